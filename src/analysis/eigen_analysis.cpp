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

std::vector<Mode> computeModes(const Jacobian& J, const HuntingBand& band) {
    const Eigen::EigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(J), true);
    const auto& values = es.eigenvalues();
    const auto& vectors = es.eigenvectors();
    std::vector<Mode> modes;
    for (int i = 0; i < kNumStates; ++i) {
        Mode m;
        m.lambda = values[i];
        m.frequency_Hz = std::abs(m.lambda.imag()) / kTwoPi;
        const double mag = std::abs(m.lambda);
        m.dampingRatio = mag > 0 ? -m.lambda.real() / mag : 0.0;
        double best = -1;
        for (int k = 1; k <= 14; ++k) {
            const double c = std::abs(vectors(st::q(k), i));
            if (c > best) {
                best = c;
                m.dominantState = st::q(k);
            }
        }
        for (int b : {st::beta_f, st::beta_r}) {
            // A spin mode: beta dominates the eigenvector far more than any position.
            if (std::abs(vectors(b, i)) > 1e3 * best) m.dominantState = b;
        }
        m.huntingCandidate = m.lambda.imag() != 0 && m.frequency_Hz >= band.minFrequency_Hz &&
                             m.frequency_Hz <= band.maxFrequency_Hz &&
                             m.dominantState <= st::q6;
        modes.push_back(m);
    }
    std::sort(modes.begin(), modes.end(),
              [](const Mode& a, const Mode& b) { return a.lambda.real() > b.lambda.real(); });
    return modes;
}

std::optional<Mode> leastDampedHunting(const std::vector<Mode>& modes) {
    for (const Mode& m : modes) {
        if (m.huntingCandidate) return m;  // sorted by decreasing real part
    }
    return std::nullopt;
}

EigenPoint analyseSpeed(BogieModel& model, const OperatingPoint& op, const StateVector& guess,
                        const HuntingBand& band) {
    OperatingProgram p;
    p.start = op;
    model.setProgram(p);
    EigenPoint e;
    e.speed_mps = op.speed_mps;
    e.equilibrium = findEquilibrium(model, 0.0, guess);
    e.modes = computeModes(finiteDifferenceJacobian(model, 0.0, e.equilibrium.y), band);
    return e;
}

CriticalSpeedResult findLinearCriticalSpeed(BogieModel& model, const OperatingPoint& base,
                                            const std::vector<double>& speeds,
                                            const StateVector& guess, const HuntingBand& band,
                                            double tol, const std::function<void(double)>& progress) {
    if (speeds.size() < 2) throw InputError("the speed range needs at least two speeds");
    for (std::size_t i = 1; i < speeds.size(); ++i) {
        if (!(speeds[i] > speeds[i - 1])) {
            throw InputError("the speeds must increase (got " + std::to_string(speeds[i - 1]) +
                             " then " + std::to_string(speeds[i]) + " m/s)");
        }
    }
    CriticalSpeedResult r;
    StateVector seed = guess;
    auto realPart = [](const EigenPoint& e) {
        const auto m = leastDampedHunting(e.modes);
        return m ? m->lambda.real() : -1e300;
    };
    std::optional<std::size_t> crossing;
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
        const std::size_t j = r.scan.size() - 1;
        if (!crossing && j > 0 && realPart(r.scan[j - 1]) < 0 && realPart(r.scan[j]) >= 0) {
            crossing = j;
        }
        // Other modes (not hunting) that cross the axis between the previous speed and this one.
        if (j > 0) {
            auto maxOther = [](const EigenPoint& p) {
                double m = -1e300;
                for (const Mode& md : p.modes) {
                    if (!md.huntingCandidate && std::abs(md.lambda.real()) > 1e-9 * std::abs(md.lambda)) {
                        m = std::max(m, md.lambda.real());
                    }
                }
                return m;
            };
            const double a = maxOther(r.scan[j - 1]);
            const double b = maxOther(r.scan[j]);
            if (a < 0 && b >= 0) {
                for (const Mode& md : r.scan[j].modes) {
                    if (!md.huntingCandidate && md.lambda.real() >= 0) {
                        std::ostringstream s;
                        s << "a non-hunting mode (dominant " << stateName(md.dominantState) << ", "
                          << md.frequency_Hz << " Hz) crosses the imaginary axis between "
                          << r.scan[j - 1].speed_mps << " and " << r.scan[j].speed_mps << " m/s";
                        r.otherCrossings.push_back(s.str());
                        break;
                    }
                }
            }
        }
    }
    if (r.scan.empty()) {
        throw SolverError("no equilibrium found at any speed of the range");
    }
    if (!crossing) return r;
    // Bisection between the stable and the unstable speed.
    double lo = r.scan[*crossing - 1].speed_mps, hi = r.scan[*crossing].speed_mps;
    StateVector yLo = r.scan[*crossing - 1].equilibrium.y;
    Mode atHi = *leastDampedHunting(r.scan[*crossing].modes);
    while (hi - lo > tol) {
        const double mid = 0.5 * (lo + hi);
        OperatingPoint op = base;
        op.speed_mps = mid;
        const EigenPoint e = analyseSpeed(model, op, yLo, band);
        const auto m = leastDampedHunting(e.modes);
        if (m && m->lambda.real() >= 0) {
            hi = mid;
            atHi = *m;
        } else {
            lo = mid;
            yLo = e.equilibrium.y;
        }
    }
    r.found = true;
    r.speed_mps = 0.5 * (lo + hi);
    r.frequency_Hz = atHi.frequency_Hz;
    return r;
}

}  // namespace bogie
