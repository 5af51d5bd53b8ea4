#pragma once
/// @file
/// The stability jobs of report ch. 5 as library functions, shared by the `bogie` command, the
/// sweep and the example programs: settled equilibria, linear critical speed from eigenvalues,
/// nonlinear critical speed by speed reduction, and the step protocol. Each writes its named-column
/// CSV files into an output folder and returns a summary.

#include <cmath>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "bogie/analysis/eigen_analysis.h"
#include "bogie/analysis/nonlinear_critical.h"
#include "bogie/jobs/model_registry.h"

namespace bogie {

/// A settled equilibrium with its stability.
struct EquilibriumPoint {
    EquilibriumResult equilibrium;
    std::optional<Mode> leastDamped;  ///< least-damped hunting-band mode at the equilibrium
    /// The fastest-growing other mode (not a hunting candidate: outside the hunting band or
    /// without wheelset energy), if one grows with a damping ratio below -0.1 %: the equilibrium
    /// is then unstable all the same.
    std::optional<Mode> growingOther;
    /// The fastest of the others that grow more slowly (damping ratio between -0.1 % and 0: the
    /// reference model's undamped wheelset contact modes in curves): noted, not instability.
    std::optional<Mode> marginalOther;
    double settle_s = 0;  ///< simulated time before Newton
    /// What the settling run ended in: half peak-to-peak of the front wheelset lateral q1 over its
    /// last second [m] and its frequency [Hz] (NaN: no settling run, Newton started from a given
    /// equilibrium, e.g. the previous point of a sweep).
    double settlingAmplitude_m = std::nan("");
    double settlingFrequency_Hz = std::nan("");
    /// The same amplitude over the second before [m]: a sustained oscillation keeps it, a decaying
    /// transient (a settling run too short) does not.
    double settlingAmplitudeBefore_m = std::nan("");
    std::string settlingCoordinate;  ///< the wheelset lateral coordinate that swung most
};

/// Above this settling amplitude [m] the settling run is said to hunt (0.1 mm, the hunting
/// threshold of the nonlinear search's default).
constexpr double kSettlingHuntingAmplitude_m = 1e-4;

/// "stable", "UNSTABLE (hunting)", "UNSTABLE (a non-hunting mode grows: ...)", or, for a
/// linearly stable equilibrium whose settling run still
/// hunts (amplitude above 0.1 mm over the last second, and at least 0.8 of the second before):
/// "linearly stable; the settling run hunts at A mm, F Hz: a hunting attractor coexists (above
/// the nonlinear critical speed)"; if that oscillation is decaying, "linearly stable; the settling
/// run has not settled (q1 still oscillates at A mm, decaying): settle longer (end_time_s)"; a
/// settling run of 2 s or less is said to be too short to tell.
std::string stabilityVerdict(const EquilibriumPoint& e, const StateLayout& layout);

/// Columns of equilibrium.csv: radius_m, speed_mps, superelevation_deg, every position
/// coordinate as NAME_UNIT (report: q1_m, q2_rad, ..., q14_rad), the radial yaw of each wheelset
/// ideal_yaw_WHEELSET_rad (report: front -b/R, rear +b/R), residual, iterations,
/// hunting_real_part_per_s, hunting_frequency_Hz, stable (1/0: linearly, every mode),
/// settling_amplitude_m, settling_frequency_Hz.
std::vector<std::string> equilibriumColumns(const StateLayout& layout);
std::vector<double> equilibriumRow(const Scenario& s, const StateLayout& layout,
                                   const EquilibriumPoint& e);

/// The hunting detector of a scenario's analysis settings (threshold, window, and the coordinate
/// `analysis.hunting_coordinate` if given, else every wheelset's lateral displacement).
/// @throws InputError for a coordinate the model does not have.
HuntingDetector huntingDetectorOf(const Scenario& s, const StateLayout& layout);

/// Simulates the scenario's end_time_s from y0 (skipped when `seedIsEquilibrium` and Newton
/// converges from y0 directly), then solves for the equilibrium by Newton.
/// @throws SolverError when Newton fails.
EquilibriumPoint settleAndSolve(ModelSetup& m, const Scenario& s, const StateVector& y0,
                                bool seedIsEquilibrium = false);

void printEquilibrium(std::ostream& o, const Scenario& s, const StateLayout& layout,
                      const EquilibriumPoint& e);
std::string describePoint(const Scenario& s);

/// Writes a one-row state CSV (header of states.csv, t = 0), usable as `initial: {from: ...}`.
void writeStateCsv(const std::string& path, const StateLayout& layout, const StateVector& y);

struct LinearCriticalReport {
    CriticalSpeedResult result;
    bool searched = true;  ///< false for a single speed (eigenvalues only)
    std::string notFoundMessage;
    /// One line per hunting crossing when more than one hunting branch crosses (a full car):
    /// speed, frequency and the wheelsets' lateral amplitudes and phases in the mode.
    std::vector<std::string> crossingLines;
};

/// "ws1_y 1.00 at 0 deg, ws2_y 0.81 at -31 deg, ...": each wheelset's lateral motion in a mode,
/// relative to the largest, phase relative to the first wheelset.
std::string wheelsetShape(const StateLayout& layout, const Eigen::VectorXcd& shape);

/// Eigenvalue scan over `speeds` at the scenario's curve and superelevation, equilibrium at every
/// speed (Newton, seeded by a settled run at the first speed if needed), bisection to 0.01 m/s.
LinearCriticalReport linearCriticalSpeed(ModelSetup& m, const Scenario& s,
                                         const std::vector<double>& speeds,
                                         const ProgressCallback& progress = nullptr);

/// Writes eigenvalues.csv (every mode at every scanned speed), least_damped.csv and
/// linear_critical_speed.json into dir.
void writeEigenFiles(const std::string& dir, const StateLayout& layout,
                     const LinearCriticalReport& r);

struct CriticalSpeedsReport {
    bool linearFound = false;
    double linearSpeed_mps = 0, linearFrequency_Hz = 0;
    bool nonlinearFound = false;
    double nonlinearSpeed_mps = 0;
    /// true: nonlinearSpeed_mps is where the hunting attractor was seen to collapse; false: no
    /// hunting attractor was seen above the linear critical speed (supercritical) and the
    /// nonlinear critical speed is taken as the linear one (inferred, not measured).
    bool nonlinearMeasured = false;
    std::string nonlinearMessage;
    std::string bifurcation;  ///< "subcritical", "supercritical" or ""
    /// The ramp: its rate [m/s per s] and start speed [m/s], and the state on the hunting
    /// attractor it started from (empty when the bogie did not hunt at the start speed).
    double rampRate_mps2 = 0, rampStartSpeed_mps = 0;
    StateVector rampStartState;
    std::vector<StepResult> steps;
    std::vector<std::string> lines;  ///< summary lines to print
    nlohmann::json json;
};

/// The linear (if `linear`) and nonlinear (if `nonlinear`) critical speeds of a scenario, and the
/// step protocol if the scenario has analysis.steps_mps. Writes deceleration.csv, envelope.csv,
/// steps.csv and step_states.csv into dir (dir may be empty: no files).
CriticalSpeedsReport criticalSpeeds(ModelSetup& m, const Scenario& s, const std::string& dir,
                                    bool linear, bool nonlinear,
                                    const ProgressCallback& progress = nullptr);

}  // namespace bogie
