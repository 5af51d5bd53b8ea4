#pragma once
/// @file
/// Time integration of a vehicle model over its state (of the size its layout declares).
///
/// An integrator advances the state to requested output times (dense output: the solver's own step
/// sequence is not disturbed by the output grid). The reference model uses SUNDIALS (ARKODE with an
/// SDIRK table as the report's SDIRK, ARKODE ERKStep explicit Runge-Kutta, or CVODE BDF); the
/// multibody model is integrated by the same explicit solvers over its full Simbody state
/// (OdeSystem), or by Simbody's integrators behind the same interface.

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
    /// unchanged. SUNDIALS solvers only (the multibody model's erk4, erk3 and erk too); Simbody's
    /// own integrators weigh their states themselves.
    double rateScale_per_s = 100;
    double maxStep_s = 0;  ///< 0: no limit
    /// erk3 and erk4: cap the step at the method's stability limit on the system linearized at
    /// the start (the largest h with |R(h lambda)| <= max(1, |exp(h lambda)|) for the Jacobian's
    /// eigenvalues lambda; stability_step.h). These two run where their step sits at that limit
    /// (the wheelset contact modes); without the cap the error test finds it by rejected steps.
    /// Measured on the report's bogie, multibody model, 10 s at 130 m/s: 25.6 k evaluations
    /// instead of 28.4 k (84 rejected steps instead of 747), amplitude and frequency within
    /// 2e-4 of the tight run. Scenario key `stability_step_cap` (default true).
    bool stabilityStepCap = true;
    long maxSteps = 5000000;  ///< per output interval (SUNDIALS counts steps per call)
    /// The scenario key these settings came from, for messages ("solver", "simbody_solver").
    std::string scenarioKey = "solver";
};

/// The multibody model's default solver (`simbody_solver` unless the scenario says otherwise):
/// erk4 at rtol 1e-5, atol 1e-6 m (rates x 100 1/s). Its step sits at the stability limit of the
/// wheelset contact modes (2 sqrt 2 / |lambda|, |lambda| ~ 1700 1/s), where classic Runge-Kutta 4
/// takes 25 % fewer evaluations than Bogacki-Shampine (erk3, the default before); on the 130 m/s
/// limit cycle the amplitude and frequency are within the aims 0.2 % / 0.1 % of Simbody's RK
/// Merson at 1e-9 (README "Work precision" and "Speed").
inline SolverSettings defaultSimbodySolver() {
    SolverSettings s;
    s.scenarioKey = "simbody_solver";
    s.name = "erk4";
    s.rtol = 1e-5;
    s.atol = 1e-6;
    return s;
}

struct IntegratorStats {
    long steps = 0;
    long rhsEvaluations = 0;
    long jacobianEvaluations = 0;
    long errorTestFailures = 0;
    long nonlinearFailures = 0;
    /// The explicit solvers' step cap from the stability limit of the system linearized at the
    /// start [s] (erk3, erk4; 0: none).
    double stabilityStepCap_s = 0;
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
    /// False for Simbody's own integrators: one relative accuracy (rtol), no absolute tolerance.
    virtual bool hasAbsoluteTolerance() const { return true; }
};

/// SUNDIALS integrators for a model that provides rhs():
/// "erk" (default):   ARKODE ERKStep, explicit Dormand-Prince 5(4) with its error estimate; no
///                    Jacobian, no linear solve. On the reference model at the defaults its step
///                    (about 0.45 ms) is held by the positions' absolute tolerance, well inside
///                    the stability of the lightly damped wheelset contact modes (|lambda| ~
///                    1700 1/s, h |lambda| ~ 0.7): 2.2 k steps per simulated second on the
///                    130 m/s limit cycle, about twice as fast as bdf at the same accuracy
///                    (bench_work_precision, README "Work precision");
/// "erk3":            ARKODE ERKStep, explicit Bogacki-Shampine 3(2), 3 evaluations a step
///                    (first same as last): for loose tolerances, where the step is held by the
///                    stability of the contact modes (sqrt(3) / |lambda|) rather than by
///                    accuracy (the multibody model's default before erk4);
/// "erk4":            ARKODE ERKStep, explicit classic Runge-Kutta 4 with a first-same-as-last
///                    3rd-order embedding (our Butcher table), 4 evaluations a step: where the
///                    step is held by the stability of the lightly damped contact modes
///                    (2 sqrt(2) / |lambda|: 0.71 a evaluation against erk3's 0.58), as the
///                    multibody model's at its default tolerances (its default);
/// "bdf":             CVODE variable-order BDF, dense Newton, finite-difference Jacobian (the
///                    bifurcation job's shooting flows: smooth in their start state);
/// "sdirk":           ARKODE ARKStep, fully implicit, SDIRK 5-stage 4th order (Hairer-Wanner),
///                    dense Newton with a finite-difference Jacobian (the report's solver);
/// "esdirk":          ARKODE ESDIRK 7-stage 5th order (Kennedy-Carpenter).
/// @throws InputError for an unknown name.
std::unique_ptr<TimeIntegrator> makeSundialsIntegrator(BogieModel& model,
                                                       const SolverSettings& settings);

/// A first-order system dy/dt = f(t, y) for the SUNDIALS solvers: a vehicle model's own state
/// (BogieModel, wrapped by makeSundialsIntegrator above) or another state of it (the multibody
/// model's full Simbody state with its spin angles: simbody_integrator.cpp).
class OdeSystem {
  public:
    virtual ~OdeSystem() = default;
    /// Names and units of y's entries: a unit ending in "/s" gets the rates' absolute tolerance
    /// (atol x rate_scale_per_s), any other atol; the names appear in error messages.
    virtual const StateLayout& layout() const = 0;
    /// dy/dt at (t, y). May throw DerailmentError or SolverError: the implicit solvers retry a
    /// smaller step (a derailment is final after 50 evaluations off the table in one output
    /// interval), the explicit ones stop.
    virtual void rhs(double t, const StateVector& y, StateVector& ydot) = 0;
    /// True: the explicit solvers step one step at a time and hand each accepted step's end to
    /// checkStepEnd(); a step that ends after the output asked for is checked once an output
    /// reaches it (the run may end before it). Outputs are then the solver's interpolant.
    virtual bool checksStepEnds() const { return false; }
    /// @throws DerailmentError if the state (t, y) at a step end has left the contact table.
    virtual void checkStepEnd(double /*t_s*/, const StateVector& /*y*/) {}
    /// What stands out in y at t, for failure messages (default: describeLargestState).
    virtual std::string describe(double t_s, const StateVector& y) const;
};

/// "largest state NAME = VALUE UNIT": the first non-finite entry of y, else the largest |y_i|.
std::string describeLargestState(const StateVector& y, const StateLayout& layout);

/// The same solvers (by settings.name, as above) over any first-order system. The system must
/// outlive the integrator.
std::unique_ptr<TimeIntegrator> makeSundialsIntegrator(OdeSystem& system,
                                                       const SolverSettings& settings);

/// Names accepted by makeSundialsIntegrator.
std::vector<std::string> sundialsIntegratorNames();

/// True for the explicit solvers ("erk", the default when the name is empty, "erk3", "erk4").
bool isExplicitSundialsSolver(const std::string& name);
/// True for a name makeSundialsIntegrator accepts (the empty name: its default).
bool isSundialsSolver(const std::string& name);

}  // namespace bogie
