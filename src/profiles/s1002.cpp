#include "bogie/profiles/s1002.h"

#include <cmath>

namespace bogie {

namespace {
// Circle parts: F = c + sign * sqrt(R^2 - (s + d)^2)
S1002Value circle(double s, double c, double sign, double radius, double d) {
    const double u = s + d;
    const double w = std::sqrt(std::max(radius * radius - u * u, 0.0));
    S1002Value v;
    v.F_mm = c + sign * w;
    v.dF = -sign * u / w;
    v.d2F_1pmm = -sign * radius * radius / (w * w * w);
    return v;
}

// Polynomial parts: F = sum c[k] s^k, with F' and F'' by Horner's scheme.
S1002Value polynomial(double s, const double* c, int degree) {
    double f = 0, df = 0, d2f = 0;
    for (int k = degree; k >= 0; --k) {
        d2f = d2f * s + 2 * df;
        df = df * s + f;
        f = f * s + c[k];
    }
    S1002Value v;
    v.F_mm = f;
    v.dF = df;
    v.d2F_1pmm = d2f;
    return v;
}
}  // namespace

S1002Value s1002(double s) {
    S1002Value v;
    if (s >= 32.15796) {  // A: 1:15 cone
        v.F_mm = 1.364323640 - 0.066666667 * s;
        v.dF = -0.066666667;
        return v;
    }
    if (s >= -26.0) {  // B: polynomial of degree 8
        static const double c[9] = {0.0,          -3.358537058e-02, 1.565681624e-03,
                                    -2.810427944e-05, 5.844240864e-08, -1.562379023e-08,
                                    5.309217349e-15,  -5.957839843e-12, 2.646656573e-13};
        return polynomial(s, c, 8);
    }
    if (s >= -35.0) {  // C: polynomial of degree 7, all terms negative
        static const double c[8] = {-4.320221063e+03, -1.038384026e+03, -1.065501873e+02,
                                    -6.051367875,     -2.054332446e-01, -4.169739389e-03,
                                    -4.687195829e-05, -2.252755540e-07};
        return polynomial(s, c, 7);
    }
    if (s >= -38.426669071) return circle(s, 16.446, -1.0, 13.0, 26.210665);  // D: flange root
    if (s >= -39.764473993) {  // E: straight flank at 70 deg
        v.F_mm = -93.576667419 - 2.747477419 * s;
        v.dF = -2.747477419;
        return v;
    }
    if (s >= -49.662510381) return circle(s, 8.834924130, 1.0, 20.0, 58.558326413);  // F
    if (s >= -62.764705882) return circle(s, 16.0, 1.0, 12.0, 55.0);                // G: tip
    return circle(s, 9.519259302, 1.0, 20.5, 49.5);                                  // H: back
}

Profile makeS1002Profile() {
    auto eval = [](double y_m) {
        const S1002Value v = s1002(y_m * 1e3);
        ProfileSample p;
        p.z_m = -v.F_mm * 1e-3;
        p.dz = -v.dF;
        p.d2z_1pm = -v.d2F_1pmm * 1e3;
        return p;
    };
    return Profile::fromEvaluator(ProfileKind::Wheel, "S1002", kS1002SMin_mm * 1e-3,
                                  kS1002SMax_mm * 1e-3, eval);
}

}  // namespace bogie
