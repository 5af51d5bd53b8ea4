// `bogie equilibrium`, `bogie eigen`, `bogie critical-speed`: the stability analyses of report
// ch. 5 for any model of the registry (--model, model_registry.h).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "bogie/analysis/eigen_analysis.h"
#include "bogie/analysis/nonlinear_critical.h"
#include "bogie/analysis/simulation.h"
#include "bogie/common/atomic_file.h"
#include "bogie/common/errors.h"
#include "bogie/io/csv_writer.h"
#include "bogie/io/gnuplot.h"
#include "bogie/io/result_plots.h"
#include "bogie/io/result_writer.h"
#include "bogie/jobs/bifurcation_job.h"
#include "bogie/jobs/model_registry.h"
#include "bogie/jobs/stability_jobs.h"
#include "bogie/jobs/sweep.h"
#include "commands.h"
#include "progress.h"

namespace bogie::cli {

namespace {

struct CommonOptions {
    std::string scenario, model, out;
    std::vector<std::string> sets;
    bool quiet = false;
    bool noPlots = false;
};

void addCommon(CLI::App* sub, CommonOptions& o) {
    sub->add_option("SCENARIO", o.scenario, "scenario YAML file")->required();
    sub->add_option("--model", o.model, modelOptionHelp())->check(CLI::IsMember(modelNames()));
    sub->add_option("--out", o.out, "output folder (created)")->required();
    sub->add_option("--set", o.sets, "override a scenario value: KEY=VALUE (dotted key)");
    sub->add_flag("--quiet,-q", o.quiet, "no progress bar");
    sub->add_flag("--no-plots", o.noPlots, "do not write PNG figures");
}

void makeDir(const std::string& d) {
    std::error_code ec;
    std::filesystem::create_directories(d, ec);
    if (ec) throw InputError(d, 0, "cannot create output folder (" + ec.message() + ")");
}

void plotIfWanted(const CommonOptions& o) {
    if (o.noPlots) return;
    if (!gnuplotAvailable()) {
        printWarning("gnuplot not found: no PNG figures (install gnuplot-nox)");
        return;
    }
    for (const auto& p : plotResultFolder(o.out)) std::cout << "figure: " << p << "\n";
}

// ---------------------------------------------------------------- equilibrium

struct EquilibriumOptions : CommonOptions {
    std::string sweep;
};

int runEquilibrium(const EquilibriumOptions& o) {
    const Scenario base = loadScenario(o.scenario, o.sets);
    makeDir(o.out);
    std::string key = "radius";
    std::vector<double> values;
    if (!o.sweep.empty()) {
        const auto eq = o.sweep.find('=');
        if (eq == std::string::npos) {
            throw UsageError("--sweep '" + o.sweep +
                             "': expected radius=START:STEP:END, speed=... or superelevation=...");
        }
        key = o.sweep.substr(0, eq);
        if (key != "radius" && key != "speed" && key != "superelevation") {
            throw UsageError("--sweep: unknown quantity '" + key +
                             "' (radius [m], speed [m/s] or superelevation [deg])");
        }
        values = rangeOption(o.sweep.substr(eq + 1), "--sweep " + key);
    }
    std::unique_ptr<CsvWriter> csv;  // columns from the model's state, opened at the first point
    std::optional<ModelSetup> built;
    ProgressBar bar("equilibrium", o.quiet);
    StateVector seed;
    bool haveSeed = false;
    const std::size_t n = values.empty() ? 1 : values.size();
    int failures = 0;
    for (std::size_t i = 0; i < n; ++i) {
        std::vector<std::string> sets = o.sets;
        if (!values.empty()) {
            const std::string k = key == "radius"  ? "track.radius_m"
                                  : key == "speed" ? "speed_mps"
                                                   : "track.superelevation_deg";
            std::ostringstream v;
            v.precision(17);
            v << values[i];
            sets.push_back(k + "=" + v.str());
        }
        const Scenario s = loadScenario(o.scenario, sets);
        // One model for every point: the points differ in the track or the speed only, which
        // settleAndSolve sets as the model's program (the table read and the model build, 10-20
        // ms, were most of a seeded point's time). A settling run of the multibody model starts
        // from the previous run's wheel spin angles, which the model's state leaves out (its
        // Newton solves set them to zero: the wheelsets are taken as bodies of revolution).
        if (!built) {
            built = buildModel(s, o.model);
            for (const auto& w : built->warnings) printWarning(w);
        }
        ModelSetup& m = *built;
        try {
            const StateLayout& layout = m.model->layout();
            if (i == 0) {
                csv = std::make_unique<CsvWriter>(o.out + "/equilibrium.csv",
                                                  equilibriumColumns(layout), 12);
                writeLayoutJson(o.out, layout);
            }
            const EquilibriumPoint p =
                settleAndSolve(m, s, haveSeed ? seed : initialState(s, layout), haveSeed);
            csv->addRow(equilibriumRow(s, layout, p));
            csv->flush();
            seed = p.equilibrium.y;
            haveSeed = true;
            if (n == 1) {
                printEquilibrium(std::cout, s, layout, p);
                writeStateCsv(o.out + "/final_state.csv", layout, p.equilibrium.y);
            }
        } catch (const SolverError& e) {
            ++failures;
            std::cerr << "error: " << describePoint(s) << ": " << e.what() << "\n";
            if (n == 1) return kExitSolverFailure;
        }
        bar.update(static_cast<double>(i + 1) / static_cast<double>(n), 0);
    }
    bar.done();
    if (csv) csv->flush();
    std::cout << "results in " << o.out << "/equilibrium.csv\n";
    if (!values.empty()) plotIfWanted(o);
    return failures ? kExitSolverFailure : kExitOk;
}

// ---------------------------------------------------------------- eigen

struct EigenOptions : CommonOptions {
    std::string speeds;
};

int runEigen(const EigenOptions& o) {
    const Scenario s = loadScenario(o.scenario, o.sets);
    const std::vector<double> speeds = o.speeds.empty()
                                           ? parseRange(s.analysis.speeds, "analysis.speeds_mps")
                                           : rangeOption(o.speeds, "--speeds");
    ModelSetup m = buildModel(s, o.model);
    for (const auto& w : m.warnings) printWarning(w);
    makeDir(o.out);
    ProgressBar bar("eigen", o.quiet);
    const LinearCriticalReport rep =
        linearCriticalSpeed(m, s, speeds, [&bar](double f, double) { bar.update(f, 0); });
    bar.done();
    writeEigenFiles(o.out, m.model->layout(), rep);
    for (const auto& c : rep.result.otherCrossings) std::cout << "note: " << c << "\n";
    plotIfWanted(o);
    if (!rep.result.found && !rep.searched) {
        std::cout << "note: " << rep.notFoundMessage << "\n";
        return kExitOk;
    }
    if (!rep.result.found) {
        std::cerr << "error: " << rep.notFoundMessage << "\n";
        return kExitSolverFailure;
    }
    for (const auto& c : rep.crossingLines) std::cout << c << "\n";
    std::printf("linear critical speed: %.2f m/s (%.3f Hz)\n", rep.result.speed_mps,
                rep.result.frequency_Hz);
    return kExitOk;
}

// ---------------------------------------------------------------- bifurcation

struct BifurcationCliOptions : CommonOptions {
    double fromSpeed = 0, toSpeed = 0;
    int maxPoints = 150;
    int threads = 2;
    bool stopAtFold = false;
    bool exact = false;
    std::string ramp;
};

BifurcationOptions bifurcationOptionsOf(const BifurcationCliOptions& o) {
    BifurcationOptions b;
    if (o.fromSpeed > 0) b.fromSpeed_mps = o.fromSpeed;
    if (o.toSpeed > 0) b.toSpeed_mps = o.toSpeed;
    b.maxPoints = o.maxPoints;
    b.threads = o.threads;
    b.stopAtFold = o.stopAtFold;
    b.exact = o.exact;
    b.plots = !o.noPlots;
    b.rampResult = o.ramp;
    b.modelOverride = o.model;
    return b;
}

int printBifurcation(const BifurcationReport& rep, const std::string& out) {
    std::cout << "results in " << out << "/ (branches.csv, multipliers.csv, fold_state.csv, "
              << "orbits/, bifurcation.json)\n";
    for (const auto& line : rep.lines) std::cout << line << "\n";
    if (rep.failed) {
        std::cerr << "error: the hunting cycle's branch failed before its fold: " << rep.stopReason
                  << " (the branch so far is in " << out << "/branches.csv)\n";
        return kExitSolverFailure;
    }
    return kExitOk;
}

int runBifurcation(const BifurcationCliOptions& o) {
    const Scenario s = loadScenario(o.scenario, o.sets);
    if (o.threads < 1 || o.threads > 64) throw UsageError("--threads: 1 to 64");
    makeDir(o.out);
    ModelSetup m = buildModel(s, o.model);
    for (const auto& w : m.warnings) printWarning(w);
    const bool quiet = o.quiet;
    const BifurcationReport rep =
        bifurcationDiagram(m, s, o.out, bifurcationOptionsOf(o), [quiet](const std::string& l) {
            if (!quiet) std::cerr << l << std::endl;
        });
    return printBifurcation(rep, o.out);
}

// ---------------------------------------------------------------- critical-speed

struct CriticalOptions : CommonOptions {
    bool nonlinear = false;
    bool linear = false;
    double startSpeed = 0;
    double rate = 0;
    std::vector<double> steps;
    double hold = 0;
    std::string method = "ramp";
    int threads = 2;
};

int runCritical(const CriticalOptions& o) {
    Scenario s = loadScenario(o.scenario, o.sets);
    if (!o.nonlinear && !o.linear) {
        throw InputError("bogie critical-speed: choose --nonlinear and/or --linear");
    }
    if (o.rate != 0) s.speedRate_mps2 = o.rate;
    if (o.startSpeed > 0) s.analysis.startSpeed_mps = o.startSpeed;
    if (!o.steps.empty()) s.analysis.steps_mps = o.steps;
    if (o.hold > 0) s.analysis.hold_s = o.hold;
    makeDir(o.out);
    ModelSetup m = buildModel(s, o.model);
    for (const auto& w : m.warnings) printWarning(w);
    if (o.method == "continuation") {
        // as a point of `sweep critical-speeds --method continuation` (sweep.h): the ramp, then
        // the fold continued from the ramp's start state and checked with the full model
        if (!o.nonlinear) throw UsageError("--method continuation: give --nonlinear");
        if (!o.quiet) std::cerr << "the ramp, then the continuation of its cycle ..." << std::endl;
        SweepPoint p;
        criticalSpeedPoint(s, m, "continuation", o.out, o.out + "/bifurcation", o.threads, o.model,
                           p);
        writeFileAtomically(o.out + "/critical_speed.json", pointJson(p).dump(2) + "\n");
        std::printf("linear critical speed: %.2f m/s (%.3f Hz)\n", p.linear_mps,
                    p.linearFrequency_Hz);
        if (p.ramp_mps > 0)
            std::printf(
                "ramp at %.3g m/s per s from %.2f m/s: the attractor collapses at %.2f m/s\n",
                p.rampRate_mps2, p.startSpeed_mps, p.ramp_mps);
        if (p.fold_mps > 0)
            std::printf(
                "fold of the hunting cycle: %.2f m/s (cycle %.4f mm), %s by the full model\n",
                p.fold_mps, p.foldAmplitude_m * 1e3,
                p.foldConfirmed == 1 ? "confirmed" : "not confirmed");
        if (!p.message.empty()) std::cout << "note: " << p.message << "\n";
        std::cout << "results in " << o.out << "/ (critical_speed.json, deceleration.csv, "
                  << "bifurcation/)\n";
        if (p.nonlinear_mps <= 0) {
            std::cerr << "error: no nonlinear critical speed by continuation"
                      << (p.message.empty() ? std::string() : ": " + p.message) << "\n";
            return kExitSolverFailure;
        }
        std::printf(
            "nonlinear critical speed: %.2f m/s %s\n", p.nonlinear_mps,
            p.nonlinearMeasured
                ? "(measured: the fold of the hunting cycle, by continuation, checked by "
                  "the full model)"
                : "(taken as the linear critical speed: supercritical, or a fold above it)");
        return kExitOk;
    }
    ProgressBar bar("critical-speed", o.quiet);
    const CriticalSpeedsReport rep =
        criticalSpeeds(m, s, o.out, o.linear || !s.analysis.startSpeed_mps, o.nonlinear,
                       [&bar](double f, double t) { bar.update(f, t); });
    bar.done();
    writeFileAtomically(o.out + "/critical_speed.json", rep.json.dump(2) + "\n");
    for (const auto& line : rep.lines) std::cout << line << "\n";
    plotIfWanted(o);
    if (o.nonlinear) {
        if (!rep.nonlinearFound) {
            std::cerr << "error: " << rep.nonlinearMessage << "\n";
            return kExitSolverFailure;
        }
        std::printf("nonlinear critical speed: %.2f m/s %s\n", rep.nonlinearSpeed_mps,
                    rep.nonlinearMeasured ? "(measured)"
                                          : "(supercritical: taken as the linear critical speed)");
    }
    return kExitOk;
}

}  // namespace

void registerStabilityCommands(CLI::App& app, Context& ctx) {
    {
        auto o = std::make_shared<EquilibriumOptions>();
        CLI::App* sub = app.add_subcommand(
            "equilibrium",
            "Steady state of a scenario by Newton's method (from a settled run), "
            "optionally swept over radius, speed or superelevation");
        addCommon(sub, *o);
        sub->add_option("--sweep", o->sweep,
                        "QUANTITY=START:STEP:END with QUANTITY radius [m], speed [m/s] or "
                        "superelevation [deg]");
        sub->callback([&ctx, o]() { ctx.action = [o]() { return runEquilibrium(*o); }; });
    }
    {
        auto o = std::make_shared<EigenOptions>();
        CLI::App* sub = app.add_subcommand(
            "eigen", "Eigenvalues at the equilibrium against speed, and the linear critical speed");
        addCommon(sub, *o);
        sub->add_option("--speeds", o->speeds,
                        "START:STEP:END [m/s] (default: the scenario's analysis.speeds_mps)");
        sub->callback([&ctx, o]() { ctx.action = [o]() { return runEigen(*o); }; });
    }
    {
        auto o = std::make_shared<CriticalOptions>();
        CLI::App* sub = app.add_subcommand(
            "critical-speed",
            "Nonlinear critical speed by adiabatic speed reduction (and the linear one), and the "
            "step protocol for hysteresis");
        addCommon(sub, *o);
        sub->add_flag("--nonlinear", o->nonlinear, "find the nonlinear critical speed");
        sub->add_flag("--linear", o->linear, "also find the linear critical speed");
        sub->add_option("--start-speed", o->startSpeed,
                        "start on the hunting attractor at this speed [m/s] (default: "
                        "analysis.start_speed_mps, else linear critical speed + 10)");
        sub->add_option("--rate", o->rate,
                        "speed reduction rate [m/s per s], negative (default: "
                        "ramps.speed_mps.rate, else -0.5)");
        sub->add_option("--steps", o->steps,
                        "step protocol: speeds held in turn [m/s], e.g. 50,49,48,50")
            ->delimiter(',');
        sub->add_option("--hold-s", o->hold, "time held at each step [s] (default 10)");
        sub->add_option("--method", o->method,
                        "nonlinear critical speed by 'ramp' (speed reduction, default) or "
                        "'continuation' (the ramp, then the fold of the hunting cycle continued "
                        "from the ramp's start state, checked by the full model; the diagram in "
                        "OUT/bifurcation/)")
            ->check(CLI::IsMember({"ramp", "continuation"}));
        sub->add_option("--threads", o->threads,
                        "continuation: models integrating in parallel (default 2)");
        sub->callback([&ctx, o]() { ctx.action = [o]() { return runCritical(*o); }; });
    }
    {
        auto o = std::make_shared<BifurcationCliOptions>();
        CLI::App* sub = app.add_subcommand(
            "bifurcation",
            "Bifurcation diagram against speed: the equilibrium branch and its Hopf point, the "
            "hunting limit cycle continued from a simulated cycle through its fold (the "
            "nonlinear critical speed) onto the unstable branch");
        addCommon(sub, *o);
        sub->add_option("--from-speed", o->fromSpeed,
                        "speed of the first cycle [m/s] (default: the scenario's speed_mps)");
        sub->add_option("--to-speed", o->toSpeed, "lowest speed followed [m/s] (default 20)");
        sub->add_option("--max-points", o->maxPoints,
                        "largest number of cycles computed (default 150)");
        sub->add_option("--threads", o->threads,
                        "models integrating the shooting Jacobian in parallel (default 2)");
        sub->add_flag("--stop-at-fold", o->stopAtFold,
                      "end the cycle branch at its fold (no unstable branch)");
        sub->add_flag("--exact", o->exact,
                      "experimental: after the branch with the undamped contact modes "
                      "quasi-static, follow the full model through its own fold");
        sub->add_option("--ramp-result", o->ramp,
                        "critical_speed.json of `critical-speed --nonlinear` to overlay (default: "
                        "OUT/critical_speed.json if present)");
        sub->callback([&ctx, o]() { ctx.action = [o]() { return runBifurcation(*o); }; });
    }
}

}  // namespace bogie::cli
