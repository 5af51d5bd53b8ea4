// Tests of the stability analyses on the reference model (report ch. 5.1): linear critical speed
// from eigenvalues against the report and against time simulation, Newton equilibria against long
// settled runs, the nonlinear critical speed (short variant), spectra, and bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bogie/analysis/eigen_analysis.h"
#include "bogie/analysis/nonlinear_critical.h"
#include "bogie/analysis/signal.h"
#include "bogie/analysis/spectrum.h"
#include "bogie/common/errors.h"
#include "bogie/jobs/model_registry.h"
#include "bogie/jobs/stability_jobs.h"
#include "bogie/models/reference_model.h"
#include "support/temp_dir.h"

using namespace bogie;
using ::testing::HasSubstr;

namespace {

std::shared_ptr<const RsgeoTable> dytsi() {
    static auto t = std::make_shared<const RsgeoTable>(
        RsgeoTable::read(BOGIE_TEST_DATA_DIR "/tables/report-equivalent.dat"));
    return t;
}

ReferenceModel reportModel() {
    return ReferenceModel(loadParameters(BOGIE_TEST_DATA_DIR "/parameters/report.yaml"), dytsi());
}

std::vector<double> range(double a, double step, double b) {
    std::vector<double> v;
    for (double x = a; x <= b + 1e-9; x += step) v.push_back(x);
    return v;
}

SolverSettings bdf() {
    SolverSettings s;
    s.name = "bdf";
    s.rtol = 1e-8;
    s.atol = 1e-9;
    return s;
}

}  // namespace

// Report Fig. 5.10: the hunting pair crosses the imaginary axis at v = 117.3 m/s. With the
// report-equivalent table we must land within 0.5 m/s (the acceptance); the frequency at
// the crossing is that of the kinematic-hunting branch, between 4 and 6 Hz.
TEST(LinearCriticalSpeed, StraightTrackMatchesReport) {
    ReferenceModel m = reportModel();
    OperatingPoint op;
    const CriticalSpeedResult r = findLinearCriticalSpeed(m, op, range(100, 1, 130), reportState());
    ASSERT_TRUE(r.found);
    EXPECT_NEAR(r.speed_mps, 117.3, 0.5);
    EXPECT_GT(r.frequency_Hz, 4.0);
    EXPECT_LT(r.frequency_Hz, 6.0);
    // The frame pitch pair is on the imaginary axis at every speed (undamped in the report's
    // equations) and must never be taken for hunting.
    for (const EigenPoint& e : r.scan) {
        bool pitchSeen = false;
        for (const Mode& md : e.modes) {
            if (md.dominantState == st::q14 && md.frequency_Hz > 1) {
                pitchSeen = true;
                EXPECT_FALSE(md.huntingCandidate);
                EXPECT_NEAR(md.lambda.real(), 0.0, 1e-8);
            }
        }
        EXPECT_TRUE(pitchSeen);
    }
}

// The linear critical speed agrees with time simulation: a small perturbation (q1 = 0.02 mm,
// far inside the linear range of the attractor) decays 1 m/s below it and grows 1 m/s above it.
// Growth/decay is measured as the ratio of the envelope of the last 2 s to that of seconds 2-4
// (after the fast transients); the eigenvalue real part there is about -+0.08 1/s, i.e. a ratio of
// about exp(-+0.08*14) = 0.33 / 3; we only require < 0.9 and > 1.1.
TEST(LinearCriticalSpeed, AgreesWithTimeSimulation) {
    ReferenceModel m = reportModel();
    OperatingPoint op;
    const CriticalSpeedResult r = findLinearCriticalSpeed(m, op, range(115, 1, 120), reportState());
    ASSERT_TRUE(r.found);
    for (double dv : {-1.0, 1.0}) {
        OperatingProgram p;
        p.start.speed_mps = r.speed_mps + dv;
        m.setProgram(p);
        StateVector y0 = r.scan.front().equilibrium.y;
        y0[st::q1] += 2e-5;
        auto integ = makeSundialsIntegrator(m, bdf());
        TrajectoryRecorder rec;
        runSimulation(m, *integ, 0, y0, 18.0, 1e-3, &rec);
        const auto q1 = rec.series(st::q1);
        const double early = halfRange(rec.t, q1, 2, 4);
        const double late = halfRange(rec.t, q1, 16, 18);
        if (dv < 0) {
            EXPECT_LT(late / early, 0.9) << "not decaying 1 m/s below " << r.speed_mps;
        } else {
            EXPECT_GT(late / early, 1.1) << "not growing 1 m/s above " << r.speed_mps;
        }
    }
}

// Newton's equilibrium equals the end state of a long settled simulation to 1e-6 m (acceptance):
// curve R = 1000 m, 2 deg, 30 m/s, 100 s of simulation (the car body roll mode, -0.104 +- 1.40i
// 1/s, decays with a 9.6 s time constant: after 100 s its trace is below 1e-7 m).
TEST(Equilibrium, NewtonEqualsLongSettledRun) {
    ReferenceModel m = reportModel();
    OperatingProgram p;
    p.start.speed_mps = 30;
    p.start.curvature_per_m = 1e-3;
    p.start.superelevation_rad = 2 * M_PI / 180;
    m.setProgram(p);
    auto integ = makeSundialsIntegrator(m, bdf());
    TrajectoryRecorder rec;
    const SimulationResult sim = runSimulation(m, *integ, 0, reportState(), 100.0, 0.1, &rec);
    const EquilibriumResult eq = findEquilibrium(m, 0, reportState());
    ASSERT_TRUE(eq.converged);
    for (int k : {1, 3, 5, 9, 10, 13}) {
        EXPECT_NEAR(eq.y[st::q(k)], sim.finalState[st::q(k)], 1e-6) << "q" << k;
    }
    for (int k : {2, 4, 6}) {
        EXPECT_NEAR(eq.y[st::q(k)], sim.finalState[st::q(k)], 1e-6) << "q" << k;  // rad
    }
    EXPECT_LT(eq.residualNorm, 1e-8);
}

// Short variant of the report's adiabatic speed reduction (Fig. 5.11/5.12: 53.97 m/s): start on
// the hunting attractor at 60 m/s (tests/data/hunting-60mps-state.csv: the end of a 140 s run
// decelerating from 130 m/s at 0.5 m/s per s), settle 3 s, reduce at 0.5 m/s per s. Acceptance:
// within 2 m/s of 53.97 m/s. The full run from 130 m/s is `bogie critical-speed
// examples/scenarios/straight.yaml --nonlinear --linear` (README).
TEST(NonlinearCriticalSpeed, StraightTrackShortVariant) {
    ReferenceModel m = reportModel();
    auto integ = makeSundialsIntegrator(m, bdf());
    NonlinearSearchSettings s;
    s.start.speed_mps = 60;
    s.settle_s = 3;
    s.rate_mps2 = -0.5;
    s.minSpeed_mps = 40;
    const StateVector y0 =
        readStateFile(BOGIE_TEST_DIR "/data/hunting-60mps-state.csv", reportLayout(1.074));
    const NonlinearCriticalResult r = findNonlinearCriticalSpeed(m, *integ, y0, s);
    ASSERT_TRUE(r.huntingAtStart);
    EXPECT_GT(r.startAmplitude_m, 5e-3);
    ASSERT_TRUE(r.found);
    EXPECT_NEAR(r.speed_mps, 53.97, 2.0);
    EXPECT_LT(r.deadSpeed_mps, r.speed_mps);  // the decay follows the collapse
}

// Power spectrum of an analytic signal: a 5.7 Hz sine plus a weaker 2 Hz one, sampled at 1 kHz for
// 4 s (frequency resolution 0.25 Hz): the parabolic peak interpolation finds 5.7 Hz to 0.02 Hz.
TEST(Spectrum, DominantFrequencyOfSines) {
    std::vector<double> x;
    for (int i = 0; i < 4000; ++i) {
        const double t = i * 1e-3;
        x.push_back(3e-3 * std::sin(2 * M_PI * 5.7 * t) + 1e-3 * std::sin(2 * M_PI * 2 * t) + 1e-4);
    }
    const Spectrum s = powerSpectrum(x, 1e-3);
    EXPECT_NEAR(s.dominant_Hz, 5.7, 0.02);
    // Parseval check on the discrete spectrum: integral of the PSD ~ variance (Hann window
    // normalised by sum w^2), to 5 %.
    double integral = 0;
    for (std::size_t k = 0; k < s.power.size(); ++k) integral += s.power[k] * 0.25;
    const double variance = 0.5 * (9e-6 + 1e-6);
    EXPECT_NEAR(integral / variance, 1.0, 0.05);
}

TEST(StabilityBadInput, RangesAndNoCrossing) {
    EXPECT_THROW(parseRange("130:0.1:100", "--speeds"), InputError);
    EXPECT_THROW(parseRange("100:0:130", "--speeds"), InputError);
    EXPECT_THROW(parseRange("100:-1:130", "--speeds"), InputError);
    EXPECT_THROW(parseRange("a:1:3", "--speeds"), InputError);
    EXPECT_THROW(parseRange("1:2", "--speeds"), InputError);
    try {
        parseRange("130:0.1:100", "--speeds");
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("reversed"));
    }
    EXPECT_EQ(parseRange("100:0.1:130", "x").size(), 301u);
    // A speed range that never crosses: the result says not found.
    ReferenceModel m = reportModel();
    const CriticalSpeedResult r =
        findLinearCriticalSpeed(m, OperatingPoint{}, range(60, 5, 80), reportState());
    EXPECT_FALSE(r.found);
    EXPECT_THROW(findLinearCriticalSpeed(m, OperatingPoint{}, {80, 70}, reportState()), InputError);
}

TEST(StabilityBadInput, NewtonNotConverging) {
    // One Newton iteration from a state far from equilibrium cannot converge: a SolverError whose
    // message names the iteration count and the residual.
    ReferenceModel m = reportModel();
    OperatingProgram p;
    p.start.speed_mps = 50;
    m.setProgram(p);
    StateVector y = reportState();
    y[st::q1] = 5e-3;
    y[st::q2_dot] = 0.3;
    NewtonSettings ns;
    ns.maxIterations = 1;
    try {
        findEquilibrium(m, 0, y, ns);
        FAIL();
    } catch (const SolverError& e) {
        EXPECT_THAT(e.what(), HasSubstr("did not converge"));
        EXPECT_THAT(e.what(), HasSubstr("residual"));
    }
}

// The hunting measure must not hide a bad signal: a NaN sample inside the window makes the half
// range NaN (std::min/max would skip it and report the range of the good samples); outside the
// window it does not matter.
TEST(Signal, HalfRangePropagatesNaN) {
    const std::vector<double> t{0, 1, 2, 3};
    const std::vector<double> x{0, 2, std::nan(""), -2};
    EXPECT_TRUE(std::isnan(halfRange(t, x, 0, 3)));
    EXPECT_DOUBLE_EQ(halfRange(t, x, 0, 1.5), 1.0);
    EXPECT_DOUBLE_EQ(halfRange(t, x, 2.5, 3), 0.0);  // one sample: no range
}

// Report what was measured. The coarse sweep scenario (5 m/s per s, 1 s settle) at R = 1250 m:
// the hunting attractor is seen to collapse 1 m/s above the linear critical speed (the fast ramp
// lags); that collapse speed is the result, marked measured (the old code replaced it by the
// linear critical speed because the two lay within 1 m/s). With a hunting threshold of 10 mm the
// 2 mm attractor at R = 2000 m does not count as hunting: no attractor is followed down, and the
// nonlinear critical speed is the linear one, marked as inferred.
TEST(NonlinearCriticalSpeed, MeasuredAndInferredAreTold) {
    {
        const Scenario s =
            loadScenario(BOGIE_TEST_DIR "/data/scenarios/sweep-fast.yaml", {"track.radius_m=1250"});
        ModelSetup m = buildModel(s);
        const CriticalSpeedsReport r = criticalSpeeds(m, s, "", true, true);
        ASSERT_TRUE(r.linearFound);
        ASSERT_TRUE(r.nonlinearFound) << r.nonlinearMessage;
        EXPECT_TRUE(r.nonlinearMeasured);
        EXPECT_EQ(r.json["nonlinear_measured"], true);
        EXPECT_DOUBLE_EQ(r.nonlinearSpeed_mps, r.json["nonlinear"]["speed_mps"].get<double>());
        EXPECT_GT(std::fabs(r.nonlinearSpeed_mps - r.linearSpeed_mps), 0.5);  // 1.0 seen
        EXPECT_LT(std::fabs(r.nonlinearSpeed_mps - r.linearSpeed_mps), 1.5);
        EXPECT_EQ(r.bifurcation, "supercritical");
    }
    {
        const Scenario s = loadScenario(BOGIE_TEST_DIR "/data/scenarios/sweep-fast.yaml",
                                        {"analysis.threshold_m=0.01"});
        ModelSetup m = buildModel(s);
        const CriticalSpeedsReport r = criticalSpeeds(m, s, "", true, true);
        ASSERT_TRUE(r.linearFound);
        ASSERT_TRUE(r.nonlinearFound);
        EXPECT_FALSE(r.nonlinearMeasured);
        EXPECT_EQ(r.json["nonlinear_measured"], false);
        EXPECT_EQ(r.nonlinearSpeed_mps, r.linearSpeed_mps);
        bool said = false;
        for (const auto& l : r.lines)
            said = said || l.find("taken as the linear one, not measured") != std::string::npos;
        EXPECT_TRUE(said);
    }
    {
        // Fig. 5.21 at R = 1900 m: 10 m/s above the linear critical speed (35.46 m/s) the
        // settling run ends at 0.113 mm, just above the 0.1 mm threshold, and the ramp's first
        // whole second stays at 0.099 mm: a weak cycle, not an attractor whose collapse can be
        // measured (the old code reported "collapsed at 45.46 m/s (measured)", 10 m/s above the
        // Hopf point).
        const Scenario s = loadScenario(BOGIE_TEST_DIR "/../examples/scenarios/fig5-21-sweep.yaml",
                                        {"track.radius_m=1900", "analysis.speeds_mps=30:1:40"});
        ModelSetup m = buildModel(s);
        const CriticalSpeedsReport r = criticalSpeeds(m, s, "", true, true);
        ASSERT_TRUE(r.linearFound);
        EXPECT_NEAR(r.linearSpeed_mps, 35.46, 0.05);
        ASSERT_TRUE(r.nonlinearFound) << r.nonlinearMessage;
        EXPECT_FALSE(r.nonlinearMeasured);
        EXPECT_EQ(r.nonlinearSpeed_mps, r.linearSpeed_mps);
        EXPECT_EQ(r.bifurcation, "supercritical");
        EXPECT_THAT(r.lines, testing::Contains(HasSubstr("below the threshold 0.1 mm over the "
                                                         "ramp's first second")));
    }
}

// Fig. 5.21 at R = 1000 m: the hunting pair that crosses first is a 10.7 Hz one at 96.78 m/s
// (the README's table, 96.8). Higher up, other hunting branches cross where the curving
// equilibrium runs into flange contact and Newton loses it (125-128 m/s, 137-144 m/s): those
// crossings cannot be bisected. They are reported as notes, and the linear critical speed is
// still found (it used to end the whole analysis with "Newton's method did not converge", and
// with it 13 of the first 17 radii the sweep reported). Tolerance 0.05 m/s: the
// bisection's 0.01 m/s and the table interpolation.
TEST(LinearCriticalSpeed, ACrossingThatCannotBeBisectedIsANote) {
    const Scenario s = loadScenario(BOGIE_SOURCE_DIR "/examples/scenarios/fig5-21-sweep.yaml");
    ModelSetup m = buildModel(s);
    const LinearCriticalReport r = linearCriticalSpeed(m, s, range(90, 1, 130));
    ASSERT_TRUE(r.result.found) << r.notFoundMessage;
    EXPECT_NEAR(r.result.speed_mps, 96.78, 0.05);
    EXPECT_NEAR(r.result.frequency_Hz, 10.73, 0.05);
    EXPECT_THAT(r.result.otherCrossings,
                testing::Contains(HasSubstr("becomes unstable between 125 and 128 m/s, not "
                                            "bisected")));
}

// Outputs that tell the truth: at R = 1000 m, 2 deg, 70 m/s the equilibrium is linearly stable
// (hunting eigenvalue -3.6 1/s) while the settling run from the centre hunts at 4.9 mm (rear
// wheelset): a hunting attractor coexists with the stable equilibrium (the nonlinear critical speed
// lies below 70 m/s in this curve). equilibrium.csv's settling_amplitude_m and the printed verdict
// say both. At 30 m/s the settling run decays (amplitude below 1 um over the last second):
// "stable"; a settling run too short to tell says so instead.
TEST(Equilibrium, SaysWhenTheSettlingRunHunts) {
    const std::string curve = BOGIE_SOURCE_DIR "/examples/scenarios/curve-r1000.yaml";
    {
        const Scenario s = loadScenario(curve, {"speed_mps=70"});
        ModelSetup m = buildModel(s);
        const EquilibriumPoint p = settleAndSolve(m, s, initialState(s, m.model->layout()));
        ASSERT_TRUE(p.leastDamped);
        EXPECT_LT(p.leastDamped->lambda.real(), 0);
        EXPECT_GT(p.settlingAmplitude_m, 1e-3);
        EXPECT_NEAR(p.settlingFrequency_Hz, 5.5, 0.5);
        EXPECT_THAT(stabilityVerdict(p, m.model->layout()),
                    HasSubstr("linearly stable; the settling run hunts at"));
        const auto row = equilibriumRow(s, m.model->layout(), p);
        const auto cols = equilibriumColumns(m.model->layout());
        ASSERT_EQ(row.size(), cols.size());
        EXPECT_EQ(cols[cols.size() - 2], "settling_amplitude_m");
        EXPECT_EQ(row[row.size() - 2], p.settlingAmplitude_m);
    }
    {
        const Scenario s = loadScenario(curve);
        ModelSetup m = buildModel(s);
        const EquilibriumPoint p = settleAndSolve(m, s, initialState(s, m.model->layout()));
        EXPECT_LT(p.settlingAmplitude_m, 1e-6);
        EXPECT_EQ(stabilityVerdict(p, m.model->layout()), "stable");
    }
    // A settling run too short for the transient is not called hunting: at 50 m/s after 3 s the
    // curve-entry oscillation (0.5 mm) is still decaying; after 1 s there is nothing to compare.
    {
        const Scenario s = loadScenario(curve, {"speed_mps=50", "end_time_s=3"});
        ModelSetup m = buildModel(s);
        const EquilibriumPoint p = settleAndSolve(m, s, initialState(s, m.model->layout()));
        EXPECT_GT(p.settlingAmplitude_m, 1e-4);
        EXPECT_THAT(stabilityVerdict(p, m.model->layout()), HasSubstr("has not settled"));
    }
    {
        const Scenario s = loadScenario(curve, {"end_time_s=1"});
        ModelSetup m = buildModel(s);
        const EquilibriumPoint p = settleAndSolve(m, s, initialState(s, m.model->layout()));
        EXPECT_THAT(stabilityVerdict(p, m.model->layout()), HasSubstr("too short to tell"));
    }
}

// An equilibrium whose hunting mode is damped can still be unstable through another mode: at
// R = 500 m, 4 deg, 50 m/s the front wheelset sits at 7.36 mm, in flange contact, and a 22.8 Hz
// mode (above the 20 Hz hunting band, dominated by the front wheelset yaw q2) has Re = +125 1/s,
// while the hunting mode has -4.8 1/s. The old verdict looked at the hunting mode only and said
// "stable"; the settling run there never comes to rest (a 13 Hz, 0.08 mm oscillation).
TEST(Equilibrium, AGrowingNonHuntingModeMakesItUnstable) {
    const Scenario s =
        loadScenario(BOGIE_SOURCE_DIR "/examples/scenarios/curve-r1000.yaml",
                     {"speed_mps=50", "track.superelevation_deg=4", "track.radius_m=500"});
    ModelSetup m = buildModel(s);
    const EquilibriumPoint p = settleAndSolve(m, s, initialState(s, m.model->layout()));
    ASSERT_TRUE(p.leastDamped);
    EXPECT_LT(p.leastDamped->lambda.real(), 0);
    ASSERT_TRUE(p.growingOther);
    EXPECT_GT(p.growingOther->lambda.real(), 10.0);
    EXPECT_GT(p.growingOther->frequency_Hz, 20.0);
    EXPECT_THAT(stabilityVerdict(p, m.model->layout()),
                HasSubstr("UNSTABLE (a non-hunting mode grows: dominant q2"));
    const auto row = equilibriumRow(s, m.model->layout(), p);
    const auto cols = equilibriumColumns(m.model->layout());
    EXPECT_EQ(cols[cols.size() - 3], "stable");
    EXPECT_EQ(row[row.size() - 3], 0.0);
}

// Contact damping (`c_contact_N_s_per_m`, not in the report): a viscous vertical force -c v_z at
// each wheel. For the wheelset vertical contact modes (two wheels) m_w z'' + 2 c z' + k z = 0, so
// c adds c / (m_w omega) to their damping ratio; for the roll modes (levers a = 0.75 m)
// I_wx phi'' + 2 c a^2 phi' + ... adds c a^2 / (I_wx omega). Checked on the four modes above
// 200 Hz at 50 m/s, both models, against the same modes without contact damping (the roll modes
// have 1e-3 of their own from the creep forces). c is small (3 kN s/m, adding about 0.0017) so
// that the mode shapes stay those of the undamped model; tolerance 10 %: the modes mix vertical,
// roll and the frame (through k3), and the contact points' levers aw differ from a by millimetres
// (measured: within 2 %).
TEST(ContactDamping, AddsItsDampingRatioToTheContactModes) {
    const BogieParameters p = loadParameters(BOGIE_TEST_DATA_DIR "/parameters/report.yaml");
    auto contactModes = [](const std::string& model, double c) {
        const Scenario s =
            loadScenario(BOGIE_SOURCE_DIR "/examples/scenarios/straight.yaml",
                         {"parameters.c_contact_N_s_per_m=" + std::to_string(c), "speed_mps=50"});
        ModelSetup m = buildModel(s, model);
        OperatingPoint op;
        op.speed_mps = 50;
        const EigenPoint e =
            analyseSpeed(*m.model, op, StateVector::Zero(m.model->layout().size()));
        std::vector<Mode> fast;
        for (const Mode& md : e.modes)
            if (md.frequency_Hz > 200 && md.lambda.imag() > 0) fast.push_back(md);
        std::sort(fast.begin(), fast.end(),
                  [](const Mode& a, const Mode& b) { return a.frequency_Hz < b.frequency_Hz; });
        return std::make_pair(fast, m.model->layout());
    };
    const double c = 3e3;  // [N s/m] per wheel
    for (const std::string model : {"reference", "simbody"}) {
        SCOPED_TRACE(model);
        const auto [undamped, layout] = contactModes(model, 0);
        const auto [damped, layout2] = contactModes(model, c);
        ASSERT_EQ(undamped.size(), 4u);
        ASSERT_EQ(damped.size(), 4u);
        for (std::size_t k = 0; k < 4; ++k) {
            const Mode& md = damped[k];
            const double omega = 2 * M_PI * md.frequency_Hz;
            const std::string& unit = layout[md.dominantState].unit;
            const bool roll = unit.rfind("rad", 0) == 0;
            const double predicted =
                roll ? c * p.a_m * p.a_m / (p.I_wx_kg_m2 * omega) : c / (p.m_w_kg * omega);
            EXPECT_NEAR(md.dampingRatio - undamped[k].dampingRatio, predicted, 0.1 * predicted)
                << layout.name(md.dominantState) << " at " << md.frequency_Hz << " Hz";
        }
    }
}
