// Stability limit of an explicit Runge-Kutta step on a linearized system; see stability_step.h.

#include "stability_step.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace bogie {

std::complex<double> stabilityFunction(ARKodeButcherTable B, std::complex<double> z) {
    // k = (I - z A)^-1 1 by forward substitution (A strictly lower), R = 1 + z b^T k
    std::vector<std::complex<double>> k(static_cast<std::size_t>(B->stages));
    std::complex<double> sum = 0.0;
    for (int i = 0; i < B->stages; ++i) {
        std::complex<double> ki = 1.0;
        for (int j = 0; j < i; ++j) ki += z * B->A[i][j] * k[static_cast<std::size_t>(j)];
        k[static_cast<std::size_t>(i)] = ki;
        sum += B->b[i] * ki;
    }
    return 1.0 + z * sum;
}

namespace {

bool stableAt(ARKodeButcherTable B, std::complex<double> z) {
    const double bound = std::max(1.0, std::exp(z.real()));
    return std::abs(stabilityFunction(B, z)) <= bound * (1 + 1e-6);
}

}  // namespace

double stabilityStepLimit(ARKodeButcherTable B, const Eigen::VectorXcd& eigenvalues) {
    double largest = 0;
    for (const auto& l : eigenvalues) largest = std::max(largest, std::abs(l));
    if (!(largest > 0) || !std::isfinite(largest)) return std::numeric_limits<double>::infinity();
    double limit = std::numeric_limits<double>::infinity();
    for (const auto& l : eigenvalues) {
        const double m = std::abs(l);
        if (m < 0.1 * largest) continue;
        // |h lambda| from 0 upwards in steps of 1e-3 to the first unstable one (an explicit
        // method's region is bounded: |R| ~ |z|^s far out), then bisected to 1e-3 relative
        const std::complex<double> dir = l / m;
        double lo = 0, hi = 0;
        bool found = false;
        for (double r = 1e-3; r < 50; r += 1e-3) {
            if (!stableAt(B, r * dir)) {
                hi = r;
                found = true;
                break;
            }
            lo = r;
        }
        if (!found || lo == 0) continue;  // stable far out, or not even at the first step
        while (hi - lo > 1e-3 * lo) {
            const double mid = 0.5 * (lo + hi);
            (stableAt(B, mid * dir) ? lo : hi) = mid;
        }
        limit = std::min(limit, lo / m);
    }
    return limit;
}

Eigen::MatrixXd differenceJacobian(
    const std::function<void(double, const Eigen::VectorXd&, Eigen::VectorXd&)>& f, double t,
    const Eigen::VectorXd& y, const Eigen::VectorXd& floor) {
    const Eigen::Index n = y.size();
    Eigen::VectorXd f0(n), f1(n), yp = y;
    f(t, y, f0);
    Eigen::MatrixXd J(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
        const double d = 1e-8 * std::max(std::abs(y[j]), floor[j]);
        yp[j] = y[j] + d;
        f(t, yp, f1);
        J.col(j) = (f1 - f0) / (yp[j] - y[j]);
        yp[j] = y[j];
    }
    return J;
}

}  // namespace bogie
