#include "bogie/analysis/bifurcation.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "bogie/analysis/signal.h"
#include "bogie/common/errors.h"

namespace bogie {

VehicleShooting::VehicleShooting(BogieModel& model, TimeIntegrator& integrator,
                                 const OperatingPoint& base)
    : m_model(model), m_integrator(integrator), m_base(base) {}

void VehicleShooting::setSpeed(double v) {
    if (m_model.program().isConstant() && m_model.program().start.speed_mps == v &&
        m_model.program().start.curvature_per_m == m_base.curvature_per_m &&
        m_model.program().start.superelevation_rad == m_base.superelevation_rad)
        return;
    OperatingProgram p;
    p.start = m_base;
    p.start.speed_mps = v;
    m_model.setProgram(p);
}

void VehicleShooting::flow(double v, const Eigen::VectorXd& y0, double T, Eigen::VectorXd& yT) {
    setSpeed(v);
    m_integrator.initialize(0.0, y0);
    yT = m_integrator.advanceTo(T);
}

bool VehicleShooting::flowSensitivity(double v, const Eigen::VectorXd& y0, double T,
                                      const Eigen::MatrixXd& V, Eigen::VectorXd& yT,
                                      Eigen::MatrixXd& S) {
    setSpeed(v);
    return m_integrator.flowSensitivity(0.0, y0, T, V, yT, S);
}

void VehicleShooting::rhs(double v, const Eigen::VectorXd& y, Eigen::VectorXd& f) {
    setSpeed(v);
    m_model.rhs(0.0, y, f);
}

void VehicleShooting::project(double v, Eigen::VectorXd& y) {
    if (m_slaved.empty()) return;
    setSpeed(v);
    const StateLayout& l = m_model.layout();
    const int nf = static_cast<int>(m_slaved.size());
    auto slaved = [&](int k) { return m_slaved[static_cast<std::size_t>(k)]; };
    auto accel = [&](const Eigen::VectorXd& yy, Eigen::VectorXd& a) {
        m_model.rhs(0.0, yy, m_f);
        a.resize(nf);
        for (int k = 0; k < nf; ++k) a[k] = m_f[l[slaved(k)].partner];
    };
    Eigen::VectorXd a, ap;
    Eigen::MatrixXd J(nf, nf);
    auto jacobian = [&](const Eigen::VectorXd& yy) {
        const double h = 1e-9;
        accel(yy, a);
        for (int k = 0; k < nf; ++k) {
            Eigen::VectorXd yp = yy;
            yp[slaved(k)] += h;
            accel(yp, ap);
            J.col(k) = (ap - a) / h;
        }
    };
    for (int pass = 0; pass < 2; ++pass) {
        for (int it = 0; it < 4; ++it) {  // positions: a_f = 0
            jacobian(y);
            const Eigen::VectorXd dq = J.partialPivLu().solve(-a);
            for (int k = 0; k < nf; ++k) y[slaved(k)] += dq[k];
            if (dq.lpNorm<Eigen::Infinity>() < 1e-13) break;
        }
        jacobian(y);  // rates: along the motion of the other states
        m_model.rhs(0.0, y, m_f);
        Eigen::VectorXd ydot = m_f;
        for (int k = 0; k < nf; ++k) ydot[slaved(k)] = 0, ydot[l[slaved(k)].partner] = 0;
        const double eps = 1e-5;  // [s]
        accel(y + eps * ydot, ap);
        const Eigen::VectorXd qdot = J.partialPivLu().solve(-(ap - a) / eps);
        for (int k = 0; k < nf; ++k) y[l[slaved(k)].partner] = qdot[k];
    }
}

StartCycle findStartCycle(BogieModel& model, TimeIntegrator& integrator, const OperatingPoint& op,
                          const Eigen::VectorXd& y, double settle_s, int sectionIndex,
                          double sectionValue, double threshold_m) {
    StartCycle c;
    c.speed_mps = op.speed_mps;
    OperatingProgram p;
    p.start = op;
    model.setProgram(p);
    // Settle in chunks of settle_s until the oscillation's amplitude over the last second is
    // within 1 % of the second before (a start on a still-growing or decaying transient is far
    // from the cycle, and Newton does not converge from it: measured at R = 2000 m, 55 m/s,
    // where 10 s end at 1.35 mm, still growing), at most kMaxChunks chunks.
    constexpr int kMaxChunks = 6;
    TrajectoryRecorder rec;
    const double dt = 1e-3;
    SimulationResult r;
    Eigen::VectorXd start = y;
    double t = 0;
    for (int chunk = 0; chunk < kMaxChunks; ++chunk) {
        rec = TrajectoryRecorder();
        r = runSimulation(model, integrator, t, start, t + settle_s, dt, &rec);
        if (r.derailed || r.solverFailed || settle_s < 2.5) break;
        const double te = r.tEnd_s;
        const double a1 = halfRange(rec.t, rec.series(sectionIndex), te - 1.0, te);
        const double a0 = halfRange(rec.t, rec.series(sectionIndex), te - 2.0, te - 1.0);
        c.settled_s = te;
        if (!(a1 > threshold_m) || std::abs(a1 - a0) <= 0.01 * a1) break;
        start = r.finalState;
        t = te;
    }
    char b[256];
    if (r.derailed) {
        std::snprintf(b, sizeof b, "the start run at %.2f m/s derailed at %.2f s: ", op.speed_mps,
                      r.derailmentTime_s);
        c.message = b + r.derailmentMessage;
        return c;
    }
    if (r.solverFailed) {
        c.message = "the start run failed: " + r.solverMessage;
        return c;
    }
    const int pos = sectionIndex;
    const double t1 = r.tEnd_s, t0 = std::max(rec.t.front(), t1 - 1.0);
    c.amplitude_m = halfRange(rec.t, rec.series(pos), t0, t1);
    // Upward crossings of the section.
    std::vector<double> times;
    std::vector<Eigen::VectorXd> states;
    for (std::size_t k = 1; k < rec.t.size(); ++k) {
        const double a = rec.y[k - 1][sectionIndex] - sectionValue,
                     bb = rec.y[k][sectionIndex] - sectionValue;
        if (rec.t[k] < t0 || !(a < 0 && bb >= 0)) continue;
        const double w = a / (a - bb);
        times.push_back(rec.t[k - 1] + w * dt);
        states.push_back((1 - w) * rec.y[k - 1] + w * rec.y[k]);
    }
    c.crossings = static_cast<int>(times.size());
    if (!(c.amplitude_m > threshold_m) || times.size() < 2) {
        std::snprintf(b, sizeof b,
                      "no limit cycle at %.2f m/s after %.1f s: %s swings %.4f mm over the last "
                      "second (hunting threshold %.3f mm), %d section crossings",
                      op.speed_mps, settle_s, model.layout().name(pos).c_str(), c.amplitude_m * 1e3,
                      threshold_m * 1e3, c.crossings);
        c.message = b;
        return c;
    }
    c.period_s = times.back() - times[times.size() - 2];
    c.y0 = states.back();
    c.y0[sectionIndex] = sectionValue;
    c.found = true;
    return c;
}

TrajectoryRecorder recordOrbit(BogieModel& model, TimeIntegrator& integrator,
                               const OperatingPoint& base, const OrbitPoint& orbit, int samples) {
    OperatingProgram p;
    p.start = base;
    p.start.speed_mps = orbit.p;
    model.setProgram(p);
    TrajectoryRecorder rec;
    const double dt = orbit.period_s / samples;
    const SimulationResult r =
        runSimulation(model, integrator, 0.0, orbit.y0, orbit.period_s + 0.5 * dt, dt, &rec);
    if (r.derailed) throw SolverError("the orbit derails: " + r.derailmentMessage);
    if (r.solverFailed) throw SolverError("the orbit's integration failed: " + r.solverMessage);
    return rec;
}

// The floor of a state's scale relative to the largest half range of its unit: the vertical and
// roll contact states move by microns and um/s, lightly damped at 230-280 Hz and periodic only to
// the solver's error at their own scale; measured on the report's bogie at 130 m/s, Newton stalls
// at residuals of their own amplitude with a floor of 1e-3.
constexpr double kScaleFloor = 0.05;

Eigen::VectorXd orbitScales(const TrajectoryRecorder& orbit, const StateLayout& layout,
                            Eigen::VectorXd* perUnit) {
    const int n = layout.size();
    Eigen::VectorXd half(n);
    std::map<std::string, double> largest;
    for (int j = 0; j < n; ++j) {
        double lo = orbit.y.front()[j], hi = lo;
        for (const auto& y : orbit.y) lo = std::min(lo, y[j]), hi = std::max(hi, y[j]);
        half[j] = 0.5 * (hi - lo);
        double& m = largest[layout[j].unit];
        m = std::max(m, half[j]);
    }
    if (perUnit) {
        perUnit->resize(n);
        for (int j = 0; j < n; ++j) (*perUnit)[j] = std::max(largest[layout[j].unit], 1e-12);
    }
    for (int j = 0; j < n; ++j) {
        const double floor = std::max(kScaleFloor * largest[layout[j].unit], 1e-12);
        half[j] = std::max(half[j], floor);
    }
    return half;
}

}  // namespace bogie
