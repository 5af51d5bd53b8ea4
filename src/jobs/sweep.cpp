#include "bogie/jobs/sweep.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "bogie/analysis/nonlinear_critical.h"
#include "bogie/analysis/simulation.h"
#include "bogie/common/atomic_file.h"
#include "bogie/common/errors.h"
#include "bogie/common/format.h"
#include "bogie/common/paths.h"
#include "bogie/jobs/bifurcation_job.h"
#include "bogie/jobs/stability_jobs.h"

namespace bogie {

namespace fs = std::filesystem;

namespace {

std::string pointFile(const std::string& dir, double R) {
    std::ostringstream s;
    s.precision(10);
    s << dir << "/points/R" << R << ".json";
    return s.str();
}

nlohmann::json toJson(const SweepPoint& p) {
    return {{"radius_m", p.radius_m},
            {"superelevation_deg", p.superelevation_deg},
            {"linear_critical_speed_mps", p.linear_mps},
            {"linear_frequency_Hz", p.linearFrequency_Hz},
            {"nonlinear_critical_speed_mps", p.nonlinear_mps},
            {"nonlinear_measured", p.nonlinearMeasured},
            {"below_threshold_speed_mps", p.belowThreshold_mps},
            {"start_speed_mps", p.startSpeed_mps},
            {"bifurcation", p.bifurcation},
            {"message", p.message},
            {"wall_time_s", p.wall_s},
            {"model", p.model},
            {"method", p.method},
            {"ramp_collapse_speed_mps", p.ramp_mps},
            {"ramp_rate_mps2", p.rampRate_mps2},
            {"fold_speed_mps", p.fold_mps},
            {"fold_amplitude_m", p.foldAmplitude_m},
            {"fold_confirmed", p.foldConfirmed},
            {"fold_check_amplitude_m", p.confirmAmplitude_m}};
}

SweepPoint fromJson(const nlohmann::json& j) {
    SweepPoint p;
    p.radius_m = j.at("radius_m");
    p.superelevation_deg = j.at("superelevation_deg");
    p.linear_mps = j.at("linear_critical_speed_mps");
    p.linearFrequency_Hz = j.at("linear_frequency_Hz");
    p.nonlinear_mps = j.at("nonlinear_critical_speed_mps");
    p.nonlinearMeasured = j.value("nonlinear_measured", false);
    p.belowThreshold_mps = j.at("below_threshold_speed_mps");
    p.startSpeed_mps = j.at("start_speed_mps");
    p.bifurcation = j.at("bifurcation");
    p.message = j.at("message");
    p.wall_s = j.at("wall_time_s");
    p.model = j.value("model", std::string());
    p.method = j.value("method", std::string("ramp"));
    // points of sweeps before the method: the nonlinear speed is the ramp's
    p.ramp_mps = j.value("ramp_collapse_speed_mps", p.nonlinearMeasured ? p.nonlinear_mps : 0.0);
    p.rampRate_mps2 = j.value("ramp_rate_mps2", 0.0);
    p.fold_mps = j.value("fold_speed_mps", 0.0);
    p.foldAmplitude_m = j.value("fold_amplitude_m", 0.0);
    p.foldConfirmed = j.value("fold_confirmed", -1);
    p.confirmAmplitude_m = j.value("fold_check_amplitude_m", 0.0);
    return p;
}

std::map<double, SweepPoint> readPoints(const std::string& dir) {
    std::map<double, SweepPoint> points;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir + "/points", ec)) {
        if (e.path().extension() != ".json") continue;
        std::ifstream in(e.path());
        try {
            const SweepPoint p = fromJson(nlohmann::json::parse(in));
            points[p.radius_m] = p;
        } catch (const std::exception& ex) {
            throw InputError(e.path().string(), 0,
                             std::string("corrupt sweep point file (") + ex.what() +
                                 "); delete it to recompute the point");
        }
    }
    return points;
}

void writeCsv(const std::string& dir, const std::map<double, SweepPoint>& points) {
    std::ostringstream o;
    const auto cols = sweepColumns();
    for (std::size_t i = 0; i < cols.size(); ++i) o << (i ? "," : "") << cols[i];
    o << "\n";
    o.precision(10);
    for (const auto& [R, p] : points) {
        const double code = p.bifurcation == "subcritical"     ? 1
                            : p.bifurcation == "supercritical" ? 2
                                                               : 0;
        auto num = [](double v) { return std::isfinite(v) && v > 0 ? v : std::nan(""); };
        o << R << "," << p.superelevation_deg << "," << num(p.linear_mps) << ","
          << num(p.linearFrequency_Hz) << "," << num(p.nonlinear_mps) << ","
          << num(p.belowThreshold_mps) << "," << (p.nonlinearMeasured ? 1 : 0) << "," << code << ","
          << p.startSpeed_mps << "," << num(p.ramp_mps) << ","
          << (p.rampRate_mps2 != 0 ? p.rampRate_mps2 : std::nan("")) << "," << num(p.fold_mps)
          << "," << (p.foldConfirmed >= 0 ? p.foldConfirmed : std::nan("")) << ","
          << (p.foldConfirmed >= 0 ? p.foldAmplitude_m : std::nan("")) << ","
          << (p.foldConfirmed >= 0 ? p.confirmAmplitude_m : std::nan("")) << ","
          << (p.method == "continuation" ? 1 : 0) << "," << p.wall_s << "\n";
    }
    writeFileAtomically(dir + "/critical_speeds.csv", o.str());
}

std::string pointDir(const std::string& dir, double R) {
    const std::string f = pointFile(dir, R);
    return f.substr(0, f.size() - 5);  // without ".json"
}

// The continuation of a point whose ramp has run (`rep`): its nonlinear critical speed becomes
// the fold of the hunting cycle continued from the ramp's start state, at the ramp's start speed.
// Where that branch fails before a fold (measured at R = 900 m: the start cycle at 83.9 m/s, a
// 9.8 Hz flange-contact motion, is not a periodic orbit Newton converges to), it is continued
// once more from 3 m/s above the ramp's collapse, from the state the ramp reached there (the
// ramp from its start state, run again to that speed): the attractor the ramp followed.
constexpr double kFoldCheckAbove_mps = 0.35, kFoldCheck_s = 20.0;

void continuePoint(const SweepSettings& s, const Scenario& sc, ModelSetup& m,
                   const CriticalSpeedsReport& rep, const std::string& dir, SweepPoint& p) {
    p.nonlinear_mps = 0;
    p.nonlinearMeasured = false;
    if (rep.rampStartState.size() == 0) {
        // no hunting attractor at the ramp's start: the ramp's verdict stands (supercritical:
        // taken as the linear critical speed; else its message says why)
        if (rep.nonlinearFound && !rep.nonlinearMeasured) p.nonlinear_mps = rep.nonlinearSpeed_mps;
        if (p.message.empty() && !rep.nonlinearFound)
            p.message = "no hunting cycle to continue: the ramp found none";
        return;
    }
    auto diagram = [&](double from, const StateVector& y, std::string& failure) {
        BifurcationOptions o;
        o.fromSpeed_mps = from;
        // down to the scenario's lowest speed (the ramp's floor) if it lies below the start
        if (sc.analysis.minSpeed_mps > 0 && sc.analysis.minSpeed_mps < from)
            o.toSpeed_mps = sc.analysis.minSpeed_mps;
        o.stopAtFold = true;
        o.plots = false;
        o.threads = s.jobs > 1 ? 1 : 2;  // the sweep's jobs share the cores
        o.modelOverride = s.model;
        o.startState = y;
        std::filesystem::create_directories(dir);
        BifurcationReport b;
        try {
            b = bifurcationDiagram(m, sc, dir, o);
        } catch (const std::exception& e) {
            failure = e.what();
            b.failed = true;
            return b;
        }
        if (!b.foldFound && !b.endsAtHopf) failure = b.stopReason;
        return b;
    };
    std::string failure;
    BifurcationReport b = diagram(rep.rampStartSpeed_mps, rep.rampStartState, failure);
    const double restart = p.ramp_mps + 3.0;
    if (!failure.empty() && p.ramp_mps > 0 && restart < rep.rampStartSpeed_mps - 1.0) {
        OperatingProgram ramp;
        ramp.start = sc.program().start;
        ramp.start.speed_mps = rep.rampStartSpeed_mps;
        ramp.speedRate_mps2 = rep.rampRate_mps2;
        m.model->setProgram(ramp);
        const double t = (restart - rep.rampStartSpeed_mps) / rep.rampRate_mps2;
        const SimulationResult r = runSimulation(*m.model, *m.integrator, 0.0, rep.rampStartState,
                                                 t, sc.outputStep_s, nullptr);
        if (r.derailed || r.solverFailed) {
            p.message = "continuation from " + formatNumber("%.2f", rep.rampStartSpeed_mps) +
                        " m/s: " + failure + "; the ramp to " + formatNumber("%.2f", restart) +
                        " m/s for a second start failed: " +
                        (r.derailed ? r.derailmentMessage : r.solverMessage);
            return;
        }
        const std::string first = failure;
        failure.clear();
        b = diagram(restart, r.finalState, failure);
        p.message = "continued from " + formatNumber("%.2f", restart) +
                    " m/s (3 m/s above the ramp's " +
                    "collapse) after the branch from the ramp's start " +
                    formatNumber("%.2f", rep.rampStartSpeed_mps) + " m/s failed: " + first;
        if (!failure.empty()) {
            p.message = "continuation from " + formatNumber("%.2f", rep.rampStartSpeed_mps) +
                        " m/s: " + first + "; and from " + formatNumber("%.2f", restart) +
                        " m/s: " + failure;
            return;
        }
    } else if (!failure.empty()) {
        p.message = "continuation: " + failure;
        return;
    }
    if (b.foldFound) {
        p.fold_mps = b.fold_mps;
        p.foldAmplitude_m = b.foldAmplitude_m;
        // the full model, 0.35 m/s above the fold, from the fold's state
        OperatingProgram hold;
        hold.start = sc.program().start;
        hold.start.speed_mps = b.fold_mps + kFoldCheckAbove_mps;
        m.model->setProgram(hold);
        TrajectoryRecorder rec;
        const SimulationResult r = runSimulation(*m.model, *m.integrator, 0.0, b.foldState,
                                                 kFoldCheck_s, sc.outputStep_s, &rec);
        std::vector<int> lateral;
        for (const WheelsetInfo& w : m.model->layout().wheelsets) lateral.push_back(w.lateral);
        p.confirmAmplitude_m =
            r.derailed || r.solverFailed ? 0.0 : huntingAmplitude(rec, 1.0, lateral);
        p.foldConfirmed = p.confirmAmplitude_m >= 0.5 * b.foldAmplitude_m ? 1 : 0;
        if (!p.foldConfirmed) {
            p.message = "fold at " + formatNumber("%.2f", b.fold_mps) + " m/s (cycle " +
                        formatNumber("%.3f", b.foldAmplitude_m * 1e3) +
                        " mm) not confirmed: from its state the full model at " +
                        formatNumber("%.2f", hold.start.speed_mps) + " m/s swings " +
                        formatNumber("%.4f", p.confirmAmplitude_m * 1e3) + " mm after " +
                        formatNumber("%.0f", kFoldCheck_s) +
                        " s (less than half); no nonlinear critical speed by continuation" +
                        (r.derailed ? " (derailed: " + r.derailmentMessage + ")" : "");
            return;
        }
        p.nonlinear_mps = b.fold_mps;
        p.nonlinearMeasured = true;
        // a fold below the Hopf point: the cycle exists below the linear critical speed
        if (p.linear_mps > 0 && b.fold_mps < p.linear_mps) p.bifurcation = "subcritical";
        if (p.message.rfind("continued from", 0) != 0) p.message.clear();
    } else if (b.endsAtHopf && p.linear_mps > 0) {
        p.nonlinear_mps = p.linear_mps;  // taken, not measured
        p.bifurcation = "supercritical";
        p.message =
            "the cycle branch shrinks onto the equilibrium at the Hopf point without a fold";
    }
}

SweepPoint computePoint(const SweepSettings& s, double R) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::string> sets = s.overrides;
    std::ostringstream v;
    v.precision(17);
    v << R;
    sets.push_back("track.radius_m=" + v.str());
    SweepPoint p;
    p.radius_m = R;
    try {
        // inside the try: a point's failure (a model file that became unreadable, a bad value)
        // is that point's message, not the end of the process (an exception would escape the
        // worker thread)
        const Scenario sc = loadScenario(s.scenarioPath, sets);
        p.superelevation_deg = sc.superelevation_deg;
        ModelSetup m = buildModel(sc, s.model);
        p.model = m.kind;
        const CriticalSpeedsReport rep = criticalSpeeds(m, sc, "", true, true);
        p.linear_mps = rep.linearFound ? rep.linearSpeed_mps : 0;
        p.linearFrequency_Hz = rep.linearFound ? rep.linearFrequency_Hz : 0;
        p.nonlinear_mps = rep.nonlinearFound ? rep.nonlinearSpeed_mps : 0;
        p.nonlinearMeasured = rep.nonlinearFound && rep.nonlinearMeasured;
        p.belowThreshold_mps =
            rep.json.contains("nonlinear") &&
                    rep.json["nonlinear"].contains("below_threshold_speed_mps")
                ? rep.json["nonlinear"]["below_threshold_speed_mps"].get<double>()
                : 0.0;
        p.startSpeed_mps = rep.json.contains("nonlinear")
                               ? rep.json["nonlinear"]["start_speed_mps"].get<double>()
                               : 0.0;
        p.bifurcation = rep.bifurcation;
        p.message = rep.nonlinearMessage;
        p.ramp_mps = p.nonlinearMeasured ? p.nonlinear_mps : 0;
        p.rampRate_mps2 = rep.rampRate_mps2;
        p.method = s.method;
        if (s.method == "continuation") continuePoint(s, sc, m, rep, pointDir(s.outDir, R), p);
    } catch (const std::exception& e) {
        p.message = e.what();
    }
    p.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return p;
}

}  // namespace

std::vector<std::string> sweepColumns() {
    return {"radius_m",
            "superelevation_deg",
            "linear_critical_speed_mps",
            "linear_frequency_Hz",
            "nonlinear_critical_speed_mps",
            "below_threshold_speed_mps",
            "nonlinear_measured",  // 1 measured collapse, 0 taken as the linear (supercritical)
            "bifurcation_code",    // 1 subcritical, 2 supercritical, 0 unknown
            "start_speed_mps",
            "ramp_collapse_speed_mps",  // the ramp's collapse (both methods)
            "ramp_rate_mps2",
            "fold_speed_mps",  // continuation: the fold of the hunting cycle
            "fold_confirmed",  // 1: the full model keeps the cycle 0.35 m/s above the fold
            "fold_amplitude_m",
            "fold_check_amplitude_m",  // after 20 s at 0.35 m/s above the fold
            "continuation",            // 1: nonlinear_critical_speed_mps is the fold, 0: the ramp's
            "wall_time_s"};
}

std::vector<SweepPoint> runCriticalSpeedSweep(
    const SweepSettings& s, const std::function<void(const SweepPoint&, int, int, bool)>& report) {
    if (s.radii_m.empty()) throw InputError("--radii: no radius given");
    for (double R : s.radii_m) {
        if (!(R >= 100)) {
            throw InputError("--radii: radius " + std::to_string(R) +
                             " m is below 100 m; give radii of at least 100 m");
        }
    }
    if (s.shardCount < 1 || s.shardIndex < 1 || s.shardIndex > s.shardCount) {
        throw InputError("--shard: expected i/n with 1 <= i <= n");
    }
    loadScenario(s.scenarioPath, s.overrides);  // fail early on a bad scenario
    std::error_code ec;
    fs::create_directories(s.outDir + "/points", ec);
    if (ec) throw InputError(s.outDir, 0, "cannot create output folder (" + ec.message() + ")");
    std::map<double, SweepPoint> done = readPoints(s.outDir);
    if (s.method != "ramp" && s.method != "continuation") {
        throw InputError("--method '" + s.method + "': expected ramp or continuation");
    }
    // Resuming must not mix models or methods: a finished point of another is an error.
    {
        const Scenario sc = loadScenario(s.scenarioPath, s.overrides);
        const std::string model = s.model.empty() ? sc.model : s.model;
        for (const auto& [R, p] : done) {
            if (!p.model.empty() && p.model != model) {
                throw InputError(pointFile(s.outDir, R), 0,
                                 "this point was computed with the " + p.model +
                                     " model, but the sweep runs the " + model +
                                     " model: choose another --out folder (or remove its "
                                     "points/ to start afresh)");
            }
            if (p.method != s.method) {
                throw InputError(pointFile(s.outDir, R), 0,
                                 "this point's nonlinear critical speed was found by the " +
                                     p.method + " method, but the sweep runs --method " + s.method +
                                     ": choose another --out folder (or remove its points/ to "
                                     "start afresh)");
            }
        }
    }
    std::vector<double> todo;
    std::vector<double> mine;
    for (std::size_t i = 0; i < s.radii_m.size(); ++i) {
        if (static_cast<int>(i % static_cast<std::size_t>(s.shardCount)) != s.shardIndex - 1)
            continue;
        mine.push_back(s.radii_m[i]);
        if (!done.count(s.radii_m[i])) todo.push_back(s.radii_m[i]);
    }
    std::mutex mutex;
    int finished = static_cast<int>(mine.size() - todo.size());
    const int total = static_cast<int>(mine.size());
    if (report) {
        for (double R : mine) {
            if (done.count(R)) report(done[R], finished, total, true);
        }
    }
    std::atomic<std::size_t> next{0};
    auto worker = [&]() {
        for (;;) {
            const std::size_t i = next++;
            if (i >= todo.size()) return;
            const SweepPoint p = computePoint(s, todo[i]);
            writeFileAtomically(pointFile(s.outDir, p.radius_m), toJson(p).dump(2) + "\n");
            std::lock_guard<std::mutex> lock(mutex);
            done[p.radius_m] = p;
            writeCsv(s.outDir, done);
            ++finished;
            if (report) report(p, finished, total, false);
        }
    };
    const int jobs = std::max(1, std::min<int>(s.jobs, static_cast<int>(todo.size())));
    std::vector<std::thread> threads;
    for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    writeCsv(s.outDir, done);
    std::vector<SweepPoint> out;
    for (double R : mine) out.push_back(done[R]);
    return out;
}

std::vector<SweepPoint> mergeSweep(const std::vector<std::string>& dirs,
                                   const std::string& outDir) {
    std::map<double, SweepPoint> all;
    for (const auto& d : dirs) {
        if (!fs::exists(d + "/points")) {
            throw InputError(d, 0, "not a sweep folder (no points/ inside)");
        }
        for (const auto& [R, p] : readPoints(d)) all[R] = p;
    }
    std::error_code ec;
    fs::create_directories(outDir + "/points", ec);
    for (const auto& [R, p] : all) {
        writeFileAtomically(pointFile(outDir, R), toJson(p).dump(2) + "\n");
    }
    writeCsv(outDir, all);
    std::vector<SweepPoint> out;
    for (const auto& kv : all) out.push_back(kv.second);
    return out;
}

}  // namespace bogie
