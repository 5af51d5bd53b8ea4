#pragma once
/// @file
/// Scenario files (YAML): which model, parameters and table, the track, speed, time span, output
/// step, solver, initial state and ramps. Schema (all keys optional unless marked; SI units in the
/// key names; unknown keys are errors naming the key and line):
///
/// ```yaml
/// name: straight-130            # free text, used in run.json
/// description: ...
/// model: simbody                # simbody (default) | reference
/// parameters: report            # report | corrected | path to a parameter YAML
/// parameter_overrides: {k1_N_per_m: 3.646e6}   # values of the parameter set replaced
/// #   (keys of the set only; `--set parameters.KEY=VALUE` writes here)
/// table: report-equivalent      # a table name in data/tables or a path
/// table_interpolation: linear   # linear (the report's find_rsgeodata) | cubic (natural spline)
/// track: {radius_m: 1000, superelevation_deg: 2}   # no radius_m: straight track
/// #   or the track as laid along its arc length s (instead of radius_m, superelevation_deg and
/// #   their ramps), a list of segments in order or a YAML file holding that list:
/// track:
///   layout:
///     - {straight_m: 50}
///     - {transition_m: 80, radius_m: 1000, superelevation_deg: 2}  # clothoid, linear cant
///     - {curve_m: 400}                    # holds the values the transition reached
///     - {transition_m: 80, radius_m: .inf}  # back to straight (superelevation_deg default 0)
///   end_at_s_m: 500                       # end the run here (default: the end of the layout)
///   irregularities: {file: rails.csv}     # the rails' positions along s (track_irregularity.h)
/// #   or synthesized from a spectrum, reproducible from the seed:
/// #   irregularities: {psd: fra-4, seed: 1, wavelengths_m: [2, 100]}   # fra-1..fra-6, erri-low, erri-high
/// #   radius_m > 0: right-hand curve, < 0: left-hand (|R| >= 100 m); superelevation > 0 raises
/// #   the left rail. With a layout, end_time_s may be left out: the run ends at end_at_s_m or at
/// #   the end of the layout (whichever is given; end_time_s, if given, ends it earlier).
/// speed_mps: 130                # required, > 0
/// end_time_s: 10                # required, > 0
/// output_step_s: 0.001          # > 0, default 0.001
/// initial: {q1: 0.001}          # the model's state names (report: q1..q14, q1_dot..q14_dot,
///                               # beta_f, beta_r) [SI]
/// #   or {from: DIR/final_state.csv}, optionally with overrides beside `from`
/// ramps: {speed_mps: {rate: -0.5}, radius_m: {rate: -20}, superelevation_deg: {rate: 0.2}}
/// solver: {name: sdirk, rtol: 1.0e-8, atol: 1.0e-10, max_step_s: 0.01}
/// #   reference model: erk (ARKODE Dormand-Prince, default) | bdf (CVODE) |
/// #   sdirk (ARKODE SDIRK4, as the report) | esdirk;
/// #   simbody: erk4 (ARKODE classic Runge-Kutta 4, default) | erk3 | erk | rk-merson | rk3 | rk2 |
/// #   semi-explicit-euler2 | cpodes
/// simbody_solver: {name: erk4, rtol: 1.0e-5, atol: 1.0e-6}   # used instead of `solver` by the simbody
/// #   model, so that one scenario holds the settings of both (e.g. for `bogie compare`)
/// model_file: models/cooperrider.urdf   # multibody model only
/// analysis:                     # settings of the stability analyses (all optional)
///   speeds_mps: "20:1:200"      # eigenvalue scan range start:step:end [m/s]
///   hunting_band_Hz: [0.1, 20]  # frequency band searched for the hunting mode
///   hunting_energy_share: 0.1   # least share of a mode's kinetic energy in the wheelsets'
///                               # lateral and yaw motion for it to count as hunting
///   start_speed_mps: 130        # nonlinear search: start on the hunting attractor here
///   settle_s: 10                # time to settle on the attractor before decelerating
///   threshold_m: 1.0e-4         # hunting = half peak-to-peak of the wheelsets' lateral
///                               # displacement (the largest) over window_s above this
///   hunting_coordinate: q1      # watch this coordinate instead of every wheelset's lateral
///   window_s: 1.0
///   min_speed_mps: 10           # stop the deceleration here
///   steps_mps: [50, 49, 48, 50] # step protocol: speeds held in turn
///   hold_s: 10                  # time held at each step
/// ```
/// The speed ramp of the nonlinear search is `ramps.speed_mps.rate` (default -0.5 m/s per s).
/// Superelevation is limited to |phi| <= 10 deg, the radius must be positive and at least 100 m.
/// `--set key=value` overrides any value by its dotted name (`--set track.radius_m=2000`);
/// `--set parameters.KEY=VALUE` one value of the parameter set (`parameter_overrides.KEY`).

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bogie/common/range.h"  // parseRange, for the analysis ranges
#include "bogie/models/bogie_model.h"
#include "bogie/models/time_integrator.h"  // SolverSettings
#include "bogie/parameters/bogie_parameters.h"
#include "bogie/track/track_irregularity.h"
#include "bogie/track/track_layout.h"

namespace bogie {

/// Settings of the stability analyses (`analysis:` block).
struct AnalysisSettings {
    std::string speeds = "20:1:200";
    double bandMin_Hz = 0.1;
    double bandMax_Hz = 20.0;
    double huntingEnergyShare = 0.1;
    std::string huntingCoordinate;  ///< "" = every wheelset's lateral displacement
    std::optional<double> startSpeed_mps;
    double settle_s = 10;
    double threshold_m = 1e-4;
    double window_s = 1.0;
    double minSpeed_mps = 10;
    std::vector<double> steps_mps;
    double hold_s = 10;
};

struct Scenario {
    std::string source;  ///< file it came from
    std::string name;
    std::string description;
    std::string model =
        "simbody";  ///< the default model (design card); `reference` for the report's equations
    std::string parameters = "report";
    /// Values replacing those of the parameter set, by key (checked against the set by
    /// applyParameterOverrides), and the line of each (0: from --set).
    std::map<std::string, double> parameterOverrides;
    std::map<std::string, int> parameterOverrideLines;
    std::string table = "report-equivalent";
    std::string tableInterpolation = "linear";  ///< linear | cubic
    std::string modelFile;           ///< multibody model file (empty: models/cooperrider.urdf)
    std::optional<double> radius_m;  ///< empty: straight track
    double superelevation_deg = 0;
    double speed_mps = 0;
    double endTime_s = 0;
    double outputStep_s = 1e-3;
    double speedRate_mps2 = 0;
    double radiusRate_m_per_s = 0;
    double superelevationRate_deg_per_s = 0;
    std::vector<TrackSegment> layout;  ///< track.layout (empty: no layout)
    std::string layoutSource;          ///< the file the layout came from (the scenario or its own)
    std::optional<double> endAt_s_m;   ///< track.end_at_s_m
    /// track.irregularities, read or synthesized when the scenario is loaded (null: ideal rails)
    std::shared_ptr<const TrackIrregularity> irregularity;
    std::string irregularitySource;  ///< "file PATH" or "fra-4 seed 1 wavelengths 2-100 m"
    std::string initialFrom;         ///< state file, "" for zeros
    std::map<std::string, double> initialOverrides;  ///< by state name
    std::map<std::string, int> initialLines;         ///< line of each override (0: --set)
    SolverSettings solver;
    std::optional<SolverSettings> simbodySolver;  ///< `simbody_solver`, for the simbody model
    AnalysisSettings analysis;

    /// The operating program (t = 0 values and rates) in SI.
    OperatingProgram program() const;
};

/// @throws InputError (naming the scenario file and `what`) if the scenario has a track.layout:
/// equilibria, eigenvalues, critical speeds and bifurcation diagrams are of one operating point
/// (track.radius_m and superelevation_deg), a layout is for time simulation.
void requireConstantTrack(const Scenario& s, const std::string& what);

/// Reads and validates a scenario file, applying `key=value` overrides (dotted names) first.
/// @throws InputError naming the file, line and key.
Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// The scenario's parameter set with its `parameter_overrides` applied.
/// @throws InputError for a key the set does not have (naming the scenario's line or --set, and
/// the set's closest keys).
BogieParameters effectiveParameters(const Scenario& s);

/// Builds the initial state of a model: zeros, or the last row of `initialFrom`, then the named
/// overrides (names of the model's layout).
/// @throws InputError for an unreadable file, a missing column or an unknown state name (with the
/// scenario's line and the closest names).
StateVector initialState(const Scenario& s, const StateLayout& layout);

/// Reads the last row of a states CSV (header `t,` then state names, as states.csv and
/// final_state.csv) as a state of the layout, every state by its column name; other columns (spin
/// angles) are ignored.
/// @throws InputError naming a missing column (the file is then from another model).
StateVector readStateFile(const std::string& path, const StateLayout& layout,
                          double* t_s = nullptr);

}  // namespace bogie
