// Both models side by side: simulated seconds per wall second for 10 s of straight track at
// 130 m/s (hunting) from q1 = 1 mm, report parameters, report-equivalent table, no output files
// (the output loop runs at 10 ms with no observer). Reference model: SUNDIALS ARKODE ERKStep
// Dormand-Prince (erk, the default, atol 1e-9), Bogacki-Shampine (erk3 at rtol 1e-k, atol
// 1e-(k+1): faster, not the default, README "Work precision") and CVODE BDF (atol 1e-9), the
// argument k giving rtol 1e-k;
// multibody: ARKODE ERKStep classic Runge-Kutta 4 (erk4, the default: rtol 1e-k, atol 1e-(k+1))
// and Bogacki-Shampine (erk3, the default before, same tolerances) over the Simbody state,
// Simbody's RK Merson (the default before those, rtol 1e-6) and CPodes (BDF); the full car
// (models/full-car.urdf, 66 states, DYTSI's parameters, cubic table) from ws1_y = 1 mm.
// Counter sim_s_per_wall_s.
// BM_Rhs_*: one right-hand side evaluation of each model at a hunting state, its time and the heap
// allocations it makes (allocs_per_rhs, counted by the operator new of this program). bogie's own
// code allocates nothing per call (the state vectors are preallocated): the reference model
// shows 0; the multibody models show 2, both inside Simbody 3.7 (a temporary vector of
// SimbodyMatterSubsystemRep::calcTreeForwardDynamicsOperator per acceleration realization).
// Run ./build/tests/benchmarks/bench_models.
#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <new>

#include "bogie/analysis/simulation.h"
#include "bogie/models/multibody_model.h"
#include "bogie/models/reference_model.h"
#include "bogie/parameters/bogie_parameters.h"

// Every heap allocation of this program is counted (for allocs_per_rhs). GCC cannot see that the
// replaced operator new pairs with this operator delete (both malloc/free).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
static std::atomic<long> g_allocations{0};
void* operator new(std::size_t n) {
    ++g_allocations;
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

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
OperatingProgram hunting() {
    OperatingProgram p;
    p.start.speed_mps = 130;
    return p;
}

void run(benchmark::State& state, BogieModel& model, TimeIntegrator& integ) {
    StateVector y0 = reportState();
    y0[st::q1] = 1e-3;
    const double tEnd = 10.0;
    double wall = 0;
    long steps = 0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        const SimulationResult r = runSimulation(model, integ, 0.0, y0, tEnd, 0.01, nullptr);
        wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        steps = r.stats.steps;
        benchmark::DoNotOptimize(r.finalState);
    }
    state.counters["sim_s_per_wall_s"] = tEnd / wall;
    state.counters["steps"] = static_cast<double>(steps);
}

void reference(benchmark::State& state, const char* solver) {
    ReferenceModel model(params(), table());
    model.setProgram(hunting());
    SolverSettings s;
    s.name = solver;
    s.rtol = std::pow(10.0, -static_cast<double>(state.range(0)));
    if (s.name == "erk3") s.atol = s.rtol / 10;
    auto integ = makeSundialsIntegrator(model, s);
    run(state, model, *integ);
}
void BM_Reference_ERK3(benchmark::State& state) { reference(state, "erk3"); }
void BM_Reference_ERK(benchmark::State& state) { reference(state, "erk"); }
void BM_Reference_BDF(benchmark::State& state) { reference(state, "bdf"); }

// rtol 1e-k (k the benchmark's argument); for erk4 and erk3 atol 1e-(k+1), the default pair.
SolverSettings multibodySolver(benchmark::State& state, const char* solver) {
    SolverSettings s;
    s.name = solver;
    s.rtol = std::pow(10.0, -static_cast<double>(state.range(0)));
    if (s.name == "erk4" || s.name == "erk3") s.atol = s.rtol / 10;
    return s;
}
void multibody(benchmark::State& state, const char* solver) {
    MultibodyModel model("", params(), table());
    model.setProgram(hunting());
    auto integ = makeSimbodyIntegrator(model, multibodySolver(state, solver));
    run(state, model, *integ);
}
void BM_Multibody_ERK4(benchmark::State& state) { multibody(state, "erk4"); }
void BM_Multibody_ERK3(benchmark::State& state) { multibody(state, "erk3"); }
void BM_Multibody_RKMerson(benchmark::State& state) { multibody(state, "rk-merson"); }
void BM_Multibody_CPodes(benchmark::State& state) { multibody(state, "cpodes"); }

MultibodyModel fullCar() {
    MultibodyModel::Options o;
    o.interpolation = Interpolation::Cubic;
    return MultibodyModel(BOGIE_BENCH_SOURCE_DIR "/models/full-car.urdf",
                          loadParameters(BOGIE_TEST_DATA_DIR "/parameters/dytsi-full-car.yaml"),
                          table(), o);
}

void fullCarRun(benchmark::State& state, const char* solver) {
    MultibodyModel model = fullCar();
    model.setProgram(hunting());
    auto integ = makeSimbodyIntegrator(model, multibodySolver(state, solver));
    StateVector y0 = StateVector::Zero(model.layout().size());
    y0[model.layout().find("ws1_y")] = 1e-3;
    const double tEnd = 10.0;
    double wall = 0;
    long steps = 0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        const SimulationResult r = runSimulation(model, *integ, 0.0, y0, tEnd, 0.01, nullptr);
        wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        steps = r.stats.steps;
        benchmark::DoNotOptimize(r.finalState);
    }
    state.counters["sim_s_per_wall_s"] = tEnd / wall;
    state.counters["steps"] = static_cast<double>(steps);
}
void BM_FullCar_ERK4(benchmark::State& state) { fullCarRun(state, "erk4"); }
void BM_FullCar_ERK3(benchmark::State& state) { fullCarRun(state, "erk3"); }
void BM_FullCar_RKMerson(benchmark::State& state) { fullCarRun(state, "rk-merson"); }

// One right-hand side at a state off the centre (every wheelset 2 mm lateral, 1 mrad yaw).
void rhsBench(benchmark::State& state, BogieModel& model) {
    model.setProgram(hunting());
    const StateLayout& L = model.layout();
    StateVector y = StateVector::Zero(L.size());
    for (const WheelsetInfo& w : L.wheelsets) {
        y[w.lateral] = 2e-3;
        y[w.yaw] = 1e-3;
    }
    StateVector ydot(L.size());
    model.rhs(0.0, y, ydot);  // first call may size caches
    const long before = g_allocations.load();
    long calls = 0;
    for (auto _ : state) {
        model.rhs(0.0, y, ydot);
        benchmark::DoNotOptimize(ydot.data());
        ++calls;
    }
    state.counters["allocs_per_rhs"] =
        static_cast<double>(g_allocations.load() - before) / static_cast<double>(calls);
    state.counters["states"] = static_cast<double>(L.size());
}
void BM_Rhs_Reference(benchmark::State& state) {
    ReferenceModel model(params(), table());
    rhsBench(state, model);
}
void BM_Rhs_Multibody(benchmark::State& state) {
    MultibodyModel model("", params(), table());
    rhsBench(state, model);
}
void BM_Rhs_FullCar(benchmark::State& state) {
    MultibodyModel model = fullCar();
    rhsBench(state, model);
}

}  // namespace

// Argument: -log10(rtol).
BENCHMARK(BM_Reference_ERK)->Arg(8)->Arg(6)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Reference_ERK3)->Arg(6)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Reference_BDF)->Arg(8)->Arg(6)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Multibody_ERK4)->Arg(5)->Arg(6)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Multibody_ERK3)->Arg(5)->Arg(6)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Multibody_RKMerson)->Arg(6)->Arg(5)->Arg(4)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Multibody_CPodes)->Arg(6)->Arg(4)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_FullCar_ERK4)->Arg(5)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_FullCar_ERK3)->Arg(5)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_FullCar_RKMerson)->Arg(6)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Rhs_Reference)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Rhs_Multibody)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Rhs_FullCar)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
