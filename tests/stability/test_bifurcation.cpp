// The bifurcation diagram of the report's bogie on straight track (bifurcation_job.h): the fold of
// the hunting cycle found by continuation against a very slow speed ramp (with contact damping,
// see below), the fold's state against simulation on both sides of it, the Hopf point against
// `eigen`, the report's hysteresis case in a curve, and a start without a cycle. Short variants:
// the continuation starts at 55 m/s, 1.5 m/s above the fold, from a state on the attractor at
// 60 m/s; the full diagram from 130 m/s is the README's example (and the benchmark
// bench_bifurcation).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "bogie/analysis/nonlinear_critical.h"
#include "bogie/common/errors.h"
#include "bogie/jobs/bifurcation_job.h"
#include "bogie/jobs/model_registry.h"
#include "bogie/scenario/scenario.h"
#include "support/csv_table.h"
#include "support/temp_dir.h"

using namespace bogie;
using ::testing::HasSubstr;

namespace {

const std::string kStraight = BOGIE_SOURCE_DIR "/examples/scenarios/straight.yaml";

struct Diagram {
    BifurcationReport report;
    std::string dir;
};

// The contact damping of the damped variant (`c_contact_N_s_per_m`, not the report's): 30 kN s/m
// per wheel, a damping ratio of 1.7 % for the wheelset vertical and roll contact modes.
const std::string kContactDamping = "parameters.c_contact_N_s_per_m=3e4";

// The straight-track continuation (reference model, with the scenario overrides given) from
// `from` down to `to` m/s or the fold, whichever comes first; no plots.
Diagram continueBetween(const std::string& dir, const std::vector<std::string>& overrides,
                        double from, double to) {
    const Scenario s = loadScenario(kStraight, overrides);
    ModelSetup m = buildModel(s);
    BifurcationOptions o;
    o.fromSpeed_mps = from;
    o.toSpeed_mps = to;
    o.stopAtFold = true;
    o.plots = false;
    return Diagram{bifurcationDiagram(m, s, dir, o), dir};
}

// A continuation from 55 m/s down to the fold, from a state on the hunting attractor at 60 m/s
// (tests/data/README.md), with the scenario overrides given.
Diagram continueFrom55(const std::string& dir, std::vector<std::string> overrides) {
    overrides.push_back("initial.from=" BOGIE_TEST_DIR "/data/hunting-60mps-state.csv");
    return continueBetween(dir, overrides, 55, 40);
}

// The collapse of the hunting attractor on a ramp at -0.05 m/s per s from 56 m/s (ten times
// slower than the report's), from the state at 60 m/s.
NonlinearCriticalResult verySlowRamp(std::vector<std::string> overrides) {
    overrides.push_back("initial.from=" BOGIE_TEST_DIR "/data/hunting-60mps-state.csv");
    const Scenario s = loadScenario(kStraight, overrides);
    ModelSetup m = buildModel(s);
    NonlinearSearchSettings ns;
    ns.start.speed_mps = 56;
    ns.settle_s = 5;
    ns.rate_mps2 = -0.05;
    ns.minSpeed_mps = 45;
    return findNonlinearCriticalSpeed(*m.model, *m.integrator, initialState(s, m.model->layout()),
                                      ns);
}

// Amplitude (half peak-to-peak) of q1 over the last second of a run of the scenario (with the
// overrides) at constant speed from the fold's state.
double amplitudeFromFoldState(const std::string& dir, double speed_mps, double duration_s,
                              const std::string& scenario = kStraight,
                              std::vector<std::string> overrides = {}) {
    overrides.push_back("initial.from=" + dir + "/fold_state.csv");
    overrides.push_back("ramps.speed_mps.rate=0");
    Scenario s = loadScenario(scenario, overrides);
    ModelSetup m = buildModel(s, "reference");
    OperatingProgram p = s.program();
    p.start.speed_mps = speed_mps;
    m.model->setProgram(p);
    TrajectoryRecorder rec;
    const SimulationResult r = runSimulation(
        *m.model, *m.integrator, 0.0, initialState(s, m.model->layout()), duration_s, 1e-3, &rec);
    EXPECT_FALSE(r.derailed || r.solverFailed);
    return huntingAmplitude(rec, 1.0, {m.model->layout().find("q1")});
}

// From the cycle at the fold, 1 m/s above it the bogie keeps hunting (the stable cycle exists
// there and the fold's orbit lies in its basin); 1 m/s below it there is no cycle and the motion
// dies. Thresholds as the issue's acceptance: above 3 mm, below 1 mm after 30 s.
void checkFoldState(const Diagram& d, const std::vector<std::string>& overrides) {
    EXPECT_GT(amplitudeFromFoldState(d.dir, d.report.fold_mps + 1.0, 30.0, kStraight, overrides),
              3e-3);
    EXPECT_LT(amplitudeFromFoldState(d.dir, d.report.fold_mps - 1.0, 30.0, kStraight, overrides),
              1e-3);
}

// The Hopf point of the equilibrium branch is `eigen`'s linear critical speed (117.28 m/s over
// 100:0.5:130, README), by the same bisection; the short variant's 40-55 m/s does not reach it,
// and its equilibria are all stable (the subcritical case: the cycle coexists with them).
void checkEquilibriumBranch(const Diagram& d) {
    EXPECT_FALSE(d.report.hopfFound);  // 40-55 m/s: below the Hopf point
    const auto lines = bogie::test::readLines(d.dir + "/branches.csv");
    ASSERT_GT(lines.size(), 12u);
    int equilibria = 0;
    for (const auto& l : lines) {
        if (l.rfind("equilibrium,", 0) != 0) continue;
        ++equilibria;
        // columns: branch, speed, period, max amplitude, 4 amplitudes, stable, ...
        std::vector<std::string> f;
        std::stringstream ss(l);
        for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
        ASSERT_GT(f.size(), 9u);
        EXPECT_EQ(f[8], "1") << l;
    }
    EXPECT_EQ(equilibria, 9);  // 40, 42, ..., 54, 55
}

}  // namespace

// The report's hysteresis case, R = 2000 m, 2 deg (report Fig. 5.26-5.30: hunting held at 49 and
// 50 m/s, gone at 48 m/s; this model's step protocol agrees, README). From the cycle settled at
// 55 m/s the branch shrinks towards the Hopf point, turns at a fold below it (subcritical) and
// comes back as the unstable cycle. Measured: Hopf 50.04 m/s (`eigen`), fold 48.72 m/s in 11 s;
// without the rejection of steps that collapse onto the equilibrium the branch slid onto it at
// 47.66 m/s and no fold was found. The full model from the fold's state dies at 48.4, 48.6 and
// 48.8 m/s and hunts at 49.0 m/s (40 s runs): the fold 0.3 m/s on either side of the computed one.
TEST(Bifurcation, CurveHysteresisCase) {
    bogie::test::TempDir d;
    const std::string curve = BOGIE_SOURCE_DIR "/examples/scenarios/fig5-21-sweep.yaml";
    const Scenario s = loadScenario(curve, {"track.radius_m=2000"});
    ModelSetup m = buildModel(s, "reference");
    BifurcationOptions o;
    o.fromSpeed_mps = 55;
    o.toSpeed_mps = 40;
    o.plots = false;  // the whole diagram: the unstable branch from the Hopf point too
    const BifurcationReport r = bifurcationDiagram(m, s, d.path(), o);
    ASSERT_TRUE(r.hopfFound);
    EXPECT_NEAR(r.hopf_mps, 50.04, 0.01);  // eigen's linear critical speed at R = 2000 m
    ASSERT_TRUE(r.foldFound) << r.stopReason;
    // the step protocol's bracket: hunting at 49 m/s, none at 48 m/s
    EXPECT_GT(r.fold_mps, 48.0);
    EXPECT_LT(r.fold_mps, 49.0);
    EXPECT_LT(r.fold_mps, r.hopf_mps - 0.5);  // subcritical
    // the full model from the fold's state: hunting 0.35 m/s above it, dying 0.3 m/s below it
    auto amplitude = [&](double v) {
        return amplitudeFromFoldState(d.path(), v, 40.0, curve, {"track.radius_m=2000"});
    };
    EXPECT_GT(amplitude(r.fold_mps + 0.35), 2e-4);  // the cycle (0.2-0.3 mm) holds or grows
    EXPECT_LT(amplitude(r.fold_mps - 0.3), 1e-5);   // decays to the equilibrium
    // The unstable cycle of the subcritical Hopf point, continued from it down in speed, meets
    // the stable branch at the fold: measured, 15 orbits from 50.10 m/s (0.05 mm, started at a
    // fifth of the fold's amplitude), unstable down to 48.81 m/s (|mu| 1.013-1.042, on the
    // unstable cycles the stable branch comes back along past its fold), stable for 3 orbits
    // from 48.84 m/s, unstable again from 48.87 up to 49.01 m/s: lowest speed 48.81 m/s, 0.09
    // from the stable branch's fold at 48.72 (before this version's contact-law change: 7 orbits,
    // lowest 48.66 m/s, 0.06; the version before, with a BDF start cycle: 12 orbits to 48.76).
    // Tolerance 0.15 m/s: the points near this piecewise smooth fold scatter by 0.2 m/s.
    ASSERT_TRUE(r.json.contains("unstable_from_hopf"));
    const nlohmann::json& u = r.json["unstable_from_hopf"];
    ASSERT_TRUE(u.value("fold_found", false)) << u.dump();
    EXPECT_NEAR(u["fold_speed_mps"].get<double>(), r.fold_mps, 0.15);
    EXPECT_GE(u["points"].get<int>(), 5);
    int unstable = 0, first = -1;
    for (const auto& l : bogie::test::readLines(d.path() + "/branches.csv")) {
        if (l.rfind("cycle-quasi-static-from-hopf,", 0) != 0) continue;
        std::vector<std::string> f;
        std::stringstream ss(l);
        for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
        ASSERT_GT(f.size(), 9u);
        if (first < 0) first = f[8] == "1" ? 1 : 0;
        unstable += f[8] == "0" ? 1 : 0;
    }
    EXPECT_EQ(first, 0);     // the small cycle near the Hopf point is unstable
    EXPECT_GE(unstable, 4);  // ... and so on down to the fold
}

// The fold (saddle-node of cycles) is the nonlinear critical speed; a ramp slow enough to follow
// the attractor collapses just below it (the cycle outlives the fold by the time it takes to
// decay). With contact damping the continuation follows the full model (only the frame pitch,
// undamped and driving nothing, is slaved) and the two agree within the issue's 0.3 m/s;
// measured: fold 53.51 m/s (the branch's end; 53.61 before this version's creepage and
// contact-angle arithmetic), collapse 53.42 m/s. Without it (the report's model) they do not, and
// for a physical reason: the undamped contact modes are excited on the cycle and grow (measured:
// their deviation from the periodic orbit grows 3-fold in 8 s at 55 m/s), so the simulated
// attractor is a cycle with contact chatter, not the periodic orbit continued, and it lives down
// to 54.09 m/s against the orbit's fold at 53.56 m/s (README, *Bifurcation diagram*).
//
// One test for the continuation's checks (ctest runs each test in its own process: the
// continuation, about 2 minutes, is computed once): the fold against the slow ramp, the fold's
// state on both sides of it, the equilibrium branch. With contact damping: the report's model
// (no contact damping) is the README's example from 130 m/s and the curve case above; its fold
// from 55 m/s (53.56 m/s; 53.58 before this version's arithmetic, 53.55-53.57 before the
// contact-law change) and its fold state
// (hunting 1 m/s above, dying 1 m/s below) were measured with this test before it moved to the
// damped model (one continuation less in CI).
TEST(Bifurcation, StraightTrackShortVariant) {
    bogie::test::TempDir dir;
    const Diagram d = continueFrom55(dir.path(), {kContactDamping});
    ASSERT_TRUE(d.report.foldFound) << d.report.stopReason;
    EXPECT_FALSE(d.report.failed);
    {
        SCOPED_TRACE("fold against a very slow ramp");
        const NonlinearCriticalResult r = verySlowRamp({kContactDamping});
        ASSERT_TRUE(r.huntingAtStart);
        ASSERT_TRUE(r.found);
        EXPECT_LT(r.speed_mps, d.report.fold_mps + 0.05)  // the ramp's lag: below the fold
            << "fold " << d.report.fold_mps << " m/s, ramp collapse " << r.speed_mps << " m/s";
        EXPECT_GT(r.speed_mps, d.report.fold_mps - 0.3)
            << "fold " << d.report.fold_mps << " m/s, ramp collapse " << r.speed_mps << " m/s";
    }
    {
        SCOPED_TRACE("the fold's state above and below the fold");
        checkFoldState(d, {kContactDamping});
    }
    {
        SCOPED_TRACE("equilibrium branch");
        checkEquilibriumBranch(d);
    }
}

// The start of the continuation is the attractor a simulation settles on. At 130 m/s the first
// seconds pass near an unstable cycle (q1 5.03 mm, its orbit's largest multiplier 1.16,
// measured), which a longer run leaves for the attractor (5.16 mm from 19 s on). Settled for 9 s
// (8 and 9 s measured alike; from the scenario's 10 s Newton reaches the stable orbit at once)
// the job finds the first orbit unstable, settles 9 s more and starts from the stable one.
// Checked against a 40 s simulation's amplitude: within 0.5 % (the attractor's amplitude holds
// to 0.1 % from 20 s on; the unstable cycle's is 3 % smaller).
TEST(Bifurcation, StartsOnTheAttractorNotOnANearbyUnstableCycle) {
    bogie::test::TempDir dir;
    const Diagram d = continueBetween(dir.path(), {"end_time_s=9"}, 130, 127);
    EXPECT_EQ(d.report.json.value("start_settle_retries", -1), 1);
    const bogie::test::CsvTable branches(dir.path() + "/branches.csv");  // throws: no file/column
    ASSERT_GT(branches.size(), 1u);
    std::size_t first = branches.size();  // the first orbit of the branch from 130 m/s
    for (std::size_t r = 0; r < branches.size() && first == branches.size(); ++r)
        if (branches.text(r, "branch") == "cycle-quasi-static") first = r;
    ASSERT_LT(first, branches.size());
    EXPECT_EQ(branches.text(first, "stable"), "1");
    // the attractor by simulation: 40 s from the scenario's start
    const Scenario s = loadScenario(kStraight);
    ModelSetup sim = buildModel(s);
    TrajectoryRecorder rec;
    const SimulationResult run = runSimulation(
        *sim.model, *sim.integrator, 0.0, initialState(s, sim.model->layout()), 40.0, 1e-3, &rec);
    ASSERT_FALSE(run.derailed || run.solverFailed);
    const double attractor = huntingAmplitude(rec, 1.0, {sim.model->layout().find("q1")});
    EXPECT_NEAR(branches.number(first, "q1_amplitude_m"), attractor, 0.005 * attractor);
}

// The README's fold of the report's model on straight track (`bogie bifurcation straight.yaml
// --stop-at-fold`): 53.60 m/s (4.695 Hz), 37 orbits from 130 m/s, confirmed by following the
// branch back. This model's fold depends on the branch's path (a loss of stability and a jump of
// the attractor, re-settled by simulation, where the path meets one, README), and so on the
// solver of the job's time-domain runs, the scenario's (seen failing with erk3 at rtol 1e-6,
// atol 1e-7 in straight.yaml: 53.56 m/s, 39 orbits), and even on the last bits of the contact
// force and the outputs' interpolation: 53.63 m/s (40 orbits) before the Hertz semi-axis scale
// became sqrt(1 + dq/q0) instead of the cube root of N/N0, 53.53 m/s (32 orbits, the branch's end
// after a jump at 93.3 m/s) before this version's creepage and contact-angle arithmetic and cubic
// output interpolation. Tolerance 0.01 m/s: the fold is printed to 0.01 m/s. About 30 s on 2
// threads.
TEST(Bifurcation, FoldOfTheMainJobIsTheReadmeValue) {
    bogie::test::TempDir dir;
    const Scenario s = loadScenario(kStraight);
    ModelSetup m = buildModel(s);
    BifurcationOptions o;
    o.stopAtFold = true;
    o.plots = false;
    const BifurcationReport r = bifurcationDiagram(m, s, dir.path(), o);
    ASSERT_TRUE(r.foldFound) << r.stopReason;
    EXPECT_NEAR(r.fold_mps, 53.60, 0.01);
    EXPECT_NEAR(r.foldFrequency_Hz, 4.695, 0.001);
    EXPECT_THAT(r.json.value("integrator", std::string()), ::testing::HasSubstr("Dormand-Prince"));
}

// `sweep critical-speeds --method continuation` (sweep.h), two radii at 2 deg.
// R = 2000 m (the report's hysteresis case): the point's nonlinear critical speed is the fold of
// the hunting cycle, continued from the state the ramp started from (60.04 m/s): measured
// 48.69 m/s, inside the step protocol's bracket (hunting at 49, none at 48 m/s), below the linear
// critical speed (50.04 m/s: subcritical) and above the ramp's collapse at -0.5 m/s per s
// (47.69 m/s: the ramp lags the fold by 1.0 m/s; kept in its own column).
// R = 900 m: the branch from the ramp's start (83.89 m/s, a flange-contact motion at 9.8 Hz) does
// not converge, and the point is continued again from 3 m/s above the ramp's collapse (50.49):
// fold 52.51 m/s, far below the linear critical speed (80.89 m/s).
// At both, from the point's fold state the full model hunts 0.35 m/s above the fold and decays
// 0.5 m/s below it (measured at 900 m: 3.12 mm held over 40 s, 0.0001 mm). About 60 s.
TEST(BifurcationCli, SweepByContinuationGivesTheFoldAtEachRadius) {
    bogie::test::TempDir d;
    const std::string curve = BOGIE_SOURCE_DIR "/examples/scenarios/fig5-21-sweep.yaml";
    std::string out;
    ASSERT_EQ(bogie::test::runCommand(std::string(BOGIE_EXE) + " sweep critical-speeds " + curve +
                                          " --radii 900:1100:2000 --jobs 2 --method continuation "
                                          "--no-plots --out " +
                                          d.path(),
                                      out),
              0)
        << out;
    const bogie::test::CsvTable t(d.path() + "/critical_speeds.csv");
    ASSERT_EQ(t.size(), 2u);
    for (const std::size_t row : {std::size_t{0}, std::size_t{1}}) {
        SCOPED_TRACE("R = " + t.text(row, "radius_m") + " m");
        const double fold = t.number(row, "fold_speed_mps");
        EXPECT_EQ(t.number(row, "continuation"), 1);
        EXPECT_EQ(t.number(row, "nonlinear_measured"), 1);
        EXPECT_EQ(t.number(row, "nonlinear_critical_speed_mps"), fold);  // the fold is the result
        EXPECT_EQ(t.number(row, "fold_confirmed"), 1);  // the sweep's own check above the fold
        EXPECT_EQ(t.number(row, "ramp_rate_mps2"), -0.5);
        EXPECT_EQ(t.number(row, "bifurcation_code"), 1);  // subcritical: below the Hopf point
        EXPECT_LT(fold, t.number(row, "linear_critical_speed_mps"));
        const double ramp = t.number(row, "ramp_collapse_speed_mps");
        EXPECT_LT(ramp, fold);        // the ramp lags the fold ...
        EXPECT_GT(ramp, fold - 2.5);  // ... by 1-2 m/s at -0.5 m/s per s
        const std::string R = "track.radius_m=" + t.text(row, "radius_m");
        const std::string point = d.path() + "/points/R" + t.text(row, "radius_m");
        EXPECT_GT(amplitudeFromFoldState(point, fold + 0.35, 40.0, curve, {R}), 2e-4);
        EXPECT_LT(amplitudeFromFoldState(point, fold - 0.5, 40.0, curve, {R}), 1e-5);
    }
    EXPECT_GT(t.number(1, "fold_speed_mps"), 48.0);  // R = 2000 m: the step protocol's bracket
    EXPECT_LT(t.number(1, "fold_speed_mps"), 49.0);
    EXPECT_NEAR(t.number(1, "linear_critical_speed_mps"), 50.04, 0.01);
    EXPECT_NEAR(t.number(0, "fold_speed_mps"), 52.51, 0.2);  // R = 900 m, after the restart
}

// `critical-speed --nonlinear --method continuation` is one point of the continuation sweep for
// the scenario as given: at R = 2000 m the checked fold (48.69 m/s, inside the step protocol's
// 48-49 m/s bracket), not the ramp's collapse (47.69 m/s), is its last line. About 40 s.
TEST(BifurcationCli, CriticalSpeedByContinuationIsTheCheckedFold) {
    bogie::test::TempDir d;
    std::string out;
    ASSERT_EQ(
        bogie::test::runCommand(std::string(BOGIE_EXE) +
                                    " critical-speed " BOGIE_SOURCE_DIR
                                    "/examples/scenarios/fig5-21-sweep.yaml --set "
                                    "track.radius_m=2000 --nonlinear --method continuation -q "
                                    "--no-plots --out " +
                                    d.path(),
                                out),
        0)
        << out;
    const nlohmann::json j =
        nlohmann::json::parse(bogie::test::readFile(d.path() + "/critical_speed.json"));
    const double fold = j.at("fold_speed_mps").get<double>();
    EXPECT_EQ(j.at("fold_confirmed").get<int>(), 1);
    EXPECT_EQ(j.at("nonlinear_critical_speed_mps").get<double>(), fold);
    EXPECT_GT(fold, 48.0);
    EXPECT_LT(fold, 49.0);
    EXPECT_LT(j.at("ramp_collapse_speed_mps").get<double>(), fold);
    char last[160];
    std::snprintf(last, sizeof last, "nonlinear critical speed: %.2f m/s (measured: the fold",
                  fold);
    EXPECT_THAT(out, HasSubstr(last));
}

TEST(BifurcationCli, NoCycleAtTheStartSpeedIsASolverFailure) {
    bogie::test::TempDir d;
    std::string out;
    const int rc = bogie::test::runCommand(std::string(BOGIE_EXE) + " bifurcation " + kStraight +
                                               " --from-speed 40 --to-speed 30 -q --no-plots"
                                               " --out " +
                                               d.path(),
                                           out);
    EXPECT_EQ(rc, kExitSolverFailure) << out;
    EXPECT_THAT(out, HasSubstr("no limit cycle at 40.00 m/s"));
    EXPECT_THAT(out, HasSubstr("--from-speed"));
}
