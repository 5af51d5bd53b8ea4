#pragma once
/// @file
/// Scenario files (YAML): which model, parameters and table, the track, speed, time span, output
/// step, solver, initial state and ramps. Schema (all keys optional unless marked; SI units in the
/// key names; unknown keys are errors naming the key and line):
///
/// ```yaml
/// name: straight-130            # free text, used in run.json
/// description: ...
/// model: reference              # reference | simbody
/// parameters: report            # report | corrected | path to a parameter YAML
/// table: report-equivalent      # a table name in data/tables or a path
/// track: {radius_m: 1000, superelevation_deg: 2}   # no radius_m: straight track
/// speed_mps: 130                # required, > 0
/// end_time_s: 10                # required, > 0
/// output_step_s: 0.001          # > 0, default 0.001
/// initial: {q1: 0.001}          # state names (q1..q14, q1_dot..q14_dot, beta_f, beta_r) [SI]
/// #   or {from: DIR/final_state.csv}, optionally with overrides beside `from`
/// ramps: {speed_mps: {rate: -0.5}, radius_m: {rate: -20}, superelevation_deg: {rate: 0.2}}
/// solver: {name: sdirk, rtol: 1.0e-8, atol: 1.0e-10, max_step_s: 0.01}
/// #   reference model: sdirk (ARKODE ESDIRK) | bdf (CVODE); simbody: rk-merson | rk3 | rk2 | semi-explicit-euler2
/// model_file: models/cooperrider.urdf   # multibody model only
/// ```
/// Superelevation is limited to |phi| <= 10 deg, the radius must be positive and at least 100 m.
/// `--set key=value` overrides any value by its dotted name (`--set track.radius_m=2000`).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bogie/models/bogie_model.h"

namespace bogie {

struct SolverSettings {
    std::string name;          ///< empty: the model's default
    double rtol = 1e-8;        ///< relative tolerance (report: 1e-8)
    double atol = 1e-10;       ///< absolute tolerance [state units]
    double maxStep_s = 0;      ///< 0: no limit
    long maxSteps = 5000000;   ///< per run
};

struct Scenario {
    std::string source;        ///< file it came from
    std::string name;
    std::string description;
    std::string model = "reference";
    std::string parameters = "report";
    std::string table = "report-equivalent";
    std::string modelFile;     ///< multibody model file (empty: models/cooperrider.urdf)
    std::optional<double> radius_m;   ///< empty: straight track
    double superelevation_deg = 0;
    double speed_mps = 0;
    double endTime_s = 0;
    double outputStep_s = 1e-3;
    double speedRate_mps2 = 0;
    double radiusRate_m_per_s = 0;
    double superelevationRate_deg_per_s = 0;
    std::string initialFrom;                       ///< state file, "" for zeros
    std::map<std::string, double> initialOverrides;  ///< by state name
    SolverSettings solver;

    /// The operating program (t = 0 values and rates) in SI.
    OperatingProgram program() const;
};

/// Reads and validates a scenario file, applying `key=value` overrides (dotted names) first.
/// @throws InputError naming the file, line and key.
Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// Builds the initial state: zeros, or the last row of `initialFrom`, then the named overrides.
/// @throws InputError for an unreadable file, a wrong column count or an unknown state name.
StateVector initialState(const Scenario& s);

/// Reads the last row of a states CSV (header t,q1..,beta_r; 31 columns) as a state.
StateVector readStateFile(const std::string& path, double* t_s = nullptr);

}  // namespace bogie
