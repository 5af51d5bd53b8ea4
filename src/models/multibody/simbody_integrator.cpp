// Integrators of the multibody model over the full Simbody state (the spin angles and the
// track-frame coordinates included), behind the TimeIntegrator interface, and the "simbody"
// model-factory hook:
// - SUNDIALS' explicit Runge-Kutta solvers ("erk4", the default, "erk3" and "erk"), with Simbody
//   as the right-hand side: each evaluation sets the state, prescribes the track frames and
//   realizes through Acceleration. Tolerances and error weights as for the reference model
//   (positions atol, rates atol x rate_scale_per_s), each spin speed carried as its perturbation
//   from rolling.
// - Simbody's own integrators (RK Merson, RK3, RK2, semi-explicit Euler, CPodes).
//
// Outputs between internal steps: the SUNDIALS solvers' own dense output (cubic Hermite). Simbody's
// explicit integrators step freely (one internal step per stepTo) and the output state is the
// cubic Hermite interpolant of the Simbody state Y = (q, u, z) between the two step ends, from Y
// and its derivative at each (the interpolation Simbody's integrators use themselves). Simbody's
// own interpolated state (stepTo(report time)) copies the whole State and realizes it through
// Acceleration at every output: with outputs every 1 ms and steps of about 0.8 ms that was a third
// of the simulation's time. CPodes keeps Simbody's.

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bogie/common/errors.h"
#include "bogie/models/multibody_model.h"
#include "multibody_impl.h"

namespace bogie {

namespace {

bool isImplicitSundialsName(const std::string& n) {
    return isSundialsSolver(n) && !isExplicitSundialsSolver(n);
}

// The full Simbody state Y = (q, u, z) as a first-order system, each spin speed u carried as its
// perturbation beta = u - V/r0 [rad/s] (the tolerances then weigh it as the model's own state
// does, not against the ~290 rad/s of rolling). Every accepted step's end is checked for
// derailment, as Simbody's own integrators' step ends are here (the contact elements clamp to
// the table, so a realization itself never fails; a trial stage off the table does not end the
// run).
class SimbodyStateOde : public OdeSystem {
  public:
    explicit SimbodyStateOde(mb::Impl& impl) : m_impl(impl) {}

    // Takes the sizes and names of the Simbody state s (the model's work state, set and
    // prescribed) and returns its y. The work states are copies of s.
    void reset(const SimTK::State& s, StateVector& y) {
        m_nq = s.getNQ();
        m_nu = s.getNU();
        const int n = s.getNY();
        if (m_layout.size() != n) {
            // the model's names where a Simbody coordinate carries one, else its index
            const int nz = n - m_nq - m_nu;
            std::vector<std::string> qName(m_nq), uName(m_nu), zName(nz);
            for (int i = 0; i < m_nq; ++i) qName[i] = "simbody q[" + std::to_string(i) + "]";
            for (int i = 0; i < m_nu; ++i) uName[i] = "simbody u[" + std::to_string(i) + "]";
            for (int i = 0; i < nz; ++i) zName[i] = "simbody z[" + std::to_string(i) + "] (damper)";
            for (const mb::CoordMap& c : m_impl.coords) {
                qName[c.qi] = c.spin ? spinAngleColumn(c.name) : c.name;
                uName[c.ui] = c.spin ? c.name : c.name + "_dot";
            }
            StateLayout l;
            for (int i = 0; i < m_nq; ++i) l.addFirstOrder(qName[i], "m or rad");
            for (int i = 0; i < m_nu; ++i) l.addFirstOrder(uName[i], "m/s or rad/s");
            for (int i = 0; i < nz; ++i) l.addFirstOrder(zName[i], "m");
            m_layout = l;
        }
        m_spin.clear();
        for (const mb::CoordMap& c : m_impl.coords)
            if (c.spin) m_spin.push_back({int(c.ui), c.spinRadius_m});
        m_work = s;
        m_check = s;
        pack(s, y);
    }

    const StateLayout& layout() const override { return m_layout; }

    void rhs(double t, const StateVector& y, StateVector& ydot) override {
        unpack(t, y, m_work);
        m_workY = y;
        m_impl.system->realize(m_work, SimTK::Stage::Acceleration);
        const SimTK::Vector& Yd = m_work.getYDot();
        if (ydot.size() != Yd.size()) ydot.resize(Yd.size());
        std::copy(Yd.getContiguousScalarData(), Yd.getContiguousScalarData() + Yd.size(),
                  ydot.data());
        if (!m_spin.empty()) {
            const double Vdot = mb::trackKinematics(m_impl.shared.program, t).Vdot;
            for (const Spin& sp : m_spin) ydot[m_nq + sp.ui] -= Vdot / sp.r0;
        }
    }

    bool checksStepEnds() const override { return true; }
    void checkStepEnd(double t, const StateVector& y) override {
        // The explicit solvers' last stage is their step end (first same as last): m_work is
        // then realized there already.
        if (m_work.getTime() == t && m_workY.size() == y.size() && m_workY == y) {
            m_impl.checkDerailment(m_work);
            return;
        }
        unpack(t, y, m_check);
        m_impl.checkDerailment(m_check);
    }
    // The model's own state at t (the report's names), its largest entry.
    std::string describe(double t, const StateVector& y) const override {
        unpack(t, y, m_check);
        StateVector x;
        m_impl.readState(m_check, x);
        return describeLargestState(x, m_impl.layout);
    }

    // y at t into the Simbody state s, with the track frames prescribed at t (prescribing
    // realizes Position).
    void unpack(double t, const StateVector& y, SimTK::State& s) const {
        unpackUnprescribed(t, y, s);
        m_impl.system->prescribe(s);
    }
    // y at t into s, the track frames' coordinates as y carries them (the interpolant's, at an
    // output between steps): enough to read the model's coordinates, not to realize s.
    void unpackUnprescribed(double t, const StateVector& y, SimTK::State& s) const {
        s.setTime(t);
        SimTK::Vector& Y = s.updY();
        if (y.size() != Y.size())
            throw SolverError("simbody integrator: a state of " + std::to_string(y.size()) +
                              " values for a Simbody state of " + std::to_string(Y.size()));
        // one copy (Simbody's element access is a bounds-checked library call, ~3 % of a run)
        std::copy(y.data(), y.data() + Y.size(), Y.updContiguousScalarData());
        if (!m_spin.empty()) {
            const double V = mb::trackKinematics(m_impl.shared.program, t).V;
            for (const Spin& sp : m_spin) Y[m_nq + sp.ui] += V / sp.r0;
        }
    }

  private:
    void pack(const SimTK::State& s, StateVector& y) const {
        const SimTK::Vector& Y = s.getY();
        y.resize(Y.size());
        std::copy(Y.getContiguousScalarData(), Y.getContiguousScalarData() + Y.size(), y.data());
        if (!m_spin.empty()) {
            const double V = mb::trackKinematics(m_impl.shared.program, s.getTime()).V;
            for (const Spin& sp : m_spin) y[m_nq + sp.ui] -= V / sp.r0;
        }
    }

    struct Spin {
        int ui;     ///< index of the spin speed among the u
        double r0;  ///< rolling radius [m]
    };
    mb::Impl& m_impl;
    StateLayout m_layout;
    int m_nq = 0, m_nu = 0;
    std::vector<Spin> m_spin;
    SimTK::State m_work;           ///< realized by rhs()
    mutable SimTK::State m_check;  ///< step-end checks and messages
    StateVector m_workY;           ///< the y m_work was set from
};

// What the integrators over the Simbody state share: the model's internals, the spin angles
// kept over a restart, and the outputs read from the output state (the model's state, the spin
// angles, a joint's coordinate, the energy).
class SimbodyStateIntegrator : public SimbodyTimeIntegrator {
  public:
    std::vector<std::pair<std::string, double>> extraOutputs() const override {
        std::vector<std::pair<std::string, double>> out;
        if (!hasOutput()) return out;
        for (const auto& c : m_impl.coords)
            if (c.spin) out.emplace_back(spinAngleColumn(c.name), outputState().getQ()[c.qi]);
        return out;
    }

    double energy() const override {
        const SimTK::State& s = outputState();
        m_impl.system->realize(s, SimTK::Stage::Dynamics);
        return m_impl.system->calcEnergy(s);
    }

    double jointQ(const std::string& joint) const override {
        auto it = m_impl.jointMobod.find(joint);
        if (it == m_impl.jointMobod.end()) throw InputError("no joint '" + joint + "'");
        return it->second.mob.getOneQ(outputState(), it->second.k);
    }

  protected:
    explicit SimbodyStateIntegrator(MultibodyModel& model) : m_impl(multibodyImpl(model)) {}
    // The state of the last output (valid when hasOutput()).
    virtual const SimTK::State& outputState() const = 0;
    virtual bool hasOutput() const = 0;

    // The model's work state set to (t0, y0), with the spin angles of the last output (a
    // restart keeps them; zero on the first start).
    void setStartState(double t0, const StateVector& y0) {
        m_impl.setState(t0, y0, true);
        std::size_t k = 0;
        for (const auto& c : m_impl.coords)
            if (c.spin && k < m_spinAngles.size()) m_impl.state.updQ()[c.qi] = m_spinAngles[k++];
    }
    // The model's state of the output state s (its spin angles kept for a restart).
    const StateVector& output(const SimTK::State& s) {
        m_spinAngles.clear();
        for (const auto& c : m_impl.coords)
            if (c.spin) m_spinAngles.push_back(s.getQ()[c.qi]);
        m_impl.readState(s, m_y);
        if (!m_y.allFinite())
            throw SolverError("simbody integrator: non-finite state at t = " +
                              std::to_string(s.getTime()) + " s");
        return m_y;
    }

    mb::Impl& m_impl;

  private:
    std::vector<double> m_spinAngles;  ///< at the last output
    StateVector m_y;                   ///< the model's state at the last output
};

// SUNDIALS' explicit solvers over the Simbody state (SimbodyStateOde).
class SundialsOnSimbody : public SimbodyStateIntegrator {
  public:
    SundialsOnSimbody(MultibodyModel& model, const SolverSettings& settings)
        : SimbodyStateIntegrator(model), m_ode(m_impl), m_settings(settings) {}

    std::string name() const override { return "simbody-" + m_settings.name; }

    void initialize(double t0, const StateVector& y0) override {
        setStartState(t0, y0);
        const int before = m_ode.layout().size();
        m_ode.reset(m_impl.state, m_Y0);
        // (re)made when the Simbody state changed its size (setProgram rebuilt the system)
        if (!m_integ || before != m_ode.layout().size())
            m_integ = makeSundialsIntegrator(m_ode, m_settings);
        m_integ->initialize(t0, m_Y0);
        m_out = m_impl.state;
    }

    // The output state is set, not prescribed: its readers (the model's state, the spin angles,
    // a joint's coordinate) need its coordinates only; energy() prescribes it (a Position
    // realization saved at each output: 6 % of `bogie simulate --model simbody`).
    const StateVector& advanceTo(double tOut) override {
        if (!m_integ) throw SolverError("simbody integrator: advanceTo() before initialize()");
        m_ode.unpackUnprescribed(tOut, m_integ->advanceTo(tOut), m_out);
        return output(m_out);
    }

    double energy() const override {
        m_impl.system->prescribe(m_out);  // the track frames at the output time
        return SimbodyStateIntegrator::energy();
    }

    IntegratorStats stats() const override {
        return m_integ ? m_integ->stats() : IntegratorStats{};
    }

  private:
    const SimTK::State& outputState() const override { return m_out; }
    bool hasOutput() const override { return m_integ != nullptr; }

    SimbodyStateOde m_ode;
    SolverSettings m_settings;
    std::unique_ptr<TimeIntegrator> m_integ;
    StateVector m_Y0;
    mutable SimTK::State m_out;  ///< the output state (set at each advanceTo; energy() prescribes)
};

class SimbodyIntegratorImpl : public SimbodyStateIntegrator {
  public:
    SimbodyIntegratorImpl(MultibodyModel& model, const SolverSettings& settings,
                          const std::string& kind)
        : SimbodyStateIntegrator(model), m_settings(settings), m_kind(kind) {}

    std::string name() const override { return "simbody-" + m_kind; }
    bool hasAbsoluteTolerance() const override { return false; }

    void initialize(double t0, const StateVector& y0) override {
        using namespace SimTK;
        const SimTK::MultibodySystem& sys = *m_impl.system;
        if (m_kind == "rk-merson")
            m_integ = std::make_unique<RungeKuttaMersonIntegrator>(sys);
        else if (m_kind == "rk3")
            m_integ = std::make_unique<RungeKutta3Integrator>(sys);
        else if (m_kind == "rk2")
            m_integ = std::make_unique<RungeKutta2Integrator>(sys);
        else if (m_kind == "semi-explicit-euler2")
            m_integ = std::make_unique<SemiExplicitEuler2Integrator>(sys);
        else
            m_integ = std::make_unique<CPodesIntegrator>(sys, CPodes::BDF, CPodes::Newton);
        m_integ->setAccuracy(m_settings.rtol);
        if (m_settings.maxStep_s > 0) m_integ->setMaximumStepSize(m_settings.maxStep_s);
        m_integ->setReturnEveryInternalStep(m_kind != "cpodes");
        m_integ->setAllowInterpolation(true);
        setStartState(t0, y0);
        const long before = m_impl.shared.forceEvaluations;
        m_integ->initialize(m_impl.state);
        m_ownOutputs = m_kind != "cpodes";
        if (m_ownOutputs) {
            const State& a = m_integ->getAdvancedState();
            m_out = a;
            readStepEnd(a);
            m_t0 = m_t1;
            m_Y0 = m_Y1;
            m_Yd0 = m_Yd1;
            m_uncheckedStepEnd = false;
        }
        m_evaluations = m_impl.shared.forceEvaluations - before;  // counts restart with the steps
        m_steps0 = 0;
    }

    const StateVector& advanceTo(double tOut) override {
        using namespace SimTK;
        if (!m_integ) throw SolverError("simbody integrator: advanceTo() before initialize()");
        // Evaluations inside the stepping only: the output's contact quantities (contacts())
        // realize the model's own work state outside this loop and are not the integrator's.
        const long before = m_impl.shared.forceEvaluations;
        struct Count {
            long& total;
            const long& now;
            long before;
            ~Count() { total += now - before; }
        } count{m_evaluations, m_impl.shared.forceEvaluations, before};
        try {
            if (m_ownOutputs) {
                // A step end is checked for derailment once the outputs reach it: the step that
                // overshoots tOut is checked by a later call (the run may end before it).
                if (m_uncheckedStepEnd && m_t1 <= tOut) {
                    m_uncheckedStepEnd = false;
                    m_impl.checkDerailment(m_integ->getAdvancedState());
                }
                while (m_t1 < tOut) {  // internal steps until one ends at or after tOut
                    takeStep(Infinity);
                    const State& a = m_integ->getAdvancedState();
                    m_t0 = m_t1;
                    std::swap(m_Y0, m_Y1);
                    std::swap(m_Yd0, m_Yd1);
                    readStepEnd(a);
                    m_uncheckedStepEnd = m_t1 > tOut;
                    if (!m_uncheckedStepEnd) m_impl.checkDerailment(a);
                }
                interpolate(tOut);
            } else {
                while (m_integ->getTime() < tOut) {
                    takeStep(tOut);
                    m_impl.checkDerailment(m_integ->getState());
                }
            }
        } catch (const DerailmentError&) {
            throw;
        } catch (const SolverError&) {
            throw;
        } catch (const std::exception& e) {
            throw SolverError(std::string("simbody integrator failed at t = ") +
                              std::to_string(m_integ->getTime()) + " s: " + e.what());
        }
        return output(outputState());
    }

    IntegratorStats stats() const override {
        IntegratorStats st;
        if (!m_integ) return st;
        st.steps = m_integ->getNumStepsTaken();
        st.rhsEvaluations = m_evaluations;
        st.errorTestFailures = m_integ->getNumErrorTestFailures();
        st.nonlinearFailures = m_integ->getNumConvergenceTestFailures();
        return st;
    }

    double energy() const override {
        if (m_ownOutputs) m_impl.system->prescribe(m_out);  // the track frames at the output time
        return SimbodyStateIntegrator::energy();
    }

  private:
    // One stepTo (an internal step, or up to reportTime with Simbody's interpolation).
    void takeStep(SimTK::Real reportTime) {
        using namespace SimTK;
        if (m_integ->getNumStepsTaken() - m_steps0 > m_settings.maxSteps)
            throw SolverError("simbody integrator: more than solver.max_steps steps");
        const Integrator::SuccessfulStepStatus st = m_integ->stepTo(reportTime);
        if (st == Integrator::EndOfSimulation)
            throw SolverError(
                "simbody integrator: end of simulation at t = " +
                std::to_string(m_integ->getTime()) +
                " s: " + Integrator::getTerminationReasonString(m_integ->getTerminationReason()));
    }
    // Y and dY/dt of a step end (the advanced state, realized through Acceleration by the step).
    void readStepEnd(const SimTK::State& a) {
        m_impl.system->realize(a, SimTK::Stage::Acceleration);
        m_t1 = a.getTime();
        m_Y1 = a.getY();
        m_Yd1 = a.getYDot();
    }
    // The output state at t in [t0, t1]: cubic Hermite in Y between the step ends.
    void interpolate(double t) {
        const double h = m_t1 - m_t0;
        SimTK::Vector& Y = m_out.updY();
        if (!(h > 0)) {
            Y = m_Y1;
        } else {
            const double x = (t - m_t0) / h, x2 = x * x, x3 = x2 * x;
            const double h00 = 2 * x3 - 3 * x2 + 1, h10 = (x3 - 2 * x2 + x) * h,
                         h01 = -2 * x3 + 3 * x2, h11 = (x3 - x2) * h;
            for (int i = 0; i < Y.size(); ++i)
                Y[i] = h00 * m_Y0[i] + h10 * m_Yd0[i] + h01 * m_Y1[i] + h11 * m_Yd1[i];
        }
        m_out.setTime(t);
    }
    const SimTK::State& outputState() const override {
        return m_ownOutputs ? m_out : m_integ->getState();
    }
    bool hasOutput() const override { return m_integ != nullptr; }

    SolverSettings m_settings;
    std::string m_kind;
    std::unique_ptr<SimTK::Integrator> m_integ;
    long m_steps0 = 0;
    long m_evaluations = 0;           ///< right-hand-side (force) evaluations by this integrator
    bool m_ownOutputs = false;        ///< outputs interpolated here (see the file comment)
    double m_t0 = 0, m_t1 = 0;        ///< the last two step ends
    bool m_uncheckedStepEnd = false;  ///< the step end t1 lies past the last output: unchecked
    SimTK::Vector m_Y0, m_Y1, m_Yd0, m_Yd1;
    mutable SimTK::State m_out;  ///< the output state (prescribed by energy())
};

}  // namespace

std::vector<std::string> simbodyIntegratorNames() {
    // Measured on straight track at 130 m/s (docs/multibody-model.md, README "Work precision"):
    // erk4, erk3, erk, rk-merson, rk3 and rk2 agree; semi-explicit-euler2 is within 0.6 % in
    // hunting frequency. Simbody's RK Feldberg (decays to the centred state at rtol 1e-5) and
    // Verlet (derails at 1e-4) were unreliable here and are not offered.
    return {"erk4", "erk3", "erk", "rk-merson", "rk3", "rk2", "semi-explicit-euler2", "cpodes"};
}

std::unique_ptr<TimeIntegrator> makeSimbodyIntegrator(MultibodyModel& model,
                                                      const SolverSettings& settings,
                                                      std::string* warning) {
    std::string kind = settings.name.empty() ? "erk4" : settings.name;
    if (isImplicitSundialsName(kind)) {
        if (warning)
            *warning = "solver '" + kind +
                       "' is a reference-model (SUNDIALS implicit) solver; the simbody "
                       "model uses erk4 (choose with simbody_solver.name: erk4 | erk3 | erk | "
                       "rk-merson | rk3 | rk2 | semi-explicit-euler2 | cpodes)";
        kind = "erk4";
    }
    bool known = false;
    for (const auto& n : simbodyIntegratorNames()) known = known || n == kind;
    if (!known) {
        std::string list;
        for (const auto& n : simbodyIntegratorNames()) list += (list.empty() ? "" : ", ") + n;
        throw InputError("unknown simbody solver '" + kind + "' (known: " + list + ")");
    }
    if (kind == "erk4" || kind == "erk3" || kind == "erk") {
        SolverSettings s = settings;
        s.name = kind;
        return std::make_unique<SundialsOnSimbody>(model, s);
    }
    return std::make_unique<SimbodyIntegratorImpl>(model, settings, kind);
}

}  // namespace bogie
