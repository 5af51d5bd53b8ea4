#include "bogie/jobs/grid_sweep.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "bogie/analysis/signal.h"
#include "bogie/analysis/simulation.h"
#include "bogie/common/atomic_file.h"
#include "bogie/common/errors.h"
#include "bogie/common/format.h"
#include "bogie/common/names.h"
#include "bogie/common/range.h"
#include "bogie/io/csv_writer.h"  // csvField
#include "bogie/io/gnuplot.h"
#include "bogie/jobs/bifurcation_job.h"
#include "bogie/jobs/model_registry.h"
#include "bogie/jobs/stability_jobs.h"
#include "bogie/scenario/scenario.h"

namespace bogie {

namespace fs = std::filesystem;

namespace {

std::string pointFile(const std::string& dir, int index) {
    char b[32];
    std::snprintf(b, sizeof b, "/points/p%06d.json", index);
    return dir + b;
}

/// The values of point `index` (row-major, last axis fastest).
std::vector<std::string> valuesAt(const std::vector<GridAxis>& axes, std::size_t index) {
    std::vector<std::string> v(axes.size());
    for (std::size_t a = axes.size(); a-- > 0;) {
        const std::size_t n = axes[a].values.size();
        v[a] = axes[a].values[index % n];
        index /= n;
    }
    return v;
}

std::vector<std::string> pointOverrides(const GridSweepSettings& s,
                                        const std::vector<std::string>& values) {
    std::vector<std::string> sets = s.overrides;
    for (std::size_t a = 0; a < s.axes.size(); ++a) {
        sets.push_back(s.axes[a].key + "=" + values[a]);
    }
    return sets;
}

/// FNV-1a hash of a file's bytes: sweep.json records the scenario's, so that the folder of a
/// sweep whose scenario file was edited since is not resumed as the same sweep.
std::string fileHash(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::uint64_t h = 1469598103934665603ull;
    char c;
    while (in.get(c)) {
        h ^= static_cast<unsigned char>(c);
        h *= 1099511628211ull;
    }
    char b[20];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
    return b;
}

nlohmann::json gridJson(const GridSweepSettings& s, const std::string& model) {
    nlohmann::json axes = nlohmann::json::array();
    for (const auto& a : s.axes) {
        axes.push_back({{"key", a.key}, {"values", a.values}, {"numeric", a.numeric}});
    }
    return {{"scenario", s.scenarioPath},
            {"scenario_fnv1a", fileHash(s.scenarioPath)},
            {"overrides", s.overrides},
            {"model", model},
            {"axes", axes},
            {"quantities", s.quantities},
            {"points", gridSize(s.axes)}};
}

GridSweepSettings gridFromJson(const nlohmann::json& j) {
    GridSweepSettings s;
    s.scenarioPath = j.at("scenario");
    s.overrides = j.at("overrides").get<std::vector<std::string>>();
    s.model = j.at("model");
    for (const auto& a : j.at("axes")) {
        s.axes.push_back({a.at("key"), a.at("values").get<std::vector<std::string>>(),
                          a.at("numeric").get<bool>()});
    }
    s.quantities = j.at("quantities").get<std::vector<std::string>>();
    return s;
}

nlohmann::json readJsonFile(const std::string& path, const std::string& what) {
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, "cannot read " + what);
    try {
        return nlohmann::json::parse(in);
    } catch (const std::exception& e) {
        throw InputError(path, 0,
                         "corrupt " + what + " (" + e.what() + "); delete it to recompute it");
    }
}

nlohmann::json toJson(const GridPointResult& p) {
    nlohmann::json cols = nlohmann::json::array();
    for (const auto& [name, v] : p.columns) {
        cols.push_back({name, std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr)});
    }
    return {{"index", p.index},     {"values", p.values}, {"columns", cols},
            {"message", p.message}, {"model", p.model},   {"wall_time_s", p.wall_s}};
}

GridPointResult fromJson(const nlohmann::json& j) {
    GridPointResult p;
    p.index = j.at("index");
    p.values = j.at("values").get<std::vector<std::string>>();
    for (const auto& c : j.at("columns")) {
        p.columns.emplace_back(c.at(0).get<std::string>(),
                               c.at(1).is_null() ? std::nan("") : c.at(1).get<double>());
    }
    p.message = j.at("message");
    p.model = j.at("model");
    p.wall_s = j.at("wall_time_s");
    return p;
}

std::map<int, GridPointResult> readPoints(const std::string& dir) {
    std::map<int, GridPointResult> points;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir + "/points", ec)) {
        if (e.path().extension() != ".json") continue;
        const nlohmann::json j = readJsonFile(e.path().string(), "sweep point file");
        try {
            const GridPointResult p = fromJson(j);
            points[p.index] = p;
        } catch (const std::exception& ex) {
            throw InputError(e.path().string(), 0,
                             std::string("corrupt sweep point file (") + ex.what() +
                                 "); delete it to recompute the point");
        }
    }
    return points;
}

/// A message as one CSV line (a newline in it would split the row for line-based readers).
std::string oneLine(std::string text) {
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text;
}

/// sweep.csv: index, keys, the union of the points' columns (in order of first appearance),
/// message, wall_time_s.
void writeCsv(const std::string& dir, const std::vector<GridAxis>& axes,
              const std::map<int, GridPointResult>& points) {
    std::vector<std::string> cols;
    std::set<std::string> seen;
    for (const auto& [i, p] : points) {
        for (const auto& c : p.columns) {
            if (seen.insert(c.first).second) cols.push_back(c.first);
        }
    }
    std::ostringstream o;
    o << "index";
    for (const auto& a : axes) o << "," << csvField(a.key);
    for (const auto& c : cols) o << "," << c;
    o << ",message,wall_time_s\n";
    for (const auto& [i, p] : points) {
        o << i;
        for (std::size_t a = 0; a < axes.size(); ++a) {
            o << ","
              << (axes[a].numeric ? formatNumber("%.10g", std::stod(p.values[a]))
                                  : csvField(p.values[a]));
        }
        std::map<std::string, double> byName(p.columns.begin(), p.columns.end());
        for (const auto& c : cols) {
            const auto it = byName.find(c);
            o << ","
              << (it == byName.end() ? std::string("nan") : formatNumber("%.10g", it->second));
        }
        o << "," << csvField(oneLine(p.message)) << "," << formatNumber("%.10g", p.wall_s) << "\n";
    }
    writeFileAtomically(dir + "/sweep.csv", o.str());
}

double orNaN(bool found, double v) { return found ? v : std::nan(""); }

/// The columns of the quantities whose columns do not depend on the model.
std::vector<const char*> fixedColumns(const std::string& q) {
    if (q == "linear-critical-speed") return {"linear_critical_speed_mps", "linear_frequency_Hz"};
    if (q == "nonlinear-critical-speed")
        return {"nonlinear_critical_speed_mps", "nonlinear_measured", "bifurcation_code"};
    if (q == "fold")
        return {"fold_start_speed_mps", "hopf_speed_mps", "hopf_frequency_Hz", "fold_speed_mps",
                "fold_quasi_static"};
    if (q == "limit-cycle") return {"lc_frequency_Hz"};
    return {};
}

void appendMessage(std::string& m, const std::string& quantity, const std::string& text) {
    if (text.empty()) return;
    m += (m.empty() ? "" : "; ") + quantity + ": " + text;
}

/// The quantities of one point. Every quantity builds its own model (the analyses change the
/// model's operating program).
GridPointResult computePoint(const GridSweepSettings& s, int index,
                             const std::vector<std::string>& values) {
    const auto t0 = std::chrono::steady_clock::now();
    GridPointResult p;
    p.index = index;
    p.values = values;
    auto add = [&p](const std::string& name, double v) { p.columns.emplace_back(name, v); };
    for (const std::string& q : s.quantities) {
        try {
            // inside the try: a point's failure (no crossing in the scan, a derailment, Newton)
            // is that point's message, not the end of the sweep
            const Scenario sc = loadScenario(s.scenarioPath, pointOverrides(s, values));
            ModelSetup m = buildModel(sc, s.model);
            p.model = m.kind;
            const StateLayout& layout = m.model->layout();
            if (q == "linear-critical-speed") {
                const auto speeds = parseRange(sc.analysis.speeds, "analysis.speeds_mps");
                const LinearCriticalReport r = linearCriticalSpeed(m, sc, speeds);
                add("linear_critical_speed_mps", orNaN(r.result.found, r.result.speed_mps));
                add("linear_frequency_Hz", orNaN(r.result.found, r.result.frequency_Hz));
                if (!r.result.found) appendMessage(p.message, q, r.notFoundMessage);
            } else if (q == "nonlinear-critical-speed") {
                // the linear critical speed sets the ramp's start (10 m/s above it) unless the
                // scenario gives analysis.start_speed_mps
                const CriticalSpeedsReport r = criticalSpeeds(m, sc, "", true, true);
                add("nonlinear_critical_speed_mps", orNaN(r.nonlinearFound, r.nonlinearSpeed_mps));
                add("nonlinear_measured", orNaN(r.nonlinearFound, r.nonlinearMeasured ? 1.0 : 0.0));
                add("bifurcation_code", r.bifurcation == "subcritical"     ? 1.0
                                        : r.bifurcation == "supercritical" ? 2.0
                                                                           : 0.0);
                if (!r.nonlinearFound) appendMessage(p.message, q, r.nonlinearMessage);
            } else if (q == "fold") {
                BifurcationOptions o;
                o.stopAtFold = true;
                o.threads = 1;
                o.plots = false;
                o.modelOverride = s.model;
                // the cycle branch starts at analysis.start_speed_mps, else 10 m/s above the
                // linear critical speed, where the ramp of nonlinear-critical-speed starts too
                // (measured at R = 1500 m: from 5 m/s above it the branch is a small cycle that
                // ends at the Hopf point; from 13.5 m/s above it, the fold 33.46 m/s)
                if (sc.analysis.startSpeed_mps) {
                    o.fromSpeed_mps = *sc.analysis.startSpeed_mps;
                } else {
                    ModelSetup ml = buildModel(sc, s.model);
                    const LinearCriticalReport lin = linearCriticalSpeed(
                        ml, sc, parseRange(sc.analysis.speeds, "analysis.speeds_mps"));
                    if (!lin.result.found) {
                        throw SolverError(
                            "no linear critical speed to start the cycle branch "
                            "above (" +
                            lin.notFoundMessage + "); give analysis.start_speed_mps");
                    }
                    o.fromSpeed_mps = lin.result.speed_mps + 10.0;
                }
                add("fold_start_speed_mps", *o.fromSpeed_mps);
                char dir[32];
                std::snprintf(dir, sizeof dir, "/points/p%06d_bifurcation", index);
                const BifurcationReport r = bifurcationDiagram(m, sc, s.outDir + dir, o);
                add("hopf_speed_mps", orNaN(r.hopfFound, r.hopf_mps));
                add("hopf_frequency_Hz", orNaN(r.hopfFound, r.hopfFrequency_Hz));
                add("fold_speed_mps", orNaN(r.foldFound, r.fold_mps));
                add("fold_quasi_static",
                    r.json.value("reported_branch", std::string()) == "cycle-quasi-static" ? 1.0
                                                                                           : 0.0);
                if (!r.foldFound) appendMessage(p.message, q, r.stopReason);
            } else if (q == "equilibrium") {
                const EquilibriumPoint e = settleAndSolve(m, sc, initialState(sc, layout));
                const auto names = equilibriumColumns(layout);
                const auto row = equilibriumRow(sc, layout, e);
                for (std::size_t k = 0; k < names.size(); ++k) {
                    const std::string& n = names[k];
                    if (n == "radius_m" || n == "speed_mps" || n == "superelevation_deg" ||
                        n.rfind("ideal_yaw_", 0) == 0 || n.rfind("settling_", 0) == 0)
                        continue;
                    add("eq_" + n, row[k]);
                }
            } else if (q == "limit-cycle") {
                TrajectoryRecorder rec;
                const SimulationResult r =
                    runSimulation(*m.model, *m.integrator, 0.0, initialState(sc, layout),
                                  sc.endTime_s, sc.outputStep_s, &rec);
                if (r.derailed) throw std::runtime_error(r.derailmentMessage);
                if (r.solverFailed) throw SolverError(r.solverMessage);
                const double tEnd = rec.t.back();
                const double t1 = std::max(rec.t.front(), tEnd - sc.analysis.window_s);
                double lead = 0;
                for (std::size_t k = 0; k < layout.wheelsets.size(); ++k) {
                    const int i = layout.wheelsets[k].lateral;
                    const double a = halfRange(rec.t, rec.series(i), t1, tEnd);
                    if (k == 0) lead = a;
                    add("lc_" + layout.name(i) + "_amplitude_m", a);
                }
                const double f =
                    layout.wheelsets.empty() || !(lead > 1e-7)
                        ? std::nan("")
                        : crossingFrequency(rec.t, rec.series(layout.wheelsets.front().lateral), t1,
                                            tEnd);
                add("lc_frequency_Hz", f);
            }
        } catch (const std::exception& e) {
            appendMessage(p.message, q, e.what());
            // the quantity's fixed columns, NaN, so that sweep.csv has them whatever failed
            // (equilibrium and limit-cycle columns are named from the model's layout)
            for (const char* c : fixedColumns(q)) {
                bool present = false;
                for (const auto& col : p.columns) present = present || col.first == c;
                if (!present) add(c, std::nan(""));
            }
        }
    }
    p.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return p;
}

void makeDirs(const std::string& dir) {
    std::error_code ec;
    fs::create_directories(dir + "/points", ec);
    if (ec) throw InputError(dir, 0, "cannot create the output folder (" + ec.message() + ")");
}

}  // namespace

GridAxis parseGridAxis(const std::string& spec) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size()) {
        throw UsageError("--grid '" + spec +
                         "': expected KEY=START:STEP:END, KEY=VALUE or KEY=a|b|c, e.g. "
                         "parameters.k1_N_per_m=1.5e6:0.5e6:3.5e6");
    }
    GridAxis a;
    a.key = spec.substr(0, eq);
    const std::string v = spec.substr(eq + 1);
    if (v.find('|') != std::string::npos) {
        a.numeric = false;
        std::stringstream ss(v);
        std::string item;
        while (std::getline(ss, item, '|')) {
            if (item.empty()) throw UsageError("--grid '" + spec + "': an empty item in the list");
            a.values.push_back(item);
        }
        return a;
    }
    char* end = nullptr;
    std::strtod(v.c_str(), &end);
    const bool number = v.find(':') != std::string::npos || (end && *end == '\0');
    if (!number) {  // one text value (a table or model file)
        a.numeric = false;
        a.values.push_back(v);
        return a;
    }
    std::vector<double> xs;
    try {
        xs = parseRange(v, "--grid " + a.key);
    } catch (const InputError& e) {
        throw UsageError(e.what());
    }
    for (double x : xs) {
        char b[40];
        std::snprintf(b, sizeof b, "%.17g", x);
        a.values.push_back(b);
    }
    return a;
}

const std::vector<SweepQuantity>& sweepQuantities() {
    static const std::vector<SweepQuantity> q = {
        {"linear-critical-speed", "eigenvalue scan over analysis.speeds_mps, bisected"},
        {"nonlinear-critical-speed", "speed ramp down the hunting attractor (critical-speed)"},
        {"fold", "fold of the hunting cycle by continuation (bifurcation --stop-at-fold)"},
        {"equilibrium", "the equilibrium at the scenario's speed and its stability"},
        {"limit-cycle", "amplitude and frequency of a run of end_time_s at the scenario's speed"},
    };
    return q;
}

std::vector<std::string> parseQuantities(const std::string& list) {
    std::vector<std::string> known;
    for (const auto& q : sweepQuantities()) known.push_back(q.name);
    std::vector<std::string> out;
    std::stringstream ss(list);
    std::string item;
    while (std::getline(ss, item, ',')) {
        if (item.empty()) continue;
        if (item == "safety") {
            throw UsageError(
                "--compute safety: this version computes no safety quantities (Y/Q, sum Y, wheel "
                "unloading: open issue 16); choose from " +
                [&] {
                    std::string k;
                    for (const auto& n : known) k += (k.empty() ? "" : ", ") + n;
                    return k;
                }());
        }
        if (std::find(known.begin(), known.end(), item) == known.end()) {
            std::string k;
            for (const auto& n : known) k += (k.empty() ? "" : ", ") + n;
            throw UsageError("--compute: unknown quantity '" + item + "' (" +
                             didYouMean(item, known) + " known: " + k + ")");
        }
        if (std::find(out.begin(), out.end(), item) == out.end()) out.push_back(item);
    }
    if (out.empty()) throw UsageError("--compute: give at least one quantity");
    return out;
}

std::size_t gridSize(const std::vector<GridAxis>& axes) {
    std::size_t n = axes.empty() ? 0 : 1;
    for (const auto& a : axes) n *= a.values.size();
    return n;
}

bool isGridSweepFolder(const std::string& dir) { return fs::exists(dir + "/sweep.json"); }

std::vector<GridPointResult> runGridSweep(
    const GridSweepSettings& s,
    const std::function<void(const GridPointResult&, int, int, bool)>& report) {
    if (s.axes.empty()) throw UsageError("bogie sweep: give at least one --grid KEY=RANGE");
    {
        std::set<std::string> keys;
        for (const auto& a : s.axes) {
            if (!keys.insert(a.key).second) {
                throw UsageError("--grid " + a.key + ": the key is given twice");
            }
            if (a.values.empty()) throw UsageError("--grid " + a.key + ": no values");
        }
    }
    if (s.quantities.empty()) throw UsageError("bogie sweep: give --compute QUANTITY[,...]");
    if (s.shardCount < 1 || s.shardIndex < 1 || s.shardIndex > s.shardCount) {
        throw UsageError("--shard: expected i/n with 1 <= i <= n");
    }
    const std::size_t total = gridSize(s.axes);
    // Every point's scenario and models before any is computed: a key that does not exist, a
    // value out of range, a parameter the model refuses, a missing table or model file fails now,
    // naming the point and the key (the loaders' messages), not in a row's message after hours.
    // Models are built once per distinct table, model file and parameter set.
    std::string model;
    std::set<std::string> built;
    for (std::size_t i = 0; i < total; ++i) {
        const std::vector<std::string> values = valuesAt(s.axes, i);
        try {
            const Scenario sc = loadScenario(s.scenarioPath, pointOverrides(s, values));
            const BogieParameters p = effectiveParameters(sc);
            if (i == 0) model = s.model.empty() ? sc.model : s.model;
            std::ostringstream key;
            key.precision(17);
            key << sc.table << '|' << sc.tableInterpolation << '|' << sc.modelFile << '|'
                << sc.model << '|' << p.source;
            for (const auto& [k, v] : p.values) key << '|' << k << '=' << v;
            if (built.insert(key.str()).second) buildModel(sc, s.model);
        } catch (const InputError& e) {
            std::string at;
            for (std::size_t a = 0; a < s.axes.size(); ++a) {
                at += (a ? ", " : "") + s.axes[a].key + "=" + values[a];
            }
            throw InputError("--grid point #" + std::to_string(i) + " (" + at + "): " + e.what());
        }
    }
    makeDirs(s.outDir);
    const nlohmann::json grid = gridJson(s, model);
    const std::string gridPath = s.outDir + "/sweep.json";
    if (fs::exists(gridPath)) {
        const nlohmann::json old = readJsonFile(gridPath, "sweep description");
        nlohmann::json same = grid;  // a folder written before sweep.json had the hash
        if (!old.contains("scenario_fnv1a")) same.erase("scenario_fnv1a");
        if (old != same) {
            throw InputError(gridPath, 0,
                             "this folder holds another sweep (" + old.dump() +
                                 "); choose another --out folder, or delete this one to start "
                                 "afresh");
        }
    } else {
        writeFileAtomically(gridPath, grid.dump(2) + "\n");
    }
    std::map<int, GridPointResult> done = readPoints(s.outDir);
    std::vector<int> mine, todo;
    for (std::size_t i = 0; i < total; ++i) {
        if (static_cast<int>(i % static_cast<std::size_t>(s.shardCount)) != s.shardIndex - 1)
            continue;
        mine.push_back(static_cast<int>(i));
        const auto it = done.find(static_cast<int>(i));
        if (it == done.end() || (s.retryFailed && !it->second.message.empty())) {
            todo.push_back(static_cast<int>(i));
        }
    }
    std::mutex mutex;
    int finished = static_cast<int>(mine.size() - todo.size());
    const int count = static_cast<int>(mine.size());
    if (report) {
        for (int i : mine) {
            if (done.count(i) && std::find(todo.begin(), todo.end(), i) == todo.end()) {
                report(done[i], finished, count, true);
            }
        }
    }
    writeCsv(s.outDir, s.axes, done);
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;  // the first error outside a point's computation (disk full...)
    auto worker = [&]() {
        try {
            for (;;) {
                const std::size_t k = next++;
                if (k >= todo.size()) return;
                const int i = todo[k];
                const GridPointResult p = computePoint(s, i, valuesAt(s.axes, i));
                writeFileAtomically(pointFile(s.outDir, i), toJson(p).dump(2) + "\n");
                std::lock_guard<std::mutex> lock(mutex);
                done[i] = p;
                writeCsv(s.outDir, s.axes, done);
                ++finished;
                if (report) report(p, finished, count, false);
            }
        } catch (...) {
            std::lock_guard<std::mutex> lock(mutex);
            if (!failure) failure = std::current_exception();
            next = todo.size();  // the other workers stop after their point
        }
    };
    const int jobs = std::max(1, std::min<int>(s.jobs, static_cast<int>(todo.size())));
    std::vector<std::thread> threads;
    for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    if (failure) std::rethrow_exception(failure);
    std::vector<GridPointResult> out;
    for (int i : mine) out.push_back(done[i]);
    return out;
}

std::vector<GridPointResult> mergeGridSweep(const std::vector<std::string>& dirs,
                                            const std::string& outDir) {
    if (dirs.empty()) throw UsageError("bogie sweep merge: give the folders to join");
    nlohmann::json grid;
    std::string first;
    std::map<int, GridPointResult> all;
    for (const auto& d : dirs) {
        const nlohmann::json g = readJsonFile(d + "/sweep.json", "sweep description");
        if (first.empty()) {
            grid = g;
            first = d;
        } else if (g != grid) {
            throw InputError(d + "/sweep.json", 0,
                             "this folder holds another sweep than " + first +
                                 " (grid, quantities, scenario or model differ); merge only the "
                                 "shards of one sweep");
        }
        for (auto& [i, p] : readPoints(d)) all[i] = p;
    }
    const GridSweepSettings s = gridFromJson(grid);
    const std::size_t total = gridSize(s.axes);
    std::string missing;
    int nMissing = 0;
    for (std::size_t i = 0; i < total; ++i) {
        if (all.count(static_cast<int>(i))) continue;
        if (++nMissing <= 10) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
    }
    if (nMissing > 0) {
        throw InputError("bogie sweep merge: " + std::to_string(nMissing) + " of the grid's " +
                         std::to_string(total) + " points are in none of the folders (#" + missing +
                         (nMissing > 10 ? ", ..." : "") +
                         "): give every shard's folder, after every shard has finished");
    }
    if (fs::exists(outDir + "/sweep.json") &&
        readJsonFile(outDir + "/sweep.json", "sweep description") != grid) {
        throw InputError(outDir + "/sweep.json", 0,
                         "the merge's --out folder holds another sweep; choose another folder");
    }
    makeDirs(outDir);
    writeFileAtomically(outDir + "/sweep.json", grid.dump(2) + "\n");
    for (const auto& [i, p] : all) {
        writeFileAtomically(pointFile(outDir, i), toJson(p).dump(2) + "\n");
    }
    writeCsv(outDir, s.axes, all);
    std::vector<GridPointResult> out;
    for (const auto& kv : all) out.push_back(kv.second);
    return out;
}

namespace {

/// Axis label of a key: "parameters.k1_N_per_m" -> "k1 [N/m]".
std::string keyLabel(const std::string& key) {
    std::string k = key.rfind("parameters.", 0) == 0 ? key.substr(11) : key;
    static const std::vector<std::pair<std::string, std::string>> units = {
        {"_N_m_s_per_rad", "N m s/rad"},
        {"_N_m_per_rad", "N m/rad"},
        {"_N_s_per_m", "N s/m"},
        {"_N_per_m", "N/m"},
        {"_kg_m2", "kg m^2"},
        {"_mps", "m/s"},
        {"_deg", "deg"},
        {"_kg", "kg"},
        {"_Pa", "Pa"},
        {"_m", "m"},
        {"_s", "s"}};
    for (const auto& [suffix, unit] : units) {
        if (k.size() > suffix.size() &&
            k.compare(k.size() - suffix.size(), suffix.size(), suffix) == 0) {
            return k.substr(0, k.size() - suffix.size()) + " [" + unit + "]";
        }
    }
    return k;
}

}  // namespace

std::vector<std::string> plotGridSweep(const std::string& dir) {
    const GridSweepSettings s =
        gridFromJson(readJsonFile(dir + "/sweep.json", "sweep description"));
    std::vector<std::string> written;
    std::vector<int> numeric;  // axes with more than one numeric value
    for (std::size_t a = 0; a < s.axes.size(); ++a) {
        if (s.axes[a].numeric && s.axes[a].values.size() > 1)
            numeric.push_back(static_cast<int>(a));
    }
    // the columns of sweep.csv, to find the speed quantities and their column numbers
    std::ifstream in(dir + "/sweep.csv");
    std::string header;
    std::getline(in, header);
    std::vector<std::string> cols;
    {
        std::stringstream ss(header);
        std::string c;
        while (std::getline(ss, c, ',')) cols.push_back(c);
    }
    auto column = [&cols](const std::string& name) {
        for (std::size_t i = 0; i < cols.size(); ++i)
            if (cols[i] == name) return static_cast<int>(i) + 1;
        return 0;
    };
    const std::vector<std::pair<std::string, std::string>> speeds = {
        {"linear_critical_speed_mps", "linear critical speed"},
        {"nonlinear_critical_speed_mps", "nonlinear critical speed (ramp)"},
        {"fold_speed_mps", "fold of the hunting cycle"},
        {"hopf_speed_mps", "Hopf point"}};
    const std::string csv = dir + "/sweep.csv";
    if (numeric.size() == 1) {
        const int a = numeric[0];
        const int x = 2 + a;  // index, then the keys
        std::vector<PlotSeries> series;
        for (const auto& [name, title] : speeds) {
            if (const int c = column(name)) {
                series.push_back(
                    {csv, std::to_string(x) + ":" + std::to_string(c), title, "linespoints"});
            }
        }
        if (!series.empty() && s.axes.size() == 1) {
            const std::string png = dir + "/sweep.png";
            linePlot(png, "Critical speeds against " + s.axes[a].key, keyLabel(s.axes[a].key),
                     "speed [m/s]", series);
            written.push_back(png);
        }
        // the limit cycle's amplitudes and the equilibrium's displacements (columns NAME_m) [mm]
        const struct {
            const char* prefix;
            const char* suffix;
            const char* file;
            const char* title;
        } groups[] = {{"lc_", "_amplitude_m", "sweep_limit_cycle.png",
                       "Limit-cycle amplitude (half peak-to-peak) against "},
                      {"eq_", "_m", "sweep_equilibrium.png", "Equilibrium displacements against "}};
        for (const auto& g : groups) {
            if (s.axes.size() != 1) break;
            std::vector<PlotSeries> mm;
            for (std::size_t c = 0; c < cols.size(); ++c) {
                const std::string& n = cols[c];
                const std::string suffix = g.suffix;
                if (n.rfind(g.prefix, 0) == 0 && n.size() > suffix.size() &&
                    n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0) {
                    mm.push_back({csv, std::to_string(x) + ":($" + std::to_string(c + 1) + "*1000)",
                                  n.substr(0, n.size() - 2) + " [mm]", "linespoints"});
                }
            }
            if (mm.empty()) continue;
            const std::string png = dir + "/" + g.file;
            linePlot(png, g.title + s.axes[a].key, keyLabel(s.axes[a].key), "displacement [mm]",
                     mm);
            written.push_back(png);
        }
    }
    if (numeric.size() == 2 && s.axes.size() == 2) {
        std::string quantity, title;
        for (const auto& [name, t] : speeds) {
            if (column(name)) {
                quantity = name;
                title = t;
                break;
            }
        }
        if (!quantity.empty()) {
            // the grid as gnuplot's grid format (x varies within a block, one block per y):
            // drawn as an image and contoured as it is, no resampling
            const GridAxis& ax = s.axes[numeric[1]];
            const GridAxis& ay = s.axes[numeric[0]];
            std::map<std::pair<std::string, std::string>, double> z;
            for (const auto& [i, p] : readPoints(dir)) {
                for (const auto& [name, v] : p.columns) {
                    if (name == quantity) z[{p.values[numeric[1]], p.values[numeric[0]]}] = v;
                }
            }
            std::ostringstream d;
            d << "# " << ax.key << " " << ay.key << " " << quantity << " (NaN: not found)\n";
            for (const auto& y : ay.values) {
                for (const auto& x : ax.values) {
                    const auto it = z.find({x, y});
                    d << x << " " << y << " "
                      << (it == z.end() || !std::isfinite(it->second)
                              ? std::string("NaN")
                              : formatNumber("%.10g", it->second))
                      << "\n";
                }
                d << "\n";
            }
            const std::string data = dir + "/stability_map.dat";
            writeFileAtomically(data, d.str());
            const std::string png = dir + "/stability_map.png";
            const std::string contours = dir + "/stability_map_contours.tmp";
            std::ostringstream g;
            g << "set output '" << png << "'\n"
              << "set title 'Stability map: " << title << " [m/s] (white: not found)'\n"
              << "set xlabel '" << keyLabel(ax.key) << "'\n"
              << "set ylabel '" << keyLabel(ay.key) << "'\n"
              << "set cblabel '" << title << " [m/s]'\n"
              << "set contour base\nset cntrparam levels auto 8\nunset surface\n"
              << "set table '" << contours << "'\n"
              << "splot '" << data << "' using 1:2:3 with lines\n"
              << "unset table\nunset contour\n"
              << "set palette rgbformulae 33,13,10\n"
              << "set xrange [*:*] noextend\nset yrange [*:*] noextend\n"
              << "plot '" << data << "' using 1:2:3 with image notitle, '" << contours
              << "' using 1:2 with lines lc rgb 'black' title 'contours of the critical speed', '"
              << contours << "' using 1:2:(sprintf('%.1f', $3)) every 25 with labels font ',9' "
              << "notitle\n";
            runGnuplot(g.str(), scriptPathFor(png));
            std::error_code ec;
            fs::remove(contours, ec);
            written.push_back(png);
        }
    }
    return written;
}

}  // namespace bogie
