// SUNDIALS ARKODE (SDIRK/ESDIRK, explicit Runge-Kutta) and CVODES (BDF; CVODE with forward
// sensitivities, used for the variational equations of flowSensitivity) behind the TimeIntegrator
// interface.

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "bogie/common/errors.h"
#include "bogie/models/time_integrator.h"
#include "classic_rk4_table.h"
#include "dense_solver_ops.h"
#include "serial_vector_ops.h"
#include "stability_step.h"

namespace bogie {

ARKodeButcherTable makeClassicRk4Table() {
    sunrealtype c[5] = {0, 0.5, 0.5, 1, 1};
    sunrealtype A[25] = {0,       0,       0,       0,       0,  //
                         0.5,     0,       0,       0,       0,  //
                         0,       0.5,     0,       0,       0,  //
                         0,       0,       1,       0,       0,  //
                         1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6, 0};
    sunrealtype b[5] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6, 0};
    sunrealtype d[5] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 0, 1.0 / 6};
    return ARKodeButcherTable_Create(5, 4, 3, c, A, b, d);
}

namespace {

// A state in units per second (a rate, a spin perturbation): its unit ends in "/s".
bool isPerSecond(const std::string& unit) {
    return unit.size() > 2 && unit.compare(unit.size() - 2, 2, "/s") == 0;
}

// erk4's table (classic_rk4_table.h) into the solver; returns ERKStepSetTable's flag.
int setClassicRk4Table(void* mem) {
    ARKodeButcherTable B = makeClassicRk4Table();
    if (!B) return -1;
    const int flag = ERKStepSetTable(mem, B);  // ERKStep keeps a copy
    ARKodeButcherTable_Free(B);
    return flag;
}

// A vehicle model's own state as the first-order system.
class ModelOde : public OdeSystem {
  public:
    explicit ModelOde(BogieModel& model) : m_model(model) {}
    const StateLayout& layout() const override { return m_model.layout(); }
    void rhs(double t, const StateVector& y, StateVector& ydot) override {
        m_model.rhs(t, y, ydot);
    }

  private:
    BogieModel& m_model;
};

// Shared state of the C callbacks: the system, a derailment caught in a callback (exceptions must
// not cross the C solver), and the evaluation count.
struct CallbackData {
    OdeSystem* model = nullptr;
    int n = 0;         ///< state size
    StateVector work;  ///< the model's output, allocated once
    StateVector y;     ///< the state the callback hands to the model, allocated once
    std::optional<DerailmentError> derailment;
    std::string otherError;
    std::string solverMessage;  ///< last message of the SUNDIALS error handler
    long rhsCount = 0;
    /// Evaluations that left the contact table in the current output interval. A trial step may
    /// overshoot now and then; many mean the motion itself is at the table's edge, and the solver,
    /// retrying ever smaller steps, would creep towards it without end (measured: s1002-60e1 table
    /// at 130 m/s, atol of rates 1e-7, millions of steps within 1 ms). Past the limit below, the
    /// derailment is final.
    int derailedEvaluations = 0;
    static constexpr int maxDerailedEvaluations = 50;
};

// SUNDIALS prints its errors to stderr by default; keep the last one for our own message instead.
void errorHandler(int, const char* module, const char* function, char* msg, void* user) {
    auto* d = static_cast<CallbackData*>(user);
    d->solverMessage = std::string(module) + "/" + function + ": " + msg;
}

}  // namespace

std::string OdeSystem::describe(double, const StateVector& y) const {
    return describeLargestState(y, layout());
}

std::string describeLargestState(const StateVector& y, const StateLayout& layout) {
    std::ostringstream s;
    int worst = 0;
    for (int i = 0; i < y.size(); ++i) {
        if (!std::isfinite(y[i])) {
            worst = i;
            break;
        }
        if (std::abs(y[i]) > std::abs(y[worst])) worst = i;
    }
    s << "largest state " << layout.name(worst) << " = " << y[worst] << " " << layout[worst].unit;
    return s.str();
}

namespace {

int rhsCallback(sunrealtype t, N_Vector yv, N_Vector ydotv, void* user) {
    auto* d = static_cast<CallbackData*>(user);
    ++d->rhsCount;
    Eigen::Map<StateVector> ydot(N_VGetArrayPointer(ydotv), d->n);
    try {
        d->y = Eigen::Map<const StateVector>(N_VGetArrayPointer(yv), d->n);
        d->model->rhs(t, d->y, d->work);
        ydot = d->work;
        if (!d->work.allFinite()) {
            // recoverable for the implicit solvers (they retry with a smaller step); an explicit
            // one stops, and this says why
            std::ostringstream m;
            m << "the right-hand side is not finite at t = " << t << " s ("
              << d->model->describe(t, d->y) << ")";
            d->otherError = m.str();
            return 1;
        }
    } catch (const DerailmentError& e) {
        d->derailment = e;
        // recoverable: a trial step may overshoot; persistent failure is derailment
        return ++d->derailedEvaluations > CallbackData::maxDerailedEvaluations ? -1 : 1;
    } catch (const SolverError& e) {
        d->otherError = e.what();
        return 1;  // recoverable (NaN in a trial stage); persistent failure ends the run
    } catch (const std::exception& e) {
        d->otherError = e.what();
        return -1;
    }
    return 0;
}

std::string likelyCause(int flag, bool cvode, const SolverSettings& s) {
    const bool tooMuchWork = cvode ? flag == CV_TOO_MUCH_WORK : flag == ARK_TOO_MUCH_WORK;
    const bool rhsFailed = cvode ? (flag == CV_REPTD_RHSFUNC_ERR || flag == CV_RHSFUNC_FAIL ||
                                    flag == CV_UNREC_RHSFUNC_ERR)
                                 : (flag == ARK_REPTD_RHSFUNC_ERR || flag == ARK_RHSFUNC_FAIL ||
                                    flag == ARK_UNREC_RHSFUNC_ERR);
    const std::string& key = s.scenarioKey;
    if (tooMuchWork) {
        return key + ".max_steps (" + std::to_string(s.maxSteps) +
               ") steps were not enough to reach the next output; raise " + key +
               ".max_steps, or loosen " + key + ".rtol if the motion is very stiff";
    }
    if (rhsFailed) {
        return "the right-hand side gave NaN/inf (or left the contact table) at every step the "
               "solver tried: the state went bad; check the initial state and the parameters";
    }
    return "the state ran away (derailment in progress, wheel lift) or the tolerances are too "
           "tight for the step-size control; try a looser " +
           key + ".rtol (1e-6 for the reference model)";
}

class SundialsIntegrator : public TimeIntegrator {
  public:
    enum class Kind { Sdirk, Esdirk, Bdf, Erk, Erk3, Erk4 };

    SundialsIntegrator(std::unique_ptr<OdeSystem> owned, OdeSystem& model,
                       const SolverSettings& settings, Kind kind)
        : m_owned(std::move(owned)), m_settings(settings), m_kind(kind) {
        m_data.model = &model;
        m_data.n = model.layout().size();
        m_data.work = StateVector::Zero(m_data.n);
        m_data.y = StateVector::Zero(m_data.n);
        m_out = StateVector::Zero(m_data.n);
        if (SUNContext_Create(nullptr, &m_ctx) != 0) throw SolverError("SUNContext_Create failed");
        m_y = N_VNew_Serial(m_data.n, m_ctx);
        // optimised vector operations (Debian's NVECTOR_SERIAL is built without optimisation;
        // serial_vector_ops.h): every solver vector is cloned from m_y and inherits them
        useOptimisedSerialOps(m_y);
        // absolute tolerance per state: atol for positions, atol x rateScale for states in units
        // per second
        m_atol = N_VNew_Serial(m_data.n, m_ctx);
        useOptimisedSerialOps(m_atol);
        for (int i = 0; i < m_data.n; ++i) {
            const std::string& u = model.layout()[i].unit;
            const bool perSecond = isPerSecond(u);
            N_VGetArrayPointer(m_atol)[i] =
                m_settings.atol * (perSecond ? m_settings.rateScale_per_s : 1.0);
        }
        m_A = SUNDenseMatrix(m_data.n, m_data.n, m_ctx);
        m_LS = SUNLinSol_Dense(m_y, m_A, m_ctx);
        useOptimisedDenseOps(m_A, m_LS);  // Debian's are unoptimised too (dense_solver_ops.h)
    }
    ~SundialsIntegrator() override {
        freeMem();
        SUNLinSolFree(m_LS);
        SUNMatDestroy(m_A);
        N_VDestroy(m_atol);
        N_VDestroy(m_y);
        SUNContext_Free(&m_ctx);
    }

    std::string name() const override {
        switch (m_kind) {
            case Kind::Sdirk:
                return "sdirk (SUNDIALS ARKODE, SDIRK 5-stage order 4)";
            case Kind::Esdirk:
                return "esdirk (SUNDIALS ARKODE, ESDIRK 7-stage order 5)";
            case Kind::Bdf:
                return "bdf (SUNDIALS CVODES, variable-order BDF)";
            case Kind::Erk:
                return "erk (SUNDIALS ARKODE ERKStep, Dormand-Prince 5(4), explicit)";
            case Kind::Erk3:
                return "erk3 (SUNDIALS ARKODE ERKStep, Bogacki-Shampine 3(2), explicit)";
            case Kind::Erk4:
                return "erk4 (SUNDIALS ARKODE ERKStep, classic Runge-Kutta 4 with a "
                       "first-same-as-last 3rd-order embedding, explicit)";
        }
        return "";
    }

    void initialize(double t0, const StateVector& y0) override {
        freeMem();
        if (y0.size() != m_data.n)
            throw InputError("initial state of " + std::to_string(y0.size()) +
                             " values for a model of " + std::to_string(m_data.n) + " states");
        Eigen::Map<StateVector>(N_VGetArrayPointer(m_y), m_data.n) = y0;
        m_t = t0;
        m_stepEnd_s = t0;
        m_pendingCheck = false;
        m_data.derailment.reset();
        m_data.otherError.clear();
        m_data.rhsCount = 0;  // evaluations of this run, as the steps
        int flag = 0;
        if (m_kind == Kind::Bdf) {
            m_mem = CVodeCreate(CV_BDF, m_ctx);
            flag |= CVodeInit(m_mem, rhsCallback, t0, m_y);
            flag |= CVodeSetUserData(m_mem, &m_data);
            flag |= CVodeSVtolerances(m_mem, m_settings.rtol, m_atol);
            flag |= CVodeSetLinearSolver(m_mem, m_LS, m_A);
            flag |= CVodeSetMaxNumSteps(m_mem, m_settings.maxSteps);
            if (m_settings.maxStep_s > 0) flag |= CVodeSetMaxStep(m_mem, m_settings.maxStep_s);
            flag |= CVodeSetMaxErrTestFails(m_mem, 20);
            flag |= CVodeSetErrHandlerFn(m_mem, errorHandler, &m_data);
        } else if (explicitKind()) {
            m_mem = ERKStepCreate(rhsCallback, t0, m_y, m_ctx);
            flag |= ERKStepSetUserData(m_mem, &m_data);
            flag |= ERKStepSVtolerances(m_mem, m_settings.rtol, m_atol);
            if (m_kind == Kind::Erk4)
                flag |= setClassicRk4Table(m_mem);
            else
                flag |=
                    ERKStepSetTableNum(m_mem, m_kind == Kind::Erk3 ? ARKODE_BOGACKI_SHAMPINE_4_2_3
                                                                   : ARKODE_DORMAND_PRINCE_7_4_5);
            // Outputs between steps: cubic Hermite interpolation from the step ends' states and
            // derivatives (both at hand: first same as last). ARKODE's default for
            // Dormand-Prince (erk), degree 4, costs one more evaluation per step with an output in
            // it (7 % of the reference model's evaluations with outputs every 1 ms); the cubic's
            // error, O(h^4), is ~1e-10 m on the wheelsets' 266 Hz contact modes at erk's 0.45 ms
            // steps, 1e-10 of the hunting amplitude, and of the order of erk4's global error.
            flag |= ERKStepSetInterpolantDegree(m_mem, 3);
            if (m_kind == Kind::Erk3 || m_kind == Kind::Erk4) {
                // They run at loose tolerances, where their step sits at the stability limit of
                // the contact modes: ARKODE's explicit Gustafsson controller (for that regime)
                // rejects fewer steps there than the default PID one (multibody model, 10 s at
                // 130 m/s: erk3 2.0 k instead of 2.8 k rejected steps, 12 % fewer evaluations;
                // erk4 28.4 k evaluations against 31.4 k (PI) to 64 k (the other controllers);
                // amplitude alike).
                flag |= ERKStepSetAdaptivityMethod(m_mem, 3, 1, 0, nullptr);
            }
            flag |= ERKStepSetMaxNumSteps(m_mem, m_settings.maxSteps);
            double maxStep = m_settings.maxStep_s;
            m_stabilityStep_s = 0;
            if ((m_kind == Kind::Erk3 || m_kind == Kind::Erk4) && m_settings.stabilityStepCap) {
                // These two run where their step sits at the stability limit of the fastest
                // modes: the step is capped at that limit on the system linearized at the start
                // (stability_step.h); the error control still shortens it where it must.
                m_stabilityStep_s = kStabilityStepFraction * stabilityStep(t0, y0);
                if (m_stabilityStep_s > 0 && std::isfinite(m_stabilityStep_s))
                    maxStep =
                        maxStep > 0 ? std::min(maxStep, m_stabilityStep_s) : m_stabilityStep_s;
                else
                    m_stabilityStep_s = 0;
            }
            if (maxStep > 0) flag |= ERKStepSetMaxStep(m_mem, maxStep);
            flag |= ERKStepSetMaxErrTestFails(m_mem, 20);
            flag |= ERKStepSetErrHandlerFn(m_mem, errorHandler, &m_data);
        } else {
            m_mem = ARKStepCreate(nullptr, rhsCallback, t0, m_y, m_ctx);
            flag |= ARKStepSetUserData(m_mem, &m_data);
            flag |= ARKStepSVtolerances(m_mem, m_settings.rtol, m_atol);
            flag |= ARKStepSetLinearSolver(m_mem, m_LS, m_A);
            flag |= ARKStepSetTableNum(
                m_mem, m_kind == Kind::Sdirk ? ARKODE_SDIRK_5_3_4 : ARKODE_ESDIRK547L2SA_7_4_5,
                ARKODE_ERK_NONE);
            flag |= ARKStepSetMaxNumSteps(m_mem, m_settings.maxSteps);
            if (m_settings.maxStep_s > 0) flag |= ARKStepSetMaxStep(m_mem, m_settings.maxStep_s);
            flag |= ARKStepSetMaxErrTestFails(m_mem, 20);
            flag |= ARKStepSetErrHandlerFn(m_mem, errorHandler, &m_data);
        }
        if (!m_mem || flag != 0) throw SolverError("cannot set up the SUNDIALS solver " + name());
    }

    // BDF: CVODES forward sensitivities, staggered corrector, the sensitivity right-hand sides
    // (d f / d y) s_j by CVODES' forward difference quotients of the model's right-hand side
    // along s_j (increments at the states' tolerances: V is in the states' units; centred ones
    // cost 25 % more for the same multipliers, measured). The steps are the flow's own (the
    // sensitivities out of the error control): measured on the report's bogie at 130 m/s, the
    // multipliers within 0.5 % of those with the sensitivities under the error control, at a
    // fifth of the cost.
    bool flowSensitivity(double t0, const StateVector& y0, double tOut, const Eigen::MatrixXd& V,
                         StateVector& yT, Eigen::MatrixXd& S) override {
        if (m_kind != Kind::Bdf) return false;
        const int k = static_cast<int>(V.cols());
        if (V.rows() != m_data.n || k < 1)
            throw SolverError("flowSensitivity: directions of the wrong size");
        initialize(t0, y0);
        struct Vectors {
            N_Vector* v;
            int k;
            ~Vectors() { N_VDestroyVectorArray(v, k); }
        } yS{N_VCloneVectorArray(k, m_y), k};
        if (!yS.v) throw SolverError("flowSensitivity: cannot allocate the sensitivities");
        for (int j = 0; j < k; ++j)
            Eigen::Map<StateVector>(N_VGetArrayPointer(yS.v[j]), m_data.n) = V.col(j);
        int flag = CVodeSensInit(m_mem, k, CV_STAGGERED, nullptr, yS.v);
        // CVODES' difference quotients need a parameter array: one the model does not read, so
        // they are (d f / d y) s_j alone (start directions, no parameter sensitivities)
        std::vector<int> plist(static_cast<std::size_t>(k), 0);
        flag |= CVodeSetSensParams(m_mem, m_unusedParameter, nullptr, plist.data());
        flag |= CVodeSensEEtolerances(m_mem);
        flag |= CVodeSetSensErrCon(m_mem, SUNFALSE);
        flag |= CVodeSetSensDQMethod(m_mem, CV_FORWARD, 0.0);
        if (flag != 0) throw SolverError("cannot set up CVODES' sensitivities for " + name());
        yT = advanceTo(tOut);
        sunrealtype tS = 0;
        if (CVodeGetSens(m_mem, &tS, yS.v) != 0)
            throw SolverError(
                "CVODES: cannot read the sensitivities at t = " + std::to_string(tOut) + " s");
        S.resize(m_data.n, k);
        for (int j = 0; j < k; ++j)
            S.col(j) = Eigen::Map<const StateVector>(N_VGetArrayPointer(yS.v[j]), m_data.n);
        // the next initialize() starts without them
        return true;
    }

    const StateVector& advanceTo(double tOut) override {
        sunrealtype tReached = m_t;
        m_data.derailedEvaluations = 0;
        m_data.otherError.clear();  // a trial step's failure that the solver got past is no news
        const int flag = explicitKind() && m_data.model->checksStepEnds()
                             ? stepsCheckedTo(tOut, tReached)
                         : m_kind == Kind::Bdf ? CVode(m_mem, tOut, m_y, &tReached, CV_NORMAL)
                         : explicitKind() ? ERKStepEvolve(m_mem, tOut, m_y, &tReached, ARK_NORMAL)
                                          : ARKStepEvolve(m_mem, tOut, m_y, &tReached, ARK_NORMAL);
        m_out = Eigen::Map<const StateVector>(N_VGetArrayPointer(m_y), m_data.n);
        const StateVector& y = m_out;
        if (flag < 0) {
            if (m_data.derailment) throw *m_data.derailment;
            // The flag names are malloc'ed by SUNDIALS; the caller frees them.
            char* flagName = m_kind == Kind::Bdf ? CVodeGetReturnFlagName(flag)
                             : explicitKind()    ? ERKStepGetReturnFlagName(flag)
                                                 : ARKStepGetReturnFlagName(flag);
            const std::string flagText = flagName ? flagName : "?";
            std::free(flagName);
            std::ostringstream m;
            m << "solver " << name() << " failed at t = " << tReached << " s (SUNDIALS flag "
              << flag << ", " << flagText << "); " << m_data.model->describe(tReached, y)
              << (m_data.otherError.empty() ? "" : "; " + m_data.otherError)
              << (m_data.solverMessage.empty() ? "" : "; " + m_data.solverMessage)
              << ". Likely cause: " << likelyCause(flag, m_kind == Kind::Bdf, m_settings);
            throw SolverError(m.str());
        }
        if (!m_out.allFinite()) {
            // an explicit solver does not retry a step whose stages went non-finite
            std::ostringstream m;
            m << "solver " << name() << ": the state is not finite at t = " << tReached << " s ("
              << m_data.model->describe(tReached, y)
              << "): the solution went bad; check the initial state and the parameters";
            throw SolverError(m.str());
        }
        m_data.derailment.reset();
        m_t = tReached;
        return m_out;
    }

    // The stability limit [s] of this explicit method on the ODE linearized at (t0, y0) (0 where
    // the Jacobian cannot be formed, e.g. a start off the contact table: no cap).
    double stabilityStep(double t0, const StateVector& y0) {
        ARKodeButcherTable B = nullptr;  // the table the solver runs (ERKStep owns it)
        if (ERKStepGetCurrentButcherTable(m_mem, &B) != ARK_SUCCESS || !B) return 0;
        Eigen::VectorXd floor(m_data.n);
        for (int i = 0; i < m_data.n; ++i)
            floor[i] = isPerSecond(m_data.model->layout()[i].unit) ? 0.1 : 1e-3;
        try {
            const Eigen::MatrixXd J = differenceJacobian(
                [this](double t, const Eigen::VectorXd& y, Eigen::VectorXd& f) {
                    ++m_data.rhsCount;  // counted with the run's evaluations
                    m_data.model->rhs(t, y, f);
                },
                t0, y0, floor);
            if (!J.allFinite()) return 0;
            const Eigen::EigenSolver<Eigen::MatrixXd> es(J, false);
            if (es.info() != Eigen::Success) return 0;
            return stabilityStepLimit(B, es.eigenvalues());
        } catch (const std::exception&) {
            return 0;
        }
    }

    IntegratorStats stats() const override {
        IntegratorStats s;
        s.stabilityStepCap_s = m_stabilityStep_s;
        long v = 0;
        if (m_kind == Kind::Bdf) {
            CVodeGetNumSteps(m_mem, &v);
            s.steps = v;
            CVodeGetNumJacEvals(m_mem, &v);
            s.jacobianEvaluations = v;
            CVodeGetNumErrTestFails(m_mem, &v);
            s.errorTestFailures = v;
            CVodeGetNumNonlinSolvConvFails(m_mem, &v);
            s.nonlinearFailures = v;
        } else if (explicitKind()) {
            ERKStepGetNumSteps(m_mem, &v);
            s.steps = v;
            ERKStepGetNumErrTestFails(m_mem, &v);
            s.errorTestFailures = v;
        } else {
            ARKStepGetNumSteps(m_mem, &v);
            s.steps = v;
            ARKStepGetNumJacEvals(m_mem, &v);
            s.jacobianEvaluations = v;
            ARKStepGetNumErrTestFails(m_mem, &v);
            s.errorTestFailures = v;
            ARKStepGetNumNonlinSolvConvFails(m_mem, &v);
            s.nonlinearFailures = v;
        }
        s.rhsEvaluations = m_data.rhsCount;
        return s;
    }

  private:
    bool explicitKind() const {
        return m_kind == Kind::Erk || m_kind == Kind::Erk3 || m_kind == Kind::Erk4;
    }

    // One step at a time to the first step end at or after tOut, each step end checked by the
    // system (a derailment is thrown from here, outside the C solver); the output is ERKStep's
    // interpolant at tOut. A step end after tOut is checked when a later output reaches it.
    int stepsCheckedTo(double tOut, sunrealtype& tReached) {
        OdeSystem& sys = *m_data.model;
        if (tOut <= m_t) {  // the last output again (m_y holds it)
            tReached = m_t;
            return 0;
        }
        if (m_pendingCheck && m_pendingT_s <= tOut) {
            m_pendingCheck = false;
            sys.checkStepEnd(m_pendingT_s, m_pendingY);
        }
        long steps = 0;
        while (m_stepEnd_s < tOut) {
            if (++steps > m_settings.maxSteps) return ARK_TOO_MUCH_WORK;  // as ARK_NORMAL would
            const int flag = ERKStepEvolve(m_mem, tOut, m_y, &tReached, ARK_ONE_STEP);
            if (flag < 0) return flag;
            m_stepEnd_s = tReached;
            m_stepY = Eigen::Map<const StateVector>(N_VGetArrayPointer(m_y), m_data.n);
            if (m_stepEnd_s <= tOut) {
                sys.checkStepEnd(m_stepEnd_s, m_stepY);
            } else {
                m_pendingCheck = true;
                m_pendingT_s = m_stepEnd_s;
                m_pendingY = m_stepY;
            }
        }
        tReached = tOut;
        return ERKStepGetDky(m_mem, tOut, 0, m_y);
    }

    void freeMem() {
        if (!m_mem) return;
        if (m_kind == Kind::Bdf) {
            CVodeFree(&m_mem);
        } else if (explicitKind()) {
            ERKStepFree(&m_mem);
        } else {
            ARKStepFree(&m_mem);
        }
        m_mem = nullptr;
    }

    std::unique_ptr<OdeSystem> m_owned;  ///< the model's own state (else the caller's system)
    SolverSettings m_settings;
    Kind m_kind;
    SUNContext m_ctx = nullptr;
    N_Vector m_y = nullptr;
    N_Vector m_atol = nullptr;     ///< absolute tolerance per state
    double m_stabilityStep_s = 0;  ///< the step cap from the stability limit (0: none)
    /// The cap as a fraction of the limit: measured on the report's bogie (multibody model, erk4,
    /// 10 s at 130 m/s, limit 1.69 ms), caps of 0.83 to 1.06 of the limit (max_step_s 1.40 to
    /// 1.80 ms) gave 28.8 k to 26.0 k evaluations, the fewest (25.6 k) at 0.98 to 1.01; without a
    /// cap 28.4 k, 747 rejected steps.
    static constexpr double kStabilityStepFraction = 1.0;
    SUNMatrix m_A = nullptr;
    SUNLinearSolver m_LS = nullptr;
    void* m_mem = nullptr;
    double m_t = 0;
    double m_stepEnd_s = 0;       ///< the last step end (stepsCheckedTo)
    bool m_pendingCheck = false;  ///< a step end after the last output, not yet checked
    double m_pendingT_s = 0;
    StateVector m_stepY, m_pendingY;
    CallbackData m_data;
    StateVector m_out;
    sunrealtype m_unusedParameter[1] = {0.0};
};

// Each solver name with its kind, the default first (the one list: names, messages, lookup).
constexpr std::pair<const char*, SundialsIntegrator::Kind> kSolverKinds[] = {
    {"erk", SundialsIntegrator::Kind::Erk},     {"erk3", SundialsIntegrator::Kind::Erk3},
    {"erk4", SundialsIntegrator::Kind::Erk4},   {"bdf", SundialsIntegrator::Kind::Bdf},
    {"sdirk", SundialsIntegrator::Kind::Sdirk}, {"esdirk", SundialsIntegrator::Kind::Esdirk}};

}  // namespace

std::vector<std::string> sundialsIntegratorNames() {
    std::vector<std::string> names;
    for (const auto& k : kSolverKinds) names.emplace_back(k.first);
    return names;
}

bool isExplicitSundialsSolver(const std::string& name) {
    return name.empty() || name == "erk" || name == "erk3" || name == "erk4";
}

bool isSundialsSolver(const std::string& name) {
    const std::vector<std::string> names = sundialsIntegratorNames();
    return name.empty() || std::find(names.begin(), names.end(), name) != names.end();
}

namespace {

std::unique_ptr<TimeIntegrator> makeSundials(std::unique_ptr<OdeSystem> owned, OdeSystem& system,
                                             const SolverSettings& settings,
                                             const std::string& whose) {
    const std::string n = settings.name.empty() ? "erk" : settings.name;
    const auto* found = std::find_if(std::begin(kSolverKinds), std::end(kSolverKinds),
                                     [&](const auto& k) { return n == k.first; });
    if (found == std::end(kSolverKinds)) {
        std::string known;
        for (const std::string& name : sundialsIntegratorNames())
            known += (known.empty() ? "" : ", ") + name;
        throw InputError("solver.name '" + n + "' is not a solver of " + whose +
                         " (known: " + known + ")");
    }
    const SundialsIntegrator::Kind kind = found->second;
    return std::make_unique<SundialsIntegrator>(std::move(owned), system, settings, kind);
}

}  // namespace

std::unique_ptr<TimeIntegrator> makeSundialsIntegrator(BogieModel& model,
                                                       const SolverSettings& settings) {
    auto ode = std::make_unique<ModelOde>(model);
    OdeSystem& system = *ode;
    return makeSundials(std::move(ode), system, settings, "the " + model.name() + " model");
}

std::unique_ptr<TimeIntegrator> makeSundialsIntegrator(OdeSystem& system,
                                                       const SolverSettings& settings) {
    return makeSundials(nullptr, system, settings, "SUNDIALS");
}

}  // namespace bogie
