// The largest step an explicit Runge-Kutta method can take on the linearized system: its
// stability function R(z) = 1 + z b^T (I - z A)^-1 1 (A strictly lower triangular, s stages;
// z = h lambda, dimensionless) against the eigenvalues lambda [1/s] of the Jacobian J = d f / d y
// at a state. The step [s] is stable on lambda while |R(h lambda)| <= max(1, |exp(h lambda)|):
// the numerical solution of each linear mode grows no faster than the mode itself. Where the
// step sits at that limit (the multibody model's explicit solvers at their default tolerances,
// on the nearly undamped 230-270 Hz wheelset contact modes), a step beyond it is rejected by
// the error test only after the unstable mode has grown: capping the step at the limit removes
// those rejected steps (measured on the report's bogie, 10 s at 130 m/s with erk4: 747 rejected
// steps without a cap). Internal to src/models (sundials_integrator.cpp) and its tests.
#pragma once

// <cstdio> first: arkode_butcher.h uses FILE without including it
// clang-format off
#include <cstdio>
#include <arkode/arkode_butcher.h>
// clang-format on

#include <Eigen/Core>
#include <complex>
#include <functional>

namespace bogie {

/// R(z) of an explicit table (A strictly lower triangular).
std::complex<double> stabilityFunction(ARKodeButcherTable B, std::complex<double> z);

/// The largest h [s] with |R(h lambda)| <= max(1, |exp(h lambda)|) (1 + 1e-6) for every h' <= h
/// and every eigenvalue lambda [1/s] of magnitude at least a tenth of the largest (the slow ones
/// do not bind first), to 0.1 % of h; infinity when there is no eigenvalue of nonzero magnitude.
double stabilityStepLimit(ARKodeButcherTable B, const Eigen::VectorXcd& eigenvalues);

/// The Jacobian d f / d y at (t, y) by forward differences, column j stepped by
/// 1e-8 max(|y_j|, floor_j) (floor_j in the units of y_j); f(t, y, ydot).
Eigen::MatrixXd differenceJacobian(
    const std::function<void(double, const Eigen::VectorXd&, Eigen::VectorXd&)>& f, double t,
    const Eigen::VectorXd& y, const Eigen::VectorXd& floor);

}  // namespace bogie
