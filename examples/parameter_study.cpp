// A parametric study of the report's bogie on straight track (reference model): how the linear
// and the nonlinear critical speed move with the primary lateral stiffness k1 and with the
// secondary yaw damper D6, each from half to twice its report value (k1 = 1.823 MN/m per axle
// box, D6 = 500 kN m s/rad), the other kept at the report's.
//
// Written against the library API: two grids (bogie/jobs/grid_sweep.h), each point a scenario
// with `parameters.KEY=VALUE` overridden, computed on two threads; the same as
//   bogie sweep examples/scenarios/straight.yaml --model reference
//     --grid parameters.k1_N_per_m=911500:455750:3646000
//     --compute linear-critical-speed,nonlinear-critical-speed --jobs 2 --out OUT/k1
// (one command line)
// Writes OUT/k1/ and OUT/D6/ (sweep.csv, points/) and OUT/parameter_study.png (both panels).
// Measured (7 points per axis, 2 threads): 125 s; the figure is docs/parameter_study.png.
//   parameter_study [POINTS=7] [OUT_DIR=out/example-parameter-study] [reference|simbody]
//                   [linear]  (linear: the linear critical speed only, for a quick look)
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "bogie/common/errors.h"
#include "bogie/io/gnuplot.h"
#include "bogie/jobs/grid_sweep.h"
#include "bogie/parameters/bogie_parameters.h"

namespace {

std::vector<std::string> scaled(double value, int points) {
    std::vector<std::string> v;
    for (int i = 0; i < points; ++i) {
        const double f = points == 1 ? 1.0 : 0.5 + 1.5 * i / (points - 1);  // 0.5x .. 2x
        char b[40];
        std::snprintf(b, sizeof b, "%.17g", f * value);
        v.push_back(b);
    }
    return v;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const int points = argc > 1 ? std::atoi(argv[1]) : 7;
        const std::string out = argc > 2 ? argv[2] : "out/example-parameter-study";
        const std::string model = argc > 3 ? argv[3] : "reference";
        const bool linearOnly = argc > 4 && std::string(argv[4]) == "linear";
        if (points < 1) {
            std::cerr << "usage: parameter_study [POINTS >= 1] [OUT_DIR] [reference|simbody] "
                         "[linear]\n";
            return 2;
        }
        const bogie::BogieParameters report = bogie::loadParameters("report");
        const struct {
            const char* key;
            const char* folder;
            double value;
        } studies[] = {{"parameters.k1_N_per_m", "k1", report.k1_N_per_m},
                       {"parameters.D6_N_m_s_per_rad", "D6", report.D6_N_m_s_per_rad}};
        for (const auto& st : studies) {
            bogie::GridSweepSettings s;
            s.scenarioPath = BOGIE_SOURCE_DIR "/examples/scenarios/straight.yaml";
            s.model = model;
            s.axes.push_back({st.key, scaled(st.value, points), true});
            s.quantities = {"linear-critical-speed"};
            if (!linearOnly) s.quantities.push_back("nonlinear-critical-speed");
            s.jobs = 2;
            s.outDir = out + "/" + st.folder;
            std::printf("%s from %s to %s (%d points):\n", st.key, s.axes[0].values.front().c_str(),
                        s.axes[0].values.back().c_str(), points);
            const auto result = bogie::runGridSweep(s);
            for (const auto& p : result) {
                std::printf("  %s = %-10s", st.folder, p.values[0].c_str());
                for (const auto& [name, v] : p.columns) {
                    if (name.find("speed_mps") != std::string::npos) {
                        std::printf("  %s %.2f m/s", name.c_str(), v);
                    }
                }
                std::printf("%s%s\n", p.message.empty() ? "" : "  -- ", p.message.c_str());
            }
        }
        if (bogie::gnuplotAvailable()) {
            // sweep.csv columns: index, key, linear_critical_speed_mps, linear_frequency_Hz,
            // nonlinear_critical_speed_mps, ...
            const std::string png = out + "/parameter_study.png";
            std::ostringstream g;
            g << "set output '" << png << "'\n"
              << "set datafile separator ','\nset grid\nset key bottom right\n"
              << "set multiplot layout 1,2 title 'Critical speeds of the report bogie, straight "
                 "track (reference model)'\n"
              << "set ylabel 'speed [m/s]'\nset yrange [0:*]\n"
              << "set arrow 1 from 1.823, graph 0 to 1.823, graph 1 nohead dt 2\n"
              << "set label 1 'report' at 1.823, graph 0.93 offset 0.5,0\n"
              << "set xlabel 'primary lateral stiffness k1 per axle box [MN/m]'\n"
              << "plot '" << out << "/k1/sweep.csv' skip 1 using ($2/1e6):3 with linespoints "
              << "pt 7 title 'linear'"
              << (linearOnly ? ""
                             : ", '' skip 1 using ($2/1e6):5 with linespoints pt 5 title "
                               "'nonlinear (ramp -0.5 m/s per s)'")
              << "\n"
              << "set xlabel 'secondary yaw damper D6 [kN m s/rad]'\n"
              << "set arrow 1 from 500, graph 0 to 500, graph 1 nohead dt 2\n"
              << "set label 1 'report' at 500, graph 0.93 offset 0.5,0\n"
              << "plot '" << out << "/D6/sweep.csv' skip 1 using ($2/1e3):3 with linespoints "
              << "pt 7 title 'linear'"
              << (linearOnly ? ""
                             : ", '' skip 1 using ($2/1e3):5 with linespoints pt 5 title "
                               "'nonlinear (ramp -0.5 m/s per s)'")
              << "\nunset multiplot\n";
            bogie::runGnuplot(g.str(), bogie::scriptPathFor(png));
            std::printf("figure: %s\n", png.c_str());
        }
        return 0;
    } catch (const bogie::InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    } catch (const bogie::UsageError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 4;
    }
}
