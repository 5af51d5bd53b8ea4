// `bogie sweep critical-speeds|merge` and `bogie plot DIR`.

#include <cstdio>
#include <iostream>

#include "bogie/common/errors.h"
#include "bogie/io/gnuplot.h"
#include "bogie/io/result_plots.h"
#include "bogie/jobs/grid_sweep.h"
#include "bogie/jobs/model_registry.h"
#include "bogie/jobs/sweep.h"
#include "bogie/scenario/scenario.h"
#include "commands.h"

namespace bogie::cli {

namespace {

struct SweepOptions {
    std::string scenario, model, out, radii, shard, method = "ramp";
    std::vector<std::string> sets;
    int jobs = 1;
    bool noPlots = false;
};

void printPoint(const SweepPoint& p, int done, int total, bool resumed) {
    char how[160] = "";
    if (p.nonlinear_mps > 0 && p.nonlinearMeasured) {
        if (p.method == "continuation" && p.ramp_mps > 0)
            std::snprintf(how, sizeof how, "(fold; ramp at %.3g m/s per s: %.2f m/s) ",
                          p.rampRate_mps2, p.ramp_mps);
        else if (p.method == "continuation")
            std::snprintf(how, sizeof how, "(fold; the ramp found no collapse) ");
        else if (p.rampRate_mps2 != 0)
            std::snprintf(how, sizeof how, "(ramp at %.3g m/s per s) ", p.rampRate_mps2);
    } else if (p.nonlinear_mps > 0) {
        std::snprintf(how, sizeof how, "(taken as the linear: %s) ",
                      p.method == "continuation" && p.fold_mps > 0 ? "the fold lies above it"
                      : p.method == "continuation" && !p.message.empty()
                          ? "supercritical, no fold"
                          : "supercritical, no attractor");
    }
    char b[600];
    std::snprintf(b, sizeof b,
                  "[%d/%d] R = %.0f m: linear %.2f m/s (%.3f Hz), nonlinear %.2f m/s %s%s%s%s%s\n",
                  done, total, p.radius_m, p.linear_mps, p.linearFrequency_Hz, p.nonlinear_mps, how,
                  p.bifurcation.c_str(), resumed ? " (already done, resumed)" : "",
                  p.message.empty() ? "" : " -- ", p.message.c_str());
    std::cerr << b;
}

void parseShard(const std::string& shard, int& index, int& count) {
    if (shard.empty()) return;
    char tail = 0;
    if (std::sscanf(shard.c_str(), "%d/%d%c", &index, &count, &tail) != 2 || count < 1 ||
        index < 1 || index > count) {
        throw UsageError("--shard '" + shard + "': expected i/n with 1 <= i <= n, e.g. 2/4");
    }
}

int runSweep(const SweepOptions& o) {
    SweepSettings s;
    s.scenarioPath = o.scenario;
    s.overrides = o.sets;
    s.model = o.model;
    s.radii_m = rangeOption(o.radii, "--radii");
    s.jobs = o.jobs;
    s.outDir = o.out;
    s.method = o.method;
    if (!o.shard.empty()) {
        if (std::sscanf(o.shard.c_str(), "%d/%d", &s.shardIndex, &s.shardCount) != 2) {
            throw UsageError("--shard '" + o.shard + "': expected i/n, e.g. 2/4");
        }
    }
    const auto points = runCriticalSpeedSweep(s, printPoint);
    std::cout << "radius_m,linear_critical_speed_mps,nonlinear_critical_speed_mps,"
                 "nonlinear_measured,bifurcation,method,ramp_collapse_speed_mps,ramp_rate_mps2\n";
    for (const auto& p : points) {
        std::printf("%.0f,%.2f,%.2f,%d,%s,%s,%.2f,%.3g\n", p.radius_m, p.linear_mps,
                    p.nonlinear_mps, p.nonlinearMeasured ? 1 : 0, p.bifurcation.c_str(),
                    p.method.c_str(), p.ramp_mps, p.rampRate_mps2);
    }
    std::cout << "results in " << o.out << "/critical_speeds.csv\n";
    if (!o.noPlots && gnuplotAvailable()) {
        for (const auto& f : plotResultFolder(o.out)) std::cout << "figure: " << f << "\n";
    }
    return kExitOk;
}

struct GridOptions {
    std::string scenario, model, out, shard, compute;
    std::vector<std::string> grids, sets;
    int jobs = 1;
    bool noPlots = false;
    bool retryFailed = false;
};

void printGridPoint(const std::vector<GridAxis>& axes, const GridPointResult& p, int done,
                    int total, bool resumed) {
    std::string line = "[" + std::to_string(done) + "/" + std::to_string(total) + "] #" +
                       std::to_string(p.index) + " ";
    for (std::size_t a = 0; a < axes.size(); ++a) {
        line += (a ? ", " : "") + axes[a].key + "=" + p.values[a];
    }
    line += ":";
    char b[120];
    for (const auto& [name, v] : p.columns) {
        std::snprintf(b, sizeof b, " %s %.6g", name.c_str(), v);
        line += b;
    }
    std::snprintf(b, sizeof b, " (%.1f s)", p.wall_s);
    line += b;
    if (resumed) line += " (already done, resumed)";
    if (!p.message.empty()) line += " -- " + p.message;
    std::cerr << line << std::endl;
}

int runGrid(const GridOptions& o) {
    if (o.scenario.empty()) {
        throw UsageError(
            "bogie sweep: give a SCENARIO with --grid KEY=START:STEP:END and --compute Q, or a "
            "subcommand (critical-speeds, merge); see bogie sweep --help");
    }
    if (o.grids.empty()) throw UsageError("bogie sweep: give at least one --grid KEY=RANGE");
    if (o.compute.empty()) throw UsageError("bogie sweep: give --compute QUANTITY[,QUANTITY...]");
    if (o.out.empty()) throw UsageError("bogie sweep: give --out DIR");
    GridSweepSettings s;
    s.scenarioPath = o.scenario;
    s.overrides = o.sets;
    s.model = o.model;
    for (const auto& g : o.grids) s.axes.push_back(parseGridAxis(g));
    s.quantities = parseQuantities(o.compute);
    s.jobs = o.jobs;
    s.retryFailed = o.retryFailed;
    s.outDir = o.out;
    parseShard(o.shard, s.shardIndex, s.shardCount);
    const auto points = runGridSweep(s, [&s](const GridPointResult& p, int d, int t, bool r) {
        printGridPoint(s.axes, p, d, t, r);
    });
    int failed = 0;
    for (const auto& p : points) failed += p.message.empty() ? 0 : 1;
    std::cout << points.size() << " points" << (s.shardCount > 1 ? " (this shard)" : "") << ", "
              << failed << " with a message; results in " << o.out << "/sweep.csv\n";
    if (!o.noPlots && gnuplotAvailable()) {
        for (const auto& f : plotGridSweep(o.out)) std::cout << "figure: " << f << "\n";
    }
    return kExitOk;
}

}  // namespace

void registerSweepAndPlotCommands(CLI::App& app, Context& ctx) {
    CLI::App* sweep = app.add_subcommand(
        "sweep",
        "Parametric studies: SCENARIO --grid KEY=START:STEP:END [--grid ...] --compute Q[,Q] "
        "--out DIR (KEY any dotted scenario key or parameters.KEY; lists a|b|c for text keys; "
        "Q: linear-critical-speed, nonlinear-critical-speed, fold, equilibrium, limit-cycle); "
        "parallel, resumable, shardable. Subcommands: critical-speeds (against radius, Fig. "
        "5.21), merge");
    sweep->require_subcommand(0, 1);
    {
        auto o = std::make_shared<GridOptions>();
        sweep->add_option("SCENARIO", o->scenario, "scenario YAML file");
        sweep->add_option("--grid", o->grids,
                          "KEY=START:STEP:END, KEY=VALUE or KEY=a|b|c (repeat for a 2-D map); "
                          "e.g. parameters.k1_N_per_m=1.5e6:0.5e6:3.5e6");
        sweep->add_option("--compute", o->compute,
                          "quantities, comma-separated: linear-critical-speed, "
                          "nonlinear-critical-speed, fold, equilibrium, limit-cycle");
        sweep->add_option("--jobs,-j", o->jobs, "worker threads")->check(CLI::Range(1, 256));
        sweep->add_option("--shard", o->shard, "i/n: run only points with index = i-1 mod n");
        sweep->add_option("--model", o->model, modelOptionHelp())
            ->check(CLI::IsMember(modelNames()));
        sweep->add_option("--out", o->out, "output folder (created; rerun to resume)");
        sweep->add_option("--set", o->sets, "override a scenario value: KEY=VALUE");
        sweep->add_flag("--no-plots", o->noPlots, "no PNG figure");
        sweep->add_flag("--retry-failed", o->retryFailed,
                        "recompute the folder's points that have a message (failed), too");
        sweep->callback([&ctx, o, sweep]() {
            if (!sweep->get_subcommands().empty()) return;  // critical-speeds or merge
            ctx.action = [o]() { return runGrid(*o); };
        });
    }
    {
        auto o = std::make_shared<SweepOptions>();
        CLI::App* sub = sweep->add_subcommand(
            "critical-speeds",
            "Linear and nonlinear critical speeds against curve radius (report Fig. 5.21); "
            "parallel, resumable, shardable");
        sub->add_option("SCENARIO", o->scenario, "scenario YAML file")->required();
        sub->add_option("--radii", o->radii, "START:STEP:END [m]")->required();
        sub->add_option("--jobs,-j", o->jobs, "worker threads")->check(CLI::Range(1, 256));
        sub->add_option("--shard", o->shard, "i/n: run only points with index = i-1 mod n");
        sub->add_option("--model", o->model, modelOptionHelp())->check(CLI::IsMember(modelNames()));
        sub->add_option("--out", o->out, "output folder (created; rerun to resume)")->required();
        sub->add_option("--set", o->sets, "override a scenario value: KEY=VALUE");
        sub->add_flag("--no-plots", o->noPlots, "no PNG figure");
        sub->add_option("--method", o->method,
                        "nonlinear critical speed by 'ramp' (speed reduction, default) or "
                        "'continuation' (the fold of the hunting cycle, continued from the "
                        "ramp's start; each radius's diagram in OUT/points/R<radius>/)")
            ->check(CLI::IsMember({"ramp", "continuation"}));
        sub->callback([&ctx, o]() { ctx.action = [o]() { return runSweep(*o); }; });
    }
    {
        auto dirs = std::make_shared<std::vector<std::string>>();
        auto out = std::make_shared<std::string>();
        CLI::App* sub = sweep->add_subcommand("merge", "Join the folders of sharded sweeps");
        sub->add_option("DIRS", *dirs, "sweep folders")->required();
        sub->add_option("--out", *out, "merged folder")->required();
        sub->callback([&ctx, dirs, out]() {
            ctx.action = [dirs, out]() {
                if (!dirs->empty() && isGridSweepFolder(dirs->front())) {
                    const auto pts = mergeGridSweep(*dirs, *out);
                    std::cout << "merged " << pts.size() << " points into " << *out
                              << "/sweep.csv\n";
                    if (gnuplotAvailable()) {
                        for (const auto& f : plotGridSweep(*out))
                            std::cout << "figure: " << f << "\n";
                    }
                    return static_cast<int>(kExitOk);
                }
                const auto pts = mergeSweep(*dirs, *out);
                std::cout << "merged " << pts.size() << " points into " << *out
                          << "/critical_speeds.csv\n";
                if (gnuplotAvailable()) plotResultFolder(*out);
                return static_cast<int>(kExitOk);
            };
        });
    }
    {
        auto dir = std::make_shared<std::string>();
        CLI::App* sub = app.add_subcommand(
            "plot", "PNG figures (gnuplot) of any result folder, titled, with units");
        sub->add_option("DIR", *dir, "result folder")->required();
        sub->callback([&ctx, dir]() {
            ctx.action = [dir]() {
                if (isGridSweepFolder(*dir)) {
                    for (const auto& f : plotGridSweep(*dir)) std::cout << "figure: " << f << "\n";
                    return static_cast<int>(kExitOk);
                }
                std::vector<std::string> notes;
                for (const auto& f : plotResultFolder(*dir, &notes)) {
                    std::cout << "figure: " << f << "\n";
                }
                for (const auto& n : notes) std::cout << n << "\n";
                return static_cast<int>(kExitOk);
            };
        });
    }
}

}  // namespace bogie::cli
