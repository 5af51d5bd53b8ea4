#include "bogie/analysis/nonlinear_critical.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "bogie/analysis/signal.h"

namespace bogie {

std::vector<int> HuntingDetector::watched(const StateLayout& layout) const {
    if (!coordinates.empty()) return coordinates;
    std::vector<int> w;
    for (const WheelsetInfo& ws : layout.wheelsets) w.push_back(ws.lateral);
    return w;
}

namespace {
double largestHalfRange(const TrajectoryRecorder& rec, const std::vector<int>& watched, double t0,
                        double t1) {
    double a = 0;
    for (int i : watched) {
        const double h = halfRange(rec.t, rec.series(i), t0, t1);
        if (std::isnan(h)) return h;
        a = std::max(a, h);
    }
    return a;
}
}  // namespace

double huntingAmplitude(const TrajectoryRecorder& rec, double window_s,
                        const std::vector<int>& watched) {
    if (rec.t.empty()) return 0;
    const double tEnd = rec.t.back();
    return largestHalfRange(rec, watched, tEnd - window_s, tEnd);
}

namespace {

// Keeps the last window of the watched states and stops the run when the envelope (the largest
// half range) falls below the threshold.
class EnvelopeMonitor : public SimulationObserver {
  public:
    EnvelopeMonitor(const NonlinearSearchSettings& s, std::vector<int> watched,
                    SimulationObserver* next)
        : m_s(s), m_watched(std::move(watched)), m_next(next) {}
    void onOutput(double t, const StateVector& y, const ContactOutput& c,
                  const std::vector<std::pair<std::string, double>>& e) override {
        if (m_next) m_next->onOutput(t, y, c, e);
        std::vector<double> values;
        values.reserve(m_watched.size());
        for (int i : m_watched) values.push_back(y[i]);
        m_buf.emplace_back(t, std::move(values));
        while (!m_buf.empty() && m_buf.front().first < t - m_s.detector.window_s) m_buf.pop_front();
        if (t - m_lastCheck < 0.1 - 1e-9) return;
        m_lastCheck = t;
        double amp = 0;
        for (std::size_t k = 0; k < m_watched.size(); ++k) {
            double lo = 1e300, hi = -1e300;
            for (const auto& p : m_buf) {
                lo = std::min(lo, p.second[k]);
                hi = std::max(hi, p.second[k]);
            }
            amp = std::max(amp, 0.5 * (hi - lo));
        }
        const double v = m_s.start.speed_mps + m_s.rate_mps2 * t;
        envelope.push_back({t, v, amp});
        const bool fullWindow = t >= m_s.detector.window_s;
        if (fullWindow && amp < m_s.detector.threshold_m && !died) {
            died = true;
            diedTime = t - m_s.detector.window_s;
            diedSpeed = m_s.start.speed_mps + m_s.rate_mps2 * diedTime;
        }
        if (v <= m_s.minSpeed_mps) stopNow = true;
    }
    bool wantsStop() const override { return died || stopNow; }

    std::vector<EnvelopePoint> envelope;
    bool died = false, stopNow = false;
    double diedTime = 0, diedSpeed = 0;

  private:
    const NonlinearSearchSettings& m_s;
    std::vector<int> m_watched;
    SimulationObserver* m_next;
    std::deque<std::pair<double, std::vector<double>>> m_buf;
    double m_lastCheck = -1;
};

}  // namespace

NonlinearCriticalResult findNonlinearCriticalSpeed(BogieModel& model, TimeIntegrator& integrator,
                                                   const StateVector& y0,
                                                   const NonlinearSearchSettings& s,
                                                   SimulationObserver* observer,
                                                   const ProgressCallback& progress) {
    NonlinearCriticalResult r;
    // 1. Settle on the attractor at the start speed.
    OperatingProgram settle;
    settle.start = s.start;
    model.setProgram(settle);
    TrajectoryRecorder rec;
    const SimulationResult sr =
        runSimulation(model, integrator, 0.0, y0, s.settle_s, s.outputStep_s, &rec);
    if (sr.derailed || sr.solverFailed) {
        r.deceleration = sr;
        return r;
    }
    const std::vector<int> watched = s.detector.watched(model.layout());
    r.startAmplitude_m = huntingAmplitude(rec, s.detector.window_s, watched);
    // Hunting = above the threshold and not decaying: the window before held at most twice the
    // amplitude (a transient from a far-away start state decays much faster than that).
    const double tEnd = rec.t.empty() ? 0 : rec.t.back();
    const double before =
        largestHalfRange(rec, watched, tEnd - 2 * s.detector.window_s, tEnd - s.detector.window_s);
    r.huntingAtStart =
        r.startAmplitude_m > s.detector.threshold_m && r.startAmplitude_m > 0.5 * before;
    r.stateAtStart = sr.finalState;
    if (!r.huntingAtStart) return r;
    // 2. Decelerate until the envelope dies.
    OperatingProgram ramp;
    ramp.start = s.start;
    ramp.speedRate_mps2 = s.rate_mps2;
    model.setProgram(ramp);
    EnvelopeMonitor monitor(s, watched, observer);
    const double tMax = (s.minSpeed_mps - s.start.speed_mps) / s.rate_mps2;
    ProgressCallback p;
    if (progress) p = progress;
    r.deceleration =
        runSimulation(model, integrator, 0.0, r.stateAtStart, tMax, s.outputStep_s, &monitor, p);
    r.envelope = monitor.envelope;
    if (monitor.died && monitor.diedTime <= 0) {
        // Below the threshold over the ramp's first whole window: the oscillation at the start
        // speed only just reached the threshold (a weak cycle or a slow transient), so there is no
        // hunting attractor to follow down, and no collapse to measure.
        r.huntingAtStart = false;
        r.weakAtStart = true;
        return r;
    }
    r.found = monitor.died;
    r.deadSpeed_mps = monitor.diedSpeed;
    r.speed_mps = monitor.diedSpeed;
    r.time_s = monitor.diedTime;
    if (r.found) {
        double maxAmp = 0;
        for (const auto& e : r.envelope) {
            if (e.t_s >= monitor.diedTime - 10.0 && e.t_s <= monitor.diedTime) {
                maxAmp = std::max(maxAmp, e.amplitude_m);
            }
        }
        for (const auto& e : r.envelope) {
            if (e.t_s <= monitor.diedTime && e.amplitude_m >= 0.5 * maxAmp) {
                r.speed_mps = e.speed_mps;
                r.time_s = e.t_s;
            }
        }
    }
    return r;
}

SimulationResult rampToSpeed(BogieModel& model, TimeIntegrator& integrator,
                             const OperatingPoint& start, double rate_mps2, const StateVector& y,
                             double to_mps, double outputStep_s) {
    const double t_s = std::abs(to_mps - start.speed_mps) / std::abs(rate_mps2);
    if (!(t_s > 0)) {
        SimulationResult r;
        r.finalState = y;
        return r;
    }
    OperatingProgram ramp;
    ramp.start = start;
    ramp.speedRate_mps2 = (to_mps < start.speed_mps ? -1.0 : 1.0) * std::abs(rate_mps2);
    model.setProgram(ramp);
    return runSimulation(model, integrator, 0.0, y, t_s, outputStep_s, nullptr);
}

std::vector<StepResult> runStepProtocol(BogieModel& model, TimeIntegrator& integrator,
                                        const StateVector& y0, const OperatingPoint& base,
                                        const std::vector<double>& speeds, double hold_s,
                                        const HuntingDetector& detector, double outputStep_s,
                                        SimulationObserver* observer) {
    std::vector<StepResult> out;
    StateVector y = y0;
    double t0 = 0;
    for (double v : speeds) {
        OperatingProgram p;
        p.start = base;
        p.start.speed_mps = v;
        model.setProgram(p);
        // Forward the outputs with continuous time.
        struct Shift : SimulationObserver {
            SimulationObserver* next;
            TrajectoryRecorder rec;
            double offset;
            void onOutput(double t, const StateVector& ys, const ContactOutput& c,
                          const std::vector<std::pair<std::string, double>>& e) override {
                rec.onOutput(t, ys, c, e);
                if (next) next->onOutput(t + offset, ys, c, e);
            }
        } shift;
        shift.next = observer;
        shift.offset = t0;
        const SimulationResult r =
            runSimulation(model, integrator, 0.0, y, hold_s, outputStep_s, &shift);
        StepResult sr;
        sr.speed_mps = v;
        sr.amplitude_m =
            huntingAmplitude(shift.rec, detector.window_s, detector.watched(model.layout()));
        sr.hunting = sr.amplitude_m > detector.threshold_m;
        out.push_back(sr);
        y = r.finalState;
        t0 += hold_s;
        if (r.derailed) break;
    }
    return out;
}

}  // namespace bogie
