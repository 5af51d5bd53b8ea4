#include "bogie/contact_geometry/kalker.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace bogie {

namespace {
// Kalker 1990, Table E.3: {C11 nu=0, 0.25, 0.5, C22 ..., C23 ...}
constexpr double kTable[19][9] = {
    {2.51, 3.31, 4.85, 2.51, 2.52, 2.53, 0.334, 0.473, 0.731},  // a/b = 0.1
    {2.59, 3.37, 4.81, 2.59, 2.63, 2.66, 0.483, 0.603, 0.809},
    {2.68, 3.44, 4.80, 2.68, 2.75, 2.81, 0.607, 0.715, 0.889},
    {2.78, 3.53, 4.82, 2.78, 2.88, 2.98, 0.720, 0.823, 0.977},
    {2.88, 3.62, 4.83, 2.88, 3.01, 3.14, 0.827, 0.929, 1.07},
    {2.98, 3.72, 4.91, 2.98, 3.14, 3.31, 0.930, 1.03, 1.18},
    {3.09, 3.81, 4.97, 3.09, 3.28, 3.48, 1.03, 1.14, 1.29},
    {3.19, 3.91, 5.05, 3.19, 3.41, 3.65, 1.13, 1.25, 1.40},
    {3.29, 4.01, 5.12, 3.29, 3.54, 3.82, 1.23, 1.36, 1.51},
    {3.40, 4.12, 5.20, 3.40, 3.67, 3.98, 1.33, 1.47, 1.63},  // a/b = 1
    {3.51, 4.22, 5.30, 3.51, 3.81, 4.16, 1.44, 1.59, 1.77},  // b/a = 0.9
    {3.65, 4.36, 5.42, 3.65, 3.99, 4.39, 1.58, 1.75, 1.94},
    {3.82, 4.54, 5.58, 3.82, 4.21, 4.67, 1.76, 1.95, 2.18},
    {4.06, 4.78, 5.80, 4.06, 4.50, 5.04, 2.01, 2.23, 2.50},
    {4.37, 5.10, 6.11, 4.37, 4.90, 5.56, 2.35, 2.62, 2.96},
    {4.84, 5.57, 6.57, 4.84, 5.48, 6.31, 2.88, 3.24, 3.70},
    {5.57, 6.34, 7.34, 5.57, 6.40, 7.51, 3.79, 4.32, 5.01},
    {6.96, 7.78, 8.82, 6.96, 8.14, 9.79, 5.72, 6.63, 7.89},
    {10.7, 11.7, 12.9, 10.7, 12.8, 16.0, 12.2, 14.6, 18.0},  // b/a = 0.1
};

double nuParabola(double c0, double c25, double c50, double nu) {
    const double inv = 8 * (nu - 0.25) * (nu - 0.5) / c0 - 16 * nu * (nu - 0.5) / c25 +
                       8 * nu * (nu - 0.25) / c50;
    return 1.0 / inv;
}
}  // namespace

double kalkerTableAxisRatio(int row) {
    assert(row >= 0 && row < 19);
    return row <= 9 ? 0.1 * (row + 1) : 1.0 / (0.1 * (19 - row));
}

KalkerCoefficients kalkerTableNode(int row, int nuIndex) {
    assert(row >= 0 && row < 19 && nuIndex >= 0 && nuIndex < 3);
    return {kTable[row][nuIndex], kTable[row][3 + nuIndex], kTable[row][6 + nuIndex]};
}

KalkerCoefficients kalkerCoefficients(double a, double b, double nu) {
    assert(a > 0 && b > 0 && nu >= 0 && nu <= 0.5);
    KalkerCoefficients c;
    const bool aSmall = a <= b;
    const double g = aSmall ? a / b : b / a;
    if (g < 0.1) {
        if (aSmall) {  // a << b
            c.C11 = M_PI * M_PI / (4 * (1 - nu));
            c.C22 = M_PI * M_PI / 4;
            c.C23 = M_PI * std::sqrt(g) / (3 * (1 - nu)) * (1 + nu * (std::log(16 / g) - 5));
        } else {  // a >> b
            const double L = std::log(16 / (g * g));
            c.C11 = 2 * M_PI / ((L - 2 * nu) * g) * (1 + (3 - std::log(4.0)) / (L - 2 * nu));
            c.C22 = 2 * M_PI / g * (1 + (1 - nu) * (3 - std::log(4.0)) / ((1 - nu) * L + 2 * nu)) /
                    ((1 - nu) * L + 2 * nu);
            c.C23 = 2 * M_PI / (3 * std::pow(g, 1.5) * ((1 - nu) * L - 2 + 4 * nu));
        }
        return c;
    }
    // row position: a <= b uses rows 0..9 (g = 0.1 (row+1)), a >= b rows 9..18 (g = 0.1 (19-row))
    double pos = aSmall ? g * 10 - 1 : 19 - g * 10;
    if (std::fabs(pos - std::round(pos)) < 1e-9) pos = std::round(pos);  // a table node
    int r0 = static_cast<int>(std::floor(pos));
    r0 = std::clamp(r0, 0, 17);
    double t = pos - r0;
    if (aSmall && r0 >= 9) {  // g = 1 exactly
        r0 = 8;
        t = 1;
    }
    double out[3];
    for (int k = 0; k < 3; ++k) {
        double cnu[3];
        for (int j = 0; j < 3; ++j) {
            const double lo = kTable[r0][3 * k + j], hi = kTable[r0 + 1][3 * k + j];
            cnu[j] = t == 0 ? lo : (t == 1 ? hi : lo + t * (hi - lo));
        }
        out[k] = nu == 0.25 ? cnu[1] : (nu == 0 ? cnu[0] : (nu == 0.5 ? cnu[2] : nuParabola(cnu[0], cnu[1], cnu[2], nu)));
    }
    c.C11 = out[0];
    c.C22 = out[1];
    c.C23 = out[2];
    return c;
}

}  // namespace bogie
