// Work-precision study: accuracy against wall time, for both models and each solver over its
// tolerances. Straight track, report parameters, report-equivalent table.
//  - The limit cycle at 130 m/s: 4 s from the limit-cycle state
//  tests/data/hunting-130mps-state.csv,
//    outputs every 1 ms kept in memory; q1's amplitude (half peak-to-peak) and frequency (zero
//    crossings) over the last 2 s. Error against the same model at rtol 1e-10 (reference model,
//    atol 1e-12) or 1e-9 (multibody, Simbody's RK Merson: its error control has no atol).
//  - The nonlinear critical speed, short variant: from the 60 m/s limit cycle
//    (tests/data/hunting-60mps-state.csv), 3 s held, then -0.5 m/s per s until the attractor
//    collapses (near 52 m/s). Error against the same tight-tolerance run.
// The linear critical speed does not depend on the integrator (Newton's method and the Jacobian at
// each equilibrium; the settling run only seeds Newton), so it is not in the study.
// Writes OUT/work_precision.csv and OUT/work_precision_cycle.png, OUT/work_precision_nonlinear.png
// (OUT: the first argument left after the benchmark flags, default ./work-precision).
// Run: ./build/tests/benchmarks/bench_work_precision [OUT] (about 5 minutes).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bogie/analysis/nonlinear_critical.h"
#include "bogie/analysis/signal.h"
#include "bogie/analysis/simulation.h"
#include "bogie/io/csv_writer.h"
#include "bogie/io/gnuplot.h"
#include "bogie/models/multibody_model.h"
#include "bogie/models/reference_model.h"
#include "bogie/scenario/scenario.h"

using namespace bogie;

namespace {

const BogieParameters& params() {
    static const BogieParameters p = loadParameters(BOGIE_TEST_DATA_DIR "/parameters/report.yaml");
    return p;
}
std::shared_ptr<const RsgeoTable> table() {
    static const auto t = std::make_shared<RsgeoTable>(
        RsgeoTable::read(BOGIE_TEST_DATA_DIR "/tables/report-equivalent.dat"));
    return t;
}

struct Config {
    std::string model, solver;
    double rtol, atol, rateScale;
    bool truth = false;  ///< the tight-tolerance run the others are compared with
    std::string label() const {
        char b[160];
        std::snprintf(
            b, sizeof b, "%s %s rtol %.0e atol %.0e%s", model.c_str(), solver.c_str(), rtol, atol,
            rateScale != 1 ? (" rate x" + std::to_string(static_cast<int>(rateScale))).c_str()
                           : "");
        return b;
    }
};

struct Result {
    Config c;
    std::string study;  ///< "cycle" or "nonlinear"
    double wall_s = 0;
    long steps = 0;
    double amplitude_m = 0, frequency_Hz = 0, critical_mps = 0;
};
std::vector<Result> g_results;

std::unique_ptr<BogieModel> makeModel(const Config& c) {
    if (c.model == "reference") return std::make_unique<ReferenceModel>(params(), table());
    return std::make_unique<MultibodyModel>("", params(), table());
}
std::unique_ptr<TimeIntegrator> makeIntegrator(BogieModel& m, const Config& c) {
    SolverSettings s;
    s.name = c.solver;
    s.rtol = c.rtol;
    s.atol = c.atol;
    s.rateScale_per_s = c.rateScale;
    if (c.model == "reference") return makeSundialsIntegrator(m, s);
    return makeSimbodyIntegrator(static_cast<MultibodyModel&>(m), s);
}

void cycle(benchmark::State& state, Config c) {
    auto m = makeModel(c);
    OperatingProgram p;
    p.start.speed_mps = 130;
    m->setProgram(p);
    auto integ = makeIntegrator(*m, c);
    const StateVector y0 =
        readStateFile(BOGIE_BENCH_SOURCE_DIR "/tests/data/hunting-130mps-state.csv", m->layout());
    Result r{c, "cycle"};
    for (auto _ : state) {
        TrajectoryRecorder rec;
        const auto t0 = std::chrono::steady_clock::now();
        const SimulationResult s = runSimulation(*m, *integ, 0.0, y0, 4.0, 1e-3, &rec);
        r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        r.steps = s.stats.steps;
        const int q1 = m->layout().find("q1");
        r.amplitude_m = halfRange(rec.t, rec.series(q1), 2.0, 4.0);
        r.frequency_Hz = crossingFrequency(rec.t, rec.series(q1), 2.0, 4.0);
    }
    state.counters["wall_s"] = r.wall_s;
    state.counters["amplitude_mm"] = r.amplitude_m * 1e3;
    state.counters["frequency_Hz"] = r.frequency_Hz;
    state.counters["steps"] = static_cast<double>(r.steps);
    g_results.push_back(r);
}

void nonlinear(benchmark::State& state, Config c) {
    auto m = makeModel(c);
    auto integ = makeIntegrator(*m, c);
    NonlinearSearchSettings s;
    s.start.speed_mps = 60;
    s.settle_s = 3;
    s.rate_mps2 = -0.5;
    s.minSpeed_mps = 40;
    const StateVector y0 =
        readStateFile(BOGIE_BENCH_SOURCE_DIR "/tests/data/hunting-60mps-state.csv", m->layout());
    Result r{c, "nonlinear"};
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        const NonlinearCriticalResult n = findNonlinearCriticalSpeed(*m, *integ, y0, s);
        r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        r.critical_mps = n.found ? n.speed_mps : std::nan("");
        r.steps = n.deceleration.stats.steps;
    }
    state.counters["wall_s"] = r.wall_s;
    state.counters["critical_mps"] = r.critical_mps;
    g_results.push_back(r);
}

std::vector<Config> configs() {
    std::vector<Config> v;
    v.push_back({"reference", "bdf", 1e-10, 1e-12, 1, true});
    for (double k : {1.0, 30.0, 100.0, 300.0})
        for (double rtol : {1e-6, 1e-7, 1e-8}) v.push_back({"reference", "bdf", rtol, 1e-9, k});
    for (double k : {1.0, 300.0})
        for (double rtol : {1e-6, 1e-8}) v.push_back({"reference", "sdirk", rtol, 1e-9, k});
    for (double atol : {1e-9, 1e-8})
        for (double rtol : {1e-5, 1e-6, 1e-7, 1e-8})
            v.push_back({"reference", "erk", rtol, atol, 100});
    for (double rtol : {1e-6, 1e-8}) v.push_back({"reference", "erk", rtol, 1e-9, 1});
    for (double rtol : {1e-5, 1e-6, 1e-7}) v.push_back({"reference", "erk3", rtol, rtol / 10, 100});
    for (double rtol : {1e-5, 1e-6, 1e-7}) v.push_back({"reference", "erk4", rtol, rtol / 10, 100});
    v.push_back({"multibody", "rk-merson", 1e-9, 1e-9, 1, true});
    for (double rtol : {1e-4, 1e-5, 1e-6, 1e-7})
        v.push_back({"multibody", "erk4", rtol, rtol / 10, 100});
    for (double rtol : {1e-4, 1e-5, 1e-6, 1e-7})
        v.push_back({"multibody", "erk3", rtol, rtol / 10, 100});
    for (double rtol : {1e-5, 1e-7}) v.push_back({"multibody", "erk", rtol, rtol / 100, 100});
    for (double rtol : {1e-4, 1e-5, 1e-6, 1e-7})
        v.push_back({"multibody", "rk-merson", rtol, 1e-9, 1});
    for (double rtol : {1e-4, 1e-5, 1e-6}) v.push_back({"multibody", "rk3", rtol, 1e-9, 1});
    for (double rtol : {1e-4, 1e-6}) v.push_back({"multibody", "cpodes", rtol, 1e-9, 1});
    return v;
}

std::vector<Config> nonlinearConfigs() {
    return {{"reference", "bdf", 1e-10, 1e-12, 1, true},
            {"reference", "bdf", 1e-8, 1e-9, 1},
            {"reference", "bdf", 1e-8, 1e-9, 30},
            {"reference", "bdf", 1e-8, 1e-9, 100},
            {"reference", "bdf", 1e-8, 1e-9, 300},
            {"reference", "bdf", 1e-6, 1e-9, 300},
            {"reference", "erk", 1e-8, 1e-9, 100},
            {"reference", "erk", 1e-6, 1e-9, 100},
            {"reference", "erk", 1e-6, 1e-8, 100},
            {"reference", "erk3", 1e-6, 1e-7, 100},
            {"multibody", "rk-merson", 1e-8, 1e-9, 1, true},
            {"multibody", "erk4", 1e-5, 1e-6, 100},
            {"multibody", "erk4", 1e-6, 1e-7, 100},
            {"multibody", "erk3", 1e-5, 1e-6, 100},
            {"multibody", "erk3", 1e-6, 1e-7, 100},
            {"multibody", "rk-merson", 1e-6, 1e-9, 1},
            {"multibody", "rk-merson", 1e-5, 1e-9, 1},
            {"multibody", "rk-merson", 1e-4, 1e-9, 1}};
}

const Result* truthOf(const Result& r) {
    for (const Result& t : g_results)
        if (t.c.truth && t.c.model == r.c.model && t.study == r.study) return &t;
    return nullptr;
}

void writeOutputs(const std::string& dir) {
    std::filesystem::create_directories(dir);
    const std::string csv = dir + "/work_precision.csv";
    {
        // columns: 1 study, 2 model, 3 solver, 4 label, 5 rtol, 6 atol, 7 rate_scale_per_s,
        // 8 wall_s, 9 steps, 10 amplitude_m, 11 frequency_Hz, 12 critical_speed_mps,
        // 13 amplitude_rel_error, 14 frequency_rel_error, 15 critical_speed_error_mps,
        // 16 tight (1: the tight-tolerance run the others are compared with)
        CsvWriter w(csv, {"study", "model", "solver", "label", "rtol", "atol", "rate_scale_per_s",
                          "wall_s", "steps", "amplitude_m", "frequency_Hz", "critical_speed_mps",
                          "amplitude_rel_error", "frequency_rel_error", "critical_speed_error_mps",
                          "tight"});
        for (const Result& r : g_results) {
            const Result* t = truthOf(r);
            const double nan = std::nan("");
            auto rel = [](double a, double b) { return std::abs(a - b) / std::abs(b); };
            const bool cyc = r.study == "cycle";
            w.addRow(
                std::vector<std::string>{r.study, r.c.model, r.c.solver, r.c.label()},
                {r.c.rtol, r.c.atol, r.c.rateScale, r.wall_s, static_cast<double>(r.steps),
                 cyc ? r.amplitude_m : nan, cyc ? r.frequency_Hz : nan, cyc ? nan : r.critical_mps,
                 t && cyc && !r.c.truth ? rel(r.amplitude_m, t->amplitude_m) : nan,
                 t && cyc && !r.c.truth ? rel(r.frequency_Hz, t->frequency_Hz) : nan,
                 t && !cyc && !r.c.truth ? std::abs(r.critical_mps - t->critical_mps) : nan,
                 r.c.truth ? 1.0 : 0.0});
        }
    }
    if (!gnuplotAvailable()) return;
    // one series per model, solver and rate scale: the points of its tolerances (atol fixed, or
    // a fixed fraction of rtol: erk3's and erk4's rtol / 10, the multibody model's erk rtol / 100)
    std::vector<PlotSeries> amp, freq, crit;
    auto atolPerRtol = [](const Config& c) {
        if (c.solver == "erk3" || c.solver == "erk4") return 0.1;
        if (c.solver == "erk" && c.model == "multibody") return 0.01;
        return 0.0;
    };
    auto seriesName = [&](const Config& c) {
        const double k = atolPerRtol(c);
        return c.model + " " + c.solver +
               (c.rateScale != 1 ? " rate x" + std::to_string(static_cast<int>(c.rateScale))
                                 : std::string()) +
               (k > 0 ? (k == 0.1 ? " atol rtol/10" : " atol rtol/100")
                : c.model == "reference" && !c.truth && c.atol != 1e-9 ? " atol 1e-8"
                                                                       : "") +
               (c.truth ? " (tight: the reference)" : "");
    };
    auto selectOf = [&](const std::string& study, const Config& c) {
        char rs[32], at[32];
        std::snprintf(rs, sizeof rs, "%g", c.rateScale);
        std::snprintf(at, sizeof at, "%g", c.atol);
        const double k = atolPerRtol(c);
        const std::string atolTest = k > 0 ? "abs($6 / ($5 * " + std::to_string(k) + ") - 1) < 1e-6"
                                           : "abs($6 / " + std::string(at) + " - 1) < 1e-6";
        return "(strcol(1) eq '" + study + "' && strcol(2) eq '" + c.model + "' && strcol(3) eq '" +
               c.solver + "' && abs($7 - " + rs + ") < 1e-9 && " + atolTest +
               (c.truth ? " && $16 == 1" : " && $16 == 0") + ")";
    };
    for (const Config& c : configs()) {
        if (c.truth) continue;  // its error is zero by definition
        const std::string name = seriesName(c);
        bool seen = false;
        for (const auto& x : amp) seen = seen || x.title == name;
        if (seen) continue;
        const std::string select = selectOf("cycle", c);
        // the explicit solver's series drawn with squares and thicker lines (more series than
        // gnuplot has colours)
        const bool explicitRk = c.solver == "erk" || c.solver == "erk3" || c.solver == "erk4";
        const std::string style = explicitRk ? "linespoints pt 5 lw 2" : "linespoints pt 7";
        amp.push_back({csv, "(" + select + " ? $8 : 1/0):13", name, style});
        freq.push_back({csv, "(" + select + " ? $8 : 1/0):14", name, style});
    }
    // the nonlinear critical speed itself (it is read every 0.1 s of the ramp, in steps of
    // 0.05 m/s, so its error is 0 or a multiple of 0.05 m/s), every run including the tight one
    for (const Config& c : nonlinearConfigs()) {
        const std::string name = seriesName(c);
        bool seen = false;
        for (const auto& x : crit) seen = seen || x.title == name;
        if (seen) continue;
        crit.push_back({csv, "(" + selectOf("nonlinear", c) + " ? $8 : 1/0):12", name,
                        c.truth ? "points pt 6 ps 2"
                        : c.solver == "erk" || c.solver == "erk3" || c.solver == "erk4"
                            ? "linespoints pt 5 lw 2"
                            : "linespoints pt 7"});
    }
    const std::string logs = "set logscale xy\nset format y '%.0e'\nset datafile missing 'nan'\n";
    linePlot(dir + "/work_precision_cycle.png",
             "Work-precision: q1 amplitude of the 130 m/s limit cycle (4 s simulated)",
             "wall time [s]", "relative error of the amplitude [-]", amp, logs);
    linePlot(dir + "/work_precision_frequency.png",
             "Work-precision: frequency of the 130 m/s limit cycle (4 s simulated)",
             "wall time [s]", "relative error of the frequency [-]", freq, logs);
    linePlot(dir + "/work_precision_nonlinear.png",
             "Work-precision: nonlinear critical speed (short variant, 60 m/s down; read in "
             "0.05 m/s steps)",
             "wall time [s]", "nonlinear critical speed [m/s]", crit,
             "set logscale x\nset datafile missing 'nan'\n");
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    const std::string out = argc > 1 ? argv[1] : "work-precision";
    for (const Config& c : configs())
        benchmark::RegisterBenchmark(("Cycle/" + c.label()).c_str(), cycle, c)
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond);
    for (const Config& c : nonlinearConfigs())
        benchmark::RegisterBenchmark(("Nonlinear/" + c.label()).c_str(), nonlinear, c)
            ->Iterations(1)
            ->Unit(benchmark::kSecond);
    benchmark::RunSpecifiedBenchmarks();
    try {
        writeOutputs(out);
    } catch (const std::exception& e) {  // e.g. a filtered run without the reference points
        std::fprintf(stderr, "note: figures not drawn: %s\n", e.what());
    }
    std::printf("results in %s (work_precision.csv, work_precision_*.png)\n", out.c_str());
    return 0;
}
