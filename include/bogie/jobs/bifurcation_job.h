#pragma once
/// @file
/// The bifurcation diagram of a scenario against speed (`bogie bifurcation`): the equilibrium
/// branch with its eigenvalues and the Hopf point (linearCriticalSpeed, bisected to 0.01 m/s), and
/// the hunting limit cycle continued in speed from a cycle found by simulation at the start speed
/// (periodic_orbit.h, bifurcation.h) to its fold (the saddle-node of cycles: the nonlinear
/// critical speed) and past it as far as it converges. Without stopAtFold, in the subcritical case
/// (fold more than 1 m/s below the Hopf point), the unstable cycle is also started at the Hopf
/// point (along the critical eigenvector, a fifth of the fold's amplitude in the leading
/// wheelset's lateral: solveOrbitAlong) and continued down in speed to where it meets the fold:
/// branch `<name>-from-hopf`, bifurcation.json `unstable_from_hopf`. (From the fold itself the
/// branch does not turn onto the unstable cycle when the fold is a corner: measured on the
/// report's bogie in flange contact.)
///
/// Modes without damping of their own (the report's wheelset vertical and roll contact modes,
/// damping ratio below 1 %, and its frame pitch) are followed quasi-static (phase A, see
/// BifurcationOptions::exact). For the report's bogie this continued orbit is not the attractor
/// of a long simulation: its undamped contact modes grow on the cycle (measured at 55 m/s) and the
/// chattering attractor ends 0.5 m/s above the orbit's fold; with contact damping
/// (`c_contact_N_s_per_m`, 30 kN s/m: 1.7 %) the contact modes are damped, only the frame pitch is
/// slaved, and the fold and a very slow ramp agree (README, *Bifurcation diagram*).
///
/// Files in the output folder:
/// - branches.csv: branch (equilibrium | cycle-quasi-static (phase A) | cycle (the full model);
///   `-from-hopf` appended: the unstable cycle started at the Hopf point),
///   speed_mps, period_s (cycles),
///   max_lateral_amplitude_m (the largest wheelset lateral half peak-to-peak; 0 on the
///   equilibrium), each wheelset's lateral and yaw amplitude NAME_amplitude_UNIT (half
///   peak-to-peak over the orbit), stable (1/0), max_abs_multiplier (cycles: largest non-trivial
///   Floquet multiplier), max_real_part_per_s (equilibria: largest eigenvalue real part),
///   newton_residual (cycles: max_j |phi_j - y0_j| / scale_j; equilibria: |f|_inf),
///   newton_iterations, corner (1: the tangent turned by more than 45 deg over a short step: a
///   corner of the branch), orbit (index of the
///   orbit file, -1 for equilibria);
/// - multipliers.csv: orbit, speed_mps, k, real, imag, abs, neutral_mode (1: the multiplier of an
///   undamped mode, not counted for stability) for every non-trivial multiplier;
/// - fold_state.csv: the computed orbit nearest the fold, at its section point (usable as
///   `initial: {from: ...}`); orbits/orbit_NNN.csv: one period of each cycle (t_s and the states);
/// - bifurcation.json: the summary; bifurcation.png, orbits.png (gnuplot).

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bogie/jobs/model_registry.h"

namespace bogie {

struct BifurcationOptions {
    std::optional<double> fromSpeed_mps;  ///< start of the cycle branch (default: scenario speed)
    std::optional<double> toSpeed_mps;    ///< lowest speed followed (default 20 m/s)
    double equilibriumStep_mps = 2;       ///< spacing of the equilibrium branch
    int maxPoints = 150;                  ///< cycle points (fold refinements included)
    bool stopAtFold = false;
    /// A vehicle with undamped modes (the report's bogie: its wheelset contact modes and frame
    /// pitch) is followed with those modes quasi-static (phase A, VehicleShooting::setSlaved):
    /// smooth and fast, and its fold is the reported one. exact: then the full model from 2 m/s
    /// above that fold (phase B), whose fold is reported instead. Experimental: measured on the
    /// report's bogie, phase B's Newton fails within 1 m/s of its start (the undamped modes make
    /// the periodicity condition ill-conditioned), and the branch so far is reported as a failure.
    bool exact = false;
    int threads = 2;  ///< models integrating the difference columns in parallel
    bool plots = true;
    /// A ramp result to overlay (`critical-speed --nonlinear`'s critical_speed.json); empty:
    /// DIR/critical_speed.json when present.
    std::string rampResult;
    std::string modelOverride;  ///< --model, to build the extra workers alike
    /// The state the start cycle is settled from (a state on or near the hunting attractor at the
    /// start speed, e.g. a ramp's start state: `sweep critical-speeds --method continuation`);
    /// empty: the scenario's initial state, else the equilibrium with a 1 mm kick.
    std::optional<StateVector> startState;
};

struct BifurcationReport {
    bool hopfFound = false;
    double hopf_mps = 0, hopfFrequency_Hz = 0;
    bool foldFound = false;
    double fold_mps = 0;
    double foldFrequency_Hz = 0;
    StateVector foldState;  ///< the orbit nearest the fold at its section point (fold_state.csv)
    double foldAmplitude_m = 0;  ///< its largest wheelset lateral half peak-to-peak
    bool failed = false;         ///< the cycle branch failed before its fold (exit 4)
    /// The cycle branch shrank onto the equilibrium (2 % of its start amplitude) without a fold:
    /// a supercritical Hopf point, where the nonlinear critical speed is the linear one.
    bool endsAtHopf = false;
    /// The branch's last orbit with at least a tenth of the first orbit's amplitude (its section
    /// state, speed and largest wheelset lateral amplitude): where a check of endsAtHopf starts.
    StateVector lastLargeOrbitState;
    double lastLargeOrbitSpeed_mps = 0, lastLargeOrbitAmplitude_m = 0;
    std::string stopReason;          ///< why the cycle branch ended
    std::vector<std::string> lines;  ///< summary lines to print, the last two as documented
    nlohmann::json json;
};

/// @param log receives progress lines (one per cycle point).
/// @throws SolverError when no cycle is found at the start speed (the files so far are written).
BifurcationReport bifurcationDiagram(ModelSetup& m, const Scenario& s, const std::string& dir,
                                     const BifurcationOptions& o,
                                     const std::function<void(const std::string&)>& log = nullptr);

}  // namespace bogie
