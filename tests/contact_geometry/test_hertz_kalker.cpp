// Hertz contact and Kalker coefficients against closed forms and tables.
#include <gtest/gtest.h>

#include <cmath>

#include "bogie/contact_geometry/hertz.h"
#include "bogie/contact_geometry/kalker.h"

using namespace bogie;

// Sphere (radius R) on a plane: A = B = 1/(2R); closed form a = (3 N R / (4 E*))^(1/3) with
// E* = E / (2 (1 - nu^2)), approach q = a^2 / R. Acceptance tolerance 1e-3 relative (the exact
// elliptic-integral path gives ~1e-12).
TEST(Hertz, SphereOnPlane) {
    const double R = 0.46, N = 66670.2, E = 2.1e11, nu = 0.27;
    const HertzContact h = hertzContact(N, 0.5 / R, 0.5 / R, E, nu);
    const double Estar = E / (2 * (1 - nu * nu));
    const double a = std::cbrt(3 * N * R / (4 * Estar));
    EXPECT_NEAR(h.a_m / a, 1.0, 1e-3);
    EXPECT_NEAR(h.b_m / a, 1.0, 1e-3);
    EXPECT_NEAR(h.q_m / (a * a / R), 1.0, 1e-3);
    EXPECT_NEAR(h.p0_Pa / (3 * N / (2 * M_PI * a * a)), 1.0, 1e-3);
}

// Classic tables: theta = 30 deg gives m = 2.731, n = 0.493 (acceptance, to 1e-3); further rows of
// the reference document's computed table to their printed precision (1e-3 absolute for m, n;
// 1e-4 for the 4-digit n and r_H).
TEST(Hertz, CoefficientsAgainstTable) {
    const HertzCoefficients c30 = hertzCoefficientsFromTheta(30 * M_PI / 180);
    EXPECT_NEAR(c30.m, 2.731, 1e-3);
    EXPECT_NEAR(c30.n, 0.493, 1e-3);
    EXPECT_NEAR(c30.rH, 0.7263, 1e-4);
    struct Row {
        double theta, m, n, rH;
    };
    for (const Row r : {Row{10, 6.612, 0.3110, 0.4280}, Row{45, 1.927, 0.6038, 0.8547},
                        Row{60, 1.486, 0.7171, 0.9376}, Row{2, 22.24, 0.1692, 0.1793},
                        Row{85, 1.061, 0.9442, 0.9983}}) {
        const HertzCoefficients c = hertzCoefficientsFromTheta(r.theta * M_PI / 180);
        EXPECT_NEAR(c.m, r.m, r.m > 10 ? 1e-2 : 1e-3) << r.theta;
        EXPECT_NEAR(c.n, r.n, 1e-4) << r.theta;
        EXPECT_NEAR(c.rH, r.rH, 1e-4) << r.theta;
    }
}

// The reference document's worked check (S1002 on 60E1 at y = 0): A = 1.1767 /m, B = 0.3756 /m,
// N = 66.69 kN -> a = 4.66 mm, b = 9.93 mm, q = 62.6 um. Tolerances 0.005 mm, 0.01 mm, 0.05 um:
// the printed digits, plus (for b) the rounding of A and B to 4-5 digits in the document.
TEST(Hertz, WorkedCheck) {
    const HertzContact h = hertzContact(66690, 1.1767, 0.3756, 2.1e11, 0.27);
    EXPECT_NEAR(h.a_m * 1e3, 4.66, 0.005);
    EXPECT_NEAR(h.b_m * 1e3, 9.93, 0.01);
    EXPECT_NEAR(h.q_m * 1e6, 62.6, 0.05);
    EXPECT_NEAR(h.p0_Pa / 1e6, 688, 1);
}

// Every node of Kalker's table is reproduced exactly (no interpolation error at the nodes).
TEST(Kalker, TableNodesExact) {
    const double nus[3] = {0.0, 0.25, 0.5};
    for (int row = 0; row < 19; ++row) {
        const double ab = kalkerTableAxisRatio(row);
        for (int k = 0; k < 3; ++k) {
            const KalkerCoefficients t = kalkerTableNode(row, k);
            const KalkerCoefficients c = kalkerCoefficients(ab, 1.0, nus[k]);
            EXPECT_EQ(c.C11, t.C11) << row << " " << k;
            EXPECT_EQ(c.C22, t.C22) << row << " " << k;
            EXPECT_EQ(c.C23, t.C23) << row << " " << k;
        }
    }
    EXPECT_EQ(kalkerTableNode(7, 1).C23, 1.25);  // the corrected typo
}

// nu = 0.27 row of the reference document (printed to 3 decimals: 1e-3 tolerance).
TEST(Kalker, InterpolatedAtNu027) {
    struct Row {
        double ab, c11, c22, c23;
    };
    for (const Row r : {Row{0.1, 3.396, 2.521, 0.488}, Row{0.5, 3.695, 3.020, 0.939},
                        Row{1.0, 4.190, 3.693, 1.482}, Row{2.0, 5.169, 4.947, 2.644},
                        Row{10.0, 11.788, 13.006, 14.828}, Row{0.8, 3.982, 3.428, 1.261}}) {
        const KalkerCoefficients c = kalkerCoefficients(r.ab, 1.0, 0.27);
        EXPECT_NEAR(c.C11, r.c11, 1e-3) << r.ab;
        EXPECT_NEAR(c.C22, r.c22, 1e-3) << r.ab;
        EXPECT_NEAR(c.C23, r.c23, 1e-3) << r.ab;
    }
    // linear in g between rows: a/b = 0.45 is the mean of the 0.4 and 0.5 rows at nu = 0.25
    const KalkerCoefficients m = kalkerCoefficients(0.45, 1.0, 0.25);
    EXPECT_NEAR(m.C11, 0.5 * (3.53 + 3.62), 1e-12);
}

// Below g = 0.1 the closed-form asymptotes take over; they stay within 15 % of the last table row
// (they are asymptotes, not a fit) and are finite.
TEST(Kalker, AsymptotesBelowTable) {
    const KalkerCoefficients small = kalkerCoefficients(0.09, 1.0, 0.25);
    EXPECT_NEAR(small.C11 / 3.31, 1.0, 0.15);
    EXPECT_NEAR(small.C22 / 2.52, 1.0, 0.15);
    const KalkerCoefficients large = kalkerCoefficients(1.0, 0.09, 0.25);
    EXPECT_NEAR(large.C11 / 11.7, 1.0, 0.15);
    EXPECT_NEAR(large.C22 / 12.8, 1.0, 0.15);
    EXPECT_TRUE(std::isfinite(large.C23) && large.C23 > 0);
}
