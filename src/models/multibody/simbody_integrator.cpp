// Simbody's integrators behind the TimeIntegrator interface, over the full Simbody state (the
// spin angles and the track-frame coordinates included), and the "simbody" model-factory hook.
//
// Outputs between internal steps: the explicit integrators step freely (one internal step per
// stepTo) and the output state is the cubic Hermite interpolant of the Simbody state Y = (q, u, z)
// between the two step ends, from Y and its derivative at each (the interpolation Simbody's
// integrators use themselves). Simbody's own interpolated state (stepTo(report time)) copies the
// whole State and realizes it through Acceleration at every output: with outputs every 1 ms and
// steps of about 0.8 ms that was a third of the simulation's time. CPodes keeps Simbody's.

#include <Simbody.h>

#include <cmath>
#include <sstream>

#include "bogie/common/errors.h"
#include "bogie/models/multibody_model.h"
#include "multibody_impl.h"

namespace bogie {

namespace {

bool isSundialsName(const std::string& n) {
    return n == "sdirk" || n == "esdirk" || n == "bdf" || n == "erk";
}

class SimbodyIntegratorImpl : public SimbodyTimeIntegrator {
  public:
    SimbodyIntegratorImpl(MultibodyModel& model, const SolverSettings& settings,
                          const std::string& kind)
        : m_impl(multibodyImpl(model)), m_settings(settings), m_kind(kind) {}

    std::string name() const override { return "simbody-" + m_kind; }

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
        // Keep the spin angles of an earlier run (restart); zero on the first start.
        const std::vector<double> spin = m_spinAngles;
        m_impl.setState(t0, y0, true);
        std::size_t k = 0;
        for (const auto& c : m_impl.coords)
            if (c.spin && k < spin.size()) m_impl.state.updQ()[c.qi] = spin[k++];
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
        const State& s = outputState();
        m_spinAngles.clear();
        for (const auto& c : m_impl.coords)
            if (c.spin) m_spinAngles.push_back(s.getQ()[c.qi]);
        m_impl.readState(s, m_y);
        if (!m_y.allFinite())
            throw SolverError("simbody integrator: non-finite state at t = " +
                              std::to_string(s.getTime()) + " s");
        return m_y;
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

    std::vector<std::pair<std::string, double>> extraOutputs() const override {
        std::vector<std::pair<std::string, double>> out;
        if (!m_integ) return out;
        for (const auto& c : m_impl.coords)
            if (c.spin) out.emplace_back(spinAngleColumn(c.name), outputState().getQ()[c.qi]);
        return out;
    }

    double energy() const override {
        if (m_ownOutputs) m_impl.system->prescribe(m_out);  // the track frames at the output time
        const SimTK::State& s = outputState();
        m_impl.system->realize(s, SimTK::Stage::Dynamics);
        return m_impl.system->calcEnergy(s);
    }

    double jointQ(const std::string& joint) const override {
        auto it = m_impl.jointMobod.find(joint);
        if (it == m_impl.jointMobod.end()) throw InputError("no joint '" + joint + "'");
        return it->second.mob.getOneQ(outputState(), it->second.k);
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
    const SimTK::State& outputState() const { return m_ownOutputs ? m_out : m_integ->getState(); }

    mb::Impl& m_impl;
    SolverSettings m_settings;
    std::string m_kind;
    std::unique_ptr<SimTK::Integrator> m_integ;
    std::vector<double> m_spinAngles;  ///< at the last advanceTo (kept over a restart)
    StateVector m_y;                   ///< the state of the last advanceTo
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
    // Measured on straight track at 130 m/s (docs/multibody-model.md): rk-merson, rk3 and rk2
    // agree; semi-explicit-euler2 is within 0.6 % in hunting frequency. Simbody's RK Feldberg
    // (decays to the centred state at rtol 1e-5) and Verlet (derails at 1e-4) were unreliable here
    // and are not offered.
    return {"rk-merson", "rk3", "rk2", "semi-explicit-euler2", "cpodes"};
}

std::unique_ptr<TimeIntegrator> makeSimbodyIntegrator(MultibodyModel& model,
                                                      const SolverSettings& settings,
                                                      std::string* warning) {
    std::string kind = settings.name.empty() ? "rk-merson" : settings.name;
    if (isSundialsName(kind)) {
        if (warning)
            *warning = "solver '" + kind +
                       "' is a reference-model (SUNDIALS) solver; the simbody "
                       "model uses rk-merson (choose with solver.name: rk-merson | rk3 | rk2 | "
                       "semi-explicit-euler2 | cpodes)";
        kind = "rk-merson";
    }
    bool known = false;
    for (const auto& n : simbodyIntegratorNames()) known = known || n == kind;
    if (!known) {
        std::string list;
        for (const auto& n : simbodyIntegratorNames()) list += (list.empty() ? "" : ", ") + n;
        throw InputError("unknown simbody solver '" + kind + "' (known: " + list + ")");
    }
    return std::make_unique<SimbodyIntegratorImpl>(model, settings, kind);
}

}  // namespace bogie
