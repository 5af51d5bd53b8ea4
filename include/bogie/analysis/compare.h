#pragma once
/// @file
/// The multibody model against the hand-derived equations on one scenario (`bogie compare`):
/// - time series of both models overlaid, with the maximum and RMS difference per state;
/// - the equilibria side by side (settled run + Newton);
/// - the least-damped modes at the equilibrium (0.1-20 Hz and the real modes), each multibody mode
///   matched to the nearest reference mode in the complex plane, with the relative distance
///   |lambda_mb - lambda_ref| / |lambda_ref|;
/// - the linear critical speeds (eigenvalue scan of the scenario's analysis.speeds_mps).
/// Written to DIR: reference/ and simbody/ (full simulation results), differences.csv,
/// equilibria.csv, modes.csv, critical_speeds.csv, overlay_*.png and report.md.

#include <string>
#include <vector>

#include "bogie/scenario/scenario.h"

namespace bogie {

struct StateDifference {
    std::string state;
    std::string unit;
    double maxAbs = 0, rms = 0, refAmplitude = 0;
};

struct ModeMatch {
    double reRef = 0, imRef = 0, reMb = 0, imMb = 0, relativeDistance = 0;
    std::string dominant;
};

struct ComparisonResult {
    std::vector<StateDifference> differences;
    std::vector<ModeMatch> modes;
    double linearRef_mps = 0, linearMb_mps = 0, linearRefFreq_Hz = 0, linearMbFreq_Hz = 0;
    bool linearRefFound = false, linearMbFound = false;
    std::vector<std::string> lines;   ///< summary to print
};

struct CompareSettings {
    std::string scenarioPath;
    std::vector<std::string> overrides;
    std::string outDir;
    bool simulate = true;       ///< time series (the slowest part)
    bool criticalSpeeds = true;
    bool plots = true;
};

ComparisonResult compareModels(const CompareSettings& settings);

}  // namespace bogie
