#include "bogie/jobs/bifurcation_job.h"

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "bogie/analysis/bifurcation.h"
#include "bogie/analysis/signal.h"
#include "bogie/common/atomic_file.h"
#include "bogie/common/errors.h"
#include "bogie/common/format.h"
#include "bogie/io/csv_writer.h"
#include "bogie/io/gnuplot.h"
#include "bogie/io/result_writer.h"
#include "bogie/jobs/stability_jobs.h"

namespace bogie {

namespace {

std::string fmt(const char* f, double v) { return formatNumber(f, v); }

// The coordinates whose amplitude branches.csv reports: each wheelset's lateral and yaw.
std::vector<int> amplitudeCoordinates(const StateLayout& l) {
    std::vector<int> c;
    for (const WheelsetInfo& w : l.wheelsets) {
        c.push_back(w.lateral);
        if (w.yaw >= 0) c.push_back(w.yaw);
    }
    return c;
}

// Half peak-to-peak of state i over a whole recording (signal.h's halfRange: NaN stays NaN).
double halfRangeOf(const TrajectoryRecorder& r, int i) {
    return halfRange(r.t, r.series(i), r.t.front(), r.t.back());
}

void plotDiagram(const std::string& dir, const BifurcationReport& rep, double rampSpeed,
                 const std::string& rampLabel, int stableCol) {
    const std::string png = dir + "/bifurcation.png";
    std::string s = "set datafile separator ','\nset output '" + png + "'\n";
    s += "set title 'Bifurcation diagram: hunting against speed'\n";
    s += "set xlabel 'speed V [m/s]'\nset ylabel 'largest wheelset lateral amplitude [mm]'\n";
    s += "set key left center\nset grid\n";
    const std::string f = "'" + dir + "/branches.csv' every ::1";
    // Rows of the branches whose name starts with `branch` (and has `-from-hopf` in it, or not:
    // the two cycle branches are drawn apart, so that no line joins them).
    auto sel = [stableCol](const char* branch, int stable, const char* y, bool fromHopf = false) {
        return std::string("using 2:((strstrt(strcol(1), '") + branch + "') == 1 && " +
               "strstrt(strcol(1), '-from-hopf') " + (fromHopf ? "> 0" : "== 0") + " && $" +
               std::to_string(stableCol) + "==" + std::to_string(stable) + ") ? " + y + " : 1/0)";
    };
    std::string plot = "plot " + f + " " + sel("equilibrium", 1, "0") +
                       " with lines lw 3 lc rgb 'black' title 'equilibrium, stable', \\\n " + f +
                       " " + sel("equilibrium", 0, "0") +
                       " with lines lw 3 dt 2 lc rgb 'black' title 'equilibrium, unstable', \\\n " +
                       f + " " + sel("cycle", 1, "$4*1e3") +
                       " with linespoints pt 7 ps 0.5 lw 2 lc rgb 'blue' title 'hunting cycle, "
                       "stable', \\\n " +
                       f + " " + sel("cycle", 0, "$4*1e3") +
                       " with linespoints pt 6 ps 0.5 lw 2 dt 2 lc rgb 'red' title 'hunting "
                       "cycle, unstable', \\\n " +
                       f + " " + sel("cycle", 0, "$4*1e3", true) +
                       " with linespoints pt 4 ps 0.5 lw 2 dt 2 lc rgb 'dark-magenta' title "
                       "'unstable cycle from the Hopf point', \\\n " +
                       f + " " + sel("cycle", 1, "$4*1e3", true) +
                       " with points pt 5 ps 0.5 lc rgb 'dark-magenta' notitle";
    std::string data;
    if (rep.hopfFound) {
        plot += ", \\\n '-' using 1:2 with points pt 5 ps 2 lc rgb 'dark-green' title 'Hopf " +
                fmt("%.2f", rep.hopf_mps) + " m/s'";
        data += fmt("%.6f", rep.hopf_mps) + ",0\ne\n";
    }
    if (rep.foldFound) {
        plot += ", \\\n '-' using 1:2 with points pt 9 ps 2 lc rgb 'orange' title 'fold " +
                fmt("%.2f", rep.fold_mps) + " m/s'";
        data += fmt("%.6f", rep.fold_mps) + "," +
                fmt("%.6f", rep.json.value("fold_amplitude_m", 0.0) * 1e3) + "\ne\n";
    }
    if (std::isfinite(rampSpeed)) {
        s += "set arrow from " + fmt("%.4f", rampSpeed) + ", graph 0 to " + fmt("%.4f", rampSpeed) +
             ", graph 1 nohead dt 3 lw 2 lc rgb 'purple'\n";
        s += "set label '" + rampLabel + "' at " + fmt("%.4f", rampSpeed) +
             ", graph 0.95 right offset -0.5,0 tc rgb 'purple'\n";
    }
    s += plot + "\n" + data;
    runGnuplot(s, scriptPathFor(png));
}

}  // namespace

BifurcationReport bifurcationDiagram(ModelSetup& m, const Scenario& s, const std::string& dir,
                                     const BifurcationOptions& o,
                                     const std::function<void(const std::string&)>& log) {
    requireConstantTrack(s, "a bifurcation diagram");
    const auto wall0 = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    };
    auto say = [&](const std::string& line) {
        if (log) log(line);
    };
    BifurcationReport rep;
    const StateLayout& layout = m.model->layout();
    if (layout.wheelsets.empty()) throw InputError("bifurcation: the model has no wheelset");
    const double from = o.fromSpeed_mps.value_or(s.speed_mps);
    const double to = o.toSpeed_mps.value_or(20.0);
    if (!(from > to) || !(to > 0)) {
        throw UsageError("bifurcation: the start speed (" + fmt("%.2f", from) +
                         " m/s) must lie above the lowest speed (" + fmt("%.2f", to) +
                         " m/s), both > 0");
    }
    std::filesystem::create_directories(dir + "/orbits");
    writeLayoutJson(dir, layout);
    rep.json["model"] = m.kind;
    rep.json["integrator"] = m.integrator->name();
    rep.json["from_speed_mps"] = from;
    rep.json["to_speed_mps"] = to;

    // ---- equilibrium branch and Hopf point
    say("equilibrium branch " + fmt("%.1f", to) + " to " + fmt("%.1f", from) + " m/s ...");
    std::vector<double> speeds;
    for (double v = to; v < from + 1e-9; v += o.equilibriumStep_mps) speeds.push_back(v);
    if (speeds.back() < from - 1e-9) speeds.push_back(from);
    const LinearCriticalReport lin = linearCriticalSpeed(m, s, speeds);
    rep.hopfFound = lin.result.found;
    rep.hopf_mps = lin.result.speed_mps;
    rep.hopfFrequency_Hz = lin.result.frequency_Hz;
    rep.json["hopf"] = {{"found", rep.hopfFound},
                        {"speed_mps", rep.hopf_mps},
                        {"frequency_Hz", rep.hopfFrequency_Hz}};
    if (rep.hopfFound) {
        say("Hopf point (linear critical speed) " + fmt("%.2f", rep.hopf_mps) + " m/s, " +
            fmt("%.0f", elapsed()) + " s");
    } else {
        say("no Hopf point between " + fmt("%.1f", to) + " and " + fmt("%.1f", from) + " m/s");
    }

    std::vector<std::string> cols{"branch", "speed_mps", "period_s", "max_lateral_amplitude_m"};
    const std::vector<int> ampCoords = amplitudeCoordinates(layout);
    for (int i : ampCoords) cols.push_back(layout.name(i) + "_amplitude_" + layout[i].unit);
    const int stableCol = static_cast<int>(cols.size()) + 1;  // gnuplot's 1-based column
    for (const char* c : {"stable", "max_abs_multiplier", "max_real_part_per_s", "newton_residual",
                          "newton_iterations", "corner", "orbit", "trivial_multiplier_error"})
        cols.push_back(c);
    CsvWriter branches(dir + "/branches.csv", cols, 10);
    const double nan = std::nan("");
    for (const EigenPoint& e : lin.result.scan) {
        double maxRe = -std::numeric_limits<double>::infinity();
        bool stable = true;
        for (const Mode& md : e.modes) {
            maxRe = std::max(maxRe, md.lambda.real());
            if (md.dampingRatio < -1e-3) stable = false;
        }
        std::vector<double> row{e.speed_mps, nan, 0.0};
        for (std::size_t k = 0; k < ampCoords.size(); ++k) row.push_back(0.0);
        row.insert(row.end(), {stable ? 1.0 : 0.0, nan, maxRe, e.equilibrium.residualNorm,
                               static_cast<double>(e.equilibrium.iterations), 0.0, -1.0, nan});
        branches.addRow({"equilibrium"}, row);
    }
    branches.flush();
    CsvWriter multipliers(dir + "/multipliers.csv",
                          {"orbit", "speed_mps", "k", "real", "imag", "abs", "neutral_mode"}, 10);

    // ---- a cycle at the start speed, by simulation
    OperatingPoint base = s.program().start;
    base.speed_mps = from;
    const int lat = layout.wheelsets.front().lateral;
    const int section = lat;
    // The equilibrium nearest the start speed: its lateral is the section's value, its modes say
    // which coordinates are neutral (below).
    const EigenPoint* near = nullptr;
    for (const EigenPoint& e : lin.result.scan)
        if (!near || std::abs(e.speed_mps - from) < std::abs(near->speed_mps - from)) near = &e;
    const double sectionValue = near ? near->equilibrium.y[lat] : 0.0;
    const HuntingDetector detector = huntingDetectorOf(s, layout);
    StateVector y0 = o.startState ? *o.startState : initialState(s, layout);
    if (o.startState && y0.size() != layout.size()) {
        throw UsageError("bifurcation: the start state has " + std::to_string(y0.size()) +
                         " values, the model " + std::to_string(layout.size()) + " states");
    }
    if (y0.isZero()) {
        // no initial state given: the equilibrium at the start speed (in a curve, the bogie
        // set into the curve at once from zeros can reach the flange and derail: measured at
        // R = 1000 m, 101.8 m/s) with its leading wheelset kicked outwards by 1 mm
        if (near && std::abs(near->speed_mps - from) < 1e-9) y0 = near->equilibrium.y;
        y0[lat] += 1e-3;
    }
    const double settle = s.endTime_s > 0 ? s.endTime_s : 10.0;
    // The cycle a run at speed v settles on from y (findStartCycle with the job's settings).
    auto settleAt = [&](double v, const Eigen::VectorXd& y) {
        OperatingPoint at = base;
        at.speed_mps = v;
        return findStartCycle(*m.model, *m.integrator, at, y, settle, section, sectionValue,
                              detector.threshold_m);
    };
    say("settling on the hunting cycle at " + fmt("%.2f", from) + " m/s for " +
        fmt("%.1f", settle) + " s ...");
    StartCycle sc = settleAt(from, y0);
    if (!sc.found && y0[lat] - sectionValue < 5e-3) {  // below the Hopf point: a larger kick
        say(sc.message + "; again with " + layout.name(lat) + " 5 mm off the equilibrium");
        y0[lat] = sectionValue + 5e-3;
        sc = settleAt(from, y0);
    }
    if (!sc.found) {
        rep.failed = true;
        rep.stopReason = sc.message;
        rep.json["cycle"] = {{"found", false}, {"message", sc.message}};
        writeFileAtomically(dir + "/bifurcation.json", rep.json.dump(2) + "\n");
        throw SolverError("bifurcation: " + sc.message +
                          " (start from a speed where the vehicle hunts: --from-speed, or from a "
                          "state on the cycle: initial.from)");
    }
    say("cycle found after " + fmt("%.1f", sc.settled_s) + " s: period " +
        fmt("%.4f", sc.period_s) + " s, " + layout.name(lat) + " +-" +
        fmt("%.3f", sc.amplitude_m * 1e3) + " mm");

    // ---- workers: models of their own (one per thread) for the shooting flows. Their SUNDIALS
    // solvers weigh rates by atol alone (rate scale 1): the nearly undamped 230-280 Hz contact
    // modes amplify the solver's error in the rates by 1 / (1 - |mu|) ~ 250 in the periodicity
    // condition; measured at 130 m/s, the scaled residual at which Newton stalls is 0.13 with the
    // default rate scale 100 and 0.007 with 1.
    Scenario shootingScenario = s;
    shootingScenario.solver.rateScale_per_s = 1;
    // The reference model's explicit solver (erk, the default) is stability-limited on
    // the contact modes: its step-size control makes the flow too rough a function of its start
    // for Newton near the fold (measured, straight track: with erk the branch ends at 53.29 m/s,
    // scaled residual 3.7e-2, where bdf reaches the fold at 53.60). The workers integrate with
    // CVODE BDF (smoothFlowSolver); the start cycle is simulated with the scenario's solver.
    shootingScenario.solver = smoothFlowSolver(m.kind, shootingScenario.solver);
    // The multibody model's workers likewise integrate with Simbody's RK Merson where the
    // scenario names a SUNDIALS solver (erk4, its default; smoothFlowSolver). Simbody's
    // integrators control a relative accuracy only: at 1e-6 the start orbit's Newton stalls at
    // 130 m/s (scaled residual 3.5e-2, measured); the workers integrate at 1e-8 at most.
    if (shootingScenario.simbodySolver) {
        shootingScenario.simbodySolver =
            smoothFlowSolver("simbody", *shootingScenario.simbodySolver);
        shootingScenario.simbodySolver->rtol = std::min(shootingScenario.simbodySolver->rtol, 1e-8);
    }
    std::vector<ModelSetup> setups;
    for (int k = 0; k < o.threads; ++k)
        setups.push_back(buildModel(shootingScenario, o.modelOverride));
    // The orbits' recordings (their amplitudes, the scales of the arclength metric, the fold's
    // start amplitude for the Hopf branch) integrate at the scenario's tolerances, with BDF too
    // where the scenario's solver is the explicit one: the arclength steps depend on the scales,
    // and the branch from the Hopf point in the R = 2000 m case on its steps (measured: with the
    // scales of erk recordings it takes 6 orbits to 48.63 m/s instead of 12 to 48.76). On the
    // job's own model, which the start cycle is done with.
    std::unique_ptr<TimeIntegrator> recorder;
    BogieModel& recModel = *m.model;
    TimeIntegrator& recIntegrator = smoothFlowIntegrator(m, recorder);
    rep.json["shooting_integrator"] = setups.front().integrator->name();
    std::vector<std::unique_ptr<VehicleShooting>> shooting;
    for (auto& e : setups)
        shooting.push_back(std::make_unique<VehicleShooting>(*e.model, *e.integrator, base));
    std::vector<ShootingProblem*> workers;
    for (auto& w : shooting) workers.push_back(w.get());

    ContinuationSettings cs;
    std::string slavedNames;  // the coordinates of modes without damping, for the summary
    cs.sectionIndex = section;
    cs.sectionValue = sectionValue;
    {
        OrbitPoint provisional;
        provisional.p = from;
        provisional.period_s = sc.period_s;
        provisional.y0 = sc.y0;
        cs.scale = orbitScales(recordOrbit(recModel, recIntegrator, base, provisional, 200), layout,
                               &cs.neutralShareScale);
        // Neutral states: the coordinates (position and rate) of the modes without damping of
        // their own at the start speed's equilibrium: nearly undamped above the hunting band
        // (damping ratio below 1 %; the report's bogie: the wheelset vertical and roll contact
        // modes at 246-266 Hz, q9-q12) or undamped at any frequency (its frame pitch at 7.9 Hz,
        // q14). Their multipliers lie on the unit circle up to the differences' error (measured
        // at 56 m/s: 1.0000 for q14, 1.05-1.27 for the contact modes, against 0.996 from their
        // damping) and do not decide the stability of the hunting cycle.
        cs.neutral.assign(static_cast<std::size_t>(layout.size()), false);
        std::vector<std::string> excluded;
        auto isHuntingCoordinate = [&layout](int j) {
            for (const WheelsetInfo& w : layout.wheelsets)
                if (j == w.lateral || j == w.yaw) return true;
            return false;
        };
        if (near) {
            for (const Mode& md : near->modes) {
                // Nearly undamped above the band, or undamped at any frequency (the report's
                // frame pitch at 7.9 Hz: no pitch damping, decoupled from the lateral motion;
                // its multipliers lie on the unit circle) and not a hunting candidate.
                const bool fastLight =
                    md.frequency_Hz > s.analysis.bandMax_Hz && md.dampingRatio < 1e-2;
                const bool undamped =
                    std::abs(md.dampingRatio) < 1e-6 && !md.huntingCandidate && md.frequency_Hz > 0;
                if (!fastLight && !undamped) continue;
                double top = 0;
                for (int j : layout.positions()) top = std::max(top, std::abs(md.shape[j]));
                for (int j : layout.positions()) {
                    // The coordinates that carry the mode (a third of its largest component at
                    // least), never the wheelsets' lateral and yaw (the hunting motion itself).
                    if (std::abs(md.shape[j]) < 0.3 * top || isHuntingCoordinate(j)) continue;
                    if (cs.neutral[static_cast<std::size_t>(j)]) continue;
                    cs.neutral[static_cast<std::size_t>(j)] = true;
                    if (layout[j].partner >= 0)
                        cs.neutral[static_cast<std::size_t>(layout[j].partner)] = true;
                    excluded.push_back(layout.name(j));
                }
            }
        }
        std::string ex;
        for (const auto& e : excluded) ex += (ex.empty() ? "" : ", ") + e;
        say("coordinates of undamped modes (their multipliers do not decide stability): " +
            (ex.empty() ? std::string("none") : ex));
        rep.json["neutral_coordinates"] = excluded;
        slavedNames = ex.empty() ? "none" : ex;
    }
    cs.pScale = 10;
    cs.ds = 0.1;
    cs.dsMin = 5e-4;
    cs.log = [&](const std::string& l) { say(l + ", wall " + fmt("%.0f", elapsed()) + " s"); };
    cs.dsMax = 0.5;
    cs.dpMax = 5;
    cs.pMin = to;
    cs.pMax = std::max(from + 5.0, rep.hopfFound ? rep.hopf_mps + 2.0 : from + 20.0);
    cs.maxPoints = o.maxPoints;
    cs.stopAtFold = o.stopAtFold;
    const bool multibody = !modelKind(m.kind).hasAbsoluteTolerance;
    // Simbody's integrators (the multibody workers: RK Merson) control a relative accuracy only:
    // coarser steps.
    cs.fdRelative = multibody ? 1e-3 : 1e-4;
    // Newton stalls at the solvers' error (see above): converged when the scaled step is below
    // this, about 1e-3 m/s in the speed and 1 um in the leading wheelset's lateral at 130 m/s.
    cs.newtonTolerance = multibody ? 1e-3 : 2e-4;
    cs.residualTolerance = 3e-3;
    cs.maxNewtonIterations = 12;
    cs.foldConfirm = 0.2;

    int orbitIndex = 0;
    double startAmplitude = 0;
    bool shrankOntoEquilibrium = false;  // the branch ended at the Hopf point (supercritical)
    struct OrbitFile {
        std::string name;
        double p;
        bool stable;
    };
    std::vector<OrbitFile> orbitFiles;
    const std::vector<std::string> stateCols = stateColumns(layout);
    std::string branchName = "cycle";
    std::string hopfBranchLine;  // the summary of the unstable branch from the Hopf point
    double lastAmplitude = 0;    // of the last accepted orbit
    auto largestLateral = [&](const TrajectoryRecorder& rec) {
        double a = 0;
        for (const WheelsetInfo& w : layout.wheelsets) a = std::max(a, halfRangeOf(rec, w.lateral));
        return a;
    };
    // The last orbit recorded by the collapse check, reused by onPoint when it accepts that orbit
    // (one period's integration per point less).
    OrbitPoint recordedOrbit;
    TrajectoryRecorder recorded;
    auto record = [&](const OrbitPoint& op) -> const TrajectoryRecorder& {
        if (!(recordedOrbit.p == op.p && recordedOrbit.period_s == op.period_s &&
              recordedOrbit.y0.size() == op.y0.size() && recordedOrbit.y0 == op.y0)) {
            recorded = recordOrbit(recModel, recIntegrator, base, op, 200);
            recordedOrbit = op;
        }
        return recorded;
    };
    // A step whose orbit shrinks to less than half the last one's, more than 1 m/s from the Hopf
    // point, is a jump onto the equilibrium (a solution of the shooting equations for any period,
    // the section being at its value), not the branch: rejected, so that the step is halved.
    // Measured at R = 2000 m, 2 deg: from 0.26 mm at 48.96 m/s one step "converged" to 0.006 mm
    // at 47.66 m/s, 2.4 m/s below the Hopf point, with a stable equilibrium's multipliers.
    // Within 1 m/s of the Hopf point a cycle of a supercritical branch shrinks fast (its amplitude
    // goes as the root of the distance), so only a jump there is rejected: to less than a tenth
    // of the last orbit, while that one still had a tenth of the first orbit's amplitude. Measured
    // at R = 1200 m, 2 deg: the branch shrank smoothly (0.66 mm at 46.5, 0.50 mm at 45.0 m/s)
    // and one step went to 0.019 mm at 43.5 m/s, below the Hopf point (44.31 m/s), where it was
    // taken for the branch's end at the Hopf point.
    cs.reject = [&](const OrbitPoint&, const OrbitPoint& next) -> std::string {
        if (!(lastAmplitude > 0)) return {};
        const double a = largestLateral(record(next));
        const bool nearHopf = rep.hopfFound && std::abs(next.p - rep.hopf_mps) < 1.0;
        const bool jump = nearHopf ? a < 0.1 * lastAmplitude && lastAmplitude > 0.1 * startAmplitude
                                   : a < 0.5 * lastAmplitude;
        if (jump) {
            return "the orbit collapsed from " + fmt("%.3f", lastAmplitude * 1e3) + " to " +
                   fmt("%.3f", a * 1e3) + " mm in one step, at " + fmt("%.2f", next.p) +
                   " m/s (onto the equilibrium)";
        }
        return {};
    };
    cs.onPoint = [&](const OrbitPoint& op) -> std::string {
        const TrajectoryRecorder rec = record(op);
        std::vector<double> amps;
        for (int i : ampCoords) amps.push_back(halfRangeOf(rec, i));
        const double maxLat = largestLateral(rec);
        lastAmplitude = maxLat;
        if (orbitIndex == 0) startAmplitude = maxLat;
        if (maxLat >= 0.1 * startAmplitude) {  // the last orbit of a tenth of the first's size
            rep.lastLargeOrbitState = op.y0;
            rep.lastLargeOrbitSpeed_mps = op.p;
            rep.lastLargeOrbitAmplitude_m = maxLat;
        }
        char name[32];
        std::snprintf(name, sizeof name, "orbits/orbit_%03d.csv", orbitIndex);
        {
            CsvWriter of(dir + "/" + name, stateCols, 12);
            for (std::size_t k = 0; k < rec.t.size(); ++k) {
                std::vector<double> row{rec.t[k]};
                for (int i : layout.outputOrder()) row.push_back(rec.y[k][i]);
                of.addRow(row);
            }
        }
        orbitFiles.push_back({name, op.p, op.stable});
        std::vector<double> row{op.p, op.period_s, maxLat};
        row.insert(row.end(), amps.begin(), amps.end());
        row.insert(row.end(), {op.stable ? 1.0 : 0.0, op.maxAbsMultiplier, nan, op.residual,
                               static_cast<double>(op.iterations), op.corner ? 1.0 : 0.0,
                               static_cast<double>(orbitIndex), std::abs(op.trivial - 1.0)});
        branches.addRow({branchName}, row);
        branches.flush();
        for (int k = 0; k < op.multipliers.size(); ++k) {
            const auto mu = op.multipliers[k];
            multipliers.addRow({static_cast<double>(orbitIndex), op.p, static_cast<double>(k),
                                mu.real(), mu.imag(), std::abs(mu),
                                op.neutralMultiplier[static_cast<std::size_t>(k)] ? 1.0 : 0.0});
        }
        multipliers.flush();
        char line[256];
        std::snprintf(line, sizeof line,
                      "%s %3d%s: %7.3f m/s  period %.4f s  %s +-%.3f mm  %s  |mu| %.4f  "
                      "%d Newton  wall %.0f s",
                      branchName.c_str(), orbitIndex, op.corner ? " (corner)" : "", op.p,
                      op.period_s, layout.name(lat).c_str(), halfRangeOf(rec, lat) * 1e3,
                      op.stable ? "stable  " : "UNSTABLE", op.maxAbsMultiplier, op.iterations,
                      elapsed());
        say(line);
        ++orbitIndex;
        if (maxLat < 0.02 * startAmplitude) {
            shrankOntoEquilibrium = true;
            return "the cycle has shrunk to " + fmt("%.3f", maxLat * 1e3) +
                   " mm (2 % of the first): it joins the equilibrium at the Hopf point";
        }
        return {};
    };

    double startSpeed = from;
    Eigen::VectorXd startY = sc.y0;
    double startT = sc.period_s;
    // The report of a cycle branch (its fold, files, plots, summary lines).
    auto finishReport = [&](const ContinuationResult& cr, const std::string& kind) {
        const bool quasiStatic = kind == "cycle-quasi-static";
        rep.json["reported_branch"] = kind;
        rep.stopReason = cr.stopReason;
        rep.foldFound = cr.foldFound;
        rep.fold_mps = cr.foldP;
        rep.failed = cr.failed && !cr.foldFound;
        rep.endsAtHopf = shrankOntoEquilibrium && !cr.foldFound;
        nlohmann::json events = nlohmann::json::array();
        for (const BranchEvent& e : cr.events) {
            events.push_back(
                {{"kind", e.kind}, {"speed_mps", e.p}, {"description", e.description}});
            if (e.kind != "fold") rep.lines.push_back("note: " + e.description);
        }
        rep.json["events"] = events;
        rep.json["cycle"] = {{"points", cr.points.size()},
                             {"stop_reason", cr.stopReason},
                             {"failed", cr.failed},
                             {"start_speed_mps", startSpeed},
                             {"start_period_s", cr.points.front().period_s}};
        if (cr.foldFound) {
            rep.foldFrequency_Hz = 1.0 / cr.foldOrbit.period_s;
            writeStateCsv(dir + "/fold_state.csv", layout, cr.foldOrbit.y0);
            const TrajectoryRecorder rec =
                recordOrbit(recModel, recIntegrator, base, cr.foldOrbit, 200);
            double maxLat = 0;
            for (const WheelsetInfo& w : layout.wheelsets)
                maxLat = std::max(maxLat, halfRangeOf(rec, w.lateral));
            rep.json["fold_amplitude_m"] = maxLat;
            rep.foldState = cr.foldOrbit.y0;
            rep.foldAmplitude_m = maxLat;
            rep.json["fold"] = {{"found", true},
                                {"speed_mps", cr.foldP},
                                {"orbit_speed_mps", cr.foldOrbit.p},
                                {"period_s", cr.foldOrbit.period_s},
                                {"frequency_Hz", rep.foldFrequency_Hz},
                                {"amplitude_m", maxLat},
                                {"scatter_mps", cr.foldScatter},
                                {"at_branch_end", cr.foldAtEnd},
                                {"confirmed_after_mps", cs.foldConfirm}};
        } else {
            rep.json["fold"] = {{"found", false}};
        }
        rep.json["wall_time_s"] = elapsed();
        writeFileAtomically(dir + "/bifurcation.json", rep.json.dump(2) + "\n");
        branches.flush();
        multipliers.flush();

        if (o.plots && gnuplotAvailable()) {
            double ramp = std::nan("");
            std::string label;
            const std::string rampFile =
                o.rampResult.empty() ? dir + "/critical_speed.json" : o.rampResult;
            std::ifstream in(rampFile);
            if (in) {
                try {
                    const nlohmann::json j = nlohmann::json::parse(in);
                    if (j.contains("nonlinear") && j["nonlinear"].value("found", false) &&
                        j["nonlinear"].contains("speed_mps")) {
                        ramp = j["nonlinear"]["speed_mps"].get<double>();
                        label = "ramp " + fmt("%.2f", ramp) + " m/s at " +
                                fmt("%.2g", j["nonlinear"].value("rate_mps2", 0.0)) + " m/s^2";
                    }
                } catch (const std::exception&) {
                    if (!o.rampResult.empty())
                        throw InputError(rampFile, 0, "not a critical_speed.json of bogie");
                }
            } else if (!o.rampResult.empty()) {
                throw InputError(rampFile, 0, "cannot read the ramp result");
            }
            plotDiagram(dir, rep, ramp, label, stableCol);
            // Phase portraits: up to 8 orbits spread along the branch.
            const int latCol = 1 + static_cast<int>(std::find(layout.outputOrder().begin(),
                                                              layout.outputOrder().end(), lat) -
                                                    layout.outputOrder().begin());
            const int yaw = layout.wheelsets.front().yaw;
            const int yawCol = 1 + static_cast<int>(std::find(layout.outputOrder().begin(),
                                                              layout.outputOrder().end(), yaw) -
                                                    layout.outputOrder().begin());
            std::vector<PlotSeries> series;
            const std::size_t nOrb = orbitFiles.size();
            const std::size_t every = std::max<std::size_t>(1, nOrb / 8);
            for (std::size_t k = 0; k < nOrb; k += every) {
                const OrbitFile& op = orbitFiles[k];
                series.push_back({dir + "/" + op.name,
                                  "($" + std::to_string(latCol + 1) + "*1e3):($" +
                                      std::to_string(yawCol + 1) + "*1e3)",
                                  fmt("%.2f m/s", op.p) + (op.stable ? "" : " (unstable)")});
            }
            linePlot(dir + "/orbits.png",
                     "Hunting cycles along the branch: " + layout.name(lat) + " against " +
                         layout.name(yaw),
                     layout.name(lat) + " [mm]", layout.name(yaw) + " [mrad]", series,
                     "set datafile separator ','\nset key outside right");
        }

        rep.lines.push_back("cycle branch: " + std::to_string(cr.points.size()) +
                            " orbits; it ends because " + cr.stopReason);
        if (cr.foldFound) {
            rep.lines.push_back(
                "fold: " + fmt("%.3f", cr.foldP) + " m/s, the branch's lowest speed" +
                (cr.foldAtEnd ? " and its end (no step beyond it converged)"
                              : ", confirmed by following the branch back " +
                                    fmt("%.2f", cs.foldConfirm) + " m/s") +
                "; computed points within " + fmt("%.2f", cs.foldConfirm) + " m/s of it span " +
                fmt("%.3f", cr.foldScatter) + " m/s; period " + fmt("%.4f", cr.foldOrbit.period_s) +
                " s (" + fmt("%.3f", rep.foldFrequency_Hz) + " Hz)");
        }
        if (!hopfBranchLine.empty()) rep.lines.push_back(hopfBranchLine);
        if (rep.hopfFound) {
            rep.lines.push_back("Hopf point: " + fmt("%.2f", rep.hopf_mps) + " m/s (" +
                                fmt("%.3f", rep.hopfFrequency_Hz) + " Hz)");
        } else {
            rep.lines.push_back("Hopf point: not found between " + fmt("%.2f", to) + " and " +
                                fmt("%.2f", from) + " m/s");
        }
        if (cr.foldFound) {
            rep.lines.push_back("fold of the hunting cycle (nonlinear critical speed): " +
                                fmt("%.2f", rep.fold_mps) + " m/s" +
                                (quasiStatic ? " (" + slavedNames +
                                                   " quasi-static: modes without damping of "
                                                   "their own, see bifurcation.json)"
                                             : ""));
        } else {
            rep.lines.push_back(
                "fold of the hunting cycle (nonlinear critical speed): not found (" +
                cr.stopReason + ")");
        }
    };

    // Phase A (the default when the vehicle has undamped modes): the branch of the model with
    // those modes on their quasi-static manifold (smooth, fast to follow) from the start speed to
    // its fold. Phase B: the full model from 2 m/s above that fold (or from the start speed)
    // through its own fold onto the unstable branch: the reported fold.
    std::vector<int> neutralPositions;
    for (int j : layout.positions())
        if (cs.neutral[static_cast<std::size_t>(j)]) neutralPositions.push_back(j);
    const bool phaseA = !neutralPositions.empty();
    auto startFailure = [&](const std::string& what, double v) {
        rep.failed = true;
        rep.stopReason = what + " at " + fmt("%.2f", v) + " m/s";
        writeFileAtomically(dir + "/bifurcation.json", rep.json.dump(2) + "\n");
        return SolverError("bifurcation: " + rep.stopReason);
    };
    // The orbit through the settled state. A settled simulation ends on an attractor, whose
    // orbit is stable; an unstable one means the run was still lingering near an unstable cycle
    // (measured on the report's bogie at 130 m/s: after 10 s q1 swings 5.03 mm near the
    // symmetric cycle, multiplier 1.16, and reaches the attractor, 5.16 mm, by 19 s). Then the
    // run goes on by settle_s and the orbit is solved again, up to kSettleRetries times.
    constexpr int kSettleRetries = 3;
    auto solveStart = [&](const ContinuationSettings& settings, double v) {
        for (int attempt = 0;; ++attempt) {
            OrbitPoint o0;
            try {
                o0 = solveOrbit(workers, v, sc.y0, sc.period_s, settings, -1.0);
            } catch (const SolverError& e) {
                throw startFailure(e.what(), v);
            }
            if (o0.stable || attempt == kSettleRetries) {
                rep.json["start_settle_retries"] = attempt;
                if (!o0.stable)
                    say("the start orbit is still unstable (|mu| " +
                        fmt("%.4f", o0.maxAbsMultiplier) + ") after " + std::to_string(attempt) +
                        " more settling runs: continuing from it");
                return o0;
            }
            say("the orbit through the settled state is unstable (|mu| " +
                fmt("%.4f", o0.maxAbsMultiplier) +
                "): the run was near an unstable cycle, not on the attractor; settling " +
                fmt("%.1f", settle) + " s more ...");
            StartCycle more = settleAt(v, sc.y0);
            if (!more.found) throw startFailure("settling further: " + more.message, v);
            sc = more;
            say("cycle found: period " + fmt("%.4f", sc.period_s) + " s, " + layout.name(lat) +
                " +-" + fmt("%.3f", sc.amplitude_m * 1e3) + " mm");
        }
    };
    // The unstable branch from the Hopf point (subcritical case, a full run: not with
    // --stop-at-fold): the small cycle along the critical eigenvector (a fifth of the fold's
    // amplitude of the leading wheelset's lateral, at the phase where it crosses the section
    // outwards), continued down in speed towards the fold, as far as it converges. From the fold
    // itself the branch does not turn onto it: in flange contact the fold is a corner (measured on
    // the report's bogie: the steps past 53.6 m/s zig-zag between stable and unstable points
    // there).
    auto unstableFromHopf = [&](const ContinuationSettings& settings, const std::string& name,
                                bool slaved, const OrbitPoint& foldOrbit) {
        if (o.stopAtFold || !rep.hopfFound || !rep.foldFound || rep.fold_mps > rep.hopf_mps - 1.0)
            return;
        OperatingPoint op = base;
        op.speed_mps = rep.hopf_mps;
        const EigenPoint* guess = nullptr;
        for (const EigenPoint& e : lin.result.scan)
            if (!guess ||
                std::abs(e.speed_mps - rep.hopf_mps) < std::abs(guess->speed_mps - rep.hopf_mps))
                guess = &e;
        const EigenPoint h = analyseSpeed(*m.model, op, guess->equilibrium.y);
        const std::optional<Mode> mode = leastDampedHunting(h.modes);
        nlohmann::json j = {{"branch", name}};
        std::string line = "unstable branch from the Hopf point: ";
        if (!mode || !h.equilibrium.converged || std::abs(mode->shape[lat]) == 0.0) {
            line += "not started (no hunting mode at the Hopf point)";
        } else {
            const std::complex<double> v = mode->shape[lat];
            const double theta = -0.5 * M_PI - std::arg(v);
            // [m] of the leading wheelset's lateral: a fifth of the fold's (the unstable cycle
            // grows from zero at the Hopf point to the fold's amplitude; measured at R = 2000 m,
            // a start of 0.5 mm, twice the fold's, converged onto the stable branch instead)
            const double amplitude = std::max(
                2e-5,
                0.2 * halfRangeOf(recordOrbit(recModel, recIntegrator, base, foldOrbit, 200), lat));
            Eigen::VectorXd shift(layout.size());
            for (int k = 0; k < layout.size(); ++k)
                shift[k] =
                    amplitude / std::abs(v) * (mode->shape[k] * std::polar(1.0, theta)).real();
            shift[lat] = 0;
            const double T = 2 * M_PI / std::abs(mode->lambda.imag());
            for (auto& w : shooting) w->setSlaved(slaved ? neutralPositions : std::vector<int>{});
            branchName = name;
            lastAmplitude = 0;
            say("the unstable cycle from the Hopf point " + fmt("%.2f", rep.hopf_mps) + " m/s ...");
            ContinuationSettings su = settings;
            su.stopAtFold = true;
            su.sectionValue = h.equilibrium.y[lat];
            try {
                const OrbitPoint first =
                    solveOrbitAlong(workers, rep.hopf_mps, h.equilibrium.y, shift, T, su, -1.0);
                const ContinuationResult rh = continueOrbit(workers, first, su);
                const OrbitPoint* low = &rh.points.front();
                for (const OrbitPoint& q : rh.points)
                    if (q.p < low->p) low = &q;
                line += std::to_string(rh.points.size()) + " orbits from " +
                        fmt("%.2f", rh.points.front().p) + " down to " + fmt("%.2f", low->p) +
                        " m/s; it ends because " + rh.stopReason;
                j["points"] = rh.points.size();
                j["lowest_speed_mps"] = low->p;
                j["stop_reason"] = rh.stopReason;
                j["fold_found"] = rh.foldFound;
                if (rh.foldFound) j["fold_speed_mps"] = rh.foldP;
            } catch (const SolverError& e) {
                line += std::string("its first orbit did not converge: ") + e.what();
                j["stop_reason"] = e.what();
            }
            for (auto& w : shooting) w->setSlaved({});
        }
        rep.json["unstable_from_hopf"] = j;
        hopfBranchLine = line;
        say(line);
    };
    if (phaseA) {
        ContinuationSettings ca = cs;
        ca.neutral.clear();
        ca.monitored.assign(static_cast<std::size_t>(layout.size()), true);
        for (int j = 0; j < layout.size(); ++j)
            if (cs.neutral[static_cast<std::size_t>(j)])
                ca.monitored[static_cast<std::size_t>(j)] = false;
        ca.stopAtFold = true;  // each fold is checked; the whole diagram goes on after the loop
        for (auto& w : shooting) w->setSlaved(neutralPositions);
        branchName = "cycle-quasi-static";
        say("phase A: the branch with the undamped modes quasi-static, from " + fmt("%.2f", from) +
            " m/s to its fold (" + std::to_string(o.threads) + " threads) ...");
        // Where the followed cycle loses stability without a fold (a real multiplier leaves the
        // unit circle while the speed still falls: a branch point, or a grazing of the flange or
        // a kink of the table, where a multiplier jumps), the attractor a falling speed follows
        // jumps to another cycle: found by simulation kJumpBelow_mps lower from the last stable
        // orbit, and followed from there (up to kMaxJumps times). Measured on the report's
        // bogie: the cycle from 130 m/s loses stability at 93.3 m/s (|mu| 0.98 -> 1.16 -> 5.7
        // within 0.3 m/s, q1 7.36 mm) and the motion settles on a cycle of 7.27 mm, the one that
        // goes on to the fold.
        constexpr double kJumpBelow_mps = 0.5;
        constexpr int kMaxJumps = 4;
        const std::string lossPrefix = "the cycle loses stability without a fold";
        OrbitPoint previous;
        bool havePrevious = false;
        bool detectLoss = false;  // on the attractor's branch only (not from the Hopf point)
        bool skipFirst = false;   // a branch resumed from a recorded point
        StartCycle jumpTo;        // the cycle the motion settles on after a loss
        double jumpSpeed = 0;
        const auto recordPoint = ca.onPoint;
        ca.onPoint = [&](const OrbitPoint& op) -> std::string {
            if (skipFirst) {
                skipFirst = false;
                return {};
            }
            std::string why = recordPoint(op);
            const OrbitPoint before = previous;
            const bool had = havePrevious;
            previous = op;
            havePrevious = true;
            if (!detectLoss || !why.empty() || !had || !before.stable || op.stable ||
                !(op.p < before.p))
                return why;
            std::complex<double> lead = 0;
            for (int k = 0; k < op.multipliers.size(); ++k)
                if (!op.neutralMultiplier[static_cast<std::size_t>(k)]) {
                    lead = op.multipliers[k];
                    break;
                }
            if (std::abs(lead.imag()) > 1e-9 * std::abs(lead)) return why;  // a torus: stays
            const std::string loss = lossPrefix + " at " + fmt("%.3f", op.p) + " m/s (|mu| " +
                                     fmt("%.4f", std::abs(lead)) + ", real; stable at " +
                                     fmt("%.3f", before.p) + " m/s)";
            jumpSpeed = op.p - kJumpBelow_mps;
            say(loss + ": settling at " + fmt("%.2f", jumpSpeed) +
                " m/s from the last stable orbit ...");
            jumpTo = settleAt(jumpSpeed, before.y0);
            if (!jumpTo.found) {
                // No other attractor below (the motion decays: measured at the fold of the
                // report's bogie with contact damping, where the stability changes 0.01 m/s
                // before the branch turns): the branch is followed on, through its fold.
                say("  no cycle there (" + jumpTo.message + "): the branch goes on");
                return why;
            }
            return loss;
        };
        ContinuationResult ra;
        OrbitPoint a0 = solveStart(ca, from);
        detectLoss = true;
        for (int jump = 0;; ++jump) {
            havePrevious = false;
            const ContinuationResult part = continueOrbit(workers, a0, ca);
            const std::vector<OrbitPoint> before = ra.points;
            ContinuationResult merged = part;
            merged.points = before;
            merged.points.insert(merged.points.end(), part.points.begin(), part.points.end());
            merged.events = ra.events;
            merged.events.insert(merged.events.end(), part.events.begin(), part.events.end());
            ra = merged;
            const bool lost = part.stopReason.rfind(lossPrefix, 0) == 0 && part.points.size() >= 2;
            std::string why = part.stopReason;
            if (!lost && part.foldFound && jump < kMaxJumps) {
                // A fold is where the attractor ends only if nothing hunts below it: measured
                // on the report's bogie with contact damping, from 130 m/s the branch turned at a
                // corner at 54.22 m/s while the cycles go on down to 53.61 m/s (from 55 m/s) and
                // a ramp at -0.02 m/s per s collapses at 53.54.
                jumpSpeed = part.foldP - kJumpBelow_mps;
                say("checking the fold at " + fmt("%.3f", part.foldP) + " m/s: simulating at " +
                    fmt("%.2f", jumpSpeed) + " m/s from its orbit ...");
                jumpTo = settleAt(jumpSpeed, part.foldOrbit.y0);
                rep.json["fold_check"] = {{"fold_speed_mps", part.foldP},
                                          {"speed_mps", jumpSpeed},
                                          {"hunting", jumpTo.found},
                                          {"message", jumpTo.message}};
                if (!jumpTo.found) {
                    say("  the motion decays (" + jumpTo.message + "): the fold stands");
                    break;
                }
                why = "the fold at " + fmt("%.3f", part.foldP) +
                      " m/s is not where the attractor ends (a corner of the branch)";
            } else if (!lost) {
                break;
            }
            if (jump == kMaxJumps) {
                ra.stopReason = why + "; no more jumps (" + std::to_string(kMaxJumps) + " done)";
                break;
            }
            const double v = jumpSpeed;
            const StartCycle kept = sc;
            sc = jumpTo;
            say("the attractor jumps: at " + fmt("%.2f", v) +
                " m/s the motion settles on a cycle of " + layout.name(lat) + " +-" +
                fmt("%.3f", sc.amplitude_m * 1e3) + " mm");
            ra.events.push_back({"jump", v, part.points.back().p,
                                 why + "; the motion settles at " + fmt("%.2f", v) +
                                     " m/s on a cycle of " + layout.name(lat) + " +-" +
                                     fmt("%.3f", sc.amplitude_m * 1e3) + " mm"});
            try {
                a0 = solveStart(ca, v);
            } catch (const SolverError& e) {
                if (lost) throw;
                // the motion below the fold was still decaying, not on a cycle: the fold stands
                say(std::string("  no orbit there (") + e.what() + "): the fold stands");
                rep.failed = false;
                rep.stopReason.clear();
                sc = kept;
                ra.events.pop_back();
                break;
            }
        }
        detectLoss = false;
        if (!o.exact && !o.stopAtFold && ra.foldFound) {
            // the whole diagram: on from the fold's branch past it (its last point recorded)
            skipFirst = true;
            ContinuationSettings past = ca;
            past.stopAtFold = false;
            const ContinuationResult rest = continueOrbit(workers, ra.points.back(), past);
            ra.points.insert(ra.points.end(), rest.points.begin() + 1, rest.points.end());
            for (const BranchEvent& e : rest.events)
                if (e.kind != "fold") ra.events.push_back(e);
            ra.stopReason = rest.stopReason;
            ra.failed = rest.failed;
        }
        for (auto& w : shooting) w->setSlaved({});
        rep.json["quasi_static"] = {{"fold_found", ra.foldFound},
                                    {"fold_speed_mps", ra.foldP},
                                    {"points", ra.points.size()},
                                    {"stop_reason", ra.stopReason}};
        if (!ra.foldFound) {
            rep.failed = true;
            rep.endsAtHopf = shrankOntoEquilibrium;
            rep.stopReason = "the quasi-static branch ended before its fold: " + ra.stopReason;
            rep.lines.push_back("cycle branch (contact modes quasi-static): " +
                                std::to_string(ra.points.size()) + " orbits; " + ra.stopReason);
            writeFileAtomically(dir + "/bifurcation.json", rep.json.dump(2) + "\n");
            return rep;
        }
        if (o.exact)
            rep.lines.push_back("fold of the branch with the undamped modes quasi-static: " +
                                fmt("%.3f", ra.foldP) + " m/s (" +
                                std::to_string(ra.points.size()) +
                                " orbits; an approximation used to reach the fold region)");
        if (!o.exact) {
            rep.foldFound = ra.foldFound;  // unstableFromHopf needs it before finishReport
            rep.fold_mps = ra.foldP;
            unstableFromHopf(ca, "cycle-quasi-static-from-hopf", true, ra.foldOrbit);
            finishReport(ra, "cycle-quasi-static");
            return rep;
        }
        // Restart: the last point before the fold at least 2 m/s above it.
        const OrbitPoint* pick = &ra.points.front();
        for (const OrbitPoint& q : ra.points) {
            if (q.p < ra.foldP + 2.0) break;
            pick = &q;
        }
        startSpeed = pick->p;
        startY = pick->y0;
        startT = pick->period_s;
        branchName = "cycle";
    }
    OrbitPoint start;
    if (phaseA) {
        try {
            start = solveOrbit(workers, startSpeed, startY, startT, cs, -1.0);
        } catch (const SolverError& e) {
            throw startFailure(e.what(), startSpeed);
        }
    } else {
        start = solveStart(cs, from);
    }
    say((phaseA ? "phase B: the full model from " : "continuation from ") +
        fmt("%.2f", startSpeed) + " m/s (" + std::to_string(o.threads) + " threads) ...");
    const ContinuationResult cr = continueOrbit(workers, start, cs);
    rep.foldFound = cr.foldFound;  // unstableFromHopf needs it before finishReport
    rep.fold_mps = cr.foldP;
    unstableFromHopf(cs, "cycle-from-hopf", false, cr.foldOrbit);
    finishReport(cr, "cycle");
    return rep;
}

}  // namespace bogie
