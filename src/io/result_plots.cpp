#include "bogie/io/result_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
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

struct PlotWheelset {
    std::string name, lateral, yaw;
};

// The wheelsets of a result folder: from run.json (written from the model's layout), else the
// report's front (q1, q2) and rear (q3, q4) when states.csv has those columns.
std::vector<PlotWheelset> wheelsetsOf(const std::string& dir, const Table& t) {
    std::vector<PlotWheelset> w;
    std::ifstream in(fileExists(dir + "/layout.json") ? dir + "/layout.json" : dir + "/run.json");
    if (in) {
        try {
            const nlohmann::json j = nlohmann::json::parse(in);
            if (j.contains("wheelsets"))
                for (const auto& x : j["wheelsets"])
                    w.push_back({x.at("name").get<std::string>(),
                                 x.at("lateral").get<std::string>(),
                                 x.at("yaw").get<std::string>()});
        } catch (const std::exception&) {
            w.clear();
        }
    }
    if (w.empty() && (t.header.empty() || (t.col("q1") >= 0 && t.col("q4") >= 0)))
        w = {{"front", "q1", "q2"}, {"rear", "q3", "q4"}};  // the report's (older folders)
    if (!t.header.empty())
        for (const auto& x : w)
            if (t.col(x.lateral) < 0 || t.col(x.yaw) < 0) return {};
    return w;
}

// The wheelsets' lateral displacements of a deceleration.csv or step_states.csv (columns t_s,
// speed_mps, then LATERAL_m of each wheelset, then their yaws) against column xcol, in mm.
std::vector<PlotSeries> wheelsetLateralSeries(const std::string& dir, const std::string& f,
                                              int xcol) {
    const Table t = readCsv(f);
    std::vector<PlotSeries> v;
    for (const auto& w : wheelsetsOf(dir, Table{})) {
        const int c = t.col(w.lateral + "_m");
        if (c >= 0)
            v.push_back({f, std::to_string(xcol) + ":" + ucol(t, w.lateral + "_m", 1e3),
                         w.name + " wheelset " + w.lateral});
    }
    if (v.empty())
        throw InputError(f, 1,
                         "no wheelset lateral column named in layout.json or run.json: cannot tell "
                         "which columns to plot");
    return v;
}

}  // namespace

SpectrumSummary writeSpectrum(const std::string& dir) {
    const Table t = readCsv(dir + "/states.csv");
    if (t.rows.size() < 16) throw InputError(dir + "/states.csv", 0, "too few rows for a spectrum");
    const std::size_t half = t.rows.size() / 2;
    const auto wheelsets = wheelsetsOf(dir, t);
    if (wheelsets.empty())
        throw InputError(dir + "/states.csv", 0, "no wheelset coordinates for a spectrum");
    const int c1 = t.col(wheelsets.front().lateral), c2 = t.col(wheelsets.front().yaw);
    std::vector<double> x1, x2;
    for (std::size_t i = half; i < t.rows.size(); ++i) {
        x1.push_back(t.rows[i][static_cast<std::size_t>(c1)]);
        x2.push_back(t.rows[i][static_cast<std::size_t>(c2)]);
    }
    const double dt = t.rows[1][0] - t.rows[0][0];
    const Spectrum s1 = powerSpectrum(x1, dt);
    const Spectrum s2 = powerSpectrum(x2, dt);
    CsvWriter w(dir + "/spectrum.csv",
                {"frequency_Hz", "psd_" + wheelsets.front().lateral + "_m2_per_Hz",
                 "psd_" + wheelsets.front().yaw + "_rad2_per_Hz"});
    for (std::size_t k = 0; k < s1.frequency_Hz.size(); ++k) {
        w.addRow({s1.frequency_Hz[k], s1.power[k], s2.power[k]});
    }
    SpectrumSummary r;
    r.q1_Hz = s1.dominant_Hz;
    r.q2_Hz = s2.dominant_Hz;
    r.resolution_Hz = 1.0 / (static_cast<double>(x1.size()) * dt);
    return r;
}

std::string SpectrumSummary::quote(double f_Hz) const {
    // as many decimals as the window resolves (bin width 1/T), and the bin width itself
    const int decimals =
        std::max(0, static_cast<int>(std::ceil(-std::log10(resolution_Hz) - 0.05)));
    char b[96];
    std::snprintf(b, sizeof b, "%.*f Hz (+-%.2g Hz, bin width of the %.3g s window)", decimals,
                  f_Hz, 0.5 * resolution_Hz, 1.0 / resolution_Hz);
    return b;
}

namespace {

std::string num(double v) {
    std::ostringstream o;
    o.precision(10);
    o << v;
    return o.str();
}

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
    return q + "'";
}

// A dashed vertical line at x with its label beside it, in front of the data on an opaque box:
// to the line's right on the page, or with `textLeft` to its left (a line near the right edge).
std::string verticalMarker(double x, const std::string& label, const std::string& colour,
                           double labelHeight, bool textLeft = false) {
    return "set style textbox opaque noborder\nset arrow from " + num(x) + ", graph 0 to " +
           num(x) + ", graph 1 nohead lw 2 lc rgb " + quoted(colour) + " dt 2\nset label " +
           quoted(label) + " at " + num(x) + ", graph " + num(labelHeight) +
           (textLeft ? " right offset -0.5,0" : " offset 0.5,0") + " front boxed tc rgb " +
           quoted(colour) + "\n";
}

// The column an equilibrium sweep varied (radius, speed or superelevation), for the x axis.
std::pair<std::string, std::string> sweptColumn(const Table& t) {
    const struct {
        const char* col;
        const char* label;
    } cands[] = {{"radius_m", "curve radius R [m]"},
                 {"speed_mps", "speed V [m/s]"},
                 {"superelevation_deg", "superelevation [deg]"}};
    for (const auto& c : cands) {
        const int k = t.col(c.col);
        if (k < 0 || t.rows.size() < 2) continue;
        for (const auto& r : t.rows)
            if (r[static_cast<std::size_t>(k)] != t.rows.front()[static_cast<std::size_t>(k)])
                return {c.col, c.label};
    }
    return {"radius_m", "curve radius R [m]"};
}

// The critical speeds of a critical-speed result folder (critical_speed.json), as markers.
std::string criticalSpeedMarkers(const std::string& dir) {
    std::ifstream in(dir + "/critical_speed.json");
    if (!in) return "";
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const std::exception&) {
        return "";
    }
    std::string m;
    if (j.contains("linear") && j["linear"].value("found", false)) {
        const double v = j["linear"]["speed_mps"];
        m +=
            verticalMarker(v, "linear " + num(std::round(v * 100) / 100) + " m/s", "#0060c0", 0.92);
    }
    if (j.contains("nonlinear") && j["nonlinear"].value("found", false) &&
        j["nonlinear"].contains("speed_mps")) {
        const double v = j["nonlinear"]["speed_mps"];
        const bool measured = j.value("nonlinear_measured", false);
        m += verticalMarker(v,
                            "nonlinear " + num(std::round(v * 100) / 100) + " m/s" +
                                (measured ? " (measured)" : " (taken as the linear)"),
                            "#c00000", 0.84, true);  // the low-speed end: right on the page
    }
    return m;
}

}  // namespace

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
        if (t.rows.empty())
            throw InputError(f, 0,
                             "no complete row yet (the run stopped before its first output step): "
                             "nothing to plot; run the scenario again");
        const auto wheelsets = wheelsetsOf(dir, t);
        if (wheelsets.empty())
            throw InputError(f, 1,
                             "no wheelset columns named in layout.json or run.json: cannot tell "
                             "which columns to plot");
        // the report's frame and car-body coordinates, when the model has them
        auto optional = [&](std::vector<PlotSeries>& v, const char* col, const char* label) {
            if (t.col(col) >= 0) v.push_back({f, "1:" + ucol(t, col, 1e3), label});
        };
        std::vector<PlotSeries> lat, yaw, roll;
        for (const auto& w : wheelsets) {
            lat.push_back({f, "1:" + ucol(t, w.lateral, 1e3), w.name + " wheelset " + w.lateral});
            yaw.push_back({f, "1:" + ucol(t, w.yaw, 1e3), w.name + " wheelset " + w.yaw});
        }
        optional(lat, "q5", "bogie frame q5");
        optional(yaw, "q6", "bogie frame q6");
        optional(roll, "q7", "bogie frame q7");
        optional(roll, "q8", "car body q8");
        optional(roll, "q11", "front wheelset q11");
        optional(roll, "q12", "rear wheelset q12");
        linePlot(png("lateral.png"), "Lateral displacements", "time t [s]",
                 "lateral displacement [mm]", lat);
        linePlot(png("yaw.png"), "Yaw angles", "time t [s]", "yaw angle [mrad]", yaw);
        if (!roll.empty())
            linePlot(png("roll.png"), "Roll angles", "time t [s]", "roll angle [mrad]", roll);
        for (const auto& w : wheelsets) {
            const std::string name = "phase_" + w.name + ".png";
            linePlot(png(name.c_str()), "Phase plot, " + w.name + " wheelset",
                     "lateral " + w.lateral + " [mm]", "yaw " + w.yaw + " [mrad]",
                     {{f, ucol(t, w.lateral, 1e3) + ":" + ucol(t, w.yaw, 1e3), w.name}});
        }
        if (t.rows.size() >= 16) {
            const SpectrumSummary dom = writeSpectrum(dir);
            const std::string sp = dir + "/spectrum.csv";
            const std::string title =
                "Power spectrum, second half of the run (dominant: " + wheelsets.front().lateral +
                " " + dom.quote(dom.q1_Hz) + ")";
            if (notes) {
                notes->push_back("dominant frequency (FFT of the second half of the run): " +
                                 wheelsets.front().lateral + " " + dom.quote(dom.q1_Hz) + ", " +
                                 wheelsets.front().yaw + " " + dom.quote(dom.q2_Hz));
            }
            const PlotWheelset& w0 = wheelsets.front();
            linePlot(
                png("spectrum.png"), title, "frequency [Hz]",
                "PSD of lateral " + w0.lateral + " [m^2/Hz]",
                {{sp, "1:2", w0.name + " wheelset lateral " + w0.lateral + " [m^2/Hz] (left axis)"},
                 {sp, "1:3", w0.name + " wheelset yaw " + w0.yaw + " [rad^2/Hz] (right axis)",
                  "lines", "x1y2"}},
                "set logscale y\nset logscale y2\nset xrange [0:20]\n"
                "set y2label 'PSD of yaw " +
                    w0.yaw +
                    " [rad^2/Hz]'\nset y2tics\nset ytics nomirror\n"
                    "set format y '%.0e'\nset format y2 '%.0e'");
        }
    }
    if (has("least_damped.csv")) {
        const std::string f = dir + "/least_damped.csv";
        linePlot(png("least_damped.png"), "Least-damped hunting eigenvalue", "speed V [m/s]",
                 "real part [1/s]", {{f, "1:2", "Re(lambda)", "linespoints pt 7 ps 0.4"}},
                 "set xzeroaxis lt -1");
    }
    if (has("eigenvalues.csv")) {
        // Every oscillatory mode below 20 Hz coloured by speed, zoomed to |Re| < 10 1/s where the
        // hunting mode crosses, the hunting branch (least_damped.csv) drawn through them; an inset
        // shows the whole range.
        const std::string f = dir + "/eigenvalues.csv";
        const std::string fig = png("eigen_migration.png");
        const std::string ld = dir + "/least_damped.csv";
        const std::string pts = quoted(f) + " skip 1 using 2:($3>0 && $4<=20 ? $3 : 1/0):1";
        std::ostringstream g;
        g << "set output " << quoted(fig) << "\nset datafile separator ','\nset multiplot\n"
          << "set title 'Eigenvalue migration: modes below 20 Hz, coloured by speed'\n"
          << "set xlabel 'real part [1/s]'\nset ylabel 'imaginary part [rad/s]'\nset grid\n"
          << "set key bottom left\nset xrange [-10:10]\nset yrange [0:*]\n"
          << "set cblabel 'speed V [m/s]'\nset palette rgbformulae 33,13,10\nset yzeroaxis lt -1\n"
          << "plot " << pts << " with points pt 7 ps 0.5 palette title 'eigenvalues (Im > 0)'";
        if (has("least_damped.csv"))
            g << ", " << quoted(ld)
              << " skip 1 using 2:3 with lines lw 2 lc rgb 'black' title 'hunting branch'";
        g << "\nset origin 0.5,0.5\nset size 0.36,0.42\nunset title\nunset colorbox\n"
          << "set xlabel 'whole range: Re [1/s]' offset 0,0.5\nunset ylabel\n"
          << "set xrange [*:*]\nset key off\nset object 1 rect from graph 0,0 to graph 1,1 "
          << "fc rgb 'white' behind\nplot " << pts << " with points pt 7 ps 0.3 palette\n"
          << "unset multiplot\n";
        runGnuplot(g.str(), scriptPathFor(fig));
    }
    if (has("equilibrium.csv")) {
        const std::string f = dir + "/equilibrium.csv";
        const Table t = readCsv(f);
        const auto [xcol, xlabel] = sweptColumn(t);
        const std::string x = ucol(t, xcol);
        const std::string st = "$" + std::to_string(t.col("stable") + 1);
        // linearly unstable equilibria: open red circles on every curve (one key entry)
        bool first = true;
        auto unstable = [&](const std::string& col) {
            PlotSeries p{
                f, x + ":(" + st + "==0 ? $" + std::to_string(t.col(col) + 1) + "*1000 : 1/0)",
                first ? "linearly unstable" : "", "points pt 6 ps 2 lc rgb 'red'"};
            first = false;
            return p;
        };
        std::vector<PlotSeries> lat, yaw, latU, yawU;
        for (const auto& w : wheelsetsOf(dir, Table{})) {
            const std::string lc = w.lateral + "_m", yc = w.yaw + "_rad";
            if (t.col(lc) < 0 || t.col(yc) < 0) continue;
            lat.push_back({f, x + ":" + ucol(t, lc, 1e3), w.name + " wheelset", "linespoints"});
            yaw.push_back({f, x + ":" + ucol(t, yc, 1e3), w.name + " wheelset", "linespoints"});
            const std::string ideal = "ideal_yaw_" + w.name + "_rad";
            if (t.col(ideal) >= 0)
                yaw.push_back({f, x + ":" + ucol(t, ideal, 1e3), "radial " + w.name, "lines dt 2"});
            latU.push_back(unstable(lc));
        }
        first = true;
        for (const auto& w : wheelsetsOf(dir, Table{}))
            if (t.col(w.yaw + "_rad") >= 0) yawU.push_back(unstable(w.yaw + "_rad"));
        if (t.col("q5_m") >= 0)
            lat.push_back({f, x + ":" + ucol(t, "q5_m", 1e3), "bogie frame", "linespoints"});
        if (t.col("q6_rad") >= 0)
            yaw.push_back({f, x + ":" + ucol(t, "q6_rad", 1e3), "bogie frame", "linespoints"});
        lat.insert(lat.end(), latU.begin(), latU.end());
        yaw.insert(yaw.end(), yawU.begin(), yawU.end());
        if (!lat.empty()) {
            linePlot(png("equilibrium_lateral.png"), "Curving equilibrium: lateral displacement",
                     xlabel, "lateral displacement [mm]", lat);
            linePlot(png("equilibrium_yaw.png"), "Curving equilibrium: yaw angle", xlabel,
                     "yaw angle [mrad]", yaw);
        }
    }
    if (has("deceleration.csv")) {
        const std::string f = dir + "/deceleration.csv";
        linePlot(png("deceleration.png"), "Adiabatic speed reduction", "speed V [m/s]",
                 "lateral displacement [mm]", wheelsetLateralSeries(dir, f, 2),
                 "set xrange [*:*] reverse\n" + criticalSpeedMarkers(dir));
    }
    if (has("step_states.csv")) {
        const std::string f = dir + "/step_states.csv";
        linePlot(
            png("step_protocol.png"), "Step protocol: held speeds", "time t [s]",
            "lateral displacement [mm]",
            [&] {
                auto v = wheelsetLateralSeries(dir, f, 1);
                v.push_back({f, "1:2", "held speed [m/s] (right axis)", "steps lw 2 lc rgb 'black'",
                             "x1y2"});
                return v;
            }(),
            "set y2label 'held speed V [m/s]'\nset y2tics\nset ytics nomirror");
    }
    if (has("critical_speeds.csv") && [&] {
            const Table t = readCsv(dir + "/critical_speeds.csv");
            for (const auto& r : t.rows) {
                if (std::isfinite(r[2]) || std::isfinite(r[4])) return true;
            }
            return false;
        }()) {
        const std::string f = dir + "/critical_speeds.csv";
        const Table t = readCsv(f);
        const std::string measured = t.col("nonlinear_measured") >= 0
                                         ? "$" + std::to_string(t.col("nonlinear_measured") + 1)
                                         : "1";
        // a sweep by continuation: the nonlinear speed is the fold, the ramp's result beside it
        bool continuation = false;
        const int contCol = t.col("continuation"), rampCol = t.col("ramp_collapse_speed_mps");
        for (const auto& r : t.rows)
            if (contCol >= 0 && r[static_cast<std::size_t>(contCol)] == 1) continuation = true;
        std::vector<PlotSeries> series{
            {f, "1:3", "linear (eigenvalues)", "linespoints pt 7"},
            {f, "1:(" + measured + "==1 ? $5 : 1/0)",
             continuation ? "nonlinear, measured: fold of the hunting cycle (continuation)"
                          : "nonlinear, measured (speed reduction)",
             "points pt 5 ps 1.3"},
            {f, "1:(" + measured + "==0 ? $5 : 1/0)",
             "nonlinear taken as the linear (supercritical, or a fold above it)",
             "points pt 4 ps 1.6"}};
        const int foldCol = t.col("fold_speed_mps"), confirmedCol = t.col("fold_confirmed");
        if (continuation && foldCol >= 0 && confirmedCol >= 0)
            series.push_back({f,
                              "1:($" + std::to_string(confirmedCol + 1) + "==0 ? $" +
                                  std::to_string(foldCol + 1) + " : 1/0)",
                              "fold not confirmed by the full model (no result)",
                              "points pt 6 ps 1.3"});
        if (continuation && rampCol >= 0) {
            // the ramp's rate, stated with its result (one rate per sweep)
            std::string rate = "its rate in ramp_rate_mps2";
            const int rateCol = t.col("ramp_rate_mps2");
            for (const auto& r : t.rows) {
                if (rateCol >= 0 && std::isfinite(r[static_cast<std::size_t>(rateCol)])) {
                    char b[64];
                    std::snprintf(b, sizeof b, "%.3g m/s per s",
                                  r[static_cast<std::size_t>(rateCol)]);
                    rate = b;
                    break;
                }
            }
            series.push_back({f, "1:" + std::to_string(rampCol + 1),
                              "collapse on the speed ramp (" + rate + ")", "points pt 2 ps 1.2"});
        }
        linePlot(png("critical_speeds.png"), "Critical speeds against curve radius",
                 "curve radius R [m]", "critical speed [m/s]", series);
    }
    if (out.empty()) {
        throw InputError(dir, 0,
                         "no result files to plot (expected states.csv, eigenvalues.csv, "
                         "equilibrium.csv, deceleration.csv or critical_speeds.csv)");
    }
    return out;
}

}  // namespace bogie
