// gnuplot plots of streamed CSVs: a last line cut by a crash (no newline, csv_writer.h) is not
// plotted. Checked with gnuplot's `set table`, which writes the plotted points as text.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "bogie/io/gnuplot.h"
#include "support/temp_dir.h"

namespace {
int plottedPoints(const std::string& table) {
    std::ifstream in(table);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        std::istringstream is(line);
        double x, y;
        if (line.empty() || line[0] == '#') continue;
        if (is >> x >> y) ++n;
    }
    return n;
}
}  // namespace

TEST(Gnuplot, CutLastLineIsNotPlotted) {
    if (!bogie::gnuplotAvailable()) GTEST_SKIP() << "gnuplot not installed";
    bogie::test::TempDir d;
    for (const bool cut : {false, true}) {
        const std::string csv = d.file(cut ? "cut.csv" : "whole.csv");
        {
            std::ofstream f(csv);
            f << "t_s,q1_m\n0,0\n1,1\n2,4\n";
            if (cut) f << "3,9";  // killed here: no newline
        }
        const std::string table = d.file(cut ? "cut.txt" : "whole.txt");
        bogie::linePlot(d.file("p.png"), "t", "x", "y", {{csv, "1:2", "q1"}},
                        "set table '" + table + "'");
        EXPECT_EQ(plottedPoints(table), 3) << (cut ? "cut" : "whole");
    }
}
