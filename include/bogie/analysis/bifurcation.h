#pragma once
/// @file
/// The hunting limit cycle of a vehicle model as a shooting problem (periodic_orbit.h) in the
/// speed V [m/s], at the scenario's fixed curvature and superelevation: the flow is the model's
/// own integrator from (0, y0) to T at the constant speed V, so every model of the registry (and
/// every vehicle a model file describes) has the same bifurcation analysis.
///
/// Section: the leading wheelset's lateral displacement at its equilibrium value at the start
/// speed, crossed with positive rate (the wheelset passes the centre of its swing on the tread,
/// away from flange contact). Measured on the report's bogie at 130 m/s: with the section at the
/// swing's extreme (in flange contact) the trivial multiplier came out 1.15 instead of 1. Scales of
/// the arclength norm and of the difference steps: each state's half range over the first orbit, at
/// least 5 % of the largest half range among the states of its unit (the nearly still vertical
/// contact states would otherwise get tolerances and difference steps below the solver's error).

#include <string>
#include <vector>

#include "bogie/analysis/periodic_orbit.h"
#include "bogie/analysis/simulation.h"

namespace bogie {

class VehicleShooting : public ShootingProblem {
  public:
    /// @param base curvature and superelevation (its speed is replaced by p).
    VehicleShooting(BogieModel& model, TimeIntegrator& integrator, const OperatingPoint& base);
    int size() const override { return m_model.layout().size(); }
    void flow(double speed_mps, const Eigen::VectorXd& y0, double T_s,
              Eigen::VectorXd& yT) override;
    void rhs(double speed_mps, const Eigen::VectorXd& y, Eigen::VectorXd& f) override;
    /// The integrator's variational equations (TimeIntegrator::flowSensitivity; the reference
    /// model's BDF: CVODES), false where it has none (Simbody's, the explicit ones).
    bool flowSensitivity(double speed_mps, const Eigen::VectorXd& y0, double T_s,
                         const Eigen::MatrixXd& V, Eigen::VectorXd& yT,
                         Eigen::MatrixXd& S) override;
    /// Puts the slaved coordinates on their quasi-static slow manifold (see setSlaved).
    void project(double speed_mps, Eigen::VectorXd& y) override;
    /// Coordinates (position states) of modes without damping of their own: project() sets their
    /// positions so that their accelerations vanish (Newton, difference Jacobian) and their rates
    /// to the rate of that quasi-static position along the motion of the other states,
    /// d q_f / dt = -(d a_f / d q_f)^-1 (d a_f / d y_s) y_s_dot. This removes their free
    /// oscillation and the chatter the contact table's kinks excite in them; measured on the
    /// report's bogie it also moves the fold of the hunting cycle by 0.5 m/s (53.57 against the
    /// full model's 54.1 m/s), so the job uses it only to follow the branch to near its fold.
    void setSlaved(const std::vector<int>& positions) { m_slaved = positions; }

  private:
    void setSpeed(double v);
    BogieModel& m_model;
    TimeIntegrator& m_integrator;
    OperatingPoint m_base;
    std::vector<int> m_slaved;
    Eigen::VectorXd m_f;
};

/// A limit cycle found by simulation, as the start of a continuation.
struct StartCycle {
    bool found = false;
    double speed_mps = 0;
    double period_s = 0;
    Eigen::VectorXd y0;      ///< at the last section crossing of the run (upwards)
    double amplitude_m = 0;  ///< half peak-to-peak of the section's coordinate over the last second
    int crossings = 0;       ///< section crossings in the last second
    double settled_s = 0;    ///< simulated time of the settling run (a multiple of settle_s)
    std::string message;     ///< why not found
};

/// Simulates settle_s (repeated, up to 6 times, while the amplitude over the last second differs
/// from the second before by more than 1 %) at the constant operating point `op` from y and reads
/// the last period
/// from the upward crossings of y[sectionIndex] = sectionValue (a position state); found when
/// that coordinate swings more than threshold_m over the last second and at least two crossings
/// lie in it. The integrator is the model's.
StartCycle findStartCycle(BogieModel& model, TimeIntegrator& integrator, const OperatingPoint& op,
                          const Eigen::VectorXd& y, double settle_s, int sectionIndex,
                          double sectionValue, double threshold_m);

/// One period of an orbit at `samples` equal steps (the recorder's t from 0 to T).
TrajectoryRecorder recordOrbit(BogieModel& model, TimeIntegrator& integrator,
                               const OperatingPoint& base, const OrbitPoint& orbit, int samples);

/// The scales of the continuation (see above) from one recorded period; `perUnit` (if given):
/// each state's largest half range among the states of its unit.
Eigen::VectorXd orbitScales(const TrajectoryRecorder& orbit, const StateLayout& layout,
                            Eigen::VectorXd* perUnit = nullptr);

}  // namespace bogie
