#include "bogie/jobs/stability_jobs.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <memory>
#include <sstream>

#include "bogie/analysis/signal.h"
#include "bogie/common/atomic_file.h"
#include "bogie/common/errors.h"
#include "bogie/common/format.h"
#include "bogie/common/names.h"
#include "bogie/io/csv_writer.h"
#include "bogie/io/result_writer.h"

namespace bogie {

HuntingDetector huntingDetectorOf(const Scenario& s, const StateLayout& layout) {
    HuntingDetector d;
    d.threshold_m = s.analysis.threshold_m;
    d.window_s = s.analysis.window_s;
    if (!s.analysis.huntingCoordinate.empty()) {
        const int i = layout.findCoordinate(s.analysis.huntingCoordinate);
        if (i < 0)
            throw InputError(s.source, 0,
                             "key 'analysis.hunting_coordinate': '" + s.analysis.huntingCoordinate +
                                 "' is not a coordinate of the model (" +
                                 didYouMean(s.analysis.huntingCoordinate, layout.columnNames()) +
                                 ")");
        d.coordinates = {i};
    }
    return d;
}

namespace {

std::string fmt(const char* f, double v) { return formatNumber(f, v); }

OperatingProgram constantProgram(const Scenario& s) {
    OperatingProgram p;
    p.start = s.program().start;
    return p;
}

HuntingBand bandOf(const Scenario& s) {
    return HuntingBand{s.analysis.bandMin_Hz, s.analysis.bandMax_Hz, s.analysis.huntingEnergyShare};
}

}  // namespace

std::string describePoint(const Scenario& s) {
    std::ostringstream o;
    o << "V = " << s.speed_mps << " m/s, ";
    if (s.radius_m) {
        o << "R = " << *s.radius_m << " m";
    } else {
        o << "straight track";
    }
    o << ", superelevation " << s.superelevation_deg << " deg";
    return o.str();
}

std::vector<std::string> equilibriumColumns(const StateLayout& layout) {
    std::vector<std::string> c{"radius_m", "speed_mps", "superelevation_deg"};
    for (int i : layout.positions()) c.push_back(layout.name(i) + "_" + layout[i].unit);
    for (const WheelsetInfo& w : layout.wheelsets) c.push_back("ideal_yaw_" + w.name + "_rad");
    for (const char* k :
         {"residual", "iterations", "hunting_real_part_per_s", "hunting_frequency_Hz", "stable",
          "settling_amplitude_m", "settling_frequency_Hz"})
        c.push_back(k);
    return c;
}

std::vector<double> equilibriumRow(const Scenario& s, const StateLayout& layout,
                                   const EquilibriumPoint& e) {
    const StateVector& y = e.equilibrium.y;
    const double R = s.radius_m ? *s.radius_m : 0.0;  // 0 = straight track
    const double kappa = s.radius_m ? 1.0 / *s.radius_m : 0.0;
    const double re = e.leastDamped ? e.leastDamped->lambda.real() : std::nan("");
    const double f = e.leastDamped ? e.leastDamped->frequency_Hz : std::nan("");
    std::vector<double> row{R, s.speed_mps, s.superelevation_deg};
    for (int i : layout.positions()) row.push_back(y[i]);
    for (const WheelsetInfo& w : layout.wheelsets) row.push_back(-w.radialYawLever_m * kappa);
    row.insert(row.end(),
               {e.equilibrium.residualNorm, static_cast<double>(e.equilibrium.iterations), re, f,
                (e.leastDamped && re < 0 && !e.growingOther) ? 1.0 : 0.0, e.settlingAmplitude_m,
                e.settlingFrequency_Hz});
    return row;
}

namespace {
// The wheelset whose lateral displacement swings most over [t0, t1] of a recording: its half
// range [m] and its state index (the hunting measure, nonlinear_critical.h).
std::pair<double, int> largestLateralSwing(const TrajectoryRecorder& rec, const StateLayout& l,
                                           double t0, double t1) {
    std::pair<double, int> best{0.0, l.wheelsets.empty() ? 0 : l.wheelsets.front().lateral};
    for (const WheelsetInfo& w : l.wheelsets) {
        const double a = halfRange(rec.t, rec.series(w.lateral), t0, t1);
        if (std::isnan(a)) return {a, w.lateral};
        if (a > best.first) best = {a, w.lateral};
    }
    return best;
}
}  // namespace

EquilibriumPoint settleAndSolve(ModelSetup& m, const Scenario& s, const StateVector& y0,
                                bool seedIsEquilibrium) {
    requireConstantTrack(s, "an equilibrium");
    EquilibriumPoint p;
    m.model->setProgram(constantProgram(s));
    bool done = false;
    if (seedIsEquilibrium) {
        try {
            p.equilibrium = findEquilibrium(*m.model, 0.0, y0);
            done = true;
        } catch (const SolverError&) {
        } catch (const DerailmentError&) {
        }
    }
    if (!done) {
        // The settling run only seeds Newton. The reference model's explicit solver (erk, the
        // default) follows a growing mode faithfully, and where the equilibrium is unstable the run
        // leaves it (measured: R = 500 m, 4 deg, 50 m/s, a 23 Hz wheelset yaw mode with Re +125
        // 1/s: erk ends in a 12.7 Hz, 0.09 mm oscillation about 7.3 mm, where Newton does not
        // converge). BDF, whose steps grow while the motion settles, damps such a mode numerically
        // and comes to rest near the equilibrium, stable or not: the settling run of the reference
        // model is BDF's, at the scenario's tolerances (smoothFlowIntegrator).
        std::unique_ptr<TimeIntegrator> settler;
        TimeIntegrator& integrator = smoothFlowIntegrator(m, settler);
        TrajectoryRecorder rec;
        const SimulationResult r =
            runSimulation(*m.model, integrator, 0.0, y0, s.endTime_s, s.outputStep_s, &rec);
        if (r.derailed) throw SolverError("the settling run derailed: " + r.derailmentMessage);
        if (r.solverFailed) throw SolverError("the settling run failed: " + r.solverMessage);
        p.settle_s = r.tEnd_s;
        const StateLayout& layout = m.model->layout();
        const double t1 = r.tEnd_s, t0 = std::max(0.0, t1 - 1.0);  // the run's last second
        // the largest lateral swing of the last second (amplitude, state index)
        const auto [a, i] = largestLateralSwing(rec, layout, t0, t1);
        p.settlingAmplitude_m = a;
        p.settlingCoordinate = layout.name(i);
        p.settlingFrequency_Hz = crossingFrequency(rec.t, rec.series(i), t0, t1);
        if (t0 > 0)
            p.settlingAmplitudeBefore_m =
                largestLateralSwing(rec, layout, std::max(0.0, t0 - 1.0), t0).first;
        m.model->setProgram(constantProgram(s));
        try {
            p.equilibrium = findEquilibrium(*m.model, 0.0, r.finalState);
        } catch (const SolverError& e) {
            // Say what the settling run ended in: a persisting oscillation means there is no
            // stable steady state to converge to (a limit cycle, e.g. chatter at a contact jump).
            if (!(a > 1e-6)) throw;
            // ... or that the run left an unstable equilibrium and oscillates about it: Newton
            // once more from the state averaged over the last second (measured: R = 500 m,
            // 4 deg, 50 m/s, a 23 Hz mode with Re +125 1/s, the run ends in a 12.7 Hz, 0.09 mm
            // oscillation about 7.30 mm; Newton from its mean converges to the equilibrium at
            // 7.36 mm, from its end it may not).
            StateVector average = StateVector::Zero(r.finalState.size());
            int count = 0;
            for (std::size_t k = 0; k < rec.t.size(); ++k)
                if (rec.t[k] >= t0) average += rec.y[k], ++count;
            bool converged = false;
            if (count > 0) {
                average /= count;  // (its component i is the mean the message below quotes)
                try {
                    p.equilibrium = findEquilibrium(*m.model, 0.0, average);
                    converged = true;
                } catch (const SolverError&) {
                } catch (const DerailmentError&) {
                }
            }
            if (!converged)
                throw SolverError(
                    std::string(e.what()) +
                    ". The settling run still oscillates at its end: " + p.settlingCoordinate +
                    " +-" + fmt("%.3f", a * 1e3) + " mm at " + fmt("%.1f", p.settlingFrequency_Hz) +
                    " Hz about " + fmt("%.2f", average[i] * 1e3) +
                    " mm over the last second, so there is probably no stable steady "
                    "state here (a limit cycle)");
        }
    }
    const std::vector<Mode> modes =
        computeModes(finiteDifferenceJacobian(*m.model, 0.0, p.equilibrium.y),
                     modalWeightsOf(*m.model), bandOf(s));
    p.leastDamped = leastDampedHunting(modes);
    for (const Mode& md : modes) {
        // Growing with a damping ratio below -0.1 %. Slower growth is marginal: the reference
        // model's undamped wheelset contact modes (230-280 Hz) reach Re of +0.1 to +0.4 1/s in
        // curves (damping ratio -2e-4), ringing at um amplitude without changing the vehicle's
        // motion; they are noted, not called instability (and the neutral frame pitch is neither).
        if (md.huntingCandidate || md.lambda.imag() < 0 || !(md.lambda.real() > 0)) continue;
        const bool grows = md.lambda.real() > 1e-3 * std::abs(md.lambda);
        std::optional<Mode>& slot = grows ? p.growingOther : p.marginalOther;
        if (!grows && !(md.lambda.real() > 1e-6 * std::max(1.0, std::abs(md.lambda)))) continue;
        if (!slot || md.lambda.real() > slot->lambda.real()) slot = md;
    }
    return p;
}

std::string stabilityVerdict(const EquilibriumPoint& e, const StateLayout& layout) {
    if (e.leastDamped && e.leastDamped->lambda.real() >= 0) return "UNSTABLE (hunting)";
    if (e.growingOther) {
        const Mode& g = *e.growingOther;
        return "UNSTABLE (a non-hunting mode grows: dominant " + layout.name(g.dominantState) +
               ", " + fmt("%.2f", g.frequency_Hz) + " Hz, Re " + fmt("%+.4g", g.lambda.real()) +
               " 1/s)";
    }
    if (!e.leastDamped) return "no hunting mode found";
    if (e.settlingAmplitude_m > kSettlingHuntingAmplitude_m &&
        std::isnan(e.settlingAmplitudeBefore_m)) {
        return "linearly stable; the settling run (" + fmt("%.3g", e.settle_s) +
               " s) is too short to tell a hunting attractor from the transient (" +
               e.settlingCoordinate + " moves " + fmt("%.2f", e.settlingAmplitude_m * 1e3) +
               " mm in its last second): settle longer (end_time_s)";
    }
    if (e.settlingAmplitude_m > kSettlingHuntingAmplitude_m &&
        e.settlingAmplitude_m < 0.8 * e.settlingAmplitudeBefore_m) {
        return "linearly stable; the settling run has not settled (" + e.settlingCoordinate +
               " still oscillates at " + fmt("%.2f", e.settlingAmplitude_m * 1e3) +
               " mm, decaying): settle longer (end_time_s)";
    }
    if (e.settlingAmplitude_m > kSettlingHuntingAmplitude_m) {
        return "linearly stable; the settling run hunts at " +
               fmt("%.2f", e.settlingAmplitude_m * 1e3) + " mm, " +
               fmt("%.2f", e.settlingFrequency_Hz) +
               " Hz: a hunting attractor coexists (above the nonlinear critical speed)";
    }
    return "stable";
}

void printEquilibrium(std::ostream& o, const Scenario& s, const StateLayout& layout,
                      const EquilibriumPoint& e) {
    const StateVector& y = e.equilibrium.y;
    char b[512];
    o << "equilibrium at " << describePoint(s) << " (Newton, " << e.equilibrium.iterations
      << " iterations, residual " << e.equilibrium.residualNorm << ")\n";
    auto value = [&](int i) {  // mm or mrad
        std::snprintf(b, sizeof b, "%.4f", y[i] * 1e3);
        return std::string(b);
    };
    std::string lat = "wheelset lateral [mm]:", yaw = "wheelset yaw [mrad]:  ", ideal;
    for (const WheelsetInfo& w : layout.wheelsets) {
        lat += " " + w.name + " " + value(w.lateral) + ",";
        yaw += " " + w.name + " " + value(w.yaw) + ",";
        if (s.radius_m) {
            std::snprintf(b, sizeof b, " %s %.4f,", w.name.c_str(),
                          -w.radialYawLever_m / *s.radius_m * 1e3);
            ideal += b;
        }
    }
    o << lat.substr(0, lat.size() - 1) << "\n" << yaw.substr(0, yaw.size() - 1) << "\n";
    if (!ideal.empty()) o << "radial yaw [mrad]:    " << ideal.substr(0, ideal.size() - 1) << "\n";
    // every other coordinate, by name, in mm or mrad
    std::string rest;
    for (int i : layout.positions()) {
        bool wheelset = false;
        for (const WheelsetInfo& w : layout.wheelsets)
            wheelset = wheelset || i == w.lateral || i == w.yaw;
        if (wheelset) continue;
        rest += " " + layout.name(i) + " " + value(i) + (layout[i].unit == "m" ? " mm," : " mrad,");
    }
    if (!rest.empty()) o << "other coordinates:" << rest.substr(0, rest.size() - 1) << "\n";
    if (e.leastDamped) {
        std::snprintf(b, sizeof b, "least-damped hunting mode: %.4f %+.4fi 1/s (%.3f Hz): ",
                      e.leastDamped->lambda.real(), std::abs(e.leastDamped->lambda.imag()),
                      e.leastDamped->frequency_Hz);
        o << b << stabilityVerdict(e, layout) << "\n";
        if (e.marginalOther && !e.growingOther) {
            const Mode& g = *e.marginalOther;
            o << "note: a mode grows marginally (dominant " << layout.name(g.dominantState) << ", "
              << fmt("%.1f", g.frequency_Hz) << " Hz, Re " << fmt("%+.3g", g.lambda.real())
              << " 1/s, damping ratio " << fmt("%.1e", -g.dampingRatio)
              << " negative): below -0.1 % it is not counted as instability\n";
        }
    }
}

void writeStateCsv(const std::string& path, const StateLayout& layout, const StateVector& y) {
    std::string text;
    const auto cols = stateColumns(layout);
    for (std::size_t i = 0; i < cols.size(); ++i) text += (i ? "," : "") + cols[i];
    text += "\n0";
    char buf[40];
    for (int i : layout.outputOrder()) {
        std::snprintf(buf, sizeof buf, ",%.17g", y[i]);
        text += buf;
    }
    text += "\n";
    writeFileAtomically(path, text);
}

LinearCriticalReport linearCriticalSpeed(ModelSetup& m, const Scenario& s,
                                         const std::vector<double>& speeds,
                                         const ProgressCallback& progress) {
    requireConstantTrack(s, "the linear critical speed");
    if (speeds.empty()) throw InputError("linear critical speed: no speeds to scan");
    for (std::size_t i = 0; i < speeds.size(); ++i) {
        if (!(std::isfinite(speeds[i]) && speeds[i] > 0) ||
            (i > 0 && !(speeds[i] > speeds[i - 1]))) {
            throw InputError(
                "linear critical speed: the speeds must be positive, finite and "
                "increasing (speed " +
                std::to_string(i) + " is " + std::to_string(speeds[i]) + " m/s)");
        }
    }
    LinearCriticalReport rep;
    Scenario first = s;
    first.speed_mps = speeds.front();
    const EquilibriumPoint seed =
        settleAndSolve(m, first, StateVector::Zero(m.model->layout().size()), true);
    OperatingPoint base = s.program().start;
    rep.result = findLinearCriticalSpeed(*m.model, base, speeds, seed.equilibrium.y, bandOf(s),
                                         0.01, [&progress](double f) {
                                             if (progress) progress(f, 0);
                                         });
    rep.searched = speeds.size() > 1;
    if (!rep.result.found && !rep.searched) {
        rep.notFoundMessage = "one speed given (" + fmt("%g", speeds.front()) +
                              " m/s): eigenvalues only, no critical speed searched (give "
                              "start:step:end to search)";
    } else if (!rep.result.found) {
        auto re = [](const EigenPoint& e) {
            const auto md = leastDampedHunting(e.modes);
            return md ? md->lambda.real() : std::nan("");
        };
        std::ostringstream o;
        const double r0 = re(rep.result.scan.front());
        const double r1 = re(rep.result.scan.back());
        if (r0 >= 0) {
            o << "the hunting mode is already unstable at the first speed " << speeds.front()
              << " m/s (real part " << r0 << " 1/s); start the speed range lower";
        } else {
            o << "the least-damped hunting mode does not cross the imaginary axis between "
              << speeds.front() << " and " << speeds.back() << " m/s (real part " << r0 << " to "
              << r1 << " 1/s); widen the speed range (--speeds or analysis.speeds_mps)";
        }
        rep.notFoundMessage = o.str();
    }
    const auto& cr = rep.result.huntingCrossings;
    if (cr.size() > 1) {
        for (std::size_t i = 0; i < cr.size(); ++i)
            rep.crossingLines.push_back(
                "hunting crossing " + std::to_string(i + 1) + " of " + std::to_string(cr.size()) +
                ": " + fmt("%.2f", cr[i].speed_mps) + " m/s (" + fmt("%.3f", cr[i].frequency_Hz) +
                " Hz), wheelset lateral amplitude and phase: " +
                wheelsetShape(m.model->layout(), cr[i].shape));
    }
    return rep;
}

std::string wheelsetShape(const StateLayout& layout, const Eigen::VectorXcd& shape) {
    double largest = 0;
    for (const WheelsetInfo& w : layout.wheelsets)
        largest = std::max(largest, std::abs(shape[w.lateral]));
    const std::complex<double> ref = shape[layout.wheelsets.front().lateral];
    std::string out;
    for (const WheelsetInfo& w : layout.wheelsets) {
        const std::complex<double> z = shape[w.lateral];
        double phase = std::abs(ref) > 0 ? std::arg(z / ref) * 180.0 / M_PI : 0.0;
        if (phase <= -179.5) phase += 360;     // +-180 printed as 180
        if (std::abs(phase) < 0.5) phase = 0;  // no "-0"
        if (!out.empty()) out += ", ";
        out += layout.name(w.lateral) + " " + fmt("%.2f", std::abs(z) / largest) + " at " +
               fmt("%.0f", phase) + " deg";
    }
    return out;
}

void writeEigenFiles(const std::string& dir, const StateLayout& layout,
                     const LinearCriticalReport& r) {
    {
        CsvWriter all(dir + "/eigenvalues.csv",
                      {"speed_mps", "re_per_s", "im_rad_per_s", "frequency_Hz", "damping_ratio",
                       "mode", "hunting_candidate", "wheelset_energy_share", "branch", "dominant"});
        CsvWriter least(dir + "/least_damped.csv",
                        {"speed_mps", "re_per_s", "im_rad_per_s", "frequency_Hz", "damping_ratio",
                         "wheelset_energy_share", "branch", "dominant"});
        for (const EigenPoint& e : r.result.scan) {
            int idx = 0;
            for (const Mode& md : e.modes) {
                all.addRow(
                    {e.speed_mps, md.lambda.real(), md.lambda.imag(), md.frequency_Hz,
                     md.dampingRatio, static_cast<double>(idx++), md.huntingCandidate ? 1.0 : 0.0,
                     md.wheelsetEnergyShare, static_cast<double>(md.branch)},
                    {layout.name(md.dominantState)});
            }
            // One mode along the whole scan: the hunting branch (followed by MAC).
            if (const Mode* h = branchMode(e, r.result.huntingBranch)) {
                least.addRow(
                    {e.speed_mps, h->lambda.real(), std::abs(h->lambda.imag()), h->frequency_Hz,
                     h->dampingRatio, h->wheelsetEnergyShare, static_cast<double>(h->branch)},
                    {layout.name(h->dominantState)});
            }
        }
    }
    writeLayoutJson(dir, layout);
    nlohmann::json j;
    j["found"] = r.result.found;
    if (r.result.found) {
        j["linear_critical_speed_mps"] = r.result.speed_mps;
        j["frequency_Hz"] = r.result.frequency_Hz;
        j["tolerance_mps"] = 0.01;
    } else {
        j["message"] = r.notFoundMessage;
    }
    j["other_crossings"] = r.result.otherCrossings;
    j["hunting_crossings"] = nlohmann::json::array();
    for (const HuntingCrossing& c : r.result.huntingCrossings) {
        nlohmann::json w;
        double largest = 0;
        for (const WheelsetInfo& ws : layout.wheelsets)
            largest = std::max(largest, std::abs(c.shape[ws.lateral]));
        const std::complex<double> ref = c.shape[layout.wheelsets.front().lateral];
        for (const WheelsetInfo& ws : layout.wheelsets) {
            const std::complex<double> z = c.shape[ws.lateral];
            w[layout.name(ws.lateral)] = {{"relative_amplitude", std::abs(z) / largest},
                                          {"phase_deg", std::arg(z / ref) * 180.0 / M_PI}};
        }
        j["hunting_crossings"].push_back({{"speed_mps", c.speed_mps},
                                          {"frequency_Hz", c.frequency_Hz},
                                          {"branch", c.branch},
                                          {"wheelset_lateral", w}});
    }
    writeFileAtomically(dir + "/linear_critical_speed.json", j.dump(2) + "\n");
}

namespace {

// The wheelsets' lateral and yaw coordinates of a layout: the columns of the speed-reduction and
// step files (t_s, speed_mps, then each wheelset's lateral [m] and each one's yaw [rad]).
std::vector<int> wheelsetColumns(const StateLayout& l) {
    std::vector<int> c;
    for (const WheelsetInfo& w : l.wheelsets) c.push_back(w.lateral);
    for (const WheelsetInfo& w : l.wheelsets) c.push_back(w.yaw);
    return c;
}
std::vector<std::string> wheelsetColumnNames(const StateLayout& l) {
    std::vector<std::string> n{"t_s", "speed_mps"};
    for (int i : wheelsetColumns(l)) n.push_back(l.name(i) + "_" + l[i].unit);
    return n;
}

class WheelsetWriter : public SimulationObserver {
  public:
    WheelsetWriter(const std::string& path, const StateLayout& layout)
        : m_columns(wheelsetColumns(layout)), m_csv(path, wheelsetColumnNames(layout), 10) {}
    void onOutput(double t, const StateVector& y, const ContactOutput&,
                  const std::vector<std::pair<std::string, double>>&) override {
        m_row.assign({t, speed(t)});
        for (int i : m_columns) m_row.push_back(y[i]);
        m_csv.addRow(m_row);
    }
    /// The speed written with an output at time t.
    std::function<double(double)> speed;
    std::vector<int> m_columns;
    std::vector<double> m_row;
    CsvWriter m_csv;
};

}  // namespace

CriticalSpeedsReport criticalSpeeds(ModelSetup& m, const Scenario& s, const std::string& dir,
                                    bool linear, bool nonlinear, const ProgressCallback& progress) {
    requireConstantTrack(s, "a critical speed");
    CriticalSpeedsReport rep;
    rep.json["model"] = m.model->name();
    rep.json["integrator"] = m.integrator->name();
    if (linear) {
        const LinearCriticalReport lin =
            linearCriticalSpeed(m, s, parseRange(s.analysis.speeds, "analysis.speeds_mps"));
        if (!dir.empty()) writeEigenFiles(dir, m.model->layout(), lin);
        rep.linearFound = lin.result.found;
        rep.linearSpeed_mps = lin.result.speed_mps;
        rep.linearFrequency_Hz = lin.result.frequency_Hz;
        rep.json["linear"] = {{"found", lin.result.found},
                              {"speed_mps", lin.result.speed_mps},
                              {"frequency_Hz", lin.result.frequency_Hz}};
        if (lin.result.found) {
            rep.lines.push_back("linear critical speed: " + fmt("%.2f", lin.result.speed_mps) +
                                " m/s (" + fmt("%.3f", lin.result.frequency_Hz) + " Hz)");
        } else {
            rep.lines.push_back("linear critical speed: not found: " + lin.notFoundMessage);
        }
        for (const auto& c : lin.result.otherCrossings) rep.lines.push_back("note: " + c);
        for (const auto& c : lin.crossingLines) rep.lines.push_back(c);
    }
    if (!nonlinear) return rep;

    NonlinearSearchSettings ns;
    ns.start = s.program().start;
    if (s.analysis.startSpeed_mps) {
        ns.start.speed_mps = *s.analysis.startSpeed_mps;
    } else if (rep.linearFound) {
        ns.start.speed_mps = rep.linearSpeed_mps + 10.0;
    } else {
        throw InputError(s.source, 0,
                         "key 'analysis.start_speed_mps': needed for the nonlinear search when "
                         "the linear critical speed is not known (give --linear or a start speed "
                         "above it)");
    }
    ns.rate_mps2 = s.speedRate_mps2 != 0 ? s.speedRate_mps2 : -0.5;
    if (!(ns.rate_mps2 < 0)) {
        throw InputError(s.source, 0,
                         "key 'ramps.speed_mps.rate': the nonlinear search reduces the speed; "
                         "the rate must be negative (e.g. -0.5 m/s per s)");
    }
    ns.settle_s = s.analysis.settle_s;
    ns.minSpeed_mps = s.analysis.minSpeed_mps;
    ns.outputStep_s = s.outputStep_s;
    const StateLayout& layout = m.model->layout();
    ns.detector = huntingDetectorOf(s, layout);
    if (!dir.empty()) writeLayoutJson(dir, layout);
    StateVector y0 = initialState(s, layout);
    const int kick = layout.wheelsets.front().lateral;  // the leading wheelset's lateral
    if (y0.isZero()) y0[kick] = 1e-3;                   // a 1 mm kick to reach the attractor
    std::unique_ptr<WheelsetWriter> writer;
    // One search from y at ns.start, into a fresh deceleration.csv.
    auto search = [&](const StateVector& y) {
        if (!dir.empty()) {
            OperatingProgram p;
            p.start = ns.start;
            p.speedRate_mps2 = ns.rate_mps2;
            writer = std::make_unique<WheelsetWriter>(dir + "/deceleration.csv", layout);
            writer->speed = [p](double t) { return p.at(t).speed_mps; };
        }
        return findNonlinearCriticalSpeed(*m.model, *m.integrator, y, ns, writer.get(), progress);
    };
    NonlinearCriticalResult nl = search(y0);
    // Without a given start speed, a start 10 m/s above the linear critical speed may derail in a
    // curve: retry closer to it (3 m/s, then 1 m/s above). In sharp curves the attractor above the
    // linear critical speed can run into flange contact even 1 m/s above it (Fig. 5.21,
    // R = 800-1100 m). A subcritical bifurcation has its hunting attractor below the linear
    // critical speed too: then start there (2, 8, 20 m/s below), with a kick large enough (5 mm)
    // to leave the stable equilibrium's basin.
    if (!s.analysis.startSpeed_mps && rep.linearFound) {
        for (double offset : {3.0, 1.0, -2.0, -8.0, -20.0}) {
            if (!nl.deceleration.derailed || nl.huntingAtStart) break;
            const bool below = offset < 0;
            rep.lines.push_back("note: derailed on the attractor at " +
                                fmt("%.2f", ns.start.speed_mps) + " m/s; starting " +
                                fmt("%.0f", std::abs(offset)) +
                                (below ? " m/s below the linear critical speed with " +
                                             layout.name(kick) + "(0) = 5 mm"
                                       : " m/s above the linear critical speed"));
            ns.start.speed_mps = rep.linearSpeed_mps + offset;
            StateVector y = y0;
            if (below) y[kick] = std::max(y[kick], 5e-3);
            nl = search(y);
        }
    }
    if (writer) writer->m_csv.flush();
    if (!dir.empty()) {
        CsvWriter env(dir + "/envelope.csv", {"t_s", "speed_mps", "amplitude_m"});
        for (const auto& e : nl.envelope) env.addRow({e.t_s, e.speed_mps, e.amplitude_m});
    }
    rep.lines.push_back(
        "hunting amplitude (largest wheelset lateral half peak-to-peak) at the start speed " +
        fmt("%.2f", ns.start.speed_mps) + " m/s: " + fmt("%.3f", nl.startAmplitude_m * 1e3) +
        " mm");
    rep.rampRate_mps2 = ns.rate_mps2;
    rep.rampStartSpeed_mps = ns.start.speed_mps;
    if (nl.huntingAtStart) rep.rampStartState = nl.stateAtStart;
    rep.json["nonlinear"] = {
        {"start_speed_mps", ns.start.speed_mps},    {"rate_mps2", ns.rate_mps2},
        {"threshold_m", ns.detector.threshold_m},   {"window_s", ns.detector.window_s},
        {"start_amplitude_m", nl.startAmplitude_m}, {"found", nl.found}};
    if (!nl.huntingAtStart && rep.linearFound && !nl.deceleration.derailed &&
        !nl.deceleration.solverFailed && ns.start.speed_mps > rep.linearSpeed_mps) {
        // Above the linear critical speed the centre is unstable, yet the oscillation stays below
        // the threshold: a weak attractor growing out of the equilibrium, i.e. a supercritical Hopf
        // bifurcation; hunting starts at the linear critical speed itself.
        rep.nonlinearFound = true;
        rep.nonlinearSpeed_mps = rep.linearSpeed_mps;
        rep.nonlinearMeasured = false;
        rep.bifurcation = "supercritical";
        rep.json["bifurcation"] = rep.bifurcation;
        rep.json["nonlinear"]["speed_mps"] = rep.linearSpeed_mps;
        rep.json["nonlinear_measured"] = false;
        rep.lines.push_back(
            "bifurcation: supercritical Hopf (above the linear critical speed the oscillation "
            "stays weak: wheelset lateral amplitude " +
            fmt("%.4f", nl.startAmplitude_m * 1e3) + " mm at " + fmt("%.2f", ns.start.speed_mps) +
            " m/s" +
            (nl.weakAtStart
                 ? ", below the threshold " + fmt("%.3g", ns.detector.threshold_m * 1e3) +
                       " mm over the ramp's first second"
                 : std::string()) +
            "): no hunting attractor to follow down; the nonlinear critical speed is taken "
            "as the linear one, not measured");
        return rep;
    }
    if (!nl.huntingAtStart) {
        rep.nonlinearMessage =
            "the bogie does not hunt at the start speed " + fmt("%.2f", ns.start.speed_mps) +
            " m/s (wheelset lateral amplitude " + fmt("%.4f", nl.startAmplitude_m * 1e3) +
            " mm after " + fmt("%.1f", ns.settle_s) +
            " s); start above the linear critical speed "
            "(analysis.start_speed_mps or --start-speed)";
        if (nl.deceleration.derailed) rep.nonlinearMessage = nl.deceleration.derailmentMessage;
        if (nl.deceleration.solverFailed) rep.nonlinearMessage = nl.deceleration.solverMessage;
        return rep;
    }
    if (!nl.found) {
        rep.nonlinearMessage = "the bogie still hunts at the minimum speed " +
                               fmt("%.2f", ns.minSpeed_mps) + " m/s; lower analysis.min_speed_mps";
        if (nl.deceleration.derailed) rep.nonlinearMessage = nl.deceleration.derailmentMessage;
        if (nl.deceleration.solverFailed) rep.nonlinearMessage = nl.deceleration.solverMessage;
        return rep;
    }
    rep.nonlinearFound = true;
    rep.nonlinearSpeed_mps = nl.speed_mps;
    rep.nonlinearMeasured = true;
    rep.json["nonlinear_measured"] = true;
    rep.json["nonlinear"]["speed_mps"] = nl.speed_mps;
    rep.json["nonlinear"]["time_s"] = nl.time_s;
    rep.json["nonlinear"]["below_threshold_speed_mps"] = nl.deadSpeed_mps;
    rep.lines.push_back("hunting attractor collapsed at " + fmt("%.2f", nl.speed_mps) +
                        " m/s (envelope below half its value); oscillation below " +
                        fmt("%.3g", ns.detector.threshold_m * 1e3) + " mm from " +
                        fmt("%.2f", nl.deadSpeed_mps) + " m/s (rate " + fmt("%.3g", ns.rate_mps2) +
                        " m/s per s)");
    if (rep.linearFound) {
        rep.bifurcation =
            nl.speed_mps < rep.linearSpeed_mps - 1.0 ? "subcritical" : "supercritical";
        rep.json["bifurcation"] = rep.bifurcation;
        rep.lines.push_back(
            "bifurcation: " + rep.bifurcation +
            (rep.bifurcation == "subcritical"
                 ? " Hopf (hysteresis: a stable hunting attractor from " +
                       fmt("%.2f", nl.speed_mps) + " to " + fmt("%.2f", rep.linearSpeed_mps) +
                       " m/s, below the linear critical speed)"
                 : " Hopf (no hysteresis: the attractor collapses at " + fmt("%.2f", nl.speed_mps) +
                       " m/s, not more than 1 m/s below the linear " + "critical speed " +
                       fmt("%.2f", rep.linearSpeed_mps) +
                       " m/s; on a ramp the envelope of a cycle that shrinks to zero at the Hopf "
                       "point halves above it)"));
    }
    // Step protocol (report Fig. 5.27-5.30).
    if (!s.analysis.steps_mps.empty()) {
        const StateVector y =
            rampToSpeed(*m.model, *m.integrator, ns.start, ns.rate_mps2, nl.stateAtStart,
                        s.analysis.steps_mps.front(), ns.outputStep_s)
                .finalState;
        std::unique_ptr<WheelsetWriter> sw;
        BogieModel* model = m.model.get();
        if (!dir.empty()) {
            sw = std::make_unique<WheelsetWriter>(dir + "/step_states.csv", layout);
            sw->speed = [model](double) { return model->program().start.speed_mps; };
        }
        struct Tracking : SimulationObserver {
            WheelsetWriter* w;
            void onOutput(double t, const StateVector& ys, const ContactOutput& c,
                          const std::vector<std::pair<std::string, double>>& e) override {
                if (w) w->onOutput(t, ys, c, e);
            }
        } track;
        track.w = sw.get();
        rep.steps = runStepProtocol(*m.model, *m.integrator, y, ns.start, s.analysis.steps_mps,
                                    s.analysis.hold_s, ns.detector, ns.outputStep_s, &track);
        if (sw) sw->m_csv.flush();
        nlohmann::json js = nlohmann::json::array();
        std::unique_ptr<CsvWriter> stepsCsv;
        if (!dir.empty()) {
            stepsCsv = std::make_unique<CsvWriter>(
                dir + "/steps.csv",
                std::vector<std::string>{"speed_mps", "amplitude_m", "hunting"});
        }
        for (const StepResult& st : rep.steps) {
            rep.lines.push_back(
                "step " + fmt("%.2f", st.speed_mps) + " m/s, held " +
                fmt("%.1f", s.analysis.hold_s) + " s: " + (st.hunting ? "hunting" : "not hunting") +
                " (wheelset lateral amplitude " + fmt("%.4f", st.amplitude_m * 1e3) + " mm)");
            js.push_back({{"speed_mps", st.speed_mps},
                          {"amplitude_m", st.amplitude_m},
                          {"hunting", st.hunting}});
            if (stepsCsv) stepsCsv->addRow({st.speed_mps, st.amplitude_m, st.hunting ? 1.0 : 0.0});
        }
        rep.json["steps"] = js;
    }
    return rep;
}

}  // namespace bogie
