#include "bogie/jobs/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bogie/analysis/eigen_analysis.h"
#include "bogie/analysis/simulation.h"
#include "bogie/common/atomic_file.h"
#include "bogie/common/errors.h"
#include "bogie/common/format.h"
#include "bogie/common/paths.h"
#include "bogie/io/csv_writer.h"
#include "bogie/io/gnuplot.h"
#include "bogie/io/result_writer.h"
#include "bogie/jobs/model_registry.h"
#include "bogie/jobs/stability_jobs.h"

namespace bogie {

namespace {

std::string fmt(const char* f, double v) { return formatNumber(f, v); }

// The unit a state is shown in (mm, mrad, mm/s, mrad/s; a first-order rad/s such as the spin
// perturbation in rad/s) and the factor from its SI value.
struct DisplayUnit {
    std::string unit;
    double scale;
};
DisplayUnit displayUnitOf(const StateInfo& s) {
    if (s.kind == StateKind::FirstOrder && s.unit == "rad/s") return {"rad/s", 1.0};
    if (s.unit.rfind("m", 0) == 0) return {"mm" + s.unit.substr(1), 1e3};
    if (s.unit.rfind("rad", 0) == 0) return {"mrad" + s.unit.substr(3), 1e3};
    return {s.unit, 1.0};
}

double nanMax(double a, double b) {
    return std::isnan(a) || std::isnan(b) ? std::nan("") : std::max(a, b);
}
double nanMin(double a, double b) {
    return std::isnan(a) || std::isnan(b) ? std::nan("") : std::min(a, b);
}

std::string describeInitial(const Scenario& s, const StateLayout& l) {
    std::string d = s.initialFrom.empty() ? "" : "from " + s.initialFrom;
    for (const auto& [name, v] : s.initialOverrides) {
        char b[96];
        const int i = l.find(name);
        const DisplayUnit u = i >= 0 ? displayUnitOf(l[i]) : DisplayUnit{"SI", 1.0};
        std::snprintf(b, sizeof b, "%s = %g %s", name.c_str(), v * u.scale, u.unit.c_str());
        d += (d.empty() ? "" : ", ") + std::string(b);
    }
    return d.empty() ? "all states zero (centred)"
                     : d + (s.initialFrom.empty() ? ", others zero" : "");
}

std::string describeSolver(const ModelSetup& m) {
    std::string d = m.integrator->name() + ", rtol " + fmt("%g", m.solver.rtol);
    if (m.integrator->hasAbsoluteTolerance()) d += ", atol " + fmt("%g", m.solver.atol);
    return d;
}

// One side of the comparison: a scenario and the model it builds.
struct Side {
    Scenario scenario;
    std::string label;   ///< "reference", "simbody (cooperrider.urdf)"
    std::string folder;  ///< output subfolder
    ModelSetup build() const { return buildModel(scenario); }
};

std::string labelOf(const Scenario& s, const std::string& kind) {
    if (!modelKind(kind).readsModelFile) return kind;
    const std::string file = s.modelFile.empty()
                                 ? "cooperrider.urdf"
                                 : std::filesystem::path(s.modelFile).filename().string();
    return kind + " (" + file + ")";
}

std::string folderOf(const std::string& label) {
    std::string f;
    for (char c : label) {
        if (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')
            f += c;
        else if (c == ' ' || c == '.')
            f += '_';
    }
    while (!f.empty() && f.back() == '_') f.pop_back();
    return f;
}

// The two sides: without --against the report's equations against the scenario's multibody model
// (`simbody`, its model_file); with --against KEY=VALUE the scenario's own model against the same
// scenario with those values (a model_file among them selects the multibody model).
std::pair<Side, Side> sidesOf(const CompareSettings& cs) {
    Side a, b;
    a.scenario = loadScenario(cs.scenarioPath, cs.overrides);
    if (cs.against.empty()) {
        b.scenario = a.scenario;
        a.scenario.model = "reference";
        a.scenario.modelFile.clear();
        b.scenario.model = "simbody";
    } else {
        std::vector<std::string> o = cs.overrides;
        o.insert(o.end(), cs.against.begin(), cs.against.end());
        b.scenario = loadScenario(cs.scenarioPath, o);
        for (const auto& kv : cs.against)
            if (kv.rfind("model_file=", 0) == 0) b.scenario.model = "simbody";
    }
    a.label = labelOf(a.scenario, a.scenario.model);
    b.label = labelOf(b.scenario, b.scenario.model);
    a.folder = folderOf(a.label);
    b.folder = folderOf(b.label);
    if (a.folder == b.folder) a.folder += "_a", b.folder += "_b";
    return {a, b};
}

// Linear critical speed of a hybrid Jacobian: the multibody model's, with the rows of `rows`
// (state-derivative equations) taken from the reference model, both at their own equilibria.
// Bisection between lo and hi on the sign of the least-damped hunting real part.
struct GapModels {
    BogieModel* ref;
    BogieModel* mb;
    OperatingPoint base;
    HuntingBand band;
    StateVector seedRef, seedMb;
};

double hybridRealPart(GapModels& g, double v, const std::vector<int>& rows) {
    OperatingProgram p;
    p.start = g.base;
    p.start.speed_mps = v;
    g.ref->setProgram(p);
    g.mb->setProgram(p);
    const EquilibriumResult er =
        findEquilibrium(*g.ref, 0, StateVector::Zero(g.ref->layout().size()));
    const EquilibriumResult em =
        findEquilibrium(*g.mb, 0, StateVector::Zero(g.mb->layout().size()));
    const Jacobian Jr = finiteDifferenceJacobian(*g.ref, 0, er.y);
    Jacobian J = finiteDifferenceJacobian(*g.mb, 0, em.y);
    for (int r : rows) J.row(r) = Jr.row(r);
    const auto m = leastDampedHunting(computeModes(J, modalWeightsOf(*g.mb), g.band));
    return m ? m->lambda.real() : -1e300;
}

double hybridCriticalSpeed(GapModels& g, const std::vector<int>& rows, double lo, double hi) {
    double fLo = hybridRealPart(g, lo, rows), fHi = hybridRealPart(g, hi, rows);
    // Widen the bracket if needed (the hybrid may cross outside the models' range).
    for (int k = 0; k < 6 && !(fLo < 0 && fHi >= 0); ++k) {
        if (fLo >= 0) lo -= 5, fLo = hybridRealPart(g, lo, rows);
        if (fHi < 0) hi += 5, fHi = hybridRealPart(g, hi, rows);
    }
    if (!(fLo < 0 && fHi >= 0)) return std::nan("");
    while (hi - lo > 0.01) {
        const double mid = 0.5 * (lo + hi);
        (hybridRealPart(g, mid, rows) >= 0 ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi);
}

std::vector<int> rowIndices(const StateLayout& l, const std::vector<std::string>& names) {
    std::vector<int> rows;
    for (const auto& n : names) {
        const int i = l.find(n);
        if (i < 0) throw InputError("gap analysis: the models have no state '" + n + "'");
        rows.push_back(i);
    }
    return rows;
}

}  // namespace

const std::vector<EquationGroup>& reportEquationGroups() {
    static const std::vector<EquationGroup> groups = {
        {"wheelset lateral (q1, q3)", {"q1_dot", "q3_dot"}},
        {"wheelset yaw (q2, q4)", {"q2_dot", "q4_dot"}},
        {"frame lateral and yaw (q5, q6)", {"q5_dot", "q6_dot"}},
        {"frame roll (q7)", {"q7_dot"}},
        {"car body roll (q8)", {"q8_dot"}},
        {"vertical and pitch (q9, q10, q13, q14)", {"q9_dot", "q10_dot", "q13_dot", "q14_dot"}},
        {"wheelset roll (q11, q12)", {"q11_dot", "q12_dot"}},
        {"wheelset spin (beta_f, beta_r)", {"beta_f", "beta_r"}},
    };
    return groups;
}

GapAnalysis analyseCriticalSpeedGap(BogieModel& reference, BogieModel& multibody,
                                    const OperatingPoint& base, const HuntingBand& band, double lo,
                                    double hi) {
    if (!reference.layout().sameNames(multibody.layout()) ||
        reference.layout().size() != multibody.layout().size())
        throw InputError(
            "gap analysis: the two models' states differ (it swaps rows of their "
            "Jacobians, so both need the same states in the same order)");
    GapModels g{&reference, &multibody, base, band, {}, {}};
    GapAnalysis a;
    a.multibody_mps = hybridCriticalSpeed(g, {}, lo, hi);
    std::vector<int> allRows;
    for (const EquationGroup& gr : reportEquationGroups()) {
        const std::vector<int> rows = rowIndices(multibody.layout(), gr.rows);
        GapRow r;
        r.group = gr.name;
        r.linearCriticalSpeed_mps = hybridCriticalSpeed(g, rows, lo, hi);
        r.shift_mps = r.linearCriticalSpeed_mps - a.multibody_mps;
        a.groups.push_back(r);
        allRows.insert(allRows.end(), rows.begin(), rows.end());
    }
    a.allReplaced_mps = hybridCriticalSpeed(g, allRows, lo, hi);
    return a;
}

ComparisonResult compareModels(const CompareSettings& cs) {
    ComparisonResult res;
    const auto [sideA, sideB] = sidesOf(cs);
    const Side* sides[2] = {&sideA, &sideB};
    res.labelA = sideA.label;
    res.labelB = sideB.label;
    const Scenario& s = sideA.scenario;
    std::filesystem::create_directories(cs.outDir);
    ModelSetup setup[2] = {sideA.build(), sideB.build()};
    const StateLayout& la = setup[0].model->layout();
    const StateLayout& lb = setup[1].model->layout();
    // The states both models have, by name, in the first model's output order.
    std::vector<std::pair<int, int>> common;
    std::vector<std::string> onlyOne;
    for (int i : la.outputOrder()) {
        const int j = lb.find(la.name(i));
        if (j >= 0)
            common.push_back({i, j});
        else
            onlyOne.push_back(la.name(i) + " (" + sideA.label + ")");
    }
    for (int j : lb.outputOrder())
        if (la.find(lb.name(j)) < 0) onlyOne.push_back(lb.name(j) + " (" + sideB.label + ")");
    if (common.empty())
        throw InputError(cs.scenarioPath, 0,
                         "the two models (" + sideA.label + ", " + sideB.label +
                             ") share no state name: there is nothing to compare");
    std::ostringstream md;
    // A link that works wherever --out is: relative from the output folder to the docs.
    const std::string doc =
        (std::filesystem::path(sourceDir()) / "docs" / "multibody-model.md").string();
    std::error_code ec;
    std::string link =
        std::filesystem::relative(doc, std::filesystem::absolute(cs.outDir), ec).string();
    if (ec || link.empty()) link = doc;
    md << "# " << sideB.label << " against " << sideA.label << "\n\n"
       << "Scenario `" << s.source << "`: " << describePoint(s) << ", parameters `" << s.parameters
       << "`, table `" << s.table << "`.\n\n"
       << "- Initial condition: " << describeInitial(s, la) << ".\n"
       << "- Solvers: " << sideA.label << ": " << describeSolver(setup[0]) << "; " << sideB.label
       << ": " << describeSolver(setup[1]) << ".\n"
       << "- Compared: the " << common.size() << " states both models have, by name"
       << (onlyOne.empty() ? "" : "; not compared: ");
    for (std::size_t k = 0; k < onlyOne.size(); ++k) md << (k ? ", " : "") << onlyOne[k];
    md << ".\n- Modelling differences: [docs/multibody-model.md](" << link << ").\n\n";

    // 1. Time series.
    if (cs.simulate) {
        TrajectoryRecorder rec[2];
        double wall[2] = {0, 0};
        for (int k = 0; k < 2; ++k) {
            ModelSetup& m = setup[k];
            const StateVector y0 = initialState(sides[k]->scenario, m.model->layout());
            ResultWriter writer(cs.outDir + "/" + sides[k]->folder, m.model->layout(),
                                m.extraColumns);
            TeeObserver tee(writer, rec[k]);
            const SimulationResult r =
                runSimulation(*m.model, *m.integrator, 0.0, y0, sides[k]->scenario.endTime_s,
                              sides[k]->scenario.outputStep_s, &tee);
            writer.finish(
                r, nlohmann::json{
                       {"model", m.kind}, {"label", sides[k]->label}, {"scenario", s.source}});
            wall[k] = r.wallTime_s;
            if (r.derailed) res.lines.push_back(sides[k]->label + ": " + r.derailmentMessage);
        }
        const std::size_t n = std::min(rec[0].t.size(), rec[1].t.size());
        CsvWriter diff(cs.outDir + "/differences.csv", {"state", "unit", "max_abs_difference",
                                                        "rms_difference", "reference_half_range"});
        md << "## Time series\n\nSimulated " << s.endTime_s << " s: " << sideA.label << " "
           << fmt("%.2f", wall[0]) << " s wall, " << sideB.label << " " << fmt("%.2f", wall[1])
           << " s wall. Differences " << sideB.label << " - " << sideA.label
           << " at every output; half range of " << sideA.label << ".\n\n"
           << "| state | unit | max abs difference | RMS difference | half range |\n"
           << "|---|---|---|---|---|\n";
        for (const auto& [i, j] : common) {
            StateDifference d;
            d.state = la.name(i);
            const DisplayUnit u = displayUnitOf(la[i]);
            d.unit = u.unit;
            double sum = 0, lo = 1e300, hi = -1e300;
            for (std::size_t k = 0; k < n; ++k) {
                const double e = (rec[1].y[k][j] - rec[0].y[k][i]) * u.scale;
                d.maxAbs = nanMax(d.maxAbs, std::abs(e));
                sum += e * e;
                lo = nanMin(lo, rec[0].y[k][i] * u.scale);
                hi = nanMax(hi, rec[0].y[k][i] * u.scale);
            }
            d.rms = n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
            d.refAmplitude = n ? 0.5 * (hi - lo) : 0.0;
            res.differences.push_back(d);
            diff.addRow({d.state, d.unit}, {d.maxAbs, d.rms, d.refAmplitude});
            md << "| " << d.state << " | " << d.unit << " | " << fmt("%.4g", d.maxAbs) << " | "
               << fmt("%.4g", d.rms) << " | " << fmt("%.4g", d.refAmplitude) << " |\n";
        }
        md << "\n";
        if (cs.plots && gnuplotAvailable()) {
            // Both models overlaid, and their difference on the right-hand axis (from
            // overlay.csv: t, then each plotted state of both models and the difference): the
            // wheelsets' lateral and yaw, and the report's frame and car-body coordinates.
            std::vector<std::pair<std::string, std::string>> figs;
            for (const WheelsetInfo& w : la.wheelsets) {
                figs.push_back(
                    {la.name(w.lateral), w.name + " wheelset lateral " + la.name(w.lateral)});
                figs.push_back({la.name(w.yaw), w.name + " wheelset yaw " + la.name(w.yaw)});
            }
            for (const auto& [c, t] :
                 std::vector<std::pair<std::string, std::string>>{{"q5", "frame lateral q5"},
                                                                  {"q6", "frame yaw q6"},
                                                                  {"q8", "car body roll q8"}})
                figs.push_back({c, t});
            std::vector<std::pair<std::string, std::string>> shown;
            for (const auto& f : figs)
                if (la.findCoordinate(f.first) >= 0 && lb.findCoordinate(f.first) >= 0)
                    shown.push_back(f);
            std::vector<std::string> cols{"t_s"};
            for (const auto& f : shown) {
                const std::string u = displayUnitOf(la[la.find(f.first)]).unit;
                for (const char* w : {"reference", "multibody", "difference"})
                    cols.push_back(f.first + "_" + w + "_" + u);
            }
            const std::string ovf = cs.outDir + "/overlay.csv";
            {
                CsvWriter ov(ovf, cols);
                for (std::size_t k = 0; k < n; ++k) {
                    std::vector<double> row{rec[0].t[k]};
                    for (const auto& f : shown) {
                        const int i = la.find(f.first), j = lb.find(f.first);
                        const double sc = displayUnitOf(la[i]).scale;
                        const double a = rec[0].y[k][i] * sc, b = rec[1].y[k][j] * sc;
                        row.insert(row.end(), {a, b, b - a});
                    }
                    ov.addRow(row);
                }
            }
            int c = 2;
            for (const auto& f : shown) {
                const std::string u = displayUnitOf(la[la.find(f.first)]).unit;
                const std::string png = cs.outDir + "/overlay_" + f.first + ".png";
                linePlot(png, "Both models: " + f.second, "time t [s]", f.second + " [" + u + "]",
                         {{ovf, "1:" + std::to_string(c), sideA.label},
                          {ovf, "1:" + std::to_string(c + 1), sideB.label},
                          {ovf, "1:" + std::to_string(c + 2),
                           "difference " + sideB.label + " - " + sideA.label + " [" + u +
                               "] (right axis)",
                           "lines lc rgb 'gray'", "x1y2"}},
                         "set y2label 'difference [" + u + "]'\nset y2tics\nset ytics nomirror");
                md << "![" << f.second << "](overlay_" << f.first << ".png)\n";
                c += 3;
            }
            md << "\n";
        }
    }

    // 2. Equilibria and modes.
    EquilibriumPoint eq[2];
    std::vector<Mode> modes[2];
    const HuntingBand band{s.analysis.bandMin_Hz, s.analysis.bandMax_Hz,
                           s.analysis.huntingEnergyShare};
    for (int k = 0; k < 2; ++k) {
        ModelSetup& m = setup[k];
        eq[k] = settleAndSolve(m, sides[k]->scenario, StateVector::Zero(m.model->layout().size()),
                               true);
        modes[k] = computeModes(finiteDifferenceJacobian(*m.model, 0.0, eq[k].equilibrium.y),
                                modalWeightsOf(*m.model), band);
    }
    {
        std::vector<std::string> cols{"model"};
        std::vector<std::pair<int, int>> pos;
        for (const auto& [i, j] : common)
            if (la[i].kind == StateKind::Position) {
                pos.push_back({i, j});
                cols.push_back(la.name(i) + "_" + la[i].unit);
            }
        CsvWriter e(cs.outDir + "/equilibria.csv", cols);
        md << "## Equilibria\n\n|";
        for (const auto& [i, j] : pos)
            md << " | " << la.name(i) << " [" << displayUnitOf(la[i]).unit << "]";
        md << " |\n|---";
        for (std::size_t k = 0; k < pos.size(); ++k) md << "|---";
        md << "|\n";
        for (int k = 0; k < 2; ++k) {
            const StateVector& y = eq[k].equilibrium.y;
            std::vector<double> row;
            md << "| " << sides[k]->label;
            for (const auto& [i, j] : pos) {
                const int idx = k == 0 ? i : j;
                row.push_back(y[idx]);
                md << " | " << fmt("%.4f", y[idx] * 1e3);
            }
            e.addRow({sides[k]->label}, row);
            md << " |\n";
        }
        md << "\n";
    }
    {
        CsvWriter mc(cs.outDir + "/modes.csv",
                     {"re_reference", "im_reference", "re_simbody", "im_simbody",
                      "relative_distance", "frequency_reference_Hz"});
        md << "## Least-damped modes at the equilibrium\n\n"
           << "| " << sideA.label << " eigenvalue [1/s] | " << sideB.label
           << " eigenvalue [1/s] | |Δλ|/|λ| | frequency [Hz] | dominant (" << sideA.label
           << ") |\n|---|---|---|---|---|\n";
        // One to one: the 10 least-damped modes of the first model below the band's top (one of
        // each conjugate pair) and the second model's, paired greedily by relative eigenvalue
        // distance, closest pair first; each mode is used once.
        std::vector<const Mode*> refs, mbs;
        for (const Mode& r : modes[0])
            if (r.lambda.imag() >= 0 && r.frequency_Hz <= s.analysis.bandMax_Hz && refs.size() < 10)
                refs.push_back(&r);
        for (const Mode& m : modes[1])
            if (m.lambda.imag() >= 0) mbs.push_back(&m);
        struct Pair {
            double d;
            std::size_t r, m;
        };
        std::vector<Pair> pairs;
        for (std::size_t i = 0; i < refs.size(); ++i)
            for (std::size_t j = 0; j < mbs.size(); ++j)
                pairs.push_back(
                    {std::abs(mbs[j]->lambda - refs[i]->lambda) / std::abs(refs[i]->lambda), i, j});
        std::sort(pairs.begin(), pairs.end(),
                  [](const Pair& a, const Pair& b) { return a.d < b.d; });
        std::vector<int> partner(refs.size(), -1);
        std::vector<bool> used(mbs.size(), false);
        for (const Pair& p : pairs) {
            if (partner[p.r] >= 0 || used[p.m]) continue;
            partner[p.r] = static_cast<int>(p.m);
            used[p.m] = true;
        }
        for (std::size_t i = 0; i < refs.size(); ++i) {
            if (partner[i] < 0) continue;
            const Mode& r = *refs[i];
            const Mode* best = mbs[static_cast<std::size_t>(partner[i])];
            ModeMatch mm;
            mm.reRef = r.lambda.real();
            mm.imRef = r.lambda.imag();
            mm.reMb = best->lambda.real();
            mm.imMb = best->lambda.imag();
            mm.relativeDistance = std::abs(best->lambda - r.lambda) / std::abs(r.lambda);
            mm.dominant = la.name(r.dominantState);
            res.modes.push_back(mm);
            mc.addRow({mm.reRef, mm.imRef, mm.reMb, mm.imMb, mm.relativeDistance, r.frequency_Hz});
            md << "| " << fmt("%.4f", mm.reRef) << " " << (mm.imRef >= 0 ? "+" : "-")
               << fmt("%.4f", std::abs(mm.imRef)) << "i | " << fmt("%.4f", mm.reMb) << " "
               << (mm.imMb >= 0 ? "+" : "-") << fmt("%.4f", std::abs(mm.imMb)) << "i | "
               << fmt("%.2f %%", 100 * mm.relativeDistance) << " | " << fmt("%.3f", r.frequency_Hz)
               << " | " << mm.dominant << (r.huntingCandidate ? " (hunting candidate)" : "")
               << " |\n";
        }
        md << "\n";
        const auto hr = leastDampedHunting(modes[0]);
        const auto hm = leastDampedHunting(modes[1]);
        if (hr && hm) {
            const double rel = std::abs(hm->lambda - hr->lambda) / std::abs(hr->lambda);
            res.lines.push_back("least-damped hunting eigenvalue: " + sideA.label + " " +
                                fmt("%.4f", hr->lambda.real()) + " +- " +
                                fmt("%.4f", std::abs(hr->lambda.imag())) + "i, " + sideB.label +
                                " " + fmt("%.4f", hm->lambda.real()) + " +- " +
                                fmt("%.4f", std::abs(hm->lambda.imag())) + "i (" +
                                fmt("%.2f", 100 * rel) + " % apart)");
        }
    }

    // 3. Linear critical speeds.
    if (cs.criticalSpeeds) {
        const auto speeds = parseRange(s.analysis.speeds, "analysis.speeds_mps");
        CsvWriter c(cs.outDir + "/critical_speeds.csv",
                    {"model", "linear_critical_speed_mps", "frequency_Hz"});
        md << "## Linear critical speed\n\n| model | linear critical speed [m/s] | frequency [Hz] "
              "|\n|---|---|---|\n";
        for (int k = 0; k < 2; ++k) {
            const LinearCriticalReport lin =
                linearCriticalSpeed(setup[k], sides[k]->scenario, speeds);
            double& v = k == 0 ? res.linearRef_mps : res.linearMb_mps;
            double& f = k == 0 ? res.linearRefFreq_Hz : res.linearMbFreq_Hz;
            bool& found = k == 0 ? res.linearRefFound : res.linearMbFound;
            found = lin.result.found;
            v = lin.result.speed_mps;
            f = lin.result.frequency_Hz;
            c.addRow({sides[k]->label}, {found ? v : std::nan(""), found ? f : std::nan("")});
            md << "| " << sides[k]->label << " | " << (found ? fmt("%.2f", v) : "not found")
               << " | " << (found ? fmt("%.3f", f) : "") << " |\n";
        }
        if (res.linearRefFound && res.linearMbFound) {
            res.lines.push_back("linear critical speed: " + sideA.label + " " +
                                fmt("%.2f", res.linearRef_mps) + " m/s, " + sideB.label + " " +
                                fmt("%.2f", res.linearMb_mps) + " m/s (difference " +
                                fmt("%+.2f", res.linearMb_mps - res.linearRef_mps) + " m/s)");
        }
        md << "\n";
        // Which equations make the gap: switch groups of equations (rows of the linearised
        // system) of the second model to the first model's and find the critical speed again.
        // Needs the same states in the same order, and the report's groups by name.
        bool groupsExist = la.sameNames(lb) && la.size() == lb.size();
        for (const EquationGroup& gr : reportEquationGroups())
            for (const auto& row : gr.rows) groupsExist = groupsExist && la.find(row) >= 0;
        if (res.linearRefFound && res.linearMbFound && !groupsExist) {
            md << "(No gap analysis: it swaps groups of the report's equations between the two "
                  "models, which needs both to have the report's 30 states.)\n\n";
        } else if (res.linearRefFound && res.linearMbFound) {
            const double lo = std::min(res.linearRef_mps, res.linearMb_mps) - 3;
            const double hi = std::max(res.linearRef_mps, res.linearMb_mps) + 3;
            const GapAnalysis gap = analyseCriticalSpeedGap(*setup[0].model, *setup[1].model,
                                                            s.program().start, band, lo, hi);
            md << "### Where the gap comes from\n\nThe second model's linearised equations, "
                  "with one group of equations (rows of the Jacobian at the equilibrium) replaced "
                  "by the first model's, and the linear critical speed found again (bisection to "
                  "0.01 m/s). The shift shows how much of the gap that group's terms cause; "
                  "docs/multibody-model.md names the terms.\n\n"
               << "| equations taken from " << sideA.label
               << " | linear critical speed [m/s] | shift [m/s] |\n|---|---|---|\n"
               << "| none (" << sideB.label << ") | " << fmt("%.2f", gap.multibody_mps) << " | |\n";
            CsvWriter csv(cs.outDir + "/gap_analysis.csv",
                          {"group", "linear_critical_speed_mps", "shift_mps"});
            csv.addRow({"none (multibody)"}, {gap.multibody_mps, 0.0});
            for (const GapRow& r : gap.groups) {
                md << "| " << r.group << " | " << fmt("%.2f", r.linearCriticalSpeed_mps) << " | "
                   << fmt("%+.2f", r.shift_mps) << " |\n";
                csv.addRow({r.group}, {r.linearCriticalSpeed_mps, r.shift_mps});
                if (std::abs(r.shift_mps) >= 0.1) {
                    res.lines.push_back("gap: the " + sideA.label + " model's " + r.group +
                                        " equations move the " + sideB.label +
                                        " critical speed by " + fmt("%+.2f", r.shift_mps) + " m/s");
                }
            }
            csv.addRow({"all (= reference)"},
                       {gap.allReplaced_mps, gap.allReplaced_mps - gap.multibody_mps});
            md << "| all (= " << sideA.label << ") | " << fmt("%.2f", gap.allReplaced_mps)
               << " | |\n\n";
        }
    }
    writeFileAtomically(cs.outDir + "/report.md", md.str());
    res.lines.push_back("report: " + cs.outDir + "/report.md");
    return res;
}

}  // namespace bogie
