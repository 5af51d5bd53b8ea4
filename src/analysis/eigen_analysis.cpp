#include "bogie/analysis/eigen_analysis.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "bogie/common/errors.h"

namespace bogie {

namespace {
constexpr double kTwoPi = 6.283185307179586;
}

ModalWeights modalWeightsOf(const BogieModel& model) {
    ModalWeights w;
    w.kinetic = model.kineticEnergyWeights();
    w.wheelsetRates = model.wheelsetLateralYawRates();
    const StateLayout& l = model.layout();
    w.coordinateOf.resize(static_cast<std::size_t>(l.size()));
    for (int i = 0; i < l.size(); ++i)
        w.coordinateOf[static_cast<std::size_t>(i)] =
            l[i].kind == StateKind::Rate ? l[i].partner : i;
    return w;
}

std::vector<Mode> computeModes(const Jacobian& J, const ModalWeights& weights,
                               const HuntingBand& band) {
    const Eigen::EigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(J), true);
    const auto& values = es.eigenvalues();
    const auto& vectors = es.eigenvectors();
    const int n = static_cast<int>(J.rows());
    std::vector<Mode> modes;
    for (int i = 0; i < n; ++i) {
        Mode m;
        m.lambda = values[i];
        m.frequency_Hz = std::abs(m.lambda.imag()) / kTwoPi;
        const double mag = std::abs(m.lambda);
        m.dampingRatio = mag > 0 ? -m.lambda.real() / mag : 0.0;
        m.shape = vectors.col(i);
        // Kinetic energy per rate state; the coordinate of the largest share dominates.
        Eigen::VectorXd e(n);
        for (int k = 0; k < n; ++k) e[k] = weights.kinetic[k] * std::norm(m.shape[k]);
        const double total = e.sum();
        if (total > 0) m.shape /= std::sqrt(total);
        int best = 0;
        for (int k = 1; k < n; ++k)
            if (e[k] > e[best]) best = k;
        // report the position coordinate whose rate carries it (beta is its own coordinate)
        m.dominantState = weights.coordinateOf.empty()
                              ? best
                              : weights.coordinateOf[static_cast<std::size_t>(best)];
        double ws = 0;
        for (int k : weights.wheelsetRates) ws += e[k];
        m.wheelsetEnergyShare = total > 0 ? ws / total : 0.0;
        m.huntingCandidate = m.lambda.imag() > 0 && m.frequency_Hz >= band.minFrequency_Hz &&
                             m.frequency_Hz <= band.maxFrequency_Hz &&
                             m.wheelsetEnergyShare >= band.minWheelsetEnergyShare;
        modes.push_back(m);
    }
    std::sort(modes.begin(), modes.end(),
              [](const Mode& a, const Mode& b) { return a.lambda.real() > b.lambda.real(); });
    return modes;
}

double modalAssurance(const Mode& a, const Mode& b, const ModalWeights& weights) {
    std::complex<double> ab = 0;
    double aa = 0, bb = 0;
    for (int k = 0; k < static_cast<int>(a.shape.size()); ++k) {
        const double w = weights.kinetic[k];
        ab += w * std::conj(a.shape[k]) * b.shape[k];
        aa += w * std::norm(a.shape[k]);
        bb += w * std::norm(b.shape[k]);
    }
    return aa > 0 && bb > 0 ? std::norm(ab) / (aa * bb) : 0.0;
}

std::optional<Mode> leastDampedHunting(const std::vector<Mode>& modes) {
    for (const Mode& m : modes) {
        if (m.huntingCandidate) return m;  // sorted by decreasing real part
    }
    return std::nullopt;
}

void trackModeBranches(std::vector<EigenPoint>& scan, const ModalWeights& weights) {
    int next = 0;
    auto tracked = [](const Mode& m) { return m.lambda.imag() >= 0; };
    for (std::size_t j = 0; j < scan.size(); ++j) {
        std::vector<Mode>& cur = scan[j].modes;
        if (j == 0) {
            for (Mode& m : cur)
                if (tracked(m)) m.branch = next++;
            continue;
        }
        const std::vector<Mode>& prev = scan[j - 1].modes;
        struct Pair {
            double mac;
            std::size_t a, b;
        };
        std::vector<Pair> pairs;
        for (std::size_t a = 0; a < prev.size(); ++a) {
            if (prev[a].branch < 0) continue;
            for (std::size_t b = 0; b < cur.size(); ++b)
                if (tracked(cur[b]))
                    pairs.push_back({modalAssurance(prev[a], cur[b], weights), a, b});
        }
        std::sort(pairs.begin(), pairs.end(),
                  [](const Pair& x, const Pair& y) { return x.mac > y.mac; });
        std::vector<bool> usedA(prev.size(), false), usedB(cur.size(), false);
        for (const Pair& p : pairs) {
            if (usedA[p.a] || usedB[p.b]) continue;
            usedA[p.a] = usedB[p.b] = true;
            cur[p.b].branch = prev[p.a].branch;
        }
        for (std::size_t b = 0; b < cur.size(); ++b)
            if (tracked(cur[b]) && !usedB[b]) cur[b].branch = next++;
    }
}

const Mode* branchMode(const EigenPoint& e, int branch) {
    if (branch < 0) return nullptr;
    for (const Mode& m : e.modes)
        if (m.branch == branch) return &m;
    return nullptr;
}

EigenPoint analyseSpeed(BogieModel& model, const OperatingPoint& op, const StateVector& guess,
                        const HuntingBand& band) {
    OperatingProgram p;
    p.start = op;
    model.setProgram(p);
    EigenPoint e;
    e.speed_mps = op.speed_mps;
    e.equilibrium = findEquilibrium(model, 0.0, guess);
    e.modes = computeModes(finiteDifferenceJacobian(model, 0.0, e.equilibrium.y),
                           modalWeightsOf(model), band);
    return e;
}

CriticalSpeedResult findLinearCriticalSpeed(BogieModel& model, const OperatingPoint& base,
                                            const std::vector<double>& speeds,
                                            const StateVector& guess, const HuntingBand& band,
                                            double tol,
                                            const std::function<void(double)>& progress) {
    if (speeds.empty()) throw InputError("the speed range is empty");
    for (std::size_t i = 1; i < speeds.size(); ++i) {
        if (!(speeds[i] > speeds[i - 1])) {
            throw InputError("the speeds must increase (got " + std::to_string(speeds[i - 1]) +
                             " then " + std::to_string(speeds[i]) + " m/s)");
        }
    }
    const ModalWeights weights = modalWeightsOf(model);
    CriticalSpeedResult r;
    StateVector seed = guess;
    for (std::size_t i = 0; i < speeds.size(); ++i) {
        OperatingPoint op = base;
        op.speed_mps = speeds[i];
        // Newton from the previous equilibrium; if that fails, continue in four sub-steps from the
        // previous speed (the equilibrium moves fast near flange contact). A speed whose
        // equilibrium cannot be found is skipped and reported.
        std::optional<EigenPoint> e;
        try {
            e = analyseSpeed(model, op, seed, band);
        } catch (const SolverError&) {
            const double vPrev = r.scan.empty() ? speeds[i] : r.scan.back().speed_mps;
            StateVector y = seed;
            try {
                for (int k = 1; k <= 4; ++k) {
                    OperatingPoint sub = base;
                    sub.speed_mps = vPrev + (speeds[i] - vPrev) * k / 4.0;
                    e = analyseSpeed(model, sub, y, band);
                    y = e->equilibrium.y;
                }
            } catch (const SolverError& err) {
                e.reset();
                std::ostringstream msg;
                msg << "no equilibrium found at " << speeds[i] << " m/s (" << err.what()
                    << "); speed skipped";
                r.otherCrossings.push_back(msg.str());
            }
        }
        if (progress) progress(static_cast<double>(i + 1) / static_cast<double>(speeds.size()));
        if (!e) continue;
        seed = e->equilibrium.y;
        r.scan.push_back(std::move(*e));
    }
    if (r.scan.empty()) {
        throw SolverError("no equilibrium found at any speed of the range");
    }
    trackModeBranches(r.scan, weights);
    auto realPart = [](const EigenPoint& e) {
        const auto m = leastDampedHunting(e.modes);
        return m ? m->lambda.real() : -1e300;
    };
    std::optional<std::size_t> crossing;
    for (std::size_t j = 1; j < r.scan.size() && !crossing; ++j)
        if (realPart(r.scan[j - 1]) < 0 && realPart(r.scan[j]) >= 0) crossing = j;
    // The hunting branch: the mode that crosses, else the least-damped candidate at the end.
    if (const auto h = leastDampedHunting(r.scan[crossing ? *crossing : r.scan.size() - 1].modes))
        r.huntingBranch = h->branch;
    // Other modes (not hunting) that cross the axis between neighbouring speeds.
    for (std::size_t j = 1; j < r.scan.size(); ++j) {
        auto maxOther = [](const EigenPoint& p) {
            double m = -1e300;
            for (const Mode& md : p.modes) {
                // one of each conjugate pair; the undamped frame pitch (Re = 0) does not cross
                if (!md.huntingCandidate && md.lambda.imag() >= 0 &&
                    std::abs(md.lambda.real()) > 1e-9 * std::abs(md.lambda)) {
                    m = std::max(m, md.lambda.real());
                }
            }
            return m;
        };
        const double a = maxOther(r.scan[j - 1]);
        const double b = maxOther(r.scan[j]);
        if (a < 0 && b >= 0) {
            for (const Mode& md : r.scan[j].modes) {
                if (!md.huntingCandidate && md.lambda.imag() >= 0 && md.lambda.real() >= 0) {
                    std::ostringstream s;
                    s << "a non-hunting mode (dominant " << model.layout().name(md.dominantState)
                      << ", " << md.frequency_Hz << " Hz) crosses the imaginary axis between "
                      << r.scan[j - 1].speed_mps << " and " << r.scan[j].speed_mps << " m/s";
                    r.otherCrossings.push_back(s.str());
                    break;
                }
            }
        }
    }
    // Bisection between the stable and the unstable speed of scan point j, following the crossing
    // mode by MAC.
    auto bisect = [&](std::size_t j, Mode atHi) {
        double lo = r.scan[j - 1].speed_mps, hi = r.scan[j].speed_mps;
        StateVector yLo = r.scan[j - 1].equilibrium.y;
        while (hi - lo > tol) {
            const double mid = 0.5 * (lo + hi);
            OperatingPoint op = base;
            op.speed_mps = mid;
            const EigenPoint e = analyseSpeed(model, op, yLo, band);
            const Mode* m = nullptr;
            double best = -1;
            for (const Mode& md : e.modes) {
                if (md.lambda.imag() < 0) continue;
                const double mac = modalAssurance(atHi, md, weights);
                if (mac > best) best = mac, m = &md;
            }
            if (m && m->lambda.real() >= 0) {
                hi = mid;
                atHi = *m;
            } else {
                lo = mid;
                yLo = e.equilibrium.y;
            }
        }
        return HuntingCrossing{atHi.branch, 0.5 * (lo + hi), atHi.frequency_Hz, atHi.shape};
    };
    // Every hunting branch that becomes unstable within the range (a full car has one per bogie),
    // in order of speed; the first is the linear critical speed.
    for (std::size_t j = 1; j < r.scan.size(); ++j) {
        for (const Mode& md : r.scan[j].modes) {
            if (!md.huntingCandidate || md.branch < 0 || md.lambda.real() < 0) continue;
            const Mode* before = branchMode(r.scan[j - 1], md.branch);
            if (!before || before->lambda.real() >= 0) continue;
            const bool main = crossing && j == *crossing && md.branch == r.huntingBranch;
            HuntingCrossing c;
            try {
                c = bisect(j, md);
            } catch (const SolverError& err) {
                // A later branch's crossing in a range where the equilibrium is hard to follow
                // (flange contact in a sharp curve): say so and keep the rest of the analysis.
                if (main) throw;
                std::ostringstream msg;
                msg << "hunting branch " << md.branch << " becomes unstable between "
                    << r.scan[j - 1].speed_mps << " and " << r.scan[j].speed_mps
                    << " m/s, not bisected (" << err.what() << ")";
                r.otherCrossings.push_back(msg.str());
                continue;
            }
            c.branch = md.branch;
            if (main) {
                r.found = true;
                r.speed_mps = c.speed_mps;
                r.frequency_Hz = c.frequency_Hz;
            }
            r.huntingCrossings.push_back(c);
        }
    }
    std::stable_sort(r.huntingCrossings.begin(), r.huntingCrossings.end(),
                     [](const HuntingCrossing& a, const HuntingCrossing& b) {
                         return a.speed_mps < b.speed_mps;
                     });
    if (crossing && !r.found) {
        // the least-damped hunting mode crossed by switching branches: bisect that mode
        const HuntingCrossing c = bisect(*crossing, *leastDampedHunting(r.scan[*crossing].modes));
        r.found = true;
        r.speed_mps = c.speed_mps;
        r.frequency_Hz = c.frequency_Hz;
        r.huntingCrossings.insert(r.huntingCrossings.begin(), c);
    }
    return r;
}

}  // namespace bogie
