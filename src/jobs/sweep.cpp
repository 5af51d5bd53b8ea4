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
    // keys added with --method continuation: absent (or null) in older point files
    auto number = [&j](const char* key, double fallback) {
        return j.contains(key) && j[key].is_number() ? j[key].get<double>() : fallback;
    };
    p.method = j.value("method", std::string("ramp"));
    // points of sweeps before the method: the nonlinear speed is the ramp's
    p.ramp_mps = number("ramp_collapse_speed_mps", p.nonlinearMeasured ? p.nonlinear_mps : 0.0);
    p.rampRate_mps2 = number("ramp_rate_mps2", 0.0);
    p.fold_mps = number("fold_speed_mps", 0.0);
    p.foldAmplitude_m = number("fold_amplitude_m", 0.0);
    p.foldConfirmed = static_cast<int>(number("fold_confirmed", -1));
    p.confirmAmplitude_m = number("fold_check_amplitude_m", 0.0);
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

// The largest wheelset lateral half peak-to-peak over the last second of `duration_s` at the
// constant speed `speed_mps` from `y` (the full model, the scenario's solver); NaN and `why` set
// when the run derails or the solver fails.
double amplitudeAfter(ModelSetup& m, const Scenario& sc, const StateVector& y, double speed_mps,
                      double duration_s, std::string& why) {
    OperatingProgram hold;
    hold.start = sc.program().start;
    hold.start.speed_mps = speed_mps;
    m.model->setProgram(hold);
    TrajectoryRecorder rec;
    const SimulationResult r =
        runSimulation(*m.model, *m.integrator, 0.0, y, duration_s, sc.outputStep_s, &rec);
    if (r.derailed || r.solverFailed) {
        why = r.derailed ? "derailed: " + r.derailmentMessage : "solver failed: " + r.solverMessage;
        return std::nan("");
    }
    // every wheelset's lateral (a detector without a chosen coordinate), as the fold's amplitude
    return huntingAmplitude(rec, 1.0, HuntingDetector().watched(m.model->layout()));
}

std::string mm(double v_m) { return formatNumber("%.4f", v_m * 1e3) + " mm"; }
std::string mps(double v) { return formatNumber("%.2f", v) + " m/s"; }

// The checks of a continuation's result with the full model (the continuation holds undamped
// modes quasi-static, and a branch's end is not a proof): from the fold's state, 20 s at 0.35 m/s
// above the fold must keep at least half the fold's amplitude and 20 s at 0.5 m/s below it must
// leave less than a quarter (measured at R = 900 m: 40 s at 0.3 m/s below still swings 0.85 of it,
// the passage near a fold is slow; at 0.5 m/s below 0.0001 mm). Relative to the fold's amplitude,
// not to the hunting threshold: some folds are of cycles below 0.1 mm.
constexpr double kAbove_mps = 0.35, kBelow_mps = 0.5, kCheck_s = 20.0;

// The continuation of a point whose ramp has run (`rep`): its nonlinear critical speed becomes
// the fold of the hunting cycle continued from the ramp's start state, at the ramp's start speed.
// Where that branch fails before a fold (measured at R = 900 m: the start cycle at 83.9 m/s, a
// 9.8 Hz flange-contact motion, is not a periodic orbit Newton converges to), it is continued
// once more from 3 m/s above the ramp's collapse, from the state the ramp reached there (the
// ramp from its start state, run again to that speed): the attractor the ramp followed.
void continuePoint(int threads, const std::string& modelOverride, const Scenario& sc, ModelSetup& m,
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
    p.bifurcation.clear();  // from here on the continuation's verdict, not the ramp's
    auto diagram = [&](double from, const StateVector& y, std::string& failure) {
        BifurcationOptions o;
        o.fromSpeed_mps = from;
        // down to the scenario's lowest speed (the ramp's floor) if it lies below the start
        if (sc.analysis.minSpeed_mps > 0 && sc.analysis.minSpeed_mps < from)
            o.toSpeed_mps = sc.analysis.minSpeed_mps;
        o.stopAtFold = true;
        o.plots = false;
        o.threads = threads;
        o.modelOverride = modelOverride;
        o.startState = y;
        std::error_code ec;
        std::filesystem::remove_all(dir, ec);  // no orbit files of an earlier diagram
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
    std::string failure, note;  // note: how the result was reached, kept in the message
    BifurcationReport b = diagram(rep.rampStartSpeed_mps, rep.rampStartState, failure);
    const double restart = p.ramp_mps + 3.0;
    if (!failure.empty() && p.ramp_mps > 0 && restart < rep.rampStartSpeed_mps - 1.0) {
        OperatingPoint start = sc.program().start;
        start.speed_mps = rep.rampStartSpeed_mps;
        const SimulationResult r = rampToSpeed(*m.model, *m.integrator, start, rep.rampRate_mps2,
                                               rep.rampStartState, restart, sc.outputStep_s);
        if (r.derailed || r.solverFailed) {
            p.message = "continuation from " + mps(rep.rampStartSpeed_mps) + ": " + failure +
                        "; the ramp to " + mps(restart) + " for a second start failed: " +
                        (r.derailed ? r.derailmentMessage : r.solverMessage);
            return;
        }
        const std::string first = failure;
        failure.clear();
        b = diagram(restart, r.finalState, failure);
        if (!failure.empty()) {
            p.message = "continuation from " + mps(rep.rampStartSpeed_mps) + ": " + first +
                        "; and from " + mps(restart) + ": " + failure;
            return;
        }
        note = "continued from " + mps(restart) +
               " (3 m/s above the ramp's collapse) after the branch from the ramp's start " +
               mps(rep.rampStartSpeed_mps) + " failed: " + first;
    } else if (!failure.empty()) {
        p.message = "continuation: " + failure;
        return;
    }
    auto say = [&](const std::string& what) {
        p.message = note.empty() ? what : note + "; " + what;
    };
    if (b.foldFound) {
        p.fold_mps = b.fold_mps;
        p.foldAmplitude_m = b.foldAmplitude_m;
        std::string why;
        const double above =
            amplitudeAfter(m, sc, b.foldState, b.fold_mps + kAbove_mps, kCheck_s, why);
        p.confirmAmplitude_m = above;
        if (!why.empty()) {
            p.foldConfirmed = 0;
            say("fold at " + mps(b.fold_mps) + " not confirmed: from its state at " +
                mps(b.fold_mps + kAbove_mps) + " the full model " + why);
            return;
        }
        const double below =
            amplitudeAfter(m, sc, b.foldState, b.fold_mps - kBelow_mps, kCheck_s, why);
        const bool holds = above >= 0.5 * b.foldAmplitude_m;
        const bool dies = why.empty() && below < 0.25 * b.foldAmplitude_m;
        p.foldConfirmed = holds && dies ? 1 : 0;
        if (!p.foldConfirmed) {
            say("fold at " + mps(b.fold_mps) + " (cycle " + mm(b.foldAmplitude_m) +
                ") not confirmed by the full model from its state: after " +
                formatNumber("%.0f", kCheck_s) + " s " + mm(above) + " at " +
                mps(b.fold_mps + kAbove_mps) + (holds ? "" : " (less than half)") + ", " +
                (why.empty() ? mm(below) : why) + " at " + mps(b.fold_mps - kBelow_mps) +
                (dies || !why.empty() ? "" : " (not below a quarter)") +
                "; no nonlinear critical speed by continuation");
            return;
        }
        if (p.linear_mps > 0 && b.fold_mps >= p.linear_mps) {
            // measured at R = 2600 m: the large cycle folds 0.9 m/s above the Hopf point, below
            // the fold the motion falls to a small oscillation; hunting of some amplitude is
            // possible down to the linear critical speed, the nonlinear one is taken as that
            p.nonlinear_mps = p.linear_mps;
            say("the fold of the cycle (" + mps(b.fold_mps) +
                ", confirmed) lies above the linear critical speed: the nonlinear critical speed "
                "is taken as the linear one");
            return;
        }
        p.nonlinear_mps = b.fold_mps;
        p.nonlinearMeasured = true;
        p.bifurcation = "subcritical";  // the fold below the Hopf point
        p.message = note;
    } else if (b.endsAtHopf && p.linear_mps > 0 && b.lastLargeOrbitState.size() > 0) {
        // supercritical if 0.5 m/s below the Hopf point the branch's last large orbit decays
        std::string why;
        const double v = std::min(p.linear_mps, b.lastLargeOrbitSpeed_mps) - kBelow_mps;
        const double a = amplitudeAfter(m, sc, b.lastLargeOrbitState, v, kCheck_s, why);
        const std::string check = "from the branch's last orbit of " +
                                  mm(b.lastLargeOrbitAmplitude_m) + " (at " +
                                  mps(b.lastLargeOrbitSpeed_mps) + "), " +
                                  formatNumber("%.0f", kCheck_s) + " s at " + mps(v) + ": ";
        if (why.empty() && a < 0.25 * b.lastLargeOrbitAmplitude_m) {
            p.nonlinear_mps = p.linear_mps;  // taken, not measured
            p.bifurcation = "supercritical";
            say("the cycle branch shrinks onto the equilibrium at the Hopf point without a fold; " +
                check + mm(a) + " (decays)");
        } else {
            say("the cycle branch ends at the Hopf point, but the motion below it does not decay "
                "(not confirmed supercritical): " +
                check + (why.empty() ? mm(a) + " (not below a quarter)" : why) +
                "; no nonlinear critical speed by continuation");
        }
    } else {
        say("the continuation ended without a fold: " + b.stopReason);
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
    p.method = s.method;  // also on a point that fails (resuming checks it)
    try {
        // inside the try: a point's failure (a model file that became unreadable, a bad value)
        // is that point's message, not the end of the process (an exception would escape the
        // worker thread)
        const Scenario sc = loadScenario(s.scenarioPath, sets);
        ModelSetup m = buildModel(sc, s.model);
        // the sweep's jobs share the cores: one thread for a continuation's workers each
        criticalSpeedPoint(sc, m, s.method, "", pointDir(s.outDir, R), s.jobs > 1 ? 1 : 2, s.model,
                           p);
    } catch (const std::exception& e) {
        p.message = p.message.empty() ? e.what() : p.message + "; then: " + e.what();
    }
    p.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return p;
}

}  // namespace

nlohmann::json pointJson(const SweepPoint& p) {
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
            // NaN (the check's run derailed or failed) as 0: JSON has no NaN
            {"fold_check_amplitude_m",
             std::isfinite(p.confirmAmplitude_m) ? p.confirmAmplitude_m : 0.0}};
}

void criticalSpeedPoint(const Scenario& sc, ModelSetup& m, const std::string& method,
                        const std::string& rampDir, const std::string& diagramDir, int threads,
                        const std::string& modelOverride, SweepPoint& p) {
    p.method = method;
    p.superelevation_deg = sc.superelevation_deg;
    p.model = m.kind;
    const CriticalSpeedsReport rep = criticalSpeeds(m, sc, rampDir, true, true);
    p.linear_mps = rep.linearFound ? rep.linearSpeed_mps : 0;
    p.linearFrequency_Hz = rep.linearFound ? rep.linearFrequency_Hz : 0;
    p.nonlinear_mps = rep.nonlinearFound ? rep.nonlinearSpeed_mps : 0;
    p.nonlinearMeasured = rep.nonlinearFound && rep.nonlinearMeasured;
    p.belowThreshold_mps = rep.json.contains("nonlinear") &&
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
    if (method == "continuation") continuePoint(threads, modelOverride, sc, m, rep, diagramDir, p);
}

std::vector<std::string> sweepColumns() {
    return {"radius_m", "superelevation_deg", "linear_critical_speed_mps", "linear_frequency_Hz",
            "nonlinear_critical_speed_mps", "below_threshold_speed_mps",
            "nonlinear_measured",  // 1 measured (collapse or fold), 0 taken as the linear
            "bifurcation_code",    // 1 subcritical, 2 supercritical, 0 unknown
            "start_speed_mps",
            "ramp_collapse_speed_mps",  // the ramp's collapse (both methods)
            "ramp_rate_mps2",
            "fold_speed_mps",  // continuation: the fold of the hunting cycle
            "fold_confirmed",  // 1: the full model keeps the cycle 0.35 m/s above the fold and
                               // loses it 0.5 m/s below (sweep.h)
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
            writeFileAtomically(pointFile(s.outDir, p.radius_m), pointJson(p).dump(2) + "\n");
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
    std::map<double, std::string> from;  // the folder of each point
    for (const auto& d : dirs) {
        if (!fs::exists(d + "/points")) {
            throw InputError(d, 0, "not a sweep folder (no points/ inside)");
        }
        for (const auto& [R, p] : readPoints(d)) {
            // one model and one method in a merged table, as in a resumed one
            for (const auto& [R0, q] : all) {
                if ((!p.model.empty() && !q.model.empty() && p.model != q.model) ||
                    p.method != q.method) {
                    throw InputError(pointFile(d, R), 0,
                                     "this point (" + p.model + " model, " + p.method +
                                         " method) does not match " + pointFile(from[R0], R0) +
                                         " (" + q.model + " model, " + q.method +
                                         " method): merge the shards of one sweep");
                }
                break;
            }
            all[R] = p;
            from[R] = d;
        }
    }
    std::error_code ec;
    fs::create_directories(outDir + "/points", ec);
    for (const auto& [R, p] : all) {
        writeFileAtomically(pointFile(outDir, R), pointJson(p).dump(2) + "\n");
        // a continuation point's diagram folder goes with it
        const std::string diagram = pointDir(from[R], R);
        std::error_code same;
        if (fs::is_directory(diagram) && !fs::equivalent(from[R], outDir, same)) {
            fs::remove_all(pointDir(outDir, R), ec);
            fs::copy(diagram, pointDir(outDir, R), fs::copy_options::recursive, ec);
            if (ec) {
                throw InputError(pointDir(outDir, R), 0,
                                 "cannot copy the point's diagram folder (" + ec.message() + ")");
            }
        }
    }
    writeCsv(outDir, all);
    std::vector<SweepPoint> out;
    for (const auto& kv : all) out.push_back(kv.second);
    return out;
}

}  // namespace bogie
