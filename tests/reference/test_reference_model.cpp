// Tests of the reference model (the report's hand-derived equations).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "bogie/analysis/nonlinear_critical.h"
#include "bogie/analysis/signal.h"
#include "bogie/analysis/simulation.h"
#include "bogie/common/errors.h"
#include "bogie/jobs/stability_jobs.h"
#include "bogie/models/reference_model.h"
#include "bogie/scenario/scenario.h"
#include "support/reductions.h"

using namespace bogie;

namespace {

std::shared_ptr<const RsgeoTable> dytsi() {
    static auto t = std::make_shared<const RsgeoTable>(
        RsgeoTable::read(BOGIE_TEST_DATA_DIR "/tables/report-equivalent.dat"));
    return t;
}

BogieParameters reportParams() {
    return loadParameters(BOGIE_TEST_DATA_DIR "/parameters/report.yaml");
}

OperatingProgram straight(double v) {
    OperatingProgram p;
    p.start.speed_mps = v;
    return p;
}

struct Solver {
    std::string name;  ///< "": the default
    double rtol, atol;
};

SolverSettings settingsOf(const Solver& solver) {
    SolverSettings s;
    s.name = solver.name;
    s.rtol = solver.rtol;
    s.atol = solver.atol;
    return s;
}

// Integrates with CVODE BDF (or the solver named; "": the default) at the given tolerances,
// returning the trajectory.
TrajectoryRecorder run(BogieModel& m, const StateVector& y0, double tEnd, double rtol = 1e-8,
                       double atol = 1e-10, const std::string& solver = "bdf") {
    auto integ = makeSundialsIntegrator(m, settingsOf({solver, rtol, atol}));
    TrajectoryRecorder rec;
    const SimulationResult r = runSimulation(m, *integ, 0.0, y0, tEnd, 1e-3, &rec);
    EXPECT_FALSE(r.derailed) << r.derailmentMessage;
    return rec;
}

// The largest difference of q1 between two solvers over 2 s on the 130 m/s limit cycle (report
// parameters), both from the same state on it (reached by a 6 s run from q1 = 1 mm).
double q1DifferenceOnTheCycle(const Solver& a, const Solver& b) {
    ReferenceModel m(reportParams(), dytsi());
    m.setProgram(straight(130));
    StateVector y0 = reportState();
    y0[st::q1] = 1e-3;
    const StateVector yc = run(m, y0, 6.0, 1e-8, 1e-9).y.back();
    const auto ra = run(m, yc, 2.0, a.rtol, a.atol, a.name);
    const auto rb = run(m, yc, 2.0, b.rtol, b.atol, b.name);
    EXPECT_EQ(ra.t.size(), rb.t.size());
    double maxDiff = 0;
    for (std::size_t i = 0; i < std::min(ra.t.size(), rb.t.size()); ++i)
        maxDiff = test::maxAbs(maxDiff, ra.y[i][st::q1] - rb.y[i][st::q1]);
    return maxDiff;
}

}  // namespace

// With contact forces off, every suspension term of the right-hand side is checked against a value
// worked out by hand from the printed equations (report ch. 2.3). Each case sets one or two states;
// the expected accelerations are written out with their arithmetic. Tolerance 1e-12 relative:
// only floating-point rounding separates the two.
TEST(ReferenceModelRhs, SuspensionTermsAgainstHandValues) {
    ReferenceModel::Options opt;
    opt.contactForces = false;
    ReferenceModel m(reportParams(), dytsi(), opt);
    m.setProgram(straight(50.0));
    const double mw = 1022.0, mf = 2918.9, Ifz = 6780.0, Ifx = 6780.0, Icx = 2.8e5, Iwz = 678.0,
                 Iwx = 678.0, Ify = 6780.0, g = 9.82, mx = 13578.45;
    auto rel = [](double a, double b) { return std::abs(a - b) / std::max(1e-30, std::abs(b)); };
    StateVector y = reportState(), f;

    // q5 = 1 mm (frame lateral):
    //   q1'' = -2 k1 (0 - 1e-3)/mw = 2*1823000*1e-3/1022 = 3.567514677103718 (+ -mx g * 0)
    //   q5'' = (2 k1 (-2e-3) + 2 k4 (-1e-3))/mf = (-7292 - 364.6)/2918.9 = -2.6231114460927062
    //   q7'' = (2 k1 h1 (-2e-3) + 2 k4 h2 (1e-3))/Ifx = (-555.6504 + 240.05264)/6780
    y[st::q5] = 1e-3;
    m.rhs(0, y, f);
    EXPECT_LT(rel(f[st::q1_dot], 3.567514677103718), 1e-12);
    EXPECT_LT(rel(f[st::q3_dot], 3.567514677103718), 1e-12);
    EXPECT_LT(rel(f[st::q5_dot], -2.6231114460927062), 1e-12);
    EXPECT_LT(rel(f[st::q7_dot], (-555.6504 + 240.05264) / Ifx), 1e-12);
    EXPECT_LT(rel(f[st::q8_dot], 2 * 182300.0 * 0.8654 * 1e-3 / Icx), 1e-12);
    // Vertical: only the static load acts on the wheelsets without contact: q9'' = -mx g / mw.
    EXPECT_LT(rel(f[st::q9_dot], -mx * g / mw), 1e-12);

    // q6 = 1 mrad (frame yaw):
    //   q6'' = (2 d1^2 k2 (-2e-3) - k6 1e-3 + 2 b k1 (-2 b 1e-3))/Ifz
    //        = (-5606.1792 - 2710 - 8411.39... )/6780
    y.setZero();
    y[st::q6] = 1e-3;
    m.rhs(0, y, f);
    const double q6dd = (2 * 0.3844 * 3646000.0 * (-2e-3) - 2710000.0 * 1e-3 +
                         2 * 1.074 * 1823000.0 * (-2 * 1.074 * 1e-3)) /
                        Ifz;
    EXPECT_LT(rel(f[st::q6_dot], q6dd), 1e-12);
    //   q1'' = -2 k1 (-b q6)/mw = 2*1823000*1.074e-3/1022; q3'' = -q1''
    EXPECT_LT(rel(f[st::q1_dot], 2 * 1823000.0 * 1.074e-3 / mw), 1e-12);
    EXPECT_LT(rel(f[st::q3_dot], -2 * 1823000.0 * 1.074e-3 / mw), 1e-12);
    //   q2'' = -2 k2 d1^2 (0 - 1e-3)/Iwz
    EXPECT_LT(rel(f[st::q2_dot], 2 * 3646000.0 * 0.3844 * 1e-3 / Iwz), 1e-12);

    // q6_dot = 1 mrad/s: only the yaw damper D6 acts: q6'' = -500000 * 1e-3 / 6780 = -500/6780.
    y.setZero();
    y[st::q6_dot] = 1e-3;
    m.rhs(0, y, f);
    EXPECT_LT(rel(f[st::q6_dot], -500.0 / Ifz), 1e-12);

    // q8 = 1 mrad (car body roll), q8_dot = 2 mrad/s:
    //   q8'' = (-2 d2^2 (k5 q8 + D1 q8dot) + 2 k4 h3 (-h3 q8) + 2 D2 h3 (-h3 q8dot) + h4 mc g
    //   q8)/Icx
    y.setZero();
    y[st::q8] = 1e-3;
    y[st::q8_dot] = 2e-3;
    m.rhs(0, y, f);
    const double h3 = 0.8654, h4 = 0.9 - 0.8654, d2d2 = 0.68 * 0.68;
    const double q8dd =
        (-2 * d2d2 * (333300.0 * 1e-3 + 20000.0 * 2e-3) + 2 * 182300.0 * h3 * (-h3 * 1e-3) +
         2 * 29200.0 * h3 * (-h3 * 2e-3) + h4 * 44388.0 * g * 1e-3) /
        Icx;
    EXPECT_LT(rel(f[st::q8_dot], q8dd), 1e-12);
    //   q5'' = (2 k4 h3 q8 + 2 D2 h3 q8dot)/mf
    EXPECT_LT(rel(f[st::q5_dot], (2 * 182300.0 * h3 * 1e-3 + 2 * 29200.0 * h3 * 2e-3) / mf), 1e-12);

    // q13 = 1 mm (frame vertical), q14 = 1 mrad (pitch), q11 = 1 mrad (front wheelset roll):
    y.setZero();
    y[st::q13] = 1e-3;
    y[st::q14] = 1e-3;
    y[st::q11] = 1e-3;
    m.rhs(0, y, f);
    //   q13'' = (-2 k3 (2e-3) - 2 k5 1e-3)/mf
    EXPECT_LT(rel(f[st::q13_dot], (-4 * 3646000.0 * 1e-3 - 2 * 333300.0 * 1e-3) / mf), 1e-12);
    //   q14'' = -2 b k3 (2 b 1e-3)/Ify
    EXPECT_LT(rel(f[st::q14_dot], -4 * 1.074 * 1.074 * 3646000.0 * 1e-3 / Ify), 1e-12);
    //   q11'' = -2 k3 d1^2 (1e-3)/Iwx ; q7'' = 2 d1^2 k3 (q11)/Ifx
    EXPECT_LT(rel(f[st::q11_dot], -2 * 3646000.0 * 0.3844 * 1e-3 / Iwx), 1e-12);
    EXPECT_LT(rel(f[st::q7_dot], 2 * 0.3844 * 3646000.0 * 1e-3 / Ifx), 1e-12);
    //   q9'' = (2 k3 (q13 - q9) - mx g)/mw
    EXPECT_LT(rel(f[st::q9_dot], (2 * 3646000.0 * 1e-3 - mx * g) / mw), 1e-12);

    // Kinematic rows: q_k' = q_k_dot for every k.
    y.setRandom();
    y *= 1e-3;
    m.rhs(0, y, f);
    for (int k = 1; k <= 14; ++k) EXPECT_EQ(f[st::q(k)], y[st::qdot(k)]);
}

// Curve terms of the suspension-only equations: centrifugal m V^2/R and gravity along the
// superelevation, exactly as printed (report ch. 2.3).
TEST(ReferenceModelRhs, CurveAndSuperelevationTerms) {
    ReferenceModel::Options opt;
    opt.contactForces = false;
    ReferenceModel m(reportParams(), dytsi(), opt);
    OperatingProgram p;
    p.start.speed_mps = 30;
    p.start.curvature_per_m = 1.0 / 1000;
    p.start.superelevation_rad = 2 * M_PI / 180;
    m.setProgram(p);
    StateVector y = reportState(), f;
    m.rhs(0, y, f);
    const double vvR = 900.0 / 1000, phi = 2 * M_PI / 180, g = 9.82, mx = 13578.45;
    EXPECT_NEAR(f[st::q1_dot], (-mx * g * phi + 1022 * vvR) / 1022, 1e-12);
    EXPECT_NEAR(f[st::q5_dot], (-2918.9 * g * phi + 2918.9 * vvR) / 2918.9, 1e-12);
    EXPECT_NEAR(f[st::q8_dot], (0.9 - 0.8654) * 44388 * (g * phi - vvR) / 2.8e5, 1e-12);
    EXPECT_NEAR(f[st::q13_dot], -phi * vvR, 1e-12);
    EXPECT_NEAR(f[st::q9_dot], (-mx * g - 1022 * phi * vvR) / 1022, 1e-9);
}

TEST(ReferenceModelRhs, LeftRightSymmetry) {
    // Mirroring the lateral, yaw and roll states (y -> -y) mirrors the lateral, yaw and roll
    // accelerations and leaves vertical ones unchanged: the table's mirror rule and the equations
    // are symmetric. Tolerance: 1e-9 relative to the largest acceleration (interpolation rounding).
    ReferenceModel m(reportParams(), dytsi());
    m.setProgram(straight(80));
    StateVector y = StateVector::Random(kNumStates) * 1e-3, ym, f, fm;
    y[st::beta_f] *= 10;
    y[st::beta_r] *= 10;
    ym = y;
    const int odd[] = {1, 2, 3, 4, 5, 6, 7, 8, 11, 12};  // lateral, yaw, roll coordinates
    for (int k : odd) {
        ym[st::q(k)] = -y[st::q(k)];
        ym[st::qdot(k)] = -y[st::qdot(k)];
    }
    m.rhs(0, y, f);
    m.rhs(0, ym, fm);
    const double scale = f.cwiseAbs().maxCoeff();
    for (int k : odd) EXPECT_NEAR(fm[st::qdot(k)], -f[st::qdot(k)], 1e-9 * scale) << "q" << k;
    for (int k : {9, 10, 13, 14}) EXPECT_NEAR(fm[st::qdot(k)], f[st::qdot(k)], 1e-9 * scale);
    EXPECT_NEAR(fm[st::beta_f], f[st::beta_f], 1e-9 * scale);
}

TEST(ReferenceModelRhs, DerailmentNamesWheelset) {
    ReferenceModel m(reportParams(), dytsi());
    m.setProgram(straight(50));
    StateVector y = reportState(), f;
    y[st::q3] = -0.0171;
    try {
        m.rhs(1.25, y, f);
        FAIL();
    } catch (const DerailmentError& e) {
        EXPECT_EQ(e.wheelset(), "rear");
        EXPECT_DOUBLE_EQ(e.time_s(), 1.25);
        EXPECT_DOUBLE_EQ(e.limit_m(), 0.017);
    }
}

// Derailment ends the run in bounded work. With our S1002/60E1 table at 130 m/s the hunting grows
// into flange contact and a wheelset reaches the table's edge near 0.6 s (which one first depends
// on the path through the flange contact: the front one before this version's arithmetic of the
// creepages and contact angles, the rear one since; the message names it). The solver used
// to take every evaluation beyond the edge as a trial step to retry smaller and crept towards it
// without end (millions of steps within one output interval at the default atol of rates). The
// whole 0.6 s run takes about 30 000 evaluations; 100 000 leaves room for any tolerance change
// while a creep (stopped here by max_steps 300 000 per interval) exceeds it.
TEST(ReferenceModelDynamics, DerailmentEndsTheRunInBoundedWork) {
    ReferenceModel m(reportParams(), std::make_shared<const RsgeoTable>(RsgeoTable::read(
                                         BOGIE_TEST_DATA_DIR "/tables/s1002-60e1.dat")));
    m.setProgram(straight(130));
    StateVector y0 = reportState();
    y0[st::q1] = 1e-3;
    SolverSettings s = settingsOf({"bdf", 1e-8, 1e-9});
    s.rateScale_per_s = 100;
    s.maxSteps = 300000;
    auto integ = makeSundialsIntegrator(m, s);
    const SimulationResult r = runSimulation(m, *integ, 0.0, y0, 1.0, 1e-3, nullptr);
    ASSERT_TRUE(r.derailed) << "the run reached 1 s without derailing";
    EXPECT_THAT(r.derailmentMessage, ::testing::AnyOf(::testing::HasSubstr("front wheelset"),
                                                      ::testing::HasSubstr("rear wheelset")));
    EXPECT_LT(integ->stats().rhsEvaluations, 100000);
}

// Report Fig. 5.1: at 40 m/s on straight track the bogie returns to the centre. Acceptance: the
// front wheelset lateral amplitude in the last second is below 1 % of the first second's.
TEST(ReferenceModelDynamics, StableAt40) {
    ReferenceModel m(reportParams(), dytsi());
    m.setProgram(straight(40));
    StateVector y0 = reportState();
    y0[st::q1] = 1e-3;
    const auto rec = run(m, y0, 6.0, 1e-8, 1e-9);
    const auto q1 = rec.series(st::q1);
    const double first = halfRange(rec.t, q1, 0, 1);
    const double last = halfRange(rec.t, q1, 5, 6);
    EXPECT_LT(last, 0.01 * first) << "first " << first << " last " << last;
}

// Report Fig. 5.3-5.5: at 130 m/s the bogie hunts on a limit cycle "just under 6 Hz". Short
// variant (8 s; the full 10 s run is examples/scenarios/straight.yaml): the amplitude of the last
// two seconds is steady within 5 % and the frequency lies in [5, 6) Hz.
TEST(ReferenceModelDynamics, HuntsAt130JustUnder6Hz) {
    ReferenceModel m(reportParams(), dytsi());
    m.setProgram(straight(130));
    StateVector y0 = reportState();
    y0[st::q1] = 1e-3;
    const auto rec = run(m, y0, 8.0, 1e-8, 1e-9);
    const auto q1 = rec.series(st::q1);
    const double a6 = halfRange(rec.t, q1, 6, 7);
    const double a7 = halfRange(rec.t, q1, 7, 8);
    EXPECT_GT(a7, 3e-3);  // a hunting amplitude of millimetres (flange contact from 8.7 mm)
    EXPECT_NEAR(a7 / a6, 1.0, 0.05);
    const double f = crossingFrequency(rec.t, q1, 6, 8);
    EXPECT_GE(f, 5.0);
    EXPECT_LT(f, 6.0);
}

// ARKODE SDIRK and CVODE BDF on the same 2 s hunting run (starting on the limit cycle, reached by
// a 6 s run). Both run at rtol 1e-8, atol 1e-10; the global error of each is bounded by about
// (tolerance) x (growth of perturbations over the run). On the limit cycle perturbations along the
// orbit neither grow nor decay, so we allow 1e-3 of the 5 mm amplitude: 5 um on q1.
TEST(ReferenceModelDynamics, SdirkAndBdfAgreeOnHuntingRun) {
    const double maxDiff = q1DifferenceOnTheCycle({"bdf", 1e-8, 1e-10}, {"sdirk", 1e-8, 1e-10});
    EXPECT_LT(maxDiff, 5e-6) << "max |q1_bdf - q1_sdirk| = " << maxDiff;
}

// The default solver, ARKODE's explicit Dormand-Prince 5(4) (erk), at the default tolerances
// (rtol 1e-8, atol 1e-9, rates x 100 1/s) against CVODE BDF at rtol 1e-10, atol 1e-12 on the same
// 2 s on the 130 m/s limit cycle (reached by a 6 s run): the explicit solver's step is held by the
// stability of the 230-280 Hz contact modes, and this checks that it follows the vehicle's motion
// as accurately as the implicit one. Tolerance as above: 1e-3 of the 5 mm amplitude, 5 um on q1
// (measured 0.3 um).
TEST(ReferenceModelDynamics, ErkAgreesWithTightBdfOnHuntingRun) {
    const SolverSettings defaults;
    const double maxDiff =
        q1DifferenceOnTheCycle({"bdf", 1e-10, 1e-12}, {"", defaults.rtol, defaults.atol});
    EXPECT_LT(maxDiff, 5e-6) << "max |q1_bdf - q1_erk| = " << maxDiff;
}

// The shipped scenarios' solver (straight.yaml: erk, ARKODE's Dormand-Prince 5(4), at rtol 1e-8,
// atol 1e-9, rates x 100 1/s) on the README's main job (130 m/s, 10 s from q1 = 1 mm), against
// the same method at rtol 1e-10, atol 1e-12: q1's amplitude over the last second within 0.2 % and
// its frequency within 0.1 %, the aims of issue 14 (measured 5.0324 against 5.0330 mm; 5.669 Hz
// both). The growth from 1 mm to the cycle amplifies integration error, so a setting that costs
// accuracy shows here (seen failing with erk3 at rtol 1e-5, atol 1e-6 in straight.yaml: 0.81 %;
// 1e-4, 1e-5: 1.05 %).
TEST(ReferenceModelDynamics, ShippedScenarioSolverMeetsTheAccuracyAimsOnTheMainJob) {
    const Scenario sc = loadScenario(BOGIE_SOURCE_DIR "/examples/scenarios/straight.yaml");
    ASSERT_EQ(sc.model, "reference");
    ReferenceModel m(reportParams(), dytsi());
    m.setProgram(straight(sc.speed_mps));
    StateVector y0 = reportState();
    y0[st::q1] = 1e-3;
    const SolverSettings tight = settingsOf({"erk", 1e-10, 1e-12});
    double amplitude[2], frequency[2];
    int k = 0;
    for (const SolverSettings& s : {sc.solver, tight}) {
        auto integ = makeSundialsIntegrator(m, s);
        TrajectoryRecorder rec;
        const SimulationResult r = runSimulation(m, *integ, 0.0, y0, 10.0, 1e-3, &rec);
        ASSERT_FALSE(r.derailed) << r.derailmentMessage;
        amplitude[k] = halfRange(rec.t, rec.series(st::q1), 9.0, 10.0);
        frequency[k] = crossingFrequency(rec.t, rec.series(st::q1), 9.0, 10.0);
        ++k;
    }
    EXPECT_GT(amplitude[1], 4e-3);  // the limit cycle, not a decay
    EXPECT_NEAR(amplitude[0] / amplitude[1], 1.0, 2e-3)
        << sc.solver.name << ": " << amplitude[0] << " m against " << amplitude[1] << " m";
    EXPECT_NEAR(frequency[0] / frequency[1], 1.0, 1e-3)
        << sc.solver.name << ": " << frequency[0] << " Hz against " << frequency[1] << " Hz";
}

// The shipped scenario's solver follows the report's model (no contact damping) down a slow ramp
// as the rtol 1e-10 run does: at -0.05 m/s per s from the hunting attractor at 56 m/s the
// collapse is where the chattering attractor ends (README *Bifurcation diagram*: the undamped
// 246-266 Hz contact modes are excited on the cycle and keep it alive below the orbit's fold).
// Within 0.1 m/s, the aim for a nonlinear critical speed (measured 54.08 against 54.06 m/s).
// The reason erk3 is not the reference model's default: Bogacki-Shampine's step sits at its
// stability limit on those modes and damps them numerically, and its ramp collapses where the
// damped model's does (53.42-53.43 m/s at every erk3 tolerance from 1e-6 / 1e-7 to 1e-7 / 1e-8;
// seen failing with straight.yaml's solver set to erk3).
TEST(ReferenceModelDynamics, ShippedScenarioSolverFollowsTheUndampedSlowRampAsTheTightRun) {
    const Scenario sc =
        loadScenario(BOGIE_SOURCE_DIR "/examples/scenarios/straight.yaml",
                     {"initial.from=" BOGIE_TEST_DIR "/data/hunting-60mps-state.csv"});
    ReferenceModel m(reportParams(), dytsi());
    const StateVector y0 = initialState(sc, m.layout());
    SolverSettings tight = sc.solver;
    tight.rtol = 1e-10;
    tight.atol = 1e-12;
    double collapse[2];
    int k = 0;
    for (const SolverSettings& s : {sc.solver, tight}) {
        auto integ = makeSundialsIntegrator(m, s);
        NonlinearSearchSettings
            ns;  // as `critical-speed --nonlinear --start-speed 56 --rate -0.05`
        ns.start = sc.program().start;
        ns.start.speed_mps = 56;
        ns.settle_s = sc.analysis.settle_s;
        ns.rate_mps2 = -0.05;
        ns.minSpeed_mps = sc.analysis.minSpeed_mps;
        ns.outputStep_s = sc.outputStep_s;
        ns.detector = huntingDetectorOf(sc, m.layout());
        const NonlinearCriticalResult r = findNonlinearCriticalSpeed(m, *integ, y0, ns);
        ASSERT_TRUE(r.huntingAtStart);
        ASSERT_TRUE(r.found);
        collapse[k++] = r.speed_mps;
    }
    EXPECT_NEAR(collapse[0], collapse[1], 0.1) << sc.solver.name << ": collapse at " << collapse[0]
                                               << " m/s, rtol 1e-10 at " << collapse[1];
}

// The rates' absolute tolerance is atol x rateScale_per_s (time_integrator.h): weighing them by the
// top of the hunting band (100 1/s) stops the solver resolving the um-amplitude 230-280 Hz contact
// modes. The README's main job (130 m/s, 10 s from q1 = 1 mm, rtol 1e-8, atol 1e-9), at 100 and
// with one atol for all states: fewer than half the steps are asserted (measured 75 k against
// 257 k), and q1's amplitude over the last second within 0.1 % of the one-atol run (the README's
// accuracy aim is 0.2 % against rtol 1e-10; measured 5.0329 against 5.0329 mm before this version's
// contact-law change, which moved the rate-scaled run to 5.0332 mm, 74.9 k steps). The growth from
// 1 mm to the cycle amplifies integration error, so a scale that costs accuracy shows here; without
// the scale the steps stay as they are (seen failing: 257 k against 257 k).
TEST(ReferenceModelDynamics, RateScaleCutsStepsKeepingTheAmplitude) {
    ReferenceModel m(reportParams(), dytsi());
    m.setProgram(straight(130));
    StateVector y0 = reportState();
    y0[st::q1] = 1e-3;
    auto runWith = [&](double k, long& steps) {
        SolverSettings s = settingsOf({"bdf", 1e-8, 1e-9});
        s.rateScale_per_s = k;
        auto integ = makeSundialsIntegrator(m, s);
        TrajectoryRecorder rec;
        const SimulationResult r = runSimulation(m, *integ, 0.0, y0, 10.0, 1e-3, &rec);
        EXPECT_FALSE(r.derailed) << r.derailmentMessage;
        steps = r.stats.steps;
        return halfRange(rec.t, rec.series(st::q1), 9.0, 10.0);
    };
    long steps1 = 0, steps100 = 0;
    const double a1 = runWith(1, steps1);
    const double a100 = runWith(100, steps100);
    EXPECT_LT(steps100, steps1 / 2) << steps100 << " steps scaled, " << steps1 << " with one atol";
    EXPECT_NEAR(a100 / a1, 1.0, 1e-3)
        << "q1 amplitude " << a100 << " m scaled, " << a1 << " m with one atol";
}

// Curve R = 1000 m, 2 deg, 30 m/s (report Fig. 5.13/5.14): the run settles to an equilibrium
// (lateral and yaw rates below 1e-5 after 10 s; the car body roll and the frame pitch are left out:
// the report's equations give the car roll a lightly damped mode (its Fig. 5.31/5.32) and the
// frame pitch none at all), shifted outwards (towards the left rail in this right-hand
// curve), the wheelsets yawed on either side of zero as the ideal +-b/R.
TEST(ReferenceModelDynamics, CurveSettlesToEquilibrium) {
    ReferenceModel m(reportParams(), dytsi());
    OperatingProgram p;
    p.start.speed_mps = 30;
    p.start.curvature_per_m = 1.0 / 1000;
    p.start.superelevation_rad = 2 * M_PI / 180;
    m.setProgram(p);
    const auto rec = run(m, reportState(), 10.0, 1e-8, 1e-9);
    const StateVector& y = rec.y.back();
    // Wheelsets below 1e-5; the frame's lateral and yaw rates below 1e-4 (it is coupled to the
    // car body roll mode through h2, h3).
    for (int k = 1; k <= 4; ++k) EXPECT_LT(std::abs(y[st::qdot(k)]), 1e-5) << "q" << k;
    for (int k = 5; k <= 6; ++k) EXPECT_LT(std::abs(y[st::qdot(k)]), 1e-4) << "q" << k;
    EXPECT_GT(y[st::q1], 1e-3);
    EXPECT_GT(y[st::q3], 1e-3);
    EXPECT_GT(y[st::q5], 1e-3);
    EXPECT_LT(y[st::q2], 0);  // front wheelset yaws towards -b/R
    EXPECT_GT(y[st::q4], 0);  // rear towards +b/R
}
