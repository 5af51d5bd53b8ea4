#pragma once
/// @file
/// The wheel/rail contact force law shared by both models (report ch. 2.4, 2.5, Appendix D).
///
/// Normal force (Hertz, penetration form): N = N0 (1 + dq/q0)^(3/2), where N0 and q0 are the tabled
/// static normal force and penetration and dq the additional penetration [m]; the semi-axes scale
/// as (N/N0)^(1/3) = (1 + dq/q0)^(1/2), computed in that form. A negative 1 + dq/q0 (wheel lifted)
/// gives N = 0, as the listing's `isnan(N)` rule.
///
/// Creep force (Kalker linear theory + Shen-Hedrick-Elkins saturation), in the contact frame C:
///   Fx~ = -a b G C11 xi_x,   Fy~ = -a b G (C22 xi_y + sqrt(a b) C23 xi_s)
///   u = |F~| / (mu N);  |F| = mu N (u - u^2/3 + u^3/27) for u < 3, else mu N;  F = (|F|/|F~|) F~
/// xi_x, xi_y are dimensionless creepages, xi_s the spin creepage [1/m]; a, b [m]; G [Pa]; N [N].

#include <cmath>

#include "bogie/rsgeo/rsgeo_table.h"

namespace bogie {

/// Contact quantities after the dynamic normal-force update.
struct NormalContact {
    double N_N = 0;   ///< normal force [N]
    double a_m = 0;   ///< semi-axis, longitudinal [m]
    double b_m = 0;   ///< semi-axis, lateral [m]
    double dq_m = 0;  ///< additional penetration [m]
};

/// Hertz update of the tabled static contact for an additional penetration dq [m]. Inline (as
/// sheCreepForce below): both run four times per right-hand side, and inlined the four contacts'
/// square roots and divisions can overlap.
inline NormalContact updateNormalContact(const RsgeoRow& t, double dq_m) {
    NormalContact c;
    c.dq_m = dq_m;
    const double s = 1.0 + dq_m / t.q0_m;
    if (!(s > 0.0)) return c;  // lifted: N = 0, ellipse vanishes (listing: isnan(N) -> N = 0)
    // N/N0 = s^(3/2), so the semi-axes' (N/N0)^(1/3) is sqrt(s): one square root serves both
    const double scale = std::sqrt(s);
    c.N_N = t.N_N * s * scale;
    c.a_m = t.a_m * scale;
    c.b_m = t.b_m * scale;
    return c;
}

/// Creep force in the contact frame, after SHE saturation.
struct CreepForce {
    double Fx_N = 0;        ///< longitudinal, contact frame [N]
    double Fy_N = 0;        ///< lateral (in the contact plane) [N]
    double saturation = 1;  ///< |F| / |F~| (1 = linear Kalker, -> 0 in full slip)
};

/// @param[in] xi_x, xi_y   longitudinal and lateral creepage [-]
/// @param[in] xi_s_per_m   spin creepage [1/m]
/// @param[in] C11, C22, C23 Kalker coefficients [-]
/// @param[in] contact      normal force and semi-axes
/// @param[in] G_Pa, mu     shear modulus [Pa], friction coefficient [-]
inline CreepForce sheCreepForce(double xi_x, double xi_y, double xi_s_per_m, double C11, double C22,
                                double C23, const NormalContact& contact, double G_Pa, double mu) {
    CreepForce f;
    if (contact.N_N <= 0.0) {
        f.saturation = 0.0;
        return f;
    }
    const double ab = contact.a_m * contact.b_m;
    const double Fx = -ab * G_Pa * C11 * xi_x;
    const double Fy = -ab * G_Pa * (C22 * xi_y + std::sqrt(ab) * C23 * xi_s_per_m);
    // |F~| (unsaturated) without std::hypot's overflow guard: the squares overflow only above
    // 1e154 N, far beyond any creep force
    const double Flin = std::sqrt(Fx * Fx + Fy * Fy);
    if (Flin == 0.0) return f;  // no creepage, no force (saturation 1)
    const double limit = mu * contact.N_N;
    const double u = Flin / limit;
    // |F| / |F~| = (u - u^2/3 + u^3/27) / u (u < 3), else 1 / u: one division for both
    constexpr double kThird = 1.0 / 3.0, kOne27th = 1.0 / 27.0;
    f.saturation = u < 3.0 ? 1.0 - u * kThird + u * u * kOne27th : limit / Flin;
    f.Fx_N = f.saturation * Fx;
    f.Fy_N = f.saturation * Fy;
    return f;
}

}  // namespace bogie
