#pragma once
/// @file
/// Kalker's linear creepage coefficients C11, C22, C23 for an elliptic contact (Kalker 1967;
/// Kalker 1990, Table E.3, as in CONTACT's `linrol`; ../shared/reference/wheel-rail-contact.md s. 3).
///
/// Table: 19 rows of the axis ratio, a/b = 0.1 ... 1.0 then b/a = 0.9 ... 0.1 (a: semi-axis in the
/// rolling direction, b: lateral), for nu = 0, 0.25, 0.5 (with C23(a/b = 0.8, nu = 0.25) = 1.25).
/// Interpolation (CONTACT `linrol`): g = min(a/b, b/a); linear in g between the rows of the branch
/// (a <= b or a >= b); across nu a parabola in 1/C through nu = 0, 0.25, 0.5:
///   1/C(nu) = 8(nu-0.25)(nu-0.5)/C(0) - 16 nu(nu-0.5)/C(0.25) + 8 nu(nu-0.25)/C(0.5).
/// For g < 0.1 Kalker's closed-form asymptotes are used (a << b and a >> b forms).
/// Forces (for the user): Fx = -G a b C11 vx, Fy = -G a b C22 vy - G (ab)^1.5 C23 phi.
/// All coefficients dimensionless.

namespace bogie {

struct KalkerCoefficients {
    double C11 = 0, C22 = 0, C23 = 0;
};

/// Coefficients for semi-axes a (rolling direction) and b (lateral) and Poisson ratio nu in
/// [0, 0.5].
KalkerCoefficients kalkerCoefficients(double a_m, double b_m, double nu);

/// The table itself: row 0..18 (a/b = 0.1 ... 1, b/a = 0.9 ... 0.1), nu index 0..2 (0, 0.25, 0.5).
KalkerCoefficients kalkerTableNode(int row, int nuIndex);
/// a/b of table row 0..18.
double kalkerTableAxisRatio(int row);

}  // namespace bogie
