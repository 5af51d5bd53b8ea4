#pragma once
/// @file
/// Key figures of an RSGEO table, as printed by `bogie table info`.
///
/// - rolling-radius difference delta_r(y) = r(y) - r(-y) [m]: left-wheel radius minus right-wheel
///   radius of a wheelset displaced by y (positive y towards the left rail);
/// - flange contact: the first y > 0 at which the contact angle exceeds 0.5 rad, found by linear
///   interpolation between the two rows that bracket the crossing.

#include <optional>
#include <string>
#include <vector>

#include "bogie/rsgeo/rsgeo_table.h"

namespace bogie {

struct TableSummary {
    std::string source;
    std::size_t rows = 0;
    double yMin_m = 0, yMax_m = 0, step_m = 0;
    double N0_N = 0;            ///< normal force at y = 0 [N]
    double delta0_rad = 0;      ///< contact angle at y = 0 [rad]
    double r0_m = 0;            ///< rolling radius at y = 0 [m]
    struct DeltaR {
        double y_m;
        double deltaR_m;
    };
    std::vector<DeltaR> deltaR;          ///< at y = 1, 3, 5 mm
    std::optional<double> flangeFrom_m;  ///< first y > 0 with delta > 0.5 rad
    bool railLateralDerived = false;
};

/// Contact angle that marks flange contact [rad].
constexpr double kFlangeContactAngle_rad = 0.5;

TableSummary summarizeTable(const RsgeoTable& table);

/// Human-readable text of a summary (SI units, one item per line).
std::string formatSummaryText(const TableSummary& s);
/// The same as a JSON document.
std::string formatSummaryJson(const TableSummary& s);

}  // namespace bogie
