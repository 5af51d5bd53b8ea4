// Benchmark of the bifurcation diagram (bifurcation_job.h): the whole diagram of the report's bogie
// on straight track, as `bogie bifurcation examples/scenarios/straight.yaml --stop-at-fold`
// computes it (equilibrium branch 20:2:130 m/s with the Hopf point bisected, the cycle settled at
// 130 m/s, its continuation down to the fold), reference model, 2 threads. Issue 15's target: under
// 2 minutes on this project's 2-core machine. Counters: the Hopf point and the fold [m/s] and the
// number of orbits computed, so a faster run is seen to give the same diagram.
// Run: ./build/tests/benchmarks/bench_bifurcation (about 1.5 minutes).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "bogie/jobs/bifurcation_job.h"
#include "bogie/jobs/model_registry.h"
#include "bogie/scenario/scenario.h"

using namespace bogie;

static void BM_StraightTrackDiagram(benchmark::State& state) {
    const std::string out = "/tmp/bogie-bench-bifurcation";
    BifurcationReport r;
    for (auto _ : state) {
        std::filesystem::remove_all(out);
        const Scenario s = loadScenario(BOGIE_BENCH_SOURCE_DIR "/examples/scenarios/straight.yaml");
        ModelSetup m = buildModel(s);
        BifurcationOptions o;
        o.stopAtFold = true;
        o.plots = false;
        o.threads = 2;
        r = bifurcationDiagram(m, s, out, o);
    }
    state.counters["hopf_mps"] = r.hopf_mps;
    state.counters["fold_mps"] = r.foldFound ? r.fold_mps : 0.0;
    state.counters["orbits"] =
        r.json.contains("cycle") ? r.json["cycle"].value("points", 0.0) : 0.0;
}
BENCHMARK(BM_StraightTrackDiagram)->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();
