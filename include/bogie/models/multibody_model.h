#pragma once
/// @file
/// The multibody model: the bogie as a Simbody system built from a model file
/// (models/cooperrider.urdf; schema in README "The multibody model", modelling differences from
/// the report's equations in docs/multibody-model.md).
///
/// Same interface as the reference model (BogieModel: the state the model file declares, rhs,
/// contacts, program), so every analysis runs on both. The state is the file's <coordinate>s in
/// file order (each a coordinate and its rate, or a spin perturbation), then the damper
/// displacements of Maxwell elements; for models/cooperrider.urdf it is the report's 30 states.
/// The Simbody state has more: the spin angles and the prescribed track-frame coordinates. rhs()
/// maps the model's state onto it (spin angles 0, track heading and position 0: the dynamics do not
/// depend on them) and back.
///
/// Simbody is not visible here (pimpl): only the library bogie_multibody includes it.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "bogie/models/bogie_model.h"
#include "bogie/models/time_integrator.h"
#include "bogie/parameters/bogie_parameters.h"
#include "bogie/rsgeo/rsgeo_table.h"

namespace bogie {

class MultibodyModel : public BogieModel {
  public:
    /// Switches for tests and comparisons (all on = the full model).
    struct Options {
        bool contactForces = true;  ///< wheel/rail forces
        bool staticLoads = true;    ///< gravity, carried loads and spring preloads
        bool damping = true;        ///< suspension dampers
        Interpolation interpolation = Interpolation::Linear;
        /// A vehicle needs its wheelsets (at least one <wheel_rail_contact>); false admits a test
        /// rig without wheels (tests of the track frames and the suspension elements).
        bool requireWheelsets = true;
    };

    struct BodyInfo {
        std::string name;
        double mass_kg = 0;
        std::array<double, 3> com_m{};          ///< in the body frame
        std::array<double, 3> inertia_kg_m2{};  ///< principal moments about the CoM (xx, yy, zz)
    };

    /// @param modelFile path or name in models/ (empty: models/cooperrider.urdf)
    /// @param table may be null for a model without wheel_rail_contact elements
    /// @throws InputError for a bad model file (naming the element)
    MultibodyModel(const std::string& modelFile, BogieParameters params,
                   std::shared_ptr<const RsgeoTable> table, Options options);
    MultibodyModel(const std::string& modelFile, BogieParameters params,
                   std::shared_ptr<const RsgeoTable> table);
    ~MultibodyModel() override;

    std::string name() const override { return "simbody"; }
    const StateLayout& layout() const override;
    void setProgram(const OperatingProgram& program) override;
    const OperatingProgram& program() const override;
    void rhs(double t, const StateVector& y, StateVector& ydot) override;
    void evaluateContacts(double t, const StateVector& y, ContactOutput& out) override;
    double derailmentLimit_m() const override;
    /// The mass-matrix diagonal of the mapped coordinates at the centred state (computed once).
    StateVector kineticEnergyWeights() const override;

    const std::string& modelFile() const;
    /// Mobilities that are integrated (not prescribed): 16 for cooperrider.urdf.
    int numFreeMobilities() const;
    /// All generalized coordinates (nq) and speeds (nu), including the prescribed track frames.
    int numCoordinates() const;
    int numMobilities() const;
    /// Number of auxiliary z states (one per Maxwell damper component; plain spring-dampers
    /// carry no state).
    int numAuxiliaryStates() const;
    /// Massive bodies (name = link name).
    std::vector<BodyInfo> bodies() const;
    /// Names of the extra output columns: the spin angle of each spin coordinate (beta_f ->
    /// "spin_f_rad", any other NAME -> "spin_NAME_spin_rad").
    std::vector<std::string> extraColumns() const;

    /// Generalized forces Q (applied minus Coriolis/gyroscopic, i.e. M udot) at (t, y), one per
    /// file coordinate in file order (q1..q14, beta_f, beta_r for cooperrider.urdf; joint units:
    /// N or N m).
    Eigen::VectorXd generalizedForces(double t, const StateVector& y);
    /// Mass-matrix diagonal on the same coordinates.
    Eigen::VectorXd massDiagonal(double t, const StateVector& y);
    /// Kinetic + potential energy at (t, y) (spin angles 0).
    double energy(double t, const StateVector& y);

    struct Impl;
    Impl& impl() { return *m; }

  private:
    std::unique_ptr<Impl> m;
};

/// Integrators over the full Simbody state (spin angles included):
/// - "erk4" (default; empty name), "erk3" and "erk": SUNDIALS ARKODE ERKStep (classic Runge-Kutta
///   4 with a 3rd-order embedding, Bogacki-Shampine 3(2), Dormand-Prince 5(4)) with Simbody as
///   the right-hand side; rtol, atol of positions [m, rad],
///   atol x rateScale_per_s of rates, each spin speed carried as its perturbation from rolling;
/// - Simbody's own: "rk-merson", "rk3", "rk2", "semi-explicit-euler2", "cpodes" (BDF with Newton
///   iteration); accuracy = settings.rtol (relative only).
/// Max step = settings.maxStep_s. A SUNDIALS implicit name (sdirk, esdirk, bdf) selects the
/// default with a warning in `warning`.
/// @throws InputError for an unknown name.
std::unique_ptr<TimeIntegrator> makeSimbodyIntegrator(MultibodyModel& model,
                                                      const SolverSettings& settings,
                                                      std::string* warning = nullptr);
std::vector<std::string> simbodyIntegratorNames();

/// Simbody integrator with access to the full state (tests).
class SimbodyTimeIntegrator : public TimeIntegrator {
  public:
    /// Total energy at the last advanceTo().
    virtual double energy() const = 0;
    /// Coordinate of a joint (by name) at the last advanceTo().
    virtual double jointQ(const std::string& joint) const = 0;
};

/// The states.csv column of a spin coordinate's spin angle [rad]: beta_f -> "spin_f_rad",
/// ws1_beta -> "ws1_spin_rad", any other NAME -> "NAME_spin_rad".
std::string spinAngleColumn(const std::string& coordinate);

/// Value of a model-file expression (the text inside ${...}) over the parameter keys.
/// @throws InputError for an unknown key or a malformed expression.
double evaluateModelExpression(const std::string& expr, const BogieParameters& p);

}  // namespace bogie
