#include "bogie/contact_geometry/hertz.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace bogie {

namespace {
/// (K - E) / (E/g^2 - K) for axis ratio g in (0, 1); increases from 0 to 1 with g.
double curvatureRatio(double g) {
    const double k = std::sqrt(1 - g * g);
    const double K = std::comp_ellint_1(k), E = std::comp_ellint_2(k);
    return (K - E) / (E / (g * g) - K);
}
}  // namespace

HertzCoefficients hertzCoefficients(double A, double B) {
    assert(A > 0 && B > 0);
    const double ratio = std::min(A, B) / std::max(A, B);
    HertzCoefficients c;
    if (ratio > 1 - 1e-12) return c;  // circular contact: m = n = r_H = 1
    double lo = 1e-8, hi = 1 - 1e-12;
    for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
        const double mid = 0.5 * (lo + hi);
        (curvatureRatio(mid) < ratio ? lo : hi) = mid;
    }
    const double g = 0.5 * (lo + hi);
    const double k = std::sqrt(1 - g * g);
    const double K = std::comp_ellint_1(k), E = std::comp_ellint_2(k);
    c.g = g;
    c.m = std::cbrt(2 * E / (M_PI * g * g));
    c.n = c.m * g;
    c.rH = 2 * K / (M_PI * c.m);
    return c;
}

HertzCoefficients hertzCoefficientsFromTheta(double theta) {
    // cos(theta) = (B - A)/(A + B) with A = 1: B = (1 + cos)/(1 - cos)
    const double ct = std::cos(theta);
    return hertzCoefficients(1.0, (1 + ct) / (1 - ct));
}

HertzContact hertzContact(double N, double A, double B, double E, double nu) {
    assert(N > 0 && A > 0 && B > 0 && E > 0);
    HertzContact h;
    h.coeff = hertzCoefficients(A, B);
    const double load = 3 * N * (1 - nu * nu) / (2 * E);
    const double c0 = std::cbrt(load / (A + B));
    const double major = h.coeff.m * c0, minor = h.coeff.n * c0;
    // the major semi-axis lies along the direction of the smaller curvature
    if (A < B) {
        h.a_m = major;
        h.b_m = minor;
    } else {
        h.a_m = minor;
        h.b_m = major;
    }
    h.q_m = h.coeff.rH * std::pow(load, 2.0 / 3.0) * std::cbrt(A + B);
    h.p0_Pa = 3 * N / (2 * M_PI * h.a_m * h.b_m);
    return h;
}

}  // namespace bogie
