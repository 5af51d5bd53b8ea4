#pragma once
// Shared helpers of the example programs: command-line arguments, running a scenario into a
// result folder (CSV + PNG), and printing. Every example takes
//   EXAMPLE [END_TIME_S] [OUT_DIR] [MODEL]
// END_TIME_S shortens the run (ctest runs each example briefly); MODEL is reference or simbody.

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "bogie/analysis/simulation.h"
#include "bogie/common/errors.h"
#include "bogie/io/gnuplot.h"
#include "bogie/io/result_plots.h"
#include "bogie/io/result_writer.h"
#include "bogie/jobs/model_registry.h"
#include "bogie/models/multibody_model.h"
#include "bogie/scenario/scenario.h"

namespace example {

struct Args {
    double endTime_s;
    std::string outDir;
    std::string model = "reference";
};

inline Args parseArgs(int argc, char** argv, double defaultEnd, const std::string& defaultOut) {
    Args a{defaultEnd, defaultOut};
    if (argc > 1) a.endTime_s = std::atof(argv[1]);
    if (argc > 2) a.outDir = argv[2];
    if (argc > 3) a.model = argv[3];
    if (!(a.endTime_s > 0)) {
        std::cerr << "usage: " << argv[0] << " [END_TIME_S > 0] [OUT_DIR] [reference|simbody]\n";
        std::exit(2);
    }
    return a;
}

/// A scenario built in code (the same struct a YAML file fills).
inline bogie::Scenario scenario(double speed_mps, double radius_m, double superelevation_deg,
                                double endTime_s) {
    bogie::Scenario s;
    s.speed_mps = speed_mps;
    if (radius_m > 0) s.radius_m = radius_m;
    s.superelevation_deg = superelevation_deg;
    s.endTime_s = endTime_s;
    s.model = "reference";
    s.solver.name = "";
    // The multibody model's own integrator settings (used with MODEL = simbody).
    s.simbodySolver = bogie::defaultSimbodySolver();
    return s;
}

/// Simulates into dir (states.csv, contact.csv, final_state.csv, run.json, PNG figures); the
/// trajectory is also kept in `rec`. Notes of the plots (FFT frequencies) are printed.
inline bogie::SimulationResult simulateInto(const bogie::Scenario& s, const std::string& model,
                                            const std::string& dir, const bogie::StateVector& y0,
                                            bogie::TrajectoryRecorder& rec) {
    bogie::ModelSetup m = bogie::buildModel(s, model);
    bogie::ResultWriter writer(dir, m.model->layout(), m.extraColumns);
    bogie::TeeObserver tee(writer, rec);
    const bogie::SimulationResult r =
        bogie::runSimulation(*m.model, *m.integrator, 0.0, y0, s.endTime_s, s.outputStep_s, &tee);
    writer.finish(r, nlohmann::json{{"example", dir}, {"model", m.model->name()}});
    if (bogie::gnuplotAvailable()) {
        std::vector<std::string> notes;
        bogie::plotResultFolder(dir, &notes);
        for (const auto& n : notes) std::printf("  %s\n", n.c_str());
    }
    return r;
}

/// As `bogie simulate`: states.csv (with s_m), contact.csv, safety.csv, final_state.csv and the
/// full run.json (parameter set, table), so that `bogie safety` / evaluateSafety can read the
/// folder. No plots.
inline bogie::SimulationResult simulateWithSafety(const bogie::Scenario& s,
                                                  const std::string& model, const std::string& dir,
                                                  const bogie::StateVector& y0,
                                                  bogie::TrajectoryRecorder& rec) {
    bogie::ModelSetup m = bogie::buildModel(s, model);
    const bogie::OperatingProgram program = m.model->program();
    bogie::ResultWriter writer(dir, m.model->layout(), m.extraColumns,
                               [program](double t) { return program.distance_m(t); });
    bogie::SafetyWriter safety(dir, *m.model);
    bogie::TeeObserver both(writer, safety);
    bogie::TeeObserver tee(both, rec);
    const bogie::SimulationResult r =
        bogie::runSimulation(*m.model, *m.integrator, 0.0, y0, s.endTime_s, s.outputStep_s, &tee);
    writer.finish(r, bogie::runInfoJson(m, s, {}));
    safety.finish();
    return r;
}

template <typename F>
int guarded(F&& body) {
    try {
        return body();
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace example
