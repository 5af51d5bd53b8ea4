// Tests of the table summary printed by `bogie table info`.
#include "bogie/rsgeo/table_summary.h"

#include <gtest/gtest.h>

using namespace bogie;

TEST(TableSummary, DytsiFigures) {
    const RsgeoTable t = RsgeoTable::read(BOGIE_TEST_DATA_DIR "/tables/report-equivalent.dat");
    const TableSummary s = summarizeTable(t);
    EXPECT_EQ(s.rows, 3402u);
    EXPECT_NEAR(s.N0_N, 66661, 5);
    ASSERT_TRUE(s.flangeFrom_m.has_value());
    // The issue and the reference notes give "close to 8.7 mm"; 0.1 mm is the resolution quoted.
    EXPECT_NEAR(*s.flangeFrom_m, 8.7e-3, 0.1e-3);
    ASSERT_EQ(s.deltaR.size(), 3u);
    // Antisymmetry: r(y) - r(-y) is odd in y, so the difference at +y is minus the one at -y.
    for (const auto& d : s.deltaR) {
        const double minus = t.interpolate(-d.y_m).r_m - t.interpolate(d.y_m).r_m;
        EXPECT_DOUBLE_EQ(d.deltaR_m, -minus);
        EXPECT_GT(d.deltaR_m, 0.0);  // moving left raises the left radius
    }
    EXPECT_LT(s.deltaR[0].deltaR_m, s.deltaR[2].deltaR_m);
}

TEST(TableSummary, NoFlangeContactInSmallTable) {
    std::vector<RsgeoRow> rows;
    for (int i = 0; i < 5; ++i) {
        RsgeoRow r{};
        r.y_m = -0.002 + 0.001 * i;
        r.N_N = 6e4;
        r.delta_rad = 0.05;
        r.a_m = r.b_m = 5e-3;
        r.r_m = 0.425;
        r.q0_m = 1e-4;
        rows.push_back(r);
    }
    const TableSummary s = summarizeTable(RsgeoTable::fromRows(rows));
    EXPECT_FALSE(s.flangeFrom_m.has_value());
    EXPECT_EQ(s.deltaR.size(), 1u);  // only y = 1 mm lies inside +-2 mm
    EXPECT_NE(formatSummaryText(s).find("flange contact: none"), std::string::npos);
}
