#pragma once
/// @file
/// Eigenvalues of the linearised bogie, mode classification, and the linear critical speed.
///
/// The Jacobian of the 30-state right-hand side at an equilibrium is decomposed with
/// Eigen::EigenSolver. Each mode is classified by its dominant coordinate: the largest component of
/// the position part (q1..q14) of its eigenvector, with positions weighted by 1 (m, rad as they
/// are: lateral/yaw amplitudes of the same order). Hunting candidates are complex modes with
/// frequency in the hunting band (default 0.1 ... 20 Hz) whose dominant coordinate is a lateral or
/// yaw coordinate (q1..q6). The frame pitch q14, left undamped by the report's equations (a pair on
/// the imaginary axis at every speed), and vertical/roll modes are reported but never taken as
/// hunting.
///
/// Linear critical speed: scan the speeds, find the first speed where the largest real part of the
/// hunting candidates changes sign, and bisect to `speedTolerance_mps` (0.01 m/s). At every speed
/// the equilibrium is recomputed by Newton from the previous one.

#include <complex>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bogie/analysis/equilibrium.h"

namespace bogie {

struct Mode {
    std::complex<double> lambda;   ///< eigenvalue [1/s]
    double frequency_Hz = 0;       ///< |Im lambda| / 2 pi
    double dampingRatio = 0;       ///< -Re lambda / |lambda|
    int dominantState = 0;         ///< listing index of the dominant coordinate (q_k -> 2(k-1))
    bool huntingCandidate = false;
};

struct HuntingBand {
    double minFrequency_Hz = 0.1;
    double maxFrequency_Hz = 20.0;
};

/// All 30 modes, sorted by decreasing real part.
std::vector<Mode> computeModes(const Jacobian& J, const HuntingBand& band = {});

/// The least-damped hunting candidate (largest real part), if any.
std::optional<Mode> leastDampedHunting(const std::vector<Mode>& modes);

struct EigenPoint {
    double speed_mps = 0;
    EquilibriumResult equilibrium;
    std::vector<Mode> modes;
};

/// Equilibrium and modes at one speed (the model's program is set to that constant speed with the
/// scenario's curve and superelevation). `guess` seeds Newton.
EigenPoint analyseSpeed(BogieModel& model, const OperatingPoint& op, const StateVector& guess,
                        const HuntingBand& band = {});

struct CriticalSpeedResult {
    bool found = false;
    double speed_mps = 0;
    double frequency_Hz = 0;
    std::vector<EigenPoint> scan;           ///< one per scanned speed
    std::vector<std::string> otherCrossings;  ///< non-hunting modes crossing the axis
};

/// Scans speeds (ascending) and bisects the first hunting crossing to speedTolerance.
CriticalSpeedResult findLinearCriticalSpeed(BogieModel& model, const OperatingPoint& base,
                                            const std::vector<double>& speeds,
                                            const StateVector& guess, const HuntingBand& band = {},
                                            double speedTolerance_mps = 0.01,
                                            const std::function<void(double)>& progress = nullptr);

}  // namespace bogie
