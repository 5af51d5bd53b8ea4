#pragma once
/// @file
/// Time integration of a vehicle model over its state (of the size its layout declares).
///
/// An integrator advances the state to requested output times (dense output: the solver's own step
/// sequence is not disturbed by the output grid). The reference model uses SUNDIALS (ARKODE with an
/// SDIRK table as the report's SDIRK, ARKODE ERKStep explicit Runge-Kutta, or CVODE BDF); the
/// multibody model brings Simbody's integrators behind the same interface.

#include <memory>
#include <string>
#include <vector>

#include "bogie/models/bogie_model.h"

namespace bogie {

struct SolverSettings {
    std::string name;    ///< empty: the model's default
    double rtol = 1e-8;  ///< relative tolerance (report: 1e-8)
    double atol = 1e-9;  ///< absolute tolerance of positions [m, rad]
    /// Absolute tolerance of the states in units per second (rates, spin perturbations) as
    /// atol x rateScale_per_s: a rate error of atol w moves a position by atol within 1/w, so
    /// with w the highest angular frequency of the vehicle motions the analyses follow, both
    /// weigh alike. Default 100 1/s (16 Hz, the top of the 0.1-20 Hz hunting band); the lightly
    /// damped 230-270 Hz wheelset contact modes, whose rates are large against their um
    /// amplitudes, then no longer set the step. 1: one atol for every state (before). Measured
    /// (bench_work_precision): 3.6 times fewer steps on the 130 m/s limit cycle, amplitude within
    /// 2e-5 and frequency within 1e-6 of the rtol 1e-10 run, the nonlinear critical speed
    /// unchanged. SUNDIALS solvers only; Simbody weighs its states itself.
    double rateScale_per_s = 100;
    double maxStep_s = 0;     ///< 0: no limit
    long maxSteps = 5000000;  ///< per output interval (SUNDIALS counts steps per call)
};

struct IntegratorStats {
    long steps = 0;
    long rhsEvaluations = 0;
    long jacobianEvaluations = 0;
    long errorTestFailures = 0;
    long nonlinearFailures = 0;
};

class TimeIntegrator {
  public:
    virtual ~TimeIntegrator() = default;
    virtual std::string name() const = 0;
    /// Starts (or restarts) at (t0, y0).
    virtual void initialize(double t0_s, const StateVector& y0) = 0;
    /// Advances to t_out and returns the state there (valid until the next call).
    /// @throws DerailmentError when the model derails, SolverError when the solver fails.
    virtual const StateVector& advanceTo(double tOut_s) = 0;
    virtual IntegratorStats stats() const = 0;
    /// The flow from (t0, y0) to tOut and its sensitivity to the start along the columns of V
    /// (n x k, in the states' units): S = (d y(tOut) / d y0) V, by the variational equations
    /// integrated with the flow. False (and nothing done) when the integrator has none; the
    /// caller then differences flows. Leaves the integrator at tOut as advanceTo does.
    /// @throws DerailmentError, SolverError as advanceTo.
    virtual bool flowSensitivity(double /*t0_s*/, const StateVector& /*y0*/, double /*tOut_s*/,
                                 const Eigen::MatrixXd& /*V*/, StateVector& /*yT*/,
                                 Eigen::MatrixXd& /*S*/) {
        return false;
    }
    /// Extra output columns (e.g. the multibody model's spin angles) at the last advanceTo().
    virtual std::vector<std::pair<std::string, double>> extraOutputs() const { return {}; }
};

/// SUNDIALS integrators for a model that provides rhs():
/// "erk" (default):   ARKODE ERKStep, explicit Dormand-Prince 5(4) with its error estimate; no
///                    Jacobian, no linear solve. Its step is held by the stability of the lightly
///                    damped wheelset contact modes (|lambda| ~ 1700 1/s), not by accuracy: on the
///                    130 m/s limit cycle 2.2 k steps per simulated second, about twice as fast as
///                    bdf at the same accuracy (bench_work_precision, README "Work precision");
/// "bdf":             CVODE variable-order BDF, dense Newton, finite-difference Jacobian (the
///                    bifurcation job's shooting flows: smooth in their start state);
/// "sdirk":           ARKODE ARKStep, fully implicit, SDIRK 5-stage 4th order (Hairer-Wanner),
///                    dense Newton with a finite-difference Jacobian (the report's solver);
/// "esdirk":          ARKODE ESDIRK 7-stage 5th order (Kennedy-Carpenter).
/// @throws InputError for an unknown name.
std::unique_ptr<TimeIntegrator> makeSundialsIntegrator(BogieModel& model,
                                                       const SolverSettings& settings);

/// Names accepted by makeSundialsIntegrator.
std::vector<std::string> sundialsIntegratorNames();

/// True for the reference model's explicit solver ("erk", the default when the name is empty).
bool isExplicitSundialsSolver(const std::string& name);

}  // namespace bogie
