// Benchmark: reading and interpolating the report-equivalent contact table.
#include <benchmark/benchmark.h>

#include "bogie/rsgeo/rsgeo_table.h"

static const char* kTable = BOGIE_TEST_DATA_DIR "/tables/report-equivalent.dat";

static void BM_ReadTable(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(bogie::RsgeoTable::read(kTable).size());
}
BENCHMARK(BM_ReadTable)->Unit(benchmark::kMillisecond);

static void BM_Interpolate(benchmark::State& state) {
    const auto table = bogie::RsgeoTable::read(kTable);
    const auto method = state.range(0) ? bogie::Interpolation::Cubic : bogie::Interpolation::Linear;
    double y = -0.0169;
    for (auto _ : state) {
        benchmark::DoNotOptimize(table.interpolate(y, method));
        y += 1.3e-6;
        if (y > 0.0169) y = -0.0169;
    }
    state.SetLabel(method == bogie::Interpolation::Cubic ? "cubic" : "linear");
}
BENCHMARK(BM_Interpolate)->Arg(0)->Arg(1);

BENCHMARK_MAIN();
