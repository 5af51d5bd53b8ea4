#pragma once
/// @file
/// Cubic smoothing spline (Reinsch 1967; Green & Silverman 1994, ch. 2) through measured profile
/// points, so that point profiles have a continuous slope and curvature.
///
/// Law: f minimises  sum_i w_i (z_i - f(y_i))^2 + lambda * integral f''(y)^2 dy  with natural end
/// conditions (f'' = 0 at both ends). The weights are w_i = (local point spacing)/(mean spacing),
/// so the sum approximates an integral and uneven point spacing does not bias the fit. The smoothing
/// is set by a cut-off wavelength L: lambda = (L / 2 pi)^4 / hbar (hbar = mean spacing); features
/// longer than L pass almost unchanged, shorter ones (measurement noise, rounding of the printed
/// coordinates) are damped as 1 / (1 + (L / wavelength)^4). L = 0 gives the natural cubic
/// interpolating spline. Solved as one banded (pentadiagonal) SPD system with Eigen's sparse LDLT.
/// Units: whatever the caller uses for y and z (bogie uses metres).

#include <vector>

namespace bogie {

class SmoothingSpline {
public:
    /// @param y strictly increasing abscissae (at least 3), z values, L cut-off wavelength (>= 0).
    SmoothingSpline(std::vector<double> y, const std::vector<double>& z, double cutoff);

    double yMin() const { return m_y.front(); }
    double yMax() const { return m_y.back(); }
    /// Value, first and second derivative at y (clamped to the end intervals outside the range).
    void evaluate(double y, double& f, double& df, double& d2f) const;
    /// Fitted values at the knots.
    const std::vector<double>& fitted() const { return m_f; }

private:
    std::vector<double> m_y, m_f, m_g;  ///< knots, fitted values, second derivatives
};

}  // namespace bogie
