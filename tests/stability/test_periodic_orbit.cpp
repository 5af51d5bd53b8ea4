// Shooting and pseudo-arclength continuation of periodic orbits (periodic_orbit.h) on an analytic
// case: the normal form of a subcritical Hopf bifurcation with a fold of cycles,
//   r' = r (mu + r^2 - r^4),  theta' = omega,
// in Cartesian coordinates. Its cycles satisfy mu = r^4 - r^2: a Hopf point at mu = 0 (r = 0), a
// fold at mu = -1/4 (r^2 = 1/2); the outer cycles (r^2 > 1/2) are stable, the inner ones unstable,
// with the radial multiplier exp(T r d/dr(mu + r^2 - r^4)) = exp(T (2 r^2 - 4 r^4)), T = 2 pi /
// omega.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bogie/analysis/periodic_orbit.h"

namespace bogie {
namespace {

constexpr double kOmega = 2.0;
constexpr double kPi = 3.14159265358979323846;

// Classical RK4, 4000 fixed steps per T: smooth in (y0, T, p), error ~1e-12.
void rk4Flow(ShootingProblem& problem, double p, const Eigen::VectorXd& y0, double T,
             Eigen::VectorXd& yT) {
    const int steps = 4000;
    const double h = T / steps;
    Eigen::VectorXd y = y0, k1, k2, k3, k4;
    for (int i = 0; i < steps; ++i) {
        problem.rhs(p, y, k1);
        problem.rhs(p, y + 0.5 * h * k1, k2);
        problem.rhs(p, y + 0.5 * h * k2, k3);
        problem.rhs(p, y + h * k3, k4);
        y += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    yT = y;
}

// Third state z' = zRate z (default -3): a decaying direction as a vehicle's damped modes are.
class NormalForm : public ShootingProblem {
  public:
    explicit NormalForm(double zRate = -3.0) : m_zRate(zRate) {}
    int size() const override { return 3; }
    void rhs(double mu, const Eigen::VectorXd& y, Eigen::VectorXd& f) override {
        const double r2 = y[0] * y[0] + y[1] * y[1];
        const double g = mu + r2 - r2 * r2;
        f.resize(3);
        f << g * y[0] - kOmega * y[1], g * y[1] + kOmega * y[0], m_zRate * y[2];
    }
    // d f / d y
    Eigen::Matrix3d jacobian(double mu, const Eigen::VectorXd& y) const {
        const double x = y[0], v = y[1], r2 = x * x + v * v;
        const double g = mu + r2 - r2 * r2, dg = 1.0 - 2.0 * r2;  // dg/dx = 2 x dg, dg/dv = 2 v dg
        Eigen::Matrix3d J;
        J << g + 2 * x * x * dg, -kOmega + 2 * x * v * dg, 0, kOmega + 2 * x * v * dg,
            g + 2 * v * v * dg, 0, 0, 0, m_zRate;
        return J;
    }
    double m_zRate;
    void flow(double mu, const Eigen::VectorXd& y0, double T, Eigen::VectorXd& yT) override {
        rk4Flow(*this, mu, y0, T, yT);
    }
};

// The same with its variational equations: RK4 on (y, S), S' = J(y) S, the steps of flow().
class NormalFormVariational : public NormalForm {
  public:
    bool flowSensitivity(double mu, const Eigen::VectorXd& y0, double T, const Eigen::MatrixXd& V,
                         Eigen::VectorXd& yT, Eigen::MatrixXd& S) override {
        ++calls;
        const int steps = 4000;
        const double h = T / steps;
        Eigen::VectorXd y = y0, k1, k2, k3, k4;
        S = V;
        for (int i = 0; i < steps; ++i) {
            rhs(mu, y, k1);
            const Eigen::VectorXd y2 = y + 0.5 * h * k1;
            rhs(mu, y2, k2);
            const Eigen::VectorXd y3 = y + 0.5 * h * k2;
            rhs(mu, y3, k3);
            const Eigen::VectorXd y4 = y + h * k3;
            rhs(mu, y4, k4);
            const Eigen::MatrixXd L1 = jacobian(mu, y) * S;
            const Eigen::MatrixXd L2 = jacobian(mu, y2) * (S + 0.5 * h * L1);
            const Eigen::MatrixXd L3 = jacobian(mu, y3) * (S + 0.5 * h * L2);
            const Eigen::MatrixXd L4 = jacobian(mu, y4) * (S + h * L3);
            y += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
            S += h / 6.0 * (L1 + 2 * L2 + 2 * L3 + L4);
        }
        yT = y;
        return true;
    }
    int calls = 0;
};

// A pitchfork of cycles: the unit cycle r' = r (1 - r^2), theta' = omega, and z' = z (p - z^2).
// The cycle at z = 0 exists for every p, with the multiplier exp(p T) of z: stable for p < 0,
// unstable for p > 0; the cycles z = +-sqrt(p) branch off at p = 0.
class PitchforkOfCycles : public ShootingProblem {
  public:
    int size() const override { return 3; }
    void rhs(double p, const Eigen::VectorXd& y, Eigen::VectorXd& f) override {
        const double g = 1.0 - (y[0] * y[0] + y[1] * y[1]);
        f.resize(3);
        f << g * y[0] - kOmega * y[1], g * y[1] + kOmega * y[0], y[2] * (p - y[2] * y[2]);
    }
    void flow(double p, const Eigen::VectorXd& y0, double T, Eigen::VectorXd& yT) override {
        rk4Flow(*this, p, y0, T, yT);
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

// The multipliers are the Poincare map's: the trivial one is removed by the section, not guessed
// as the eigenvalue of M nearest 1. A real multiplier within 3.2e-8 of 1 (z' = -1e-8 z:
// exp(-1e-8 T)) lies closer to 1 than the differenced M's own trivial eigenvalue (steps of 1e-3:
// measured 5.6e-7 off): taken as the trivial one, it would be dropped and that error reported in
// its place.
TEST(PeriodicOrbit, AMultiplierNearOneIsNotTakenForTheTrivialOne) {
    NormalForm nf(-1e-8);
    std::vector<ShootingProblem*> w{&nf};
    ContinuationSettings s = settings();
    s.fdRelative = 1e-3;
    const double mu = -0.1;
    const OrbitPoint o = solveOrbit(w, mu, Eigen::Vector3d(1.1, 0.05, 0.0), 3.0, s);
    const double T = 2 * kPi / kOmega;
    ASSERT_EQ(o.multipliers.size(), 2);
    // the case: M's eigenvalue nearest 1 is z's, not the trivial one
    EXPECT_LT(std::abs(o.trivial - std::exp(-1e-8 * T)), 1e-9);
    // z is decoupled (M_zz = exp(-1e-8 T) exactly, differenced: roundoff 1e-12): within 1e-9.
    double nearest = 1e9;
    for (int j = 0; j < o.multipliers.size(); ++j)
        nearest = std::min(nearest, std::abs(o.multipliers[j] - std::exp(-1e-8 * T)));
    EXPECT_LT(nearest, 1e-9);
    EXPECT_TRUE(o.stable);
}

// The variational equations (flowSensitivity) give M: the multipliers to RK4's accuracy (1e-9
// here, against 1e-5 by differences), with z's scale 0.01 (the directions are scaled by it and
// the columns unscaled).
TEST(PeriodicOrbit, MonodromyFromTheVariationalEquations) {
    NormalFormVariational nf;
    std::vector<ShootingProblem*> w{&nf};
    ContinuationSettings s = settings();
    s.scale = Eigen::Vector3d(1.0, 1.0, 0.01);
    const double mu = -0.1;
    const double r = std::sqrt(0.5 * (1 + std::sqrt(1 + 4 * mu)));
    const OrbitPoint o = solveOrbit(w, mu, Eigen::Vector3d(1.1, 0.05, 0.002), 3.0, s);
    EXPECT_GT(nf.calls, 0);
    const double T = 2 * kPi / kOmega;
    const double r2 = r * r;
    EXPECT_NEAR(radius(o), r, 1e-7);
    ASSERT_EQ(o.multipliers.size(), 2);
    EXPECT_NEAR(std::abs(o.multipliers[0]), std::exp(T * (2 * r2 - 4 * r2 * r2)), 1e-9);
    EXPECT_NEAR(std::abs(o.multipliers[1]), std::exp(-3 * T), 1e-9);
    EXPECT_NEAR(std::abs(o.trivial), 1.0, 1e-9);
}

// A real multiplier through +1 without a fold is a branch point: reported between the two
// points that bracket p = 0, and no fold.
TEST(PeriodicOrbit, ReportsABranchPointWhereARealMultiplierCrossesOne) {
    PitchforkOfCycles pf;
    std::vector<ShootingProblem*> w{&pf};
    ContinuationSettings s = settings();
    s.dpMax = 0.02;
    s.pMin = -0.2;
    const OrbitPoint start = solveOrbit(w, 0.2, Eigen::Vector3d(1.05, 0.0, 0.0), 3.0, s, -1);
    EXPECT_FALSE(start.stable);
    const ContinuationResult r = continueOrbit(w, start, s);
    EXPECT_FALSE(r.failed) << r.stopReason;
    EXPECT_FALSE(r.foldFound);
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_EQ(r.events.front().kind, "branch-point");
    EXPECT_GT(r.events.front().pBefore, 0.0);
    EXPECT_LT(r.events.front().p, 0.0);
    EXPECT_LT(r.events.front().pBefore - r.events.front().p, 0.05);
    EXPECT_TRUE(r.points.back().stable);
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
