// Shooting and pseudo-arclength continuation of periodic orbits (periodic_orbit.h) on an analytic
// case: the normal form of a subcritical Hopf bifurcation with a fold of cycles,
//   r' = r (mu + r^2 - r^4),  theta' = omega,
// in Cartesian coordinates. Its cycles satisfy mu = r^4 - r^2: a Hopf point at mu = 0 (r = 0), a
// fold at mu = -1/4 (r^2 = 1/2); the outer cycles (r^2 > 1/2) are stable, the inner ones unstable,
// with the radial multiplier exp(T r d/dr(mu + r^2 - r^4)) = exp(T (2 r^2 - 4 r^4)), T = 2 pi /
// omega.

#include <gtest/gtest.h>

#include <cmath>

#include "bogie/analysis/periodic_orbit.h"

namespace bogie {
namespace {

constexpr double kOmega = 2.0;
constexpr double kPi = 3.14159265358979323846;

// Third state z' = -3 z: a decaying direction as a vehicle's damped modes are.
class NormalForm : public ShootingProblem {
  public:
    int size() const override { return 3; }
    void rhs(double mu, const Eigen::VectorXd& y, Eigen::VectorXd& f) override {
        const double r2 = y[0] * y[0] + y[1] * y[1];
        const double g = mu + r2 - r2 * r2;
        f.resize(3);
        f << g * y[0] - kOmega * y[1], g * y[1] + kOmega * y[0], -3.0 * y[2];
    }
    // Classical RK4, 4000 fixed steps per T: smooth in (y0, T, mu), error ~1e-12.
    void flow(double mu, const Eigen::VectorXd& y0, double T, Eigen::VectorXd& yT) override {
        const int steps = 4000;
        const double h = T / steps;
        Eigen::VectorXd y = y0, k1, k2, k3, k4;
        for (int i = 0; i < steps; ++i) {
            rhs(mu, y, k1);
            rhs(mu, y + 0.5 * h * k1, k2);
            rhs(mu, y + 0.5 * h * k2, k3);
            rhs(mu, y + h * k3, k4);
            y += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
        yT = y;
    }
};

double radius(const OrbitPoint& o) { return std::hypot(o.y0[0], o.y0[1]); }

ContinuationSettings settings() {
    ContinuationSettings s;
    s.sectionIndex = 1;  // y = 0: the orbit's point on the x axis
    s.scale = Eigen::Vector3d(1.0, 1.0, 1.0);
    s.pScale = 0.1;
    s.ds = 0.05;
    s.dsMax = 0.2;
    s.dpMax = 0.05;
    s.fdRelative = 1e-6;
    s.foldConfirm = 0.01;
    s.newtonTolerance = 1e-9;
    return s;
}

TEST(PeriodicOrbit, FindsTheCycleOfTheNormalFormFromAGuess) {
    NormalForm nf;
    std::vector<ShootingProblem*> w{&nf};
    const double mu = -0.1;  // outer cycle r^2 = (1 + sqrt(1 + 4 mu)) / 2
    const double r = std::sqrt(0.5 * (1 + std::sqrt(1 + 4 * mu)));
    const OrbitPoint o = solveOrbit(w, mu, Eigen::Vector3d(1.1, 0.05, 0.2), 3.0, settings());
    // Tolerances: the RK4 flow is exact to ~1e-12 and Newton stops at 1e-9 steps.
    EXPECT_NEAR(radius(o), r, 1e-7);
    EXPECT_NEAR(o.period_s, 2 * kPi / kOmega, 1e-7);
    EXPECT_NEAR(o.y0[1], 0.0, 1e-12);
    EXPECT_TRUE(o.stable);
    // Multipliers: radial exp(T (2 r^2 - 4 r^4)), and exp(-3 T) of z; forward differences at
    // 1e-6 of the scale: 1e-5.
    const double T = 2 * kPi / kOmega;
    const double r2 = r * r;
    EXPECT_NEAR(o.maxAbsMultiplier, std::exp(T * (2 * r2 - 4 * r2 * r2)), 1e-5);
    EXPECT_NEAR(std::abs(o.trivial), 1.0, 1e-5);
    ASSERT_EQ(o.multipliers.size(), 2);
    EXPECT_NEAR(std::abs(o.multipliers[1]), std::exp(-3 * T), 1e-5);
}

TEST(PeriodicOrbit, ContinuationFindsTheFoldAndFollowsTheUnstableBranch) {
    NormalForm nf;
    std::vector<ShootingProblem*> w{&nf};
    ContinuationSettings s = settings();
    // Stop when the inner cycle has shrunk to r < 0.2 (towards the Hopf point at mu = 0).
    s.onPoint = [](const OrbitPoint& o) {
        return radius(o) < 0.2 ? std::string("shrunk") : std::string();
    };
    const OrbitPoint start = solveOrbit(w, 0.3, Eigen::Vector3d(1.2, 0.0, 0.0), kPi, s, -1);
    const ContinuationResult r = continueOrbit(w, start, s);
    EXPECT_FALSE(r.failed) << r.stopReason;
    EXPECT_EQ(r.stopReason, "shrunk");
    ASSERT_TRUE(r.foldFound);
    // The fold at mu = -1/4: the branch's lowest mu. Near the fold mu is quadratic in the
    // arclength and the steps are ~4e-3 long there: within 1e-4.
    EXPECT_NEAR(r.foldP, -0.25, 1e-4);
    EXPECT_NEAR(radius(r.foldOrbit) * radius(r.foldOrbit), 0.5, 2e-2);
    int checked = 0;
    for (const OrbitPoint& o : r.points) {
        const double r2 = radius(o) * radius(o);
        // Every point lies on mu = r^4 - r^2 (Newton's tolerance, RK4's error).
        EXPECT_NEAR(o.p, r2 * r2 - r2, 1e-7) << "r^2 = " << r2;
        // Stability away from the fold (|mu| - 1 there is larger than the differences' error).
        if (std::abs(r2 - 0.5) > 0.05) {
            EXPECT_EQ(o.stable, r2 > 0.5) << "r^2 = " << r2;
            ++checked;
        }
    }
    EXPECT_GT(checked, 10);
    // It went past the fold onto the inner branch: the last point is an unstable small cycle.
    EXPECT_LT(radius(r.points.back()), 0.2);
    EXPECT_FALSE(r.points.back().stable);
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_EQ(r.events.front().kind, "fold");
}

}  // namespace
}  // namespace bogie
