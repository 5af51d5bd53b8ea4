#include "bogie/jobs/model_registry.h"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <mutex>

#include "bogie/common/errors.h"
#include "bogie/common/names.h"
#include "bogie/common/paths.h"
#include "bogie/models/multibody_model.h"
#include "bogie/models/reference_model.h"
#include "bogie/version.h"

namespace bogie {

const std::vector<ModelKind>& modelKinds() {
    static const std::vector<ModelKind> kinds = {
        {"reference", "the report's hand-derived equations (30 states)", false, true},
        {"simbody", "the multibody model of a model file (default models/cooperrider.urdf)", true,
         false},
    };
    return kinds;
}

std::vector<std::string> modelNames() {
    std::vector<std::string> n;
    for (const auto& k : modelKinds()) n.push_back(k.name);
    return n;
}

const ModelKind& modelKind(const std::string& name) {
    for (const auto& k : modelKinds())
        if (k.name == name) return k;
    std::string known;
    for (const auto& n : modelNames()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown model '" + name + "' (known: " + known + "; " +
                     didYouMean(name, modelNames()) + ")");
}

nlohmann::json solverJson(const ModelSetup& m) {
    nlohmann::json j = {{"name", m.integrator->name()}, {"rtol", m.solver.rtol}};
    if (m.integrator->hasAbsoluteTolerance()) {
        j["atol"] = m.solver.atol;
        j["rate_scale_per_s"] = m.solver.rateScale_per_s;     // atol of rates: atol x this
        j["stability_step_cap"] = m.solver.stabilityStepCap;  // erk3, erk4
    } else {
        j["accuracy"] = "relative, Simbody Integrator::setAccuracy (no absolute tolerance)";
    }
    if (m.solver.maxStep_s > 0) j["max_step_s"] = m.solver.maxStep_s;
    return j;
}

nlohmann::json runInfoJson(const ModelSetup& m, const Scenario& s,
                           const std::vector<std::string>& overrides) {
    const OperatingPoint op0 = s.program().at(0);
    nlohmann::json info = {
        {"bogie_version", BOGIE_VERSION},
        {"scenario", {{"file", s.source}, {"name", s.name}}},
        {"model", m.model->name()},
        {"parameter_set",
         {{"name", m.parameters.name},
          {"file", m.parameters.source},
          {"overrides", s.parameterOverrides},
          {"values", m.parameters.values}}},  // the effective set, overrides applied
        {"table", m.tablePath},
        {"solver", solverJson(m)},
        {"speed_mps", op0.speed_mps},
        {"radius_m", s.radius_m ? nlohmann::json(*s.radius_m) : nlohmann::json(nullptr)},
        {"superelevation_deg", s.superelevation_deg},
        {"output_step_s", s.outputStep_s},
        {"overrides", overrides}};
    if (!m.modelFile.empty()) info["model_file"] = m.modelFile;
    if (s.irregularity) info["track_irregularities"] = s.irregularitySource;
    if (!s.layout.empty()) {
        // the track as laid (SI: lengths m, curvature 1/m, superelevation rad)
        nlohmann::json segs = nlohmann::json::array();
        for (const TrackSegment& g : s.layout) {
            const char* kind = g.kind == TrackSegment::Kind::Straight     ? "straight"
                               : g.kind == TrackSegment::Kind::Transition ? "transition"
                                                                          : "curve";
            nlohmann::json j = {{"kind", kind}, {"length_m", g.length_m}};
            if (g.kind == TrackSegment::Kind::Transition) {
                j["curvature_per_m"] = g.curvature_per_m;
                j["superelevation_rad"] = g.superelevation_rad;
            }
            segs.push_back(j);
        }
        info["track_layout"] = {{"file", s.layoutSource}, {"segments", segs}};
        info["radius_m"] = nullptr;  // along the track: track_layout
        info["superelevation_deg"] = nullptr;
    }
    return info;
}

SolverSettings smoothFlowSolver(const std::string& modelKind, SolverSettings s) {
    if (modelKind == "reference" && isExplicitSundialsSolver(s.name)) s.name = "bdf";
    // the multibody model: any SUNDIALS name (erk4, its default, erk3, erk; an implicit name,
    // which the multibody model replaces with erk4) -> Simbody's RK Merson
    if (modelKind == "simbody" && isSundialsSolver(s.name)) {
        s.name = "rk-merson";
        s.rtol = std::min(s.rtol, 1e-6);
    }
    return s;
}

TimeIntegrator& smoothFlowIntegrator(ModelSetup& m, std::unique_ptr<TimeIntegrator>& holder) {
    const SolverSettings smooth = smoothFlowSolver(m.kind, m.solver);
    if (smooth.name == m.solver.name) return *m.integrator;
    if (m.kind == "simbody")
        holder = makeSimbodyIntegrator(static_cast<MultibodyModel&>(*m.model), smooth);
    else
        holder = makeSundialsIntegrator(*m.model, smooth);
    return *holder;
}

std::shared_ptr<const RsgeoTable> sharedTable(const std::string& path) {
    struct Entry {
        std::string path;
        std::uintmax_t size = 0;
        std::filesystem::file_time_type mtime;
        std::shared_ptr<const RsgeoTable> table;
    };
    static std::mutex mutex;
    static std::vector<Entry> cache;  // most recent last
    constexpr std::size_t kKept = 4;
    std::error_code e1, e2;
    const std::uintmax_t size = std::filesystem::file_size(path, e1);
    const auto mtime = std::filesystem::last_write_time(path, e2);
    const std::lock_guard<std::mutex> lock(mutex);
    if (!e1 && !e2) {
        for (auto it = cache.begin(); it != cache.end(); ++it) {
            if (it->path == path && it->size == size && it->mtime == mtime) {
                Entry hit = *it;
                cache.erase(it);
                cache.push_back(hit);
                return hit.table;
            }
        }
    }
    // not cached (or not statable: read() names the problem)
    auto table = std::make_shared<const RsgeoTable>(RsgeoTable::read(path));
    if (!e1 && !e2) {
        cache.erase(std::remove_if(cache.begin(), cache.end(),
                                   [&](const Entry& x) { return x.path == path; }),
                    cache.end());
        if (cache.size() >= kKept) cache.erase(cache.begin());
        cache.push_back({path, size, mtime, table});
    }
    return table;
}

ModelSetup buildModel(const Scenario& s, const std::string& modelOverride) {
    ModelSetup m;
    const ModelKind& kind = modelKind(modelOverride.empty() ? s.model : modelOverride);
    m.kind = kind.name;
    m.parameters = effectiveParameters(s);
    m.tablePath = resolveTablePath(s.table);
    auto table = sharedTable(m.tablePath);
    m.warnings = table->warnings();
    m.table = table;
    const Interpolation interpolation =
        s.tableInterpolation == "cubic" ? Interpolation::Cubic : Interpolation::Linear;
    if (!kind.readsModelFile && !s.modelFile.empty()) {
        throw InputError(
            s.source, 0,
            "key 'model_file' (" + s.modelFile + "): model files are for the multibody " +
                "model (--model simbody); the " + kind.name + " model (" + kind.description +
                ") reads none. Drop model_file or run --model "
                "simbody");
    }
    if (kind.name == "reference") {
        ReferenceModel::Options options;
        options.interpolation = interpolation;
        m.model = std::make_unique<ReferenceModel>(m.parameters, m.table, options);
        m.model->setProgram(s.program());
        m.solver = s.solver;
        m.integrator = makeSundialsIntegrator(*m.model, m.solver);
        return m;
    }
    // simbody
    MultibodyModel::Options options;
    options.interpolation = interpolation;
    auto model = std::make_unique<MultibodyModel>(s.modelFile, m.parameters, m.table, options);
    model->setProgram(s.program());
    m.modelFile = model->modelFile();
    m.solver = s.simbodySolver ? *s.simbodySolver : s.solver;
    std::string warning;
    m.integrator = makeSimbodyIntegrator(*model, m.solver, &warning);
    if (!warning.empty()) m.warnings.push_back(warning);
    m.extraColumns = model->extraColumns();
    m.model = std::move(model);
    return m;
}

}  // namespace bogie
