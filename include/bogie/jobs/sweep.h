#pragma once
/// @file
/// Critical speeds against curve radius (report Fig. 5.21): for each radius at the scenario's
/// superelevation, the linear critical speed (eigenvalues) and the nonlinear one, by `method`:
/// - "ramp" (default): where the hunting attractor collapses on the scenario's speed ramp
///   (critical-speed --nonlinear);
/// - "continuation": the fold of the hunting cycle's branch (bifurcation_job.h), continued from
///   the state the ramp started from (the ramp runs first: its start-speed retries find a speed
///   where the bogie hunts, and its result is kept beside the fold). Where the branch shrinks onto
///   the equilibrium without a fold (supercritical Hopf point) the nonlinear critical speed is
///   taken as the linear one (nonlinear_measured 0); where the ramp finds no hunting attractor,
///   likewise; where the continuation fails, the point has no nonlinear speed and says why. Each
///   point's diagram is in DIR/points/R<radius>/ (branches.csv, fold_state.csv, ...).
///   Every result is checked with the full model (the continuation holds undamped modes
///   quasi-static, and a branch's end proves nothing): from the fold's state 20 s at 0.35 m/s
///   above the fold must keep at least half the fold's amplitude and 20 s at 0.5 m/s below it
///   must leave less than a quarter (fold_confirmed 1); a branch that ends at the Hopf point is
///   supercritical only if its last orbit of a tenth of the first one's amplitude decays (to less
///   than a quarter) in 20 s at 0.5 m/s below the Hopf point. A confirmed fold above the linear
///   critical speed (measured at R = 2600, 2700 m) gives the linear one, taken (nonlinear_measured
///   0). An unconfirmed fold is written as
///   fold_speed_mps with fold_confirmed 0; such points have no nonlinear critical speed and no
///   bifurcation type (the message says why).
///
/// Runs on N threads (each point builds its own model), is resumable (each finished point is
/// written atomically to DIR/points/R<radius>.json and skipped when the sweep is run again; a
/// killed sweep loses at most the points in progress), and can be sharded (`shard i/n` runs the
/// points with index = i-1 mod n) for cluster job arrays; `mergeSweep` joins shard folders.
/// DIR/critical_speeds.csv (one row per radius, sorted) is rewritten atomically after every point.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bogie/jobs/model_registry.h"

namespace bogie {

struct SweepSettings {
    std::string scenarioPath;
    std::vector<std::string> overrides;
    std::string model;  ///< "" = the scenario's
    std::vector<double> radii_m;
    int jobs = 1;
    int shardIndex = 1;  ///< 1-based
    int shardCount = 1;
    std::string outDir;
    std::string method = "ramp";  ///< "ramp" or "continuation"
};

struct SweepPoint {
    double radius_m = 0;
    double superelevation_deg = 0;
    double linear_mps = 0, linearFrequency_Hz = 0;
    double nonlinear_mps = 0, belowThreshold_mps = 0, startSpeed_mps = 0;
    bool nonlinearMeasured =
        false;                    ///< false: taken as the linear one (supercritical, no attractor)
    std::string method = "ramp";  ///< how nonlinear_mps was found ("ramp" or "continuation")
    double ramp_mps = 0;          ///< the ramp's collapse speed (0: none measured)
    double rampRate_mps2 = 0;     ///< the ramp's rate
    double fold_mps = 0;          ///< continuation: the fold of the hunting cycle (0: none)
    double foldAmplitude_m = 0;   ///< the fold orbit's largest wheelset lateral amplitude
    int foldConfirmed = -1;       ///< 1 / 0: the full model keeps / loses the cycle above the fold
    double confirmAmplitude_m = 0;  ///< the amplitude after the check's 20 s
    std::string bifurcation;
    std::string message;  ///< non-empty if a speed was not found
    double wall_s = 0;
    std::string model;  ///< the model that computed it ("" in points of old sweeps)
};

/// A point as its points/R<radius>.json holds it.
nlohmann::json pointJson(const SweepPoint& p);

/// Column names of critical_speeds.csv.
std::vector<std::string> sweepColumns();

/// One point as the sweep computes it, for the scenario as given (its radius, straight track too):
/// the linear critical speed, the ramp (its files in rampDir; "" for none) and, with method
/// "continuation", the fold continued from the ramp's start and checked with the full model (the
/// diagram in diagramDir, which is emptied first; `threads` workers). Fills p (not radius_m,
/// wall_s); throws what criticalSpeeds throws (bad input).
void criticalSpeedPoint(const Scenario& sc, ModelSetup& m, const std::string& method,
                        const std::string& rampDir, const std::string& diagramDir, int threads,
                        const std::string& modelOverride, SweepPoint& p);

/// Runs the sweep; `report` is called (under a lock) after every finished point with
/// (point, done, total). Returns all points of this shard (finished earlier or now).
std::vector<SweepPoint> runCriticalSpeedSweep(
    const SweepSettings& settings,
    const std::function<void(const SweepPoint&, int done, int total, bool resumed)>& report =
        nullptr);

/// Joins the point files of several sweep folders into OUT/critical_speeds.csv (+ points/).
std::vector<SweepPoint> mergeSweep(const std::vector<std::string>& dirs, const std::string& outDir);

}  // namespace bogie
