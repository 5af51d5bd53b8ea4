#pragma once
/// @file
/// Parametric studies: a grid over any scenario keys and, at every grid point, the stability
/// quantities asked for.
///
/// An axis is a dotted key as `--set` takes it (`track.radius_m`, `speed_mps`,
/// `parameters.k1_N_per_m` for one value of the parameter set, `table`, `model_file`) with values
/// START:STEP:END (MATLAB order, end included), one value, or a list `a|b|c` (text keys). The grid
/// is the Cartesian product of the axes, row-major: the last axis varies fastest; the point's
/// index (0-based) fixes its place, its shard (index mod n) and its file.
///
/// Quantities (each its own columns, SI units in the names; NaN where a point has no value, the
/// reason in `message`):
/// - linear-critical-speed: `linear_critical_speed_mps`, `linear_frequency_Hz` (eigenvalue scan
///   over analysis.speeds_mps, bisected to 0.01 m/s);
/// - nonlinear-critical-speed: `nonlinear_critical_speed_mps`, `nonlinear_measured` (1: the
///   hunting attractor's measured collapse in the speed ramp; 0: supercritical, taken as the
///   linear critical speed), `bifurcation_code` (1 subcritical, 2 supercritical, 0 unknown);
/// - fold: `fold_start_speed_mps`, `hopf_speed_mps`, `hopf_frequency_Hz`, `fold_speed_mps` (the
///   fold of the hunting cycle by continuation, `bogie bifurcation --stop-at-fold`, from the
///   scenario's analysis.start_speed_mps, else 10 m/s above the linear critical speed),
///   `fold_quasi_static` (1: the branch with the undamped contact modes quasi-static);
/// - equilibrium: at the scenario's speed, every position coordinate `eq_NAME_UNIT`, the hunting
///   mode's `eq_hunting_real_part_per_s` and `eq_hunting_frequency_Hz`, `eq_stable` (1/0);
/// - limit-cycle: a run of end_time_s at the scenario's speed: each wheelset's lateral half
///   peak-to-peak over the last analysis.window_s `lc_NAME_amplitude_m`, and the leading
///   wheelset's frequency `lc_frequency_Hz` (NaN when its amplitude is below 0.1 um).
///
/// Files in the output folder: sweep.json (the grid: scenario and a hash of its file, overrides,
/// model, axes, quantities), points/pNNNNNN.json (one per finished point, written atomically; a
/// rerun skips them: a killed sweep loses at most the points in progress), sweep.csv (index, one
/// column per key, the quantities' columns, message, wall_time_s; rewritten atomically after every
/// point). A folder holding another grid is refused rather than mixed.

#include <functional>
#include <string>
#include <vector>

namespace bogie {

/// One axis of a grid: a dotted key and its values, as text (as `--set KEY=VALUE` takes them).
struct GridAxis {
    std::string key;
    std::vector<std::string> values;
    bool numeric = true;  ///< START:STEP:END or one number (false: a list a|b|c)
};

/// Parses "KEY=START:STEP:END", "KEY=VALUE" or "KEY=a|b|c".
/// @throws UsageError for a missing '=', an empty key, or a malformed, empty or reversed range.
GridAxis parseGridAxis(const std::string& spec);

/// The quantities a sweep can compute, in the order of their columns.
struct SweepQuantity {
    const char* name;
    const char* description;
};
const std::vector<SweepQuantity>& sweepQuantities();

/// Parses a comma-separated list of quantity names.
/// @throws UsageError naming an unknown quantity (with the known ones) or one this version cannot
///         compute.
std::vector<std::string> parseQuantities(const std::string& list);

struct GridSweepSettings {
    std::string scenarioPath;
    std::vector<std::string> overrides;  ///< --set KEY=VALUE, applied before the grid's values
    std::string model;                   ///< "" = the scenario's
    std::vector<GridAxis> axes;
    std::vector<std::string> quantities;
    int jobs = 1;
    /// Recompute the points of the folder whose row has a message (a failure), as well as the
    /// missing ones; without it a rerun keeps every finished point.
    bool retryFailed = false;
    int shardIndex = 1;  ///< 1-based
    int shardCount = 1;
    std::string outDir;
};

/// One computed grid point.
struct GridPointResult {
    int index = 0;
    std::vector<std::string> values;                      ///< one per axis
    std::vector<std::pair<std::string, double>> columns;  ///< the quantities' columns, in order
    std::string message;                                  ///< why a quantity is missing, or ""
    std::string model;                                    ///< the model that computed it
    double wall_s = 0;
};

/// Number of points of the grid (product of the axes' sizes).
std::size_t gridSize(const std::vector<GridAxis>& axes);

/// Runs this shard's points of the grid on `jobs` threads (each point builds its own models),
/// skipping points already in the folder. Every point's scenario is loaded (and its parameter
/// overrides checked) before any is computed, so a bad key or value fails at once.
/// `report` is called under a lock after every point (resumed ones first) with (point, done,
/// total, resumed). Returns this shard's points by index.
/// @throws InputError / UsageError for a bad scenario, key, value or folder.
std::vector<GridPointResult> runGridSweep(
    const GridSweepSettings& settings,
    const std::function<void(const GridPointResult&, int done, int total, bool resumed)>& report =
        nullptr);

/// Joins the points of several folders of the same grid (the shards of a sweep) into outDir
/// (sweep.json, points/, sweep.csv). @throws InputError when the folders hold different grids,
/// when a point of the grid is in none of them, or when outDir holds another grid.
std::vector<GridPointResult> mergeGridSweep(const std::vector<std::string>& dirs,
                                            const std::string& outDir);

/// True if the folder holds a grid sweep (sweep.json), as opposed to a critical-speeds sweep.
bool isGridSweepFolder(const std::string& dir);

/// Figures of a grid sweep folder through gnuplot: one numeric key -> each speed quantity
/// against it (sweep.png); two numeric keys -> a stability map of the first critical-speed
/// quantity (heat map with labelled contours, stability_map.png). Returns the files written.
std::vector<std::string> plotGridSweep(const std::string& dir);

}  // namespace bogie
