#include "bogie/analysis/safety.h"

#include <fftw3.h>

#include <cmath>
#include <limits>
#include <regex>

#include "bogie/common/errors.h"

namespace bogie {

std::vector<int> frameLateralCoordinates(const StateLayout& layout) {
    std::vector<int> out;
    const int q5 = layout.findCoordinate("q5");
    if (q5 >= 0 && layout.findCoordinate("q1") >= 0) return {q5};
    static const std::regex frame("(bf[0-9]+|frame)_y");
    for (int i : layout.positions())
        if (std::regex_match(layout.name(i), frame)) out.push_back(i);
    return out;
}

SafetyEvaluator::SafetyEvaluator(BogieModel& model)
    : m_model(model), m_frames(frameLateralCoordinates(model.layout())) {
    // Static wheel loads: Q at the centred state on straight level track with ideal rails
    // (penetration zero: the
    // table's static load N0; the spin creep force's vertical share included). A curved program
    // is swapped for a straight one and restored (the multibody model rebuilds its track frames:
    // construct this before an integrator is initialized).
    const OperatingProgram saved = model.program();
    const bool swap = saved.isCurved() || saved.start.superelevation_rad != 0 ||
                      saved.superelevationRate_rad_per_s != 0 || saved.irregularity;
    if (swap) {
        OperatingProgram straight;
        straight.start.speed_mps = saved.start.speed_mps;
        model.setProgram(straight);
    }
    const ContactOutput c0 = model.contacts(0.0, StateVector::Zero(model.layout().size()));
    if (swap) model.setProgram(saved);
    for (const WheelContactOutput& w : c0) m_Q0.push_back(w.Fz_N + w.Nz_N);
    for (std::size_t i = 0; i < m_Q0.size(); ++i)
        if (!(m_Q0[i] > 0))
            throw SolverError("safety quantities: the static wheel load of wheel " +
                              std::to_string(i) + " is " + std::to_string(m_Q0[i]) +
                              " N at the centred state; the contact table's N0 must be positive");
}

std::vector<std::string> SafetyEvaluator::columns() const {
    const StateLayout& l = m_model.layout();
    std::vector<std::string> c{"t", "s_m"};
    for (const WheelsetInfo& w : l.wheelsets)
        for (const std::string& wheel : w.wheels)
            for (const char* q : {"_Y_N", "_Q_N", "_Y_over_Q", "_dQ_over_Q0"})
                c.push_back(wheel + q);
    for (const WheelsetInfo& w : l.wheelsets) c.push_back(w.name + "_sumY_N");
    for (int f : m_frames) c.push_back(l.name(f) + "_ddot_mps2");
    return c;
}

void SafetyEvaluator::evaluate(double t, const StateVector& /*y*/, const ContactOutput& contacts,
                               std::vector<double>& row) const {
    const StateLayout& l = m_model.layout();
    row.clear();  // (the caller's row keeps its capacity: no allocation per output)
    row.push_back(t);
    row.push_back(m_model.program().distance_m(t));
    for (std::size_t k = 0; k < contacts.size(); ++k) {
        const WheelContactOutput& w = contacts[k];
        const double Y = w.Fy_N + w.Ny_N, Q = w.Fz_N + w.Nz_N;
        row.push_back(Y);
        row.push_back(Q);
        row.push_back(Q > 0 ? std::abs(Y) / Q : std::numeric_limits<double>::infinity());
        row.push_back((m_Q0[k] - Q) / m_Q0[k]);
    }
    // per wheelset the sum of its wheels' Y (each wheel's Y is row[2 + 4 k])
    const std::size_t sums = row.size();
    row.insert(row.end(), l.wheelsets.size(), 0.0);
    for (std::size_t k = 0; k < contacts.size(); ++k) row[sums + k / 2] += row[2 + 4 * k];
    row.insert(row.end(), m_frames.size(), std::numeric_limits<double>::quiet_NaN());
}

std::vector<double> SafetyEvaluator::frameRates(const StateVector& y) const {
    std::vector<double> v;
    frameRates(y, v);
    return v;
}

void SafetyEvaluator::frameRates(const StateVector& y, std::vector<double>& rates) const {
    rates.clear();
    for (int f : m_frames) rates.push_back(y[m_model.layout()[f].partner]);
}

namespace {
template <class F>
std::vector<double> slidingWindow(const std::vector<double>& s, const std::vector<double>& x,
                                  double w, F finish) {
    if (s.size() != x.size()) throw InputError("sliding window: sizes differ");
    // running sums of the finite values; a window holding an infinite value (a lifted wheel's
    // Y/Q) is +inf, one holding a NaN is NaN: never dropped, never smeared beyond the window
    std::vector<double> out(x.size());
    std::size_t lo = 0, hi = 0;
    double sum = 0, sum2 = 0;
    long nInf = 0, nNaN = 0;
    auto add = [&](double v, int sign) {
        if (std::isnan(v))
            nNaN += sign;
        else if (std::isinf(v))
            nInf += sign;
        else
            sum += sign * v, sum2 += sign * v * v;
    };
    for (std::size_t i = 0; i < x.size(); ++i) {
        while (hi < x.size() && s[hi] <= s[i] + 0.5 * w) add(x[hi++], +1);
        while (s[lo] < s[i] - 0.5 * w) add(x[lo++], -1);
        out[i] = nNaN   ? std::numeric_limits<double>::quiet_NaN()
                 : nInf ? std::numeric_limits<double>::infinity()
                        : finish(sum, sum2, static_cast<double>(hi - lo));
    }
    return out;
}
}  // namespace

std::vector<double> slidingMeanOverDistance(const std::vector<double>& s,
                                            const std::vector<double>& x, double w) {
    return slidingWindow(s, x, w, [](double a, double, double n) { return a / n; });
}

std::vector<double> slidingRmsOverDistance(const std::vector<double>& s,
                                           const std::vector<double>& x, double w) {
    return slidingWindow(
        s, x, w, [](double, double b, double n) { return std::sqrt(std::max(0.0, b / n)); });
}

std::vector<double> bandPass(const std::vector<double>& x, double dt, double f1, double f2) {
    const int n = static_cast<int>(x.size());
    std::vector<double> y(x.size(), 0.0);
    if (n < 4) return y;
    double* in = fftw_alloc_real(static_cast<std::size_t>(n));
    fftw_complex* spec = fftw_alloc_complex(static_cast<std::size_t>(n / 2 + 1));
    const fftw_plan fwd = fftw_plan_dft_r2c_1d(n, in, spec, FFTW_ESTIMATE);
    const fftw_plan inv = fftw_plan_dft_c2r_1d(n, spec, in, FFTW_ESTIMATE);
    for (int i = 0; i < n; ++i) in[i] = x[static_cast<std::size_t>(i)];
    fftw_execute(fwd);
    for (int k = 0; k <= n / 2; ++k) {
        const double f = k / (n * dt);
        if (k == 0 || f < f1 || f > f2) spec[k][0] = spec[k][1] = 0;
    }
    fftw_execute(inv);
    for (int i = 0; i < n; ++i) y[static_cast<std::size_t>(i)] = in[i] / n;
    fftw_destroy_plan(fwd);
    fftw_destroy_plan(inv);
    fftw_free(in);
    fftw_free(spec);
    return y;
}

double nadalLimit(double g, double mu) { return (std::tan(g) - mu) / (1 + mu * std::tan(g)); }

double prudhommeLimit_N(double P0_N, double alpha) { return alpha * (10e3 + P0_N / 3); }

double frameAccelerationRmsLimit_mps2(double m_kg) { return 0.5 * (12 - m_kg / 1000 / 5); }

}  // namespace bogie
