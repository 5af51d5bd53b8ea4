#include "bogie/profiles/smoothing_spline.h"

#include <Eigen/Sparse>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace bogie {

SmoothingSpline::SmoothingSpline(std::vector<double> y, const std::vector<double>& z,
                                 double cutoff)
    : m_y(std::move(y)), m_f(z), m_g(m_y.size(), 0.0) {
    const int n = static_cast<int>(m_y.size());
    assert(n >= 3 && z.size() == m_y.size() && cutoff >= 0);
    std::vector<double> h(static_cast<std::size_t>(n - 1));
    for (int i = 0; i + 1 < n; ++i) {
        h[i] = m_y[i + 1] - m_y[i];
        if (!(h[i] > 0)) throw std::invalid_argument("SmoothingSpline: abscissae not increasing");
    }
    const double hbar = (m_y.back() - m_y.front()) / (n - 1);
    // sum_i w_i e_i^2 ~ (1/hbar) integral e^2 dy, so the transfer function is
    // 1 / (1 + lambda hbar k^4) at wavenumber k: lambda hbar = (L / 2 pi)^4 puts the half-power
    // point at wavelength L.
    const double lambda = std::pow(cutoff / (2 * M_PI), 4) / hbar;
    // inverse weights 1/w_i
    std::vector<double> winv(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double left = i > 0 ? h[i - 1] : h[0];
        const double right = i + 1 < n ? h[i] : h[n - 2];
        winv[i] = hbar / (0.5 * (left + right));
    }
    const int m = n - 2;  // interior knots
    // Q: n x m, column j (interior knot j+1) has entries at rows j, j+1, j+2.
    auto q = [&](int row, int col) -> double {
        const int k = col + 1;  // knot index
        if (row == k - 1) return 1.0 / h[k - 1];
        if (row == k) return -1.0 / h[k - 1] - 1.0 / h[k];
        if (row == k + 1) return 1.0 / h[k];
        return 0.0;
    };
    using Trip = Eigen::Triplet<double>;
    std::vector<Trip> trips;
    trips.reserve(static_cast<std::size_t>(5 * m));
    Eigen::VectorXd rhs(m);
    for (int j = 0; j < m; ++j) {
        const int k = j + 1;
        rhs[j] = (m_f[k + 1] - m_f[k]) / h[k] - (m_f[k] - m_f[k - 1]) / h[k - 1];
        for (int jj = std::max(0, j - 2); jj <= std::min(m - 1, j + 2); ++jj) {
            double v = 0;
            if (jj == j) v += (h[k - 1] + h[k]) / 3.0;
            if (jj == j + 1 || jj == j - 1) v += h[std::max(j, jj) + 0] / 6.0;
            if (lambda > 0) {
                double s = 0;
                for (int row = std::max(j, jj); row <= std::min(j, jj) + 2; ++row)
                    s += q(row, j) * winv[row] * q(row, jj);
                v += lambda * s;
            }
            if (v != 0) trips.emplace_back(j, jj, v);
        }
    }
    Eigen::SparseMatrix<double> a(m, m);
    a.setFromTriplets(trips.begin(), trips.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
    if (solver.info() != Eigen::Success)
        throw std::runtime_error("SmoothingSpline: factorisation failed");
    const Eigen::VectorXd gamma = solver.solve(rhs);
    for (int j = 0; j < m; ++j) m_g[j + 1] = gamma[j];
    if (lambda > 0) {
        for (int i = 0; i < n; ++i) {
            double qg = 0;
            for (int j = std::max(0, i - 2); j <= std::min(m - 1, i); ++j) qg += q(i, j) * gamma[j];
            m_f[i] -= lambda * winv[i] * qg;
        }
    }
}

void SmoothingSpline::evaluate(double y, double& f, double& df, double& d2f) const {
    const auto it = std::upper_bound(m_y.begin(), m_y.end(), y);
    std::size_t i = it == m_y.begin() ? 0 : static_cast<std::size_t>(it - m_y.begin()) - 1;
    if (i >= m_y.size() - 1) i = m_y.size() - 2;
    const double h = m_y[i + 1] - m_y[i];
    const double a = (m_y[i + 1] - y) / h, b = 1 - a;
    f = a * m_f[i] + b * m_f[i + 1] + ((a * a * a - a) * m_g[i] + (b * b * b - b) * m_g[i + 1]) * h * h / 6;
    df = (m_f[i + 1] - m_f[i]) / h - (3 * a * a - 1) / 6 * h * m_g[i] + (3 * b * b - 1) / 6 * h * m_g[i + 1];
    d2f = a * m_g[i] + b * m_g[i + 1];
}

}  // namespace bogie
