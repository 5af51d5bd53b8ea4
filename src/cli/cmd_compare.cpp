// `bogie compare SCENARIO --out DIR`: the multibody model against the report's equations.

#include <iostream>

#include "bogie/analysis/compare.h"
#include "bogie/common/errors.h"
#include "commands.h"

namespace bogie::cli {

void registerCompareCommand(CLI::App& app, Context& ctx) {
    auto o = std::make_shared<CompareSettings>();
    auto noSim = std::make_shared<bool>(false);
    auto noCrit = std::make_shared<bool>(false);
    auto noPlots = std::make_shared<bool>(false);
    CLI::App* sub = app.add_subcommand(
        "compare", "Run both models on a scenario and write a comparison report (Markdown + PNG)");
    sub->add_option("SCENARIO", o->scenarioPath, "scenario YAML file")->required();
    sub->add_option("--out", o->outDir, "output folder (created)")->required();
    sub->add_option("--set", o->overrides, "override a scenario value: KEY=VALUE");
    sub->add_flag("--no-simulation", *noSim, "skip the time series");
    sub->add_flag("--no-critical-speed", *noCrit, "skip the linear critical speeds");
    sub->add_flag("--no-plots", *noPlots, "no PNG figures");
    sub->callback([&ctx, o, noSim, noCrit, noPlots]() {
        ctx.action = [o, noSim, noCrit, noPlots]() {
            CompareSettings s = *o;
            s.simulate = !*noSim;
            s.criticalSpeeds = !*noCrit;
            s.plots = !*noPlots;
            for (const auto& l : compareModels(s).lines) std::cout << l << "\n";
            return static_cast<int>(kExitOk);
        };
    });
}

}  // namespace bogie::cli
