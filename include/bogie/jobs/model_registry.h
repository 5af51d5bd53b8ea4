#pragma once
/// @file
/// The model registry: every kind of vehicle model bogie can build, by name, and how a scenario
/// builds one (`model: reference | simbody`, or --model), with the parameter set and the contact
/// table it names. The only place that knows the model names.
///
/// - "reference": the report's hand-derived equations (ReferenceModel), SUNDIALS integrators;
/// - "simbody":   the multibody model of a model file (MultibodyModel, default
///                models/cooperrider.urdf), Simbody as the right-hand side of SUNDIALS' explicit
///                solvers (erk4, the default) or Simbody's integrators; reads `simbody_solver` if
///                the scenario has one, else `solver`.

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bogie/models/time_integrator.h"
#include "bogie/parameters/bogie_parameters.h"
#include "bogie/rsgeo/rsgeo_table.h"
#include "bogie/scenario/scenario.h"

namespace bogie {

struct ModelSetup {
    std::string kind;  ///< the registry name it was built as
    BogieParameters parameters;
    std::shared_ptr<const RsgeoTable> table;
    std::string tablePath;
    std::string modelFile;  ///< resolved model file ("" for the reference model)
    std::unique_ptr<BogieModel> model;
    std::unique_ptr<TimeIntegrator> integrator;
    /// The solver settings the integrator runs with: the scenario's `solver`, or its
    /// `simbody_solver` for the multibody model (record these, not the scenario's `solver`).
    SolverSettings solver;
    std::vector<std::string> extraColumns;  ///< extra states.csv columns of this model
    std::vector<std::string> warnings;      ///< to print once
};

struct ModelKind {
    std::string name;
    std::string description;
    bool readsModelFile = false;
    /// The integrators of its smooth flows (smoothFlowSolver: the bifurcation job's shooting) take
    /// an absolute tolerance (SUNDIALS) or only a relative accuracy (Simbody's RK Merson).
    bool hasAbsoluteTolerance = true;
};

/// Every model kind, in the order --help lists them.
const std::vector<ModelKind>& modelKinds();
/// The registry's names ("reference", "simbody").
std::vector<std::string> modelNames();
/// @throws InputError naming the unknown kind and the known ones.
const ModelKind& modelKind(const std::string& name);

/// The settings the integrator runs with, as run.json records them (Simbody's own integrators
/// control the error with one relative accuracy and have no absolute one).
nlohmann::json solverJson(const ModelSetup& m);

/// What run.json records of a run's set-up: bogie's version, the scenario (file, name, the
/// --set overrides), the model, the effective parameter set (name, file, overrides, values), the
/// table, the solver, the t = 0 operating point and the output step.
nlohmann::json runInfoJson(const ModelSetup& m, const Scenario& s,
                           const std::vector<std::string>& overrides);

/// The solver for flows that must be smooth functions of their start state (the settling run that
/// seeds Newton for an equilibrium, the bifurcation job's shooting flows and orbit recordings):
/// `s` itself, except for the explicit SUNDIALS solvers (erk, erk3, erk4; erk and erk4 the
/// defaults of the reference and the multibody model), whose step-size control makes them rough
/// (README "The reference model"): then CVODE BDF at the same tolerances (reference model); for
/// the multibody model every SUNDIALS name gives Simbody's RK Merson at rtol 1e-6 or tighter (the
/// solver those flows were measured with).
SolverSettings smoothFlowSolver(const std::string& modelKind, SolverSettings s);

/// The integrator for such flows on `m`'s model: m's own, or (smoothFlowSolver differs) the
/// smooth one made into `holder`.
TimeIntegrator& smoothFlowIntegrator(ModelSetup& m, std::unique_ptr<TimeIntegrator>& holder);

/// @param modelOverride non-empty: use this model instead of the scenario's.
/// @throws InputError for unknown names or bad files.
ModelSetup buildModel(const Scenario& scenario, const std::string& modelOverride = "");

/// The contact table of file `path`, read once per process while the file is unchanged (its
/// size and modification time): every point of a sweep shares one immutable table instead of
/// parsing 3402 rows each (thread-safe; the last few tables are kept).
/// @throws InputError as RsgeoTable::read.
std::shared_ptr<const RsgeoTable> sharedTable(const std::string& path);

}  // namespace bogie
