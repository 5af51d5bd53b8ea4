#include "bogie/analysis/periodic_orbit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <thread>

#include "bogie/common/errors.h"
#include "bogie/common/format.h"

namespace bogie {

namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

std::string fmt(const char* f, double v) { return formatNumber(f, v); }

// Runs body(worker, i) for i in [0, count), worker k taking i = k, k + w, ... on its own thread.
// The first exception of any worker is rethrown after all have finished.
void parallelFor(const std::vector<ShootingProblem*>& workers, int count,
                 const std::function<void(ShootingProblem&, int)>& body) {
    const int w = static_cast<int>(workers.size());
    std::vector<std::exception_ptr> errors(static_cast<std::size_t>(w));
    auto run = [&](int k) {
        try {
            for (int i = k; i < count; i += w) body(*workers[static_cast<std::size_t>(k)], i);
        } catch (...) {
            errors[static_cast<std::size_t>(k)] = std::current_exception();
        }
    };
    std::vector<std::thread> threads;
    for (int k = 1; k < w; ++k) threads.emplace_back(run, k);
    run(0);
    for (auto& t : threads) t.join();
    for (auto& e : errors)
        if (e) std::rethrow_exception(e);
}

bool isNeutral(const ContinuationSettings& s, int state) {
    return !s.neutral.empty() && s.neutral[static_cast<std::size_t>(state)];
}

// The monitored states (Newton's unknowns) of a problem of size n.
std::vector<int> monitoredIndices(const ContinuationSettings& s, int n) {
    std::vector<int> m;
    for (int j = 0; j < n; ++j)
        if (s.monitored.empty() || s.monitored[static_cast<std::size_t>(j)]) m.push_back(j);
    return m;
}

// Position of the section index among the monitored states.
int sectionRow(const std::vector<int>& mon, int k) {
    const auto it = std::find(mon.begin(), mon.end(), k);
    if (it == mon.end()) throw SolverError("the section state is not among the monitored states");
    return static_cast<int>(it - mon.begin());
}

struct Linearization {
    Vec phiFull;  // flow at the full state
    Mat M;        // monodromy matrix of the monitored states (m x m)
    Vec f;        // f(phi), monitored rows
    Vec phiP;     // d phi / dp, monitored rows
};

Vec restrict(const Vec& v, const std::vector<int>& mon) {
    Vec r(static_cast<int>(mon.size()));
    for (std::size_t i = 0; i < mon.size(); ++i) r[static_cast<int>(i)] = v[mon[i]];
    return r;
}

// exact: the converged orbit's (its multipliers, its tangent): from the variational equations
// where the settings and the problem allow; otherwise (Newton's chords, refreshed Jacobians) by
// differences of flows, cheaper and as good for a chord (measured on the report's bogie: the
// variational ones cost about twice the differences).
Linearization linearize(const std::vector<ShootingProblem*>& workers, double p, const Vec& yFull,
                        double T, const ContinuationSettings& s, bool exact = false) {
    const int n = static_cast<int>(yFull.size());
    const std::vector<int> mon = monitoredIndices(s, n);
    const int m = static_cast<int>(mon.size());
    Linearization L;
    L.phiFull.resize(n);
    Vec yBase = yFull;
    workers.front()->project(p, yBase);
    workers.front()->flow(p, yBase, T, L.phiFull);
    Vec fFull;
    workers.front()->rhs(p, L.phiFull, fFull);
    L.f = restrict(fFull, mon);
    const Vec phi = restrict(L.phiFull, mon);
    L.M.resize(m, m);
    L.phiP = Vec::Zero(m);
    // Column j by forward differences of a flow from y0 + h e_j (projected).
    auto differenced = [&](ShootingProblem& w, int j) {
        Vec yT(n);
        Vec y = yBase;
        const double h = s.fdRelative * s.scale[mon[static_cast<std::size_t>(j)]];
        y[mon[static_cast<std::size_t>(j)]] += h;
        w.project(p, y);
        w.flow(p, y, T, yT);
        L.M.col(j) = (restrict(yT, mon) - phi) / h;
    };
    auto parameterColumn = [&](ShootingProblem& w) {
        Vec yT(n);
        const double h = s.fdRelative * s.pScale;
        Vec y = yFull;
        w.project(p + h, y);
        w.flow(p + h, y, T, yT);
        L.phiP = (restrict(yT, mon) - phi) / h;
    };
    if (!s.variational || !exact) {
        parallelFor(workers, m + 1, [&](ShootingProblem& w, int j) {
            if (j < m)
                differenced(w, j);
            else
                parameterColumn(w);
        });
        return L;
    }
    // The variational equations, the columns in one block per worker (d phi / dp the last task):
    // start directions scale_j d project(y) / d y_j (the projection differenced alone: e_j
    // scale_j when nothing is projected), S / scale_j the columns of M.
    const int blocks = static_cast<int>(workers.size());
    parallelFor(workers, blocks + 1, [&](ShootingProblem& w, int b) {
        if (b == blocks) {
            parameterColumn(w);
            return;
        }
        std::vector<int> cols;
        for (int j = b; j < m; j += blocks) cols.push_back(j);
        if (cols.empty()) return;
        Mat V(n, static_cast<int>(cols.size()));
        for (std::size_t c = 0; c < cols.size(); ++c) {
            const int st = mon[static_cast<std::size_t>(cols[c])];
            const double h = s.fdRelative * s.scale[st];
            Vec y = yBase;
            y[st] += h;
            w.project(p, y);
            V.col(static_cast<int>(c)) = (y - yBase) * (s.scale[st] / h);
        }
        Vec yT(n);
        Mat S;
        if (w.flowSensitivity(p, yBase, T, V, yT, S)) {
            for (std::size_t c = 0; c < cols.size(); ++c) {
                const int st = mon[static_cast<std::size_t>(cols[c])];
                L.M.col(cols[c]) = restrict(S.col(static_cast<int>(c)), mon) / s.scale[st];
            }
        } else {
            for (int j : cols) differenced(w, j);
        }
    });
    return L;
}

// Weights of the reduced unknowns z = (y_mon, T, p).
Vec weights(const ContinuationSettings& s, const std::vector<int>& mon) {
    const int m = static_cast<int>(mon.size());
    Vec W(m + 2);
    int counted = 0;
    for (int j = 0; j < m; ++j) counted += isNeutral(s, mon[static_cast<std::size_t>(j)]) ? 0 : 1;
    for (int j = 0; j < m; ++j) {
        const int st = mon[static_cast<std::size_t>(j)];
        const double sc = s.scale[st];
        W[j] = isNeutral(s, st) ? 0.0 : 1.0 / (std::max(counted, 1) * sc * sc);
    }
    W[m] = 0;
    W[m + 1] = 1.0 / (s.pScale * s.pScale);
    return W;
}

// The first m + 1 rows of the extended Jacobian: [M - I, f, phi_p; e_k^T, 0, 0].
Mat orbitRows(const Linearization& L, int kRow) {
    const int m = static_cast<int>(L.M.rows());
    Mat J = Mat::Zero(m + 1, m + 2);
    J.topLeftCorner(m, m) = L.M - Mat::Identity(m, m);
    J.col(m).head(m) = L.f;
    J.col(m + 1).head(m) = L.phiP;
    J(m, kRow) = 1.0;
    return J;
}

Vec pack(const OrbitPoint& o, const std::vector<int>& mon) {
    const int m = static_cast<int>(mon.size());
    Vec z(m + 2);
    z.head(m) = restrict(o.y0, mon);
    z[m] = o.period_s;
    z[m + 1] = o.p;
    return z;
}

double scaledNorm(const Vec& dz, const Vec& z, const ContinuationSettings& s,
                  const std::vector<int>& mon) {
    const int m = static_cast<int>(mon.size());
    double r = 0;
    for (int j = 0; j < m; ++j) {
        const int st = mon[static_cast<std::size_t>(j)];
        if (!isNeutral(s, st)) r = std::max(r, std::abs(dz[j]) / s.scale[st]);
    }
    r = std::max(r, std::abs(dz[m]) / std::max(std::abs(z[m]), 1e-12));
    r = std::max(r, std::abs(dz[m + 1]) / s.pScale);
    return std::isfinite(r) ? r : std::numeric_limits<double>::infinity();
}

// The full state of reduced unknowns z over the other states of yFull.
Vec expand(const Vec& z, const Vec& yFull, const std::vector<int>& mon) {
    Vec y = yFull;
    for (std::size_t i = 0; i < mon.size(); ++i) y[mon[i]] = z[static_cast<int>(i)];
    return y;
}

// The orbit's Floquet multipliers, stability and trivial multiplier from L (the monitored states
// of s).
void setMultipliers(OrbitPoint& o, const Linearization& L, const ContinuationSettings& s) {
    const std::vector<int> mon = monitoredIndices(s, static_cast<int>(o.y0.size()));
    const int m = static_cast<int>(mon.size());
    // Multipliers: the eigenvalues of the Poincare map's Jacobian on the section y[k] = c,
    // D = (I - f e_k^T / f_k) M on the section's coordinates (all but k): a perturbation returns
    // to the section a time -dy_k(T) / f_k early or late, which removes the direction along the
    // flow. M's own eigenvalue nearest 1 (the trivial multiplier) is kept as a measure of M's
    // error only: taken as "the one nearest 1", it is confused with a real multiplier near 1
    // (tests/stability/test_periodic_orbit.cpp, AMultiplierNearOneIsNotTakenForTheTrivialOne).
    const int kRow = sectionRow(mon, s.sectionIndex);
    const int r = m - 1;
    std::vector<int> onSection;  // rows of M on the section
    for (int j = 0; j < m; ++j)
        if (j != kRow) onSection.push_back(j);
    Mat D(r, r);
    for (int a = 0; a < r; ++a)
        for (int b = 0; b < r; ++b) {
            const int i = onSection[static_cast<std::size_t>(a)];
            const int j = onSection[static_cast<std::size_t>(b)];
            D(a, b) = L.M(i, j) - L.f[i] * L.M(kRow, j) / L.f[kRow];
        }
    {
        Eigen::EigenSolver<Mat> full(L.M, false);
        const Eigen::VectorXcd muM = full.eigenvalues();
        int trivial = 0;
        for (int j = 1; j < m; ++j)
            if (std::abs(muM[j] - 1.0) < std::abs(muM[trivial] - 1.0)) trivial = j;
        o.trivial = m > 0 ? muM[trivial] : std::complex<double>(1.0, 0.0);
    }
    const bool withNeutral = !s.neutral.empty();
    Eigen::EigenSolver<Mat> es(D, withNeutral);
    Eigen::VectorXcd mu = es.eigenvalues();
    std::vector<std::pair<std::complex<double>, bool>> rest;
    for (int j = 0; j < r; ++j) {
        bool neutral = false;
        if (withNeutral) {
            double inside = 0, all = 0;
            for (int a = 0; a < r; ++a) {
                const int st =
                    mon[static_cast<std::size_t>(onSection[static_cast<std::size_t>(a)])];
                const double sc =
                    s.neutralShareScale.size() ? s.neutralShareScale[st] : s.scale[st];
                const double w = std::norm(es.eigenvectors()(a, j)) / (sc * sc);
                all += w;
                if (s.neutral[static_cast<std::size_t>(st)]) inside += w;
            }
            neutral = inside > 0.5 * all;
        }
        rest.push_back({mu[j], neutral});
    }
    std::sort(rest.begin(), rest.end(),
              [](const auto& a, const auto& b) { return std::abs(a.first) > std::abs(b.first); });
    o.multipliers.resize(static_cast<int>(rest.size()));
    o.maxAbsMultiplier = 0;
    for (std::size_t j = 0; j < rest.size(); ++j) {
        o.multipliers[static_cast<int>(j)] = rest[j].first;
        o.neutralMultiplier.push_back(rest[j].second);
        if (!rest[j].second)
            o.maxAbsMultiplier = std::max(o.maxAbsMultiplier, std::abs(rest[j].first));
    }
    o.stable = o.maxAbsMultiplier < 1.0;
}

// Fills the orbit's multipliers, stability, residual and tangent from L at (z, yFull).
OrbitPoint finish(const Vec& z, const Vec& yFull, const Linearization& L, const Vec& tauPrev,
                  const ContinuationSettings& s, int iterations) {
    const int n = static_cast<int>(yFull.size());
    const std::vector<int> mon = monitoredIndices(s, n);
    const int m = static_cast<int>(mon.size());
    OrbitPoint o;
    o.y0 = expand(z, yFull, mon);
    o.period_s = z[m];
    o.p = z[m + 1];
    o.iterations = iterations;
    o.residual = 0;
    for (int j : mon)
        if (!isNeutral(s, j))
            o.residual = std::max(o.residual, std::abs(L.phiFull[j] - o.y0[j]) / s.scale[j]);
    setMultipliers(o, L, s);
    // Tangent: null vector of the orbit rows, normalised in W, oriented along tauPrev.
    const Vec W = weights(s, mon);
    Mat A(m + 2, m + 2);
    A.topRows(m + 1) = orbitRows(L, sectionRow(mon, s.sectionIndex));
    A.row(m + 1) = (tauPrev.array() * W.array()).matrix().transpose();
    Vec rhs = Vec::Zero(m + 2);
    rhs[m + 1] = 1.0;
    Vec t = Eigen::PartialPivLU<Mat>(A).solve(rhs);
    const double norm = std::sqrt((t.array() * t.array() * W.array()).sum());
    t /= norm;
    if ((t.array() * tauPrev.array() * W.array()).sum() < 0) t = -t;
    o.tangent = t;
    return o;
}

struct Corrected {
    bool ok = false;
    bool refreshed = false;  // the corrector computed a Jacobian of its own
    OrbitPoint orbit;
    Linearization L;
    std::string message;
};

// Newton from zPred on the plane tau . W (z - zPred) = 0 for the monitored states, T and p, with
// the Jacobian of `chord` (the last converged point) and Broyden's rank-one updates in the scaled
// variables (one flow per iteration), refreshed by differences at the iterate once if the steps
// stop shrinking. The other states are set by project(). The converged orbit's own
// linearization gives its multipliers and tangent.
Corrected correct(const std::vector<ShootingProblem*>& workers, const Vec& zPred,
                  const Vec& yFullStart, const Vec& tau, const Linearization& chord,
                  const ContinuationSettings& s) {
    const int n = static_cast<int>(yFullStart.size());
    const std::vector<int> mon = monitoredIndices(s, n);
    const int m = static_cast<int>(mon.size());
    const int kRow = sectionRow(mon, s.sectionIndex);
    const Vec W = weights(s, mon);
    const Vec tw = (tau.array() * W.array()).matrix();
    Corrected c;
    auto build = [&](const Linearization& L) {
        Mat A(m + 2, m + 2);
        A.topRows(m + 1) = orbitRows(L, kRow);
        A.row(m + 1) = tw.transpose();
        return A;
    };
    Mat A = build(chord);
    Vec z = zPred, yFull = yFullStart, phiFull(n), G(m + 2), Gprev, dzPrev;
    bool refreshed = false;
    double prevStep = std::numeric_limits<double>::infinity();
    double residual = std::numeric_limits<double>::infinity();
    double prevResidual = std::numeric_limits<double>::infinity();
    double radius = s.maxNewtonStep;
    double fraction = 1;  // of the last Newton step taken
    bool clipped = false;
    try {
        for (int it = 1; it <= s.maxNewtonIterations + (refreshed ? 4 : 0); ++it) {
            if (!(z[m] > 0)) throw SolverError("the period became " + fmt("%.3g", z[m]) + " s");
            yFull = expand(z, yFull, mon);
            workers.front()->project(z[m + 1], yFull);
            workers.front()->flow(z[m + 1], yFull, z[m], phiFull);
            G.head(m) = restrict(phiFull, mon) - z.head(m);
            G[m] = z[kRow] - s.sectionValue;
            G[m + 1] = tw.dot(z - zPred);
            residual = 0;
            for (int j = 0; j < m; ++j) {
                const int st = mon[static_cast<std::size_t>(j)];
                if (!isNeutral(s, st)) residual = std::max(residual, std::abs(G[j]) / s.scale[st]);
            }
            if (dzPrev.size()) {  // Broyden: A dz = dG along the last step (scaled norm)
                Vec wz(m + 2);
                for (int j = 0; j < m; ++j) {
                    const double sc = s.scale[mon[static_cast<std::size_t>(j)]];
                    wz[j] = dzPrev[j] / (sc * sc);
                }
                wz[m] = dzPrev[m] / (z[m] * z[m]);
                wz[m + 1] = dzPrev[m + 1] / (s.pScale * s.pScale);
                const double d = wz.dot(dzPrev);
                if (d > 0) A += ((G - Gprev) - A * dzPrev) * wz.transpose() / d;
            }
            // A trust region of radius maxNewtonStep (scaled), widened (up to 16 times) while
            // clipped steps keep reducing the residual, as from a start far from the orbit, and
            // narrowed back when the residual grows.
            // (A clipped step of a fraction f of the Newton step predicts a residual reduction
            // of f times the residual; the radius doubles when at least half of it is achieved.)
            if (clipped && prevResidual - residual >= 0.5 * fraction * prevResidual) {
                radius = std::min(2 * radius, 16 * s.maxNewtonStep);
            } else if (residual > prevResidual) {
                radius = std::max(0.5 * radius, s.maxNewtonStep);
            }
            prevResidual = residual;
            Vec dz = -Eigen::PartialPivLU<Mat>(A).solve(G);
            {
                const double full = scaledNorm(dz, z, s, mon);
                clipped = full > radius;
                fraction = clipped ? radius / full : 1.0;
                if (clipped) dz *= radius / full;
            }
            z += dz;
            const double step = scaledNorm(dz, z, s, mon);
            if (std::getenv("BOGIE_DEBUG_NEWTON")) {
                int worst = 0;
                double wv = 0;
                for (int j = 0; j < m; ++j) {
                    const int st = mon[static_cast<std::size_t>(j)];
                    const double r = isNeutral(s, st) ? 0 : std::abs(G[j]) / s.scale[st];
                    if (r > wv) wv = r, worst = st;
                }
                std::fprintf(stderr,
                             "newton %d: p %.4f T %.5f residual %.3e (state %d) step %.3e\n", it,
                             z[m + 1], z[m], residual, worst, step);
            }
            if (!std::isfinite(step)) break;
            // Converged: the step below newtonTolerance, or (a piecewise smooth flow, whose
            // residual stalls at the solver's error) the residual below residualTolerance.
            if (step < s.newtonTolerance || (it >= 2 && residual < s.residualTolerance)) {
                yFull = expand(z, yFull, mon);
                workers.front()->project(z[m + 1], yFull);
                c.L = linearize(workers, z[m + 1], yFull, z[m], s, true);
                c.orbit = finish(z, yFull, c.L, tau, s, it);
                c.ok = true;
                return c;
            }
            Gprev = G;
            dzPrev = dz;
            if (step > 0.5 * prevStep && !refreshed) {  // stalls: a fresh Jacobian
                A = build(linearize(workers, z[m + 1], expand(z, yFull, mon), z[m], s));
                refreshed = true;
                c.refreshed = true;
                dzPrev.resize(0);
            }
            prevStep = step;
        }
        c.message = "Newton did not converge at " + fmt("%.3f", z[m + 1]) + " (scaled residual " +
                    fmt("%.2e", residual) + ")";
    } catch (const std::exception& e) {
        c.message = std::string("at ") + fmt("%.3f", z[m + 1]) + ": " + e.what();
    }
    return c;
}

struct Counts {
    int realNegative = 0, realPositive = 0, complexPairs = 0;
};

Counts outside(const OrbitPoint& o) {
    Counts c;
    for (int j = 0; j < o.multipliers.size(); ++j) {
        const auto mu = o.multipliers[j];
        if (std::abs(mu) <= 1.0 || o.neutralMultiplier[static_cast<std::size_t>(j)]) continue;
        if (std::abs(mu.imag()) < 1e-9 * std::abs(mu) + 1e-12) {
            if (mu.real() < 0)
                c.realNegative++;
            else
                c.realPositive++;
        } else if (mu.imag() > 0) {
            c.complexPairs++;
        }
    }
    return c;
}

double tangentP(const OrbitPoint& o) { return o.tangent[o.tangent.size() - 1]; }

}  // namespace

OrbitPoint solveOrbit(const std::vector<ShootingProblem*>& workers, double p,
                      const Eigen::VectorXd& y0, double T_s, const ContinuationSettings& s,
                      double direction) {
    const std::vector<int> mon = monitoredIndices(s, static_cast<int>(y0.size()));
    const int m = static_cast<int>(mon.size());
    Vec z(m + 2);
    z.head(m) = restrict(y0, mon);
    z[m] = T_s;
    z[m + 1] = p;
    Vec ep = Vec::Zero(m + 2);
    ep[m + 1] = 1.0;  // the arclength row fixes p
    Corrected c = correct(workers, z, y0, ep, linearize(workers, p, y0, T_s, s), s);
    if (!c.ok) throw SolverError("periodic orbit: " + c.message);
    // Orient the tangent by the wanted direction of p.
    c.orbit = finish(pack(c.orbit, mon), c.orbit.y0, c.L, direction * ep, s, c.orbit.iterations);
    return c.orbit;
}

OrbitPoint solveOrbitAlong(const std::vector<ShootingProblem*>& workers, double p,
                           const Eigen::VectorXd& yBase, const Eigen::VectorXd& shift, double T_s,
                           const ContinuationSettings& s, double direction) {
    const std::vector<int> mon = monitoredIndices(s, static_cast<int>(yBase.size()));
    const int m = static_cast<int>(mon.size());
    const Vec y0 = yBase + shift;
    Vec z(m + 2);
    z.head(m) = restrict(y0, mon);
    z[m] = T_s;
    z[m + 1] = p;
    Vec along = Vec::Zero(m + 2);
    along.head(m) = restrict(shift, mon);  // the arclength row holds the extent along the shift
    Corrected c = correct(workers, z, y0, along, linearize(workers, p, y0, T_s, s), s);
    if (!c.ok) throw SolverError("periodic orbit along the start direction: " + c.message);
    Vec ep = Vec::Zero(m + 2);
    ep[m + 1] = 1.0;
    c.orbit = finish(pack(c.orbit, mon), c.orbit.y0, c.L, direction * ep, s, c.orbit.iterations);
    return c.orbit;
}

ContinuationResult continueOrbit(const std::vector<ShootingProblem*>& workers,
                                 const OrbitPoint& start, const ContinuationSettings& s) {
    ContinuationResult res;
    const std::vector<int> mon = monitoredIndices(s, static_cast<int>(start.y0.size()));
    const Vec W = weights(s, mon);  // of the arclength norm
    res.points.push_back(start);
    if (s.onPoint) {
        const std::string why = s.onPoint(start);
        if (!why.empty()) {
            res.stopReason = why;
            return res;
        }
    }
    OrbitPoint cur = start;
    OrbitPoint extreme = start;
    const double direction = tangentP(start) > 0 ? 1.0 : -1.0;  // p's sense before the fold
    Linearization Lcur = linearize(workers, cur.p, cur.y0, cur.period_s, s);
    double ds = s.ds;
    auto stop = [&](const std::string& why, bool failed) {
        res.stopReason = why;
        res.failed = failed;
        return res;
    };
    while (static_cast<int>(res.points.size()) < s.maxPoints) {
        double dsEff = ds;
        const double tp = std::abs(tangentP(cur));
        if (tp * dsEff > s.dpMax) dsEff = s.dpMax / tp;
        const Vec zPred = pack(cur, mon) + dsEff * cur.tangent;
        Corrected c = correct(workers, zPred, cur.y0, cur.tangent, Lcur, s);
        if (!c.ok && !c.refreshed) {  // once more with a Jacobian at the predicted point
            try {
                const Vec y = expand(zPred, cur.y0, mon);
                const int m = static_cast<int>(mon.size());
                const Linearization Lp = linearize(workers, zPred[m + 1], y, zPred[m], s);
                c = correct(workers, zPred, cur.y0, cur.tangent, Lp, s);
            } catch (const std::exception& e) {
                c.message = e.what();
            }
        }
        const double cosAngle =
            c.ok ? (c.orbit.tangent.array() * cur.tangent.array() * W.array()).sum() : 0.0;
        // A sharp turn of the tangent over a long step may be a jump to another branch: shorter
        // steps. Over a step of dsCorner or less it is a corner of the branch (a piecewise smooth
        // flow: the orbit starts to touch a kink of the contact table) and is taken.
        const bool corner = c.ok && cosAngle < 0.7 && dsEff <= s.dsCorner;
        // The stability changing with a jump of the largest multiplier over a long step is a
        // jump to another branch too, or a loss of stability to be located (the report's bogie at
        // 92 m/s: two cycles 0.1 mm apart, |mu| 0.98 and 2.06; a step of 5 m/s from 97 m/s landed
        // on the unstable one).
        if (c.ok && dsEff > s.dsCorner && c.orbit.stable != cur.stable &&
            std::abs(c.orbit.maxAbsMultiplier - cur.maxAbsMultiplier) > s.maxMultiplierJump) {
            c.ok = false;
            c.message = "the largest multiplier jumps from " + fmt("%.3f", cur.maxAbsMultiplier) +
                        " to " + fmt("%.3f", c.orbit.maxAbsMultiplier) + " at " +
                        fmt("%.3f", c.orbit.p) + ": another branch";
        }
        // A corrector that lands far from its predicted point (more than maxCorrection of the
        // step, in the arclength norm) over a long step has likely left for a neighbouring branch
        // (the report's bogie near its fold: from 54.18 m/s, 8.39 mm, one step landed on a cycle
        // 0.1 mm smaller that turns 0.6 m/s lower).
        if (c.ok && dsEff > s.dsCorner) {
            const Vec dz = pack(c.orbit, mon) - zPred;
            const double moved = std::sqrt((dz.array() * dz.array() * W.array()).sum());
            if (moved > s.maxCorrection * dsEff) {
                c.ok = false;
                c.message = "the corrector moved " + fmt("%.2f", moved / dsEff) +
                            " steps from the predicted point at " + fmt("%.3f", c.orbit.p) +
                            ": another branch";
            }
        }
        if (c.ok && s.reject) {
            const std::string why = s.reject(cur, c.orbit);
            if (!why.empty()) {
                c.ok = false;
                c.message = why;
            }
        }
        if (!c.ok || (cosAngle < 0.7 && !corner)) {
            ds = 0.5 * dsEff;
            if (s.log)
                s.log("  step " + fmt("%.2e", dsEff) + " rejected (" +
                      (c.ok ? "tangent turns " + fmt("%.0f", std::acos(cosAngle) * 57.3) + " deg"
                            : c.message) +
                      "): " + fmt("%.2e", ds));
            if (ds < s.dsMin) {
                // Every step fails within foldConfirm of the branch's extreme: its end. Where
                // stable and
                // unstable cycles meet at a fold of a piecewise smooth flow, Newton may not
                // converge past it (the report's bogie: two cycles 0.03 mm apart at 53.6 m/s); the
                // extreme is then the fold, stated as the end of the branch.
                if (!res.foldFound && std::abs(extreme.p - start.p) > s.foldConfirm &&
                    std::abs(cur.p - extreme.p) < s.foldConfirm) {
                    res.foldFound = true;
                    res.foldAtEnd = true;
                    res.foldP = extreme.p;
                    res.foldOrbit = extreme;
                    double lo = extreme.p, hi = extreme.p;
                    for (const OrbitPoint& q : res.points)
                        if (std::abs(q.p - extreme.p) < s.foldConfirm)
                            lo = std::min(lo, q.p), hi = std::max(hi, q.p);
                    res.foldScatter = hi - lo;
                    res.events.push_back(
                        {"fold", extreme.p, cur.p,
                         "fold (saddle-node of cycles) at " + fmt("%.3f", extreme.p) +
                             ": the branch ends at its extreme, no step beyond it converges (" +
                             c.message + ")"});
                }
                return stop(c.message, true);
            }
            continue;
        }
        OrbitPoint next = c.orbit;
        next.corner = corner;
        next.arclength = cur.arclength + dsEff;
        // Fold: the extreme p along the branch, confirmed once p has come back from it by
        // foldConfirm. Near a fold of a piecewise smooth flow the computed points scatter (the
        // report's bogie: by ~0.05 m/s over the last 0.1 m/s), and the tangent's p-component
        // changes sign back and forth; the extreme is robust to that.
        if (direction * (next.p - extreme.p) > 0) extreme = next;
        if (!res.foldFound && direction * (extreme.p - next.p) > s.foldConfirm) {
            res.foldFound = true;
            res.foldP = extreme.p;
            res.foldOrbit = extreme;
            double lo = extreme.p, hi = extreme.p;  // scatter: points within foldConfirm of it
            for (const OrbitPoint& q : res.points)
                if (std::abs(q.p - extreme.p) < s.foldConfirm)
                    lo = std::min(lo, q.p), hi = std::max(hi, q.p);
            res.foldScatter = hi - lo;
            res.events.push_back({"fold", extreme.p, cur.p,
                                  "fold (saddle-node of cycles) at " + fmt("%.3f", extreme.p) +
                                      " (the branch's extreme; points within " +
                                      fmt("%.3g", s.foldConfirm) + " of it span " +
                                      fmt("%.3f", res.foldScatter) + ")"});
        }
        const Counts before = outside(cur), after = outside(next);
        if (before.realNegative != after.realNegative) {
            res.events.push_back({"period-doubling", next.p, cur.p,
                                  "a real multiplier crosses -1 between " + fmt("%.3f", cur.p) +
                                      " and " + fmt("%.3f", next.p)});
        }
        // A real multiplier through +1 where p keeps its sense (no fold between): a branch
        // point, where another branch of cycles crosses this one (a symmetric vehicle: the
        // symmetry-breaking pitchfork, the asymmetric cycles on the side where the symmetric one
        // is unstable).
        const bool turned = res.points.size() >= 2 &&
                            (next.p - cur.p) * (cur.p - res.points[res.points.size() - 2].p) <= 0;
        if (before.realPositive != after.realPositive && tangentP(cur) * tangentP(next) > 0 &&
            !turned && !next.corner) {
            res.events.push_back({"branch-point", next.p, cur.p,
                                  "a real multiplier crosses +1 between " + fmt("%.3f", cur.p) +
                                      " and " + fmt("%.3f", next.p) +
                                      " without a fold: a branch point of cycles (symmetry-"
                                      "breaking pitchfork or transcritical); the other branch is "
                                      "not followed"});
        }
        if (before.complexPairs != after.complexPairs) {
            res.events.push_back({"torus", next.p, cur.p,
                                  "a complex pair of multipliers crosses the unit circle "
                                  "(Neimark-Sacker) between " +
                                      fmt("%.3f", cur.p) + " and " + fmt("%.3f", next.p)});
        }
        res.points.push_back(next);
        if (s.onPoint) {
            const std::string why = s.onPoint(next);
            if (!why.empty()) return stop(why, false);
        }
        if (res.foldFound && s.stopAtFold) return stop("stopped at the fold (as asked)", false);
        if (next.p < s.pMin) return stop("reached the lowest speed asked for", false);
        if (next.p > s.pMax) return stop("reached the highest speed asked for", false);
        if (next.iterations <= 3) ds = std::min(s.dsMax, 1.5 * dsEff);
        if (next.iterations >= s.maxNewtonIterations - 1) ds = 0.7 * dsEff;
        cur = next;
        Lcur = c.L;
    }
    return stop("reached the largest number of points (" + std::to_string(s.maxPoints) + ")",
                false);
}

}  // namespace bogie
