// The explicit SUNDIALS solvers' methods on the linear oscillator x'' = -w^2 x (the model of a
// lightly damped contact mode), where their properties are closed forms: with the error control
// out of the way (tolerances of 1e3, so every step is accepted, and a maximum step h, so every
// step is h) each step multiplies the oscillator's state by the method's stability polynomial
// R(i h w), and the global error after a fixed time falls as h^p for a method of order p.

#include <arkode/arkode_erkstep.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "bogie/models/state_layout.h"
#include "bogie/models/time_integrator.h"
#include "models/classic_rk4_table.h"
#include "models/stability_step.h"

namespace {

using bogie::StateVector;

// y = (x [m], v [m/s]); x' = v, v' = -w^2 x.
class Oscillator : public bogie::OdeSystem {
  public:
    explicit Oscillator(double w_rad_per_s) : m_w(w_rad_per_s) {
        m_layout.addFirstOrder("x", "m");
        m_layout.addFirstOrder("v", "m/s");
    }
    const bogie::StateLayout& layout() const override { return m_layout; }
    void rhs(double, const StateVector& y, StateVector& ydot) override {
        ydot.resize(2);
        ydot[0] = y[1];
        ydot[1] = -m_w * m_w * y[0];
    }

  private:
    double m_w;
    bogie::StateLayout m_layout;
};

// Steps of h [s] (every one accepted; the first few shorter: ARKODE's initial step grows to h)
// from x = 1 m, v = 0 to t = T [s]; returns the state.
StateVector fixedSteps(const std::string& solver, double w, double h, double T,
                       bogie::IntegratorStats* stats = nullptr) {
    Oscillator osc(w);
    bogie::SolverSettings s;
    s.name = solver;
    s.rtol = 1e3;
    s.atol = 1e3;
    s.rateScale_per_s = 1;
    s.maxStep_s = h;
    s.stabilityStepCap = false;  // every step h, also beyond the stability limit
    auto integ = bogie::makeSundialsIntegrator(osc, s);
    StateVector y0(2);
    y0 << 1.0, 0.0;
    integ->initialize(0.0, y0);
    const StateVector y = integ->advanceTo(T);
    if (stats) *stats = integ->stats();
    return y;
}

// The oscillator's energy per unit mass over its start value: (v^2 + w^2 x^2) / w^2.
double energyRatio(const StateVector& y, double w) {
    return (y[1] * y[1] + w * w * y[0] * y[0]) / (w * w);
}

}  // namespace

// erk4's Butcher table, checked by ARKODE's own order conditions (ARKodeButcherTable_CheckOrder,
// the conditions up to order 6 evaluated on the table): the method of order 4 and its embedding of
// order 3 (the error estimate; the oscillator tests below run with the error control out of the
// way), five stages, the last one first same as last (its row of A is b, c = 1: four evaluations
// a step). Seen failing with b^ set to b (an embedding of order 4) and with c4 = 0.9 (c then no
// longer the row sums of A: no order at all, the checker returns -1).
TEST(ExplicitSolvers, Erk4TableIsOfOrderFourWithAnEmbeddingOfOrderThree) {
    ARKodeButcherTable B = bogie::makeClassicRk4Table();
    ASSERT_NE(B, nullptr);
    int q = 0, p = 0;
    const int flag = ARKodeButcherTable_CheckOrder(B, &q, &p, nullptr);
    EXPECT_EQ(flag, 0) << "the orders the table declares differ from its conditions'";
    EXPECT_EQ(q, 4);
    EXPECT_EQ(p, 3);
    EXPECT_EQ(B->stages, 5);
    EXPECT_EQ(B->c[4], 1.0);
    for (int j = 0; j < 5; ++j) EXPECT_EQ(B->A[4][j], B->b[j]) << j;
    ARKodeButcherTable_Free(B);
}

// erk4 (classic Runge-Kutta 4 with a first-same-as-last 3rd-order embedding) is of order 4: on
// the oscillator (w = 2 pi rad/s, 1 s: one period) the error at the end falls 16-fold when the
// step halves (h = 1/40 -> 1/80 s; the ratio within 2 %: the next term of the error is h^5,
// measured 0.02 % here), erk3 (Bogacki-Shampine 3(2)) 8-fold. Seen failing with the
// table's b (1/6, 1/3, 1/3, 1/6) changed to (1/6, 1/6, 1/2, 1/6), a method of order 2 (ratio
// 4.0), and with Bogacki-Shampine's table in its place (8.0).
TEST(ExplicitSolvers, Erk4IsOfOrderFourAndErk3OfOrderThree) {
    const double w = 2 * M_PI;
    auto error = [&](const std::string& solver, double h) {
        const StateVector y = fixedSteps(solver, w, h, 1.0);
        return std::hypot(y[0] - std::cos(w), (y[1] + w * std::sin(w)) / w);
    };
    const double r4 = error("erk4", 1.0 / 40) / error("erk4", 1.0 / 80);
    const double r3 = error("erk3", 1.0 / 40) / error("erk3", 1.0 / 80);
    std::printf("error ratio when the step halves: erk4 %.3f (16 for order 4), erk3 %.3f (8)\n", r4,
                r3);
    EXPECT_NEAR(r4 / 16, 1.0, 0.02);
    EXPECT_NEAR(r3 / 8, 1.0, 0.02);
}

// The reason erk4 is the multibody model's default: its stability interval on the imaginary axis
// (|R(iy)| <= 1 for |y| <= 2 sqrt 2 = 2.83) against erk3's (sqrt 3 = 1.73). Each is bracketed
// within 2 % by 200 steps at h w just inside and just outside it: |R| = 0.987 (erk3, h w =
// 1.70) and 0.931 (erk4, 2.80) inside, the energy ratio after 200 steps at most 1 (|R|^400 =
// 5.7e-3 and 3.3e-13; measured 5.7e-3 and 1.6e-14: the first steps are shorter and the output
// is the interpolant's); 1.013 (erk3, 1.76) and 1.082 (erk4, 2.86) outside, the energy ratio at
// least 100 (|R|^400 = 170 and 4.8e13; measured 170 and 1.2e10). R is the method's stability
// polynomial: 1 + z + z^2/2 + z^3/6 for Bogacki-Shampine, plus z^4/24 for classic Runge-Kutta 4.
// Counted: four evaluations a step for erk4 (its fifth stage is the next step's first), three for
// erk3, plus 1-3 at the start (the first stage and ARKODE's initial-step estimate). Seen failing
// with erk4's table set to Bogacki-Shampine's.
TEST(ExplicitSolvers, StabilityIntervalsOnTheImaginaryAxisAreRungeKuttas) {
    const double w = 1700;  // rad/s, the multibody model's wheelset contact modes (~270 Hz)
    const int n = 200;
    struct Case {
        const char* solver;
        double hw;
        bool stable;
        int evaluationsPerStep;
    };
    for (const Case& c : {Case{"erk3", 1.70, true, 3}, Case{"erk3", 1.76, false, 3},
                          Case{"erk4", 2.80, true, 4}, Case{"erk4", 2.86, false, 4}}) {
        const double h = c.hw / w;
        bogie::IntegratorStats st;
        const double E = energyRatio(fixedSteps(c.solver, w, h, n * h, &st), w);
        std::printf("%s at h w = %.2f: energy ratio %.3g after %ld steps, %ld evaluations\n",
                    c.solver, c.hw, E, st.steps, st.rhsEvaluations);
        if (c.stable)
            EXPECT_LE(E, 1.0) << c.solver << " at h w = " << c.hw;
        else
            EXPECT_GE(E, 100.0) << c.solver << " at h w = " << c.hw;
        EXPECT_GE(st.steps, n) << c.solver;
        const long extra = st.rhsEvaluations - c.evaluationsPerStep * st.steps;
        EXPECT_GE(extra, 1) << c.solver;
        EXPECT_LE(extra, 3) << c.solver;
    }
}

// The stability limit the step cap uses (stability_step.h), against closed forms: classic
// Runge-Kutta 4 is stable on the imaginary axis up to |h lambda| = 2 sqrt 2 = 2.8284 and on the
// negative real axis up to 2.7853 (R(-x) = 1: the real root of x^3 - 4 x^2 + 12 x - 24 = 0);
// Bogacki-Shampine 3(2) up to sqrt 3 = 1.7321 and 2.5127 (R(-x) = -1: x^3 - 3 x^2 + 6 x - 12 =
// 0). The limit is the smallest over the fast eigenvalues (a slow one, below a tenth of the
// largest, is left out: here a growing mode of +0.5 1/s). Tolerance 0.2 %: the search's resolution
// is 0.1 %. Seen failing with the largest limit over the eigenvalues taken instead of the smallest,
// and with A read transposed in R(z) (no limit at all: the transposed table is strictly upper
// triangular).
TEST(ExplicitSolvers, StabilityStepLimitIsTheMethodsIntervalOverTheFastestEigenvalue) {
    ARKodeButcherTable rk4 = bogie::makeClassicRk4Table();
    ARKodeButcherTable bs3 = ARKodeButcherTable_LoadERK(ARKODE_BOGACKI_SHAMPINE_4_2_3);
    ASSERT_NE(rk4, nullptr);
    ASSERT_NE(bs3, nullptr);
    auto limit = [](ARKodeButcherTable B, const Eigen::VectorXcd& l) {
        return bogie::stabilityStepLimit(B, l);
    };
    const double w = 1700;  // 1/s
    Eigen::VectorXcd imag(3), real(2);
    imag << std::complex<double>(0, w), std::complex<double>(0, -w), std::complex<double>(0.5, 0);
    real << std::complex<double>(-w, 0), std::complex<double>(0.5, 0);
    EXPECT_NEAR(limit(rk4, imag) * w / (2 * std::sqrt(2.0)), 1.0, 2e-3);
    EXPECT_NEAR(limit(rk4, real) * w / 2.78529356, 1.0, 2e-3);
    EXPECT_NEAR(limit(bs3, imag) * w / std::sqrt(3.0), 1.0, 2e-3);
    EXPECT_NEAR(limit(bs3, real) * w / 2.51274532, 1.0, 2e-3);
    // the smaller of two fast modes binds: RK4 on -w (2.785 / w) and on 1.2 i w (2.828 / 1.2 w)
    Eigen::VectorXcd both(2);
    both << std::complex<double>(-w, 0), std::complex<double>(0, 1.2 * w);
    EXPECT_NEAR(limit(rk4, both) * 1.2 * w / (2 * std::sqrt(2.0)), 1.0, 2e-3);
    ARKodeButcherTable_Free(rk4);
    ARKodeButcherTable_Free(bs3);
}

// The cap on the oscillator (x'' = -w^2 x, w = 1700 rad/s) at loose tolerances: without it the
// error control lets the step grow past erk4's stability limit 2 sqrt 2 / w = 1.664 ms and
// rejects steps when the mode grows; with it no step exceeds the limit (the cap is reported,
// 1.664 ms within 0.2 %) and the energy does not grow (|R| <= 1 on the imaginary axis up to the
// limit). The cap's Jacobian takes n + 1 = 3 evaluations, counted with the run's. Seen failing
// with the cap's fraction set to 1.1 (a cap of 1.83 ms; the energy still decays: ARKODE's error
// control then rejects the steps that grow).
TEST(ExplicitSolvers, StepCapHoldsTheStepAtTheStabilityLimit) {
    const double w = 1700;
    Oscillator osc(w);
    bogie::SolverSettings s;
    s.name = "erk4";
    s.rtol = 1e-2;
    s.atol = 1e-2;
    s.rateScale_per_s = 1;
    auto integ = bogie::makeSundialsIntegrator(osc, s);
    StateVector y0(2);
    y0 << 1e-3, 0.0;
    integ->initialize(0.0, y0);
    const StateVector y = integ->advanceTo(2.0);
    const bogie::IntegratorStats st = integ->stats();
    std::printf("erk4 with the cap: %ld steps, %ld evaluations, cap %.4f ms, energy ratio %.3g\n",
                st.steps, st.rhsEvaluations, st.stabilityStepCap_s * 1e3,
                energyRatio(y, w) / energyRatio(y0, w));
    EXPECT_NEAR(st.stabilityStepCap_s * w / (2 * std::sqrt(2.0)), 1.0, 2e-3);
    EXPECT_GE(st.steps, static_cast<long>(2.0 / st.stabilityStepCap_s));
    EXPECT_LE(energyRatio(y, w) / energyRatio(y0, w), 1.0);
}
