#include "bogie/io/result_plots.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bogie/analysis/spectrum.h"
#include "bogie/common/errors.h"
#include "bogie/common/paths.h"
#include "bogie/io/csv_writer.h"
#include "bogie/io/gnuplot.h"

namespace bogie {

namespace {

struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
    int col(const std::string& name) const {
        for (std::size_t i = 0; i < header.size(); ++i) {
            if (header[i] == name) return static_cast<int>(i);
        }
        return -1;
    }
};

Table readCsv(const std::string& path) {
    Table t;
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, "cannot open");
    std::string line;
    if (std::getline(in, line)) {
        std::stringstream ss(line);
        std::string c;
        while (std::getline(ss, c, ',')) t.header.push_back(c);
    }
    while (std::getline(in, line)) {
        // A last line without its newline is a row cut by a crash (csv_writer.h): dropped.
        if (in.eof()) break;
        if (line.empty()) continue;
        std::vector<double> r;
        std::stringstream ss(line);
        std::string c;
        while (std::getline(ss, c, ',')) r.push_back(std::strtod(c.c_str(), nullptr));
        if (r.size() == t.header.size()) t.rows.push_back(std::move(r));
    }
    return t;
}

std::string ucol(const Table& t, const std::string& name, double scale = 1.0) {
    const int c = t.col(name);
    if (c < 0) throw InputError("column '" + name + "' missing");
    std::ostringstream s;
    if (scale == 1.0) {
        s << c + 1;
    } else {
        s << "($" << c + 1 << "*" << scale << ")";
    }
    return s.str();
}

}  // namespace

std::pair<double, double> writeSpectrum(const std::string& dir) {
    const Table t = readCsv(dir + "/states.csv");
    if (t.rows.size() < 16) throw InputError(dir + "/states.csv", 0, "too few rows for a spectrum");
    const std::size_t half = t.rows.size() / 2;
    const int c1 = t.col("q1"), c2 = t.col("q2");
    std::vector<double> x1, x2;
    for (std::size_t i = half; i < t.rows.size(); ++i) {
        x1.push_back(t.rows[i][static_cast<std::size_t>(c1)]);
        x2.push_back(t.rows[i][static_cast<std::size_t>(c2)]);
    }
    const double dt = t.rows[1][0] - t.rows[0][0];
    const Spectrum s1 = powerSpectrum(x1, dt);
    const Spectrum s2 = powerSpectrum(x2, dt);
    CsvWriter w(dir + "/spectrum.csv", {"frequency_Hz", "psd_q1_m2_per_Hz", "psd_q2_rad2_per_Hz"});
    for (std::size_t k = 0; k < s1.frequency_Hz.size(); ++k) {
        w.addRow({s1.frequency_Hz[k], s1.power[k], s2.power[k]});
    }
    return {s1.dominant_Hz, s2.dominant_Hz};
}

std::vector<std::string> plotResultFolder(const std::string& dir, std::vector<std::string>* notes) {
    std::vector<std::string> out;
    auto has = [&](const char* f) { return fileExists(dir + "/" + f); };
    auto png = [&](const char* f) {
        out.push_back(dir + "/" + f);
        return out.back();
    };
    if (has("states.csv")) {
        const std::string f = dir + "/states.csv";
        const Table t = readCsv(f);
        linePlot(png("lateral.png"), "Lateral displacements", "time t [s]", "lateral displacement [mm]",
                 {{f, "1:" + ucol(t, "q1", 1e3), "front wheelset q1"},
                  {f, "1:" + ucol(t, "q3", 1e3), "rear wheelset q3"},
                  {f, "1:" + ucol(t, "q5", 1e3), "bogie frame q5"}});
        linePlot(png("yaw.png"), "Yaw angles", "time t [s]", "yaw angle [mrad]",
                 {{f, "1:" + ucol(t, "q2", 1e3), "front wheelset q2"},
                  {f, "1:" + ucol(t, "q4", 1e3), "rear wheelset q4"},
                  {f, "1:" + ucol(t, "q6", 1e3), "bogie frame q6"}});
        linePlot(png("roll.png"), "Roll angles", "time t [s]", "roll angle [mrad]",
                 {{f, "1:" + ucol(t, "q7", 1e3), "bogie frame q7"},
                  {f, "1:" + ucol(t, "q8", 1e3), "car body q8"},
                  {f, "1:" + ucol(t, "q11", 1e3), "front wheelset q11"},
                  {f, "1:" + ucol(t, "q12", 1e3), "rear wheelset q12"}});
        linePlot(png("phase_front.png"), "Phase plot, front wheelset", "lateral q1 [mm]",
                 "yaw q2 [mrad]", {{f, ucol(t, "q1", 1e3) + ":" + ucol(t, "q2", 1e3), "front"}});
        linePlot(png("phase_rear.png"), "Phase plot, rear wheelset", "lateral q3 [mm]",
                 "yaw q4 [mrad]", {{f, ucol(t, "q3", 1e3) + ":" + ucol(t, "q4", 1e3), "rear"}});
        if (t.rows.size() >= 16) {
            const auto dom = writeSpectrum(dir);
            const std::string sp = dir + "/spectrum.csv";
            std::ostringstream title;
            title << "Power spectrum, second half of the run (dominant: q1 " << dom.first
                  << " Hz, q2 " << dom.second << " Hz)";
            if (notes) {
                char b[160];
                std::snprintf(b, sizeof b,
                              "dominant frequency (FFT of the second half of the run): q1 %.3f "
                              "Hz, q2 %.3f Hz",
                              dom.first, dom.second);
                notes->push_back(b);
            }
            linePlot(png("spectrum.png"), title.str(), "frequency [Hz]", "PSD (normalised)",
                     {{sp, "1:2", "lateral q1 [m^2/Hz]"}, {sp, "1:3", "yaw q2 [rad^2/Hz]"}},
                     "set logscale y\nset xrange [0:20]");
        }
    }
    if (has("least_damped.csv")) {
        const std::string f = dir + "/least_damped.csv";
        linePlot(png("least_damped.png"), "Least-damped hunting eigenvalue", "speed V [m/s]",
                 "real part [1/s]", {{f, "1:2", "Re(lambda)", "linespoints pt 7 ps 0.4"}},
                 "set xzeroaxis lt -1");
    }
    if (has("eigenvalues.csv")) {
        const std::string f = dir + "/eigenvalues.csv";
        linePlot(png("eigen_migration.png"), "Eigenvalue migration (hunting band)",
                 "real part [1/s]", "imaginary part [rad/s]",
                 {{f, "2:($8>0?$3:1/0)", "hunting-band eigenvalues", "points pt 7 ps 0.3"}},
                 "set yzeroaxis lt -1\nset yrange [0:*]");
    }
    if (has("equilibrium.csv")) {
        const std::string f = dir + "/equilibrium.csv";
        const Table t = readCsv(f);
        const std::string x = ucol(t, "radius_m");
        linePlot(png("equilibrium_lateral.png"), "Curving equilibrium: lateral displacement",
                 "curve radius R [m]", "lateral displacement [mm]",
                 {{f, x + ":" + ucol(t, "q1_m", 1e3), "front wheelset", "linespoints"},
                  {f, x + ":" + ucol(t, "q3_m", 1e3), "rear wheelset", "linespoints"},
                  {f, x + ":" + ucol(t, "q5_m", 1e3), "bogie frame", "linespoints"}});
        linePlot(png("equilibrium_yaw.png"), "Curving equilibrium: yaw angle", "curve radius R [m]",
                 "yaw angle [mrad]",
                 {{f, x + ":" + ucol(t, "q2_rad", 1e3), "front wheelset", "linespoints"},
                  {f, x + ":" + ucol(t, "q4_rad", 1e3), "rear wheelset", "linespoints"},
                  {f, x + ":" + ucol(t, "q6_rad", 1e3), "bogie frame", "linespoints"},
                  {f, x + ":" + ucol(t, "ideal_yaw_front_rad", 1e3), "ideal front -b/R", "lines dt 2"},
                  {f, x + ":" + ucol(t, "ideal_yaw_rear_rad", 1e3), "ideal rear +b/R", "lines dt 2"}});
    }
    if (has("deceleration.csv")) {
        const std::string f = dir + "/deceleration.csv";
        linePlot(png("deceleration.png"), "Adiabatic speed reduction", "speed V [m/s]",
                 "lateral displacement [mm]",
                 {{f, "2:($3*1000)", "front wheelset q1"}, {f, "2:($4*1000)", "rear wheelset q3"}},
                 "set xrange [*:*] reverse");
    }
    if (has("step_states.csv")) {
        const std::string f = dir + "/step_states.csv";
        linePlot(png("step_protocol.png"), "Step protocol: held speeds", "time t [s]",
                 "lateral displacement [mm]",
                 {{f, "1:($3*1000)", "front wheelset q1"},
                  {f, "1:($4*1000)", "rear wheelset q3"},
                  {f, "1:($5*1000)", "bogie frame q5"}});
    }
    if (has("critical_speeds.csv") && [&] {
            const Table t = readCsv(dir + "/critical_speeds.csv");
            for (const auto& r : t.rows) {
                if (std::isfinite(r[2]) || std::isfinite(r[4])) return true;
            }
            return false;
        }()) {
        const std::string f = dir + "/critical_speeds.csv";
        linePlot(png("critical_speeds.png"), "Critical speeds against curve radius",
                 "curve radius R [m]", "critical speed [m/s]",
                 {{f, "1:3", "linear (eigenvalues)", "linespoints pt 7"},
                  {f, "1:5", "nonlinear (speed reduction)", "linespoints pt 5"}});
    }
    if (out.empty()) {
        throw InputError(dir, 0,
                         "no result files to plot (expected states.csv, eigenvalues.csv, "
                         "equilibrium.csv, deceleration.csv or critical_speeds.csv)");
    }
    return out;
}

}  // namespace bogie
