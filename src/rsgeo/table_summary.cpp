#include "bogie/rsgeo/table_summary.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace bogie {

TableSummary summarizeTable(const RsgeoTable& table) {
    TableSummary s;
    s.source = table.source();
    s.rows = table.size();
    s.yMin_m = table.yMin_m();
    s.yMax_m = table.yMax_m();
    s.step_m = table.step_m();
    s.railLateralDerived = table.railLateralDerived();
    const RsgeoRow c = table.interpolate(0.0);
    s.N0_N = c.N_N;
    s.delta0_rad = c.delta_rad;
    s.r0_m = c.r_m;
    for (double y : {1e-3, 3e-3, 5e-3}) {
        if (y < table.wheelsetLimit_m()) {
            s.deltaR.push_back({y, table.interpolate(y).r_m - table.interpolate(-y).r_m});
        }
    }
    const auto& rows = table.rows();
    for (std::size_t i = 1; i < rows.size(); ++i) {
        if (rows[i].y_m <= 0) continue;
        if (rows[i].delta_rad > kFlangeContactAngle_rad) {
            const RsgeoRow& lo = rows[i - 1];
            const RsgeoRow& hi = rows[i];
            double y = hi.y_m;
            if (lo.y_m >= 0 && lo.delta_rad <= kFlangeContactAngle_rad) {
                const double t =
                    (kFlangeContactAngle_rad - lo.delta_rad) / (hi.delta_rad - lo.delta_rad);
                y = lo.y_m + t * (hi.y_m - lo.y_m);
            }
            s.flangeFrom_m = y;
            break;
        }
    }
    return s;
}

std::string formatSummaryText(const TableSummary& s) {
    std::ostringstream o;
    char b[256];
    o << "table: " << s.source << "\n";
    o << "rows: " << s.rows << "\n";
    std::snprintf(b, sizeof b, "y range: %.6g m to %.6g m, step %.6g m\n", s.yMin_m, s.yMax_m,
                  s.step_m);
    o << b;
    std::snprintf(b, sizeof b, "normal force at y = 0: %.1f N\n", s.N0_N);
    o << b;
    std::snprintf(b, sizeof b, "contact angle at y = 0: %.6g rad\n", s.delta0_rad);
    o << b;
    std::snprintf(b, sizeof b, "rolling radius at y = 0: %.6f m\n", s.r0_m);
    o << b;
    for (const auto& d : s.deltaR) {
        std::snprintf(b, sizeof b, "rolling-radius difference r(y) - r(-y) at y = %g mm: %.4f mm\n",
                      d.y_m * 1e3, d.deltaR_m * 1e3);
        o << b;
    }
    if (s.flangeFrom_m) {
        std::snprintf(b, sizeof b, "flange contact from y = %.2f mm (contact angle > %.1f rad)\n",
                      *s.flangeFrom_m * 1e3, kFlangeContactAngle_rad);
        o << b;
    } else {
        o << "flange contact: none within the table (contact angle stays <= 0.5 rad)\n";
    }
    return o.str();
}

std::string formatSummaryJson(const TableSummary& s) {
    nlohmann::json j;
    j["table"] = s.source;
    j["rows"] = s.rows;
    j["y_min_m"] = s.yMin_m;
    j["y_max_m"] = s.yMax_m;
    j["y_step_m"] = s.step_m;
    j["normal_force_at_0_N"] = s.N0_N;
    j["contact_angle_at_0_rad"] = s.delta0_rad;
    j["rolling_radius_at_0_m"] = s.r0_m;
    j["rolling_radius_difference"] = nlohmann::json::array();
    for (const auto& d : s.deltaR) {
        j["rolling_radius_difference"].push_back({{"y_m", d.y_m}, {"delta_r_m", d.deltaR_m}});
    }
    j["flange_contact_from_m"] = s.flangeFrom_m ? nlohmann::json(*s.flangeFrom_m) : nullptr;
    j["column13_derived"] = s.railLateralDerived;
    return j.dump(2) + "\n";
}

}  // namespace bogie
