#pragma once
/// @file
/// Nonlinear critical speed by adiabatic speed reduction (report ch. 5.1.3, 5.2.2), and the
/// report's step protocol for hysteresis (Fig. 5.27-5.30).
///
/// Hunting measure: the envelope A(t) = half the peak-to-peak range over the last `window_s` of
/// the wheelsets' lateral displacements, the largest of them (or of the coordinates the detector
/// names); offset-free, so it works about a curving equilibrium. The vehicle hunts while
/// A > threshold_m. For the report's bogie that is the larger of q1 and q3.
///
/// Search: settle on the hunting attractor at `startSpeed` for `settle_s`, then reduce the speed at
/// `rate` (m/s per s, negative) until A falls below the threshold (the oscillation has died). The
/// nonlinear critical speed is then read where the attractor collapsed: the last time before the
/// death at which A was still at least half of its largest value over the preceding 10 s. (The
/// decay after the saddle-node takes a few periods, during which the speed keeps falling: the
/// threshold crossing itself lies about |rate| x (decay time) lower, ~1 m/s at 0.5 m/s per s; it is
/// reported too.) Halve the rate to check that the estimate has converged.

#include <string>
#include <vector>

#include "bogie/analysis/simulation.h"

namespace bogie {

struct HuntingDetector {
    double threshold_m = 1e-4;
    double window_s = 1.0;
    /// State indices watched; empty: every wheelset's lateral displacement (the model's layout).
    std::vector<int> coordinates;
    /// The watched indices for a model (coordinates, or the wheelsets' lateral ones).
    std::vector<int> watched(const StateLayout& layout) const;
};

struct EnvelopePoint {
    double t_s, speed_mps, amplitude_m;
};

struct NonlinearCriticalResult {
    bool huntingAtStart = false;
    /// The settling run ended just above the threshold but the ramp's first whole window fell
    /// below it: a weak oscillation at the start speed, not a hunting attractor (huntingAtStart
    /// is then false).
    bool weakAtStart = false;
    double startAmplitude_m = 0;
    bool found = false;
    double speed_mps = 0;  ///< collapse of the attractor (the nonlinear critical speed)
    double time_s = 0;
    double deadSpeed_mps = 0;             ///< where A fell below the threshold
    std::vector<EnvelopePoint> envelope;  ///< every 0.1 s during the deceleration
    StateVector stateAtStart;             ///< on the attractor before decelerating
    SimulationResult deceleration;
};

struct NonlinearSearchSettings {
    OperatingPoint start;  ///< curve and superelevation of the scenario, speed = start speed
    double settle_s = 10;
    double rate_mps2 = -0.5;
    double minSpeed_mps = 10;
    double outputStep_s = 1e-3;
    HuntingDetector detector;
};

/// @param y0 initial state for the settling run (e.g. q1 = 1 mm, or a state on the attractor).
/// @param observer receives the deceleration outputs (may be null).
NonlinearCriticalResult findNonlinearCriticalSpeed(BogieModel& model, TimeIntegrator& integrator,
                                                   const StateVector& y0,
                                                   const NonlinearSearchSettings& settings,
                                                   SimulationObserver* observer = nullptr,
                                                   const ProgressCallback& progress = nullptr);

struct StepResult {
    double speed_mps = 0;
    double amplitude_m = 0;  ///< envelope over the last window of the hold
    bool hunting = false;
};

/// From y at `start` (its speed), the speed changed at |rate_mps2| towards `to_mps` until it is
/// reached (after |to_mps - start speed| / |rate_mps2| s): finalState is the state there, or the
/// run says where it derailed or the solver failed. Outputs every outputStep_s, none recorded.
SimulationResult rampToSpeed(BogieModel& model, TimeIntegrator& integrator,
                             const OperatingPoint& start, double rate_mps2, const StateVector& y,
                             double to_mps, double outputStep_s);

/// Holds each speed for hold_s in turn, starting from y0, and reports whether it hunts at the end
/// of each hold. The observer sees all holds one after the other (time continues).
std::vector<StepResult> runStepProtocol(BogieModel& model, TimeIntegrator& integrator,
                                        const StateVector& y0, const OperatingPoint& base,
                                        const std::vector<double>& speeds, double hold_s,
                                        const HuntingDetector& detector, double outputStep_s,
                                        SimulationObserver* observer = nullptr);

/// The largest half peak-to-peak of the states `watched` over the last window of a recorded
/// trajectory (NaN if a watched state is NaN there).
double huntingAmplitude(const TrajectoryRecorder& rec, double window_s,
                        const std::vector<int>& watched);

}  // namespace bogie
