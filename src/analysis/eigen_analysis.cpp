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
        EigenPoint e = analyseSpeed(model, op, seed, band);
        seed = e.equilibrium.y;
        r.scan.push_back(std::move(e));
        if (progress) progress(static_cast<double>(i + 1) / static_cast<double>(speeds.size()));
        if (!crossing && i > 0 && realPart(r.scan[i - 1]) < 0 && realPart(r.scan[i]) >= 0) {
            crossing = i;
        }
        // Other modes (not hunting) that cross the axis between the previous speed and this one.
        if (i > 0) {
            auto maxOther = [](const EigenPoint& p) {
                double m = -1e300;
                for (const Mode& md : p.modes) {
                    if (!md.huntingCandidate && std::abs(md.lambda.real()) > 1e-9 * std::abs(md.lambda)) {
                        m = std::max(m, md.lambda.real());
                    }
                }
                return m;
            };
            const double a = maxOther(r.scan[i - 1]);
            const double b = maxOther(r.scan[i]);
            if (a < 0 && b >= 0) {
                for (const Mode& md : r.scan[i].modes) {
                    if (!md.huntingCandidate && md.lambda.real() >= 0) {
                        std::ostringstream s;
                        s << "a non-hunting mode (dominant " << stateName(md.dominantState) << ", "
                          << md.frequency_Hz << " Hz) crosses the imaginary axis between "
                          << speeds[i - 1] << " and " << speeds[i] << " m/s";
                        r.otherCrossings.push_back(s.str());
                        break;
                    }
                }
            }
        }
    }
    if (!crossing) return r;
    // Bisection between the stable and the unstable speed.
    double lo = speeds[*crossing - 1], hi = speeds[*crossing];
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
