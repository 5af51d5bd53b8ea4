#include "bogie/wheel_rail/contact_law.h"

#include <cmath>

namespace bogie {

NormalContact updateNormalContact(const RsgeoRow& t, double dq_m) {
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

CreepForce sheCreepForce(double xi_x, double xi_y, double xi_s, double C11, double C22, double C23,
                         const NormalContact& n, double G, double mu) {
    CreepForce f;
    if (n.N_N <= 0.0) {
        f.saturation = 0.0;
        return f;
    }
    const double ab = n.a_m * n.b_m;
    const double Fx = -ab * G * C11 * xi_x;
    const double Fy = -ab * G * (C22 * xi_y + std::sqrt(ab) * C23 * xi_s);
    // |F~| (unsaturated) without std::hypot's overflow guard: the squares overflow only above
    // 1e154 N, far beyond any creep force
    const double Flin = std::sqrt(Fx * Fx + Fy * Fy);
    if (Flin == 0.0) return f;  // no creepage, no force (saturation 1)
    const double limit = mu * n.N_N;
    const double u = Flin / limit;
    const double F = u < 3.0 ? limit * (u - u * u / 3.0 + u * u * u / 27.0) : limit;
    f.saturation = F / Flin;
    f.Fx_N = f.saturation * Fx;
    f.Fy_N = f.saturation * Fy;
    return f;
}

}  // namespace bogie
