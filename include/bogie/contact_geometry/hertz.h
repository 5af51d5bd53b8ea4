#pragma once
/// @file
/// Hertz contact of two elastic bodies of the same material (steel wheel on steel rail).
///
/// Law (Hertz 1882; Johnson, Contact Mechanics, ch. 4; Iwnicki, Handbook ch. 7):
/// - A, B [1/m]: principal relative curvatures, A in the rolling direction, B lateral
///   (half sums of the two bodies' curvatures, positive when convex towards the other body).
/// - cos(theta) = |B - A| / (A + B).
/// - Semi-axes: c0 = [3 N (1 - nu^2) / (2 E (A + B))]^(1/3); the semi-axis along the direction of the
///   smaller curvature is m c0, the other n c0 (A < B: a = m c0, b = n c0).
/// - Approach (penetration): q = r_H [3 N (1 - nu^2) / (2 E)]^(2/3) (A + B)^(1/3).
/// - m, n, r_H exactly from complete elliptic integrals K(k), E(k) (std::comp_ellint_1/2, modulus
///   k, k^2 = 1 - g^2) of the axis ratio g = n/m < 1:  min(A,B)/max(A,B) = (K - E)/(E/g^2 - K),
///   solved for g by bisection; m = (2E/(pi g^2))^(1/3), n = m g, r_H = 2K/(pi m).
/// Units: SI (N, Pa, m); m, n, r_H dimensionless.

namespace bogie {

struct HertzCoefficients {
    double m = 1, n = 1, rH = 1;
    double g = 1;  ///< n/m
};

/// m, n, r_H for principal relative curvatures A, B > 0.
HertzCoefficients hertzCoefficients(double A, double B);

/// m, n, r_H for the auxiliary angle theta [rad] (0 < theta <= pi/2).
HertzCoefficients hertzCoefficientsFromTheta(double theta_rad);

struct HertzContact {
    double a_m = 0;   ///< semi-axis in the rolling direction
    double b_m = 0;   ///< lateral semi-axis
    double q_m = 0;   ///< approach (static penetration)
    double p0_Pa = 0; ///< peak pressure 3N/(2 pi a b)
    HertzCoefficients coeff;
};

/// Ellipse and approach for normal force N, curvatures A, B (both > 0), Young's modulus E and
/// Poisson ratio nu of both bodies.
HertzContact hertzContact(double N_N, double A_1pm, double B_1pm, double E_Pa, double nu);

}  // namespace bogie
