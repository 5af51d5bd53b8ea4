#include "bogie/scenario/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "bogie/common/errors.h"
#include "bogie/common/format.h"
#include "bogie/common/names.h"

namespace bogie {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxSuperelevation_deg = 10.0;
constexpr double kMinRadius_m = 100.0;

struct Ctx {
    std::string path;
    std::set<std::string> overridden;  ///< dotted keys set by --set (no file line)
    int line(const YAML::Node& n) const { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }
    [[noreturn]] void fail(const YAML::Node& n, const std::string& key,
                           const std::string& msg) const {
        if (overridden.count(key)) {
            // `--set parameters.KEY=...` is stored as parameter_overrides.KEY: name it as typed
            const std::string typed =
                key.rfind("parameter_overrides.", 0) == 0 ? "parameters." + key.substr(20) : key;
            throw InputError(path, 0,
                             "key '" + typed + "': " + msg + " (from --set " + typed + "=...)");
        }
        const int l = line(n);
        throw InputError(path, l, "key '" + key + "': " + msg + (l == 0 ? " (from --set)" : ""));
    }
    double number(const YAML::Node& n, const std::string& key) const {
        if (!n.IsScalar()) fail(n, key, "must be a number");
        try {
            return n.as<double>();
        } catch (const YAML::Exception&) {
            fail(n, key, "must be a number, got '" + n.as<std::string>() + "'");
        }
    }
    std::string text(const YAML::Node& n, const std::string& key) const {
        if (!n.IsScalar()) fail(n, key, "must be a string");
        return n.as<std::string>();
    }
    bool flag(const YAML::Node& n, const std::string& key) const {
        if (!n.IsScalar()) fail(n, key, "must be true or false");
        bool v = false;
        if (!YAML::convert<bool>::decode(n, v))
            fail(n, key, "must be true or false, got '" + n.as<std::string>() + "'");
        return v;
    }
    void onlyKeys(const YAML::Node& map, const std::string& where,
                  const std::set<std::string>& allowed) const {
        if (!map.IsMap()) fail(map, where, "must be a mapping (key: value)");
        for (const auto& kv : map) {
            const std::string k = kv.first.as<std::string>();
            if (!allowed.count(k)) {
                std::string list;
                for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
                const std::string full = where.empty() ? k : where + "." + k;
                const int l = line(kv.first);
                const std::vector<std::string> names(allowed.begin(), allowed.end());
                throw InputError(path, l,
                                 "unknown key '" + full + "' (allowed" +
                                     (where.empty() ? "" : " in " + where) + ": " + list + "); " +
                                     didYouMean(k, names) + (l == 0 ? " (from --set)" : ""));
            }
        }
    }
};

// A file a scenario names: as given if it exists or is absolute, else beside the scenario.
std::filesystem::path besideScenario(const std::string& file, const std::string& scenario) {
    std::filesystem::path f(file);
    if (f.is_relative() && !std::filesystem::exists(f))
        f = std::filesystem::path(scenario).parent_path() / f;
    return f;
}

// track.layout: a list of segments (or a YAML file holding one), each one of
// {straight_m: L}, {transition_m: L, radius_m: R, superelevation_deg: phi}, {curve_m: L}.
std::vector<TrackSegment> readLayout(const Ctx& c, const YAML::Node& list, const std::string& key) {
    if (!list.IsSequence() || list.size() == 0)
        c.fail(list, key,
               "must be a list of segments, e.g. [{straight_m: 50}, {transition_m: 80, radius_m: "
               "1000, superelevation_deg: 2}, {curve_m: 400}], or the name of a YAML file of one");
    std::vector<TrackSegment> out;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const YAML::Node g = list[i];
        const std::string where = key + "[" + std::to_string(i) + "]";
        c.onlyKeys(g, where,
                   {"straight_m", "transition_m", "curve_m", "radius_m", "superelevation_deg"});
        TrackSegment seg;
        seg.line = c.line(g);
        int kinds = 0;
        auto length = [&](const char* k) {
            const double L = c.number(g[k], where + "." + k);
            if (!(L >= 0) || !std::isfinite(L))
                c.fail(g[k], where + "." + k, "a segment length must be zero or positive (m)");
            return L;
        };
        if (g["straight_m"])
            ++kinds, seg.kind = TrackSegment::Kind::Straight, seg.length_m = length("straight_m");
        if (g["curve_m"])
            ++kinds, seg.kind = TrackSegment::Kind::Curve, seg.length_m = length("curve_m");
        if (g["transition_m"])
            ++kinds, seg.kind = TrackSegment::Kind::Transition,
                     seg.length_m = length("transition_m");
        if (kinds != 1)
            c.fail(g, where,
                   "a segment is exactly one of straight_m, transition_m (with radius_m and "
                   "superelevation_deg), curve_m");
        if (seg.kind != TrackSegment::Kind::Transition) {
            for (const char* k : {"radius_m", "superelevation_deg"})
                if (g[k])
                    c.fail(g[k], where + "." + k,
                           "only a transition sets radius and superelevation (a curve holds "
                           "the values its transition reached; a straight is level)");
        } else {
            if (!g["radius_m"])
                c.fail(g, where,
                       "a transition needs radius_m (the radius it ends with; .inf: straight)");
            const double R = c.number(g["radius_m"], where + ".radius_m");
            if (std::isnan(R) || (std::isfinite(R) && !(std::abs(R) >= kMinRadius_m)))
                c.fail(g["radius_m"], where + ".radius_m",
                       "|radius| must be at least 100 m or .inf (straight); > 0 right-hand, "
                       "< 0 left-hand curve");
            seg.curvature_per_m = std::isfinite(R) ? 1.0 / R : 0.0;
            if (g["superelevation_deg"]) {
                const double p = c.number(g["superelevation_deg"], where + ".superelevation_deg");
                if (!(std::abs(p) <= kMaxSuperelevation_deg))
                    c.fail(g["superelevation_deg"], where + ".superelevation_deg",
                           "superelevation must lie within +-10 deg");
                seg.superelevation_rad = p * kPi / 180.0;
            }
        }
        out.push_back(seg);
    }
    return out;
}

std::string applyOverride(YAML::Node& root, const std::string& assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) {
        throw InputError("--set '" + assignment + "': expected KEY=VALUE with a dotted key, e.g. " +
                         "track.radius_m=2000");
    }
    const std::string key = assignment.substr(0, eq);
    const std::string value = assignment.substr(eq + 1);
    std::vector<std::string> parts;
    std::stringstream ss(key);
    std::string part;
    while (std::getline(ss, part, '.')) parts.push_back(part);
    // `parameters` names the set (a scalar); `parameters.KEY` overrides one of its values.
    if (parts.size() > 2 && parts[0] == "parameters") {
        throw InputError("--set '" + assignment +
                         "': parameters.KEY=VALUE sets one value of the parameter set; KEY has "
                         "no dots (e.g. parameters.k1_N_per_m=3646000)");
    }
    if (parts.size() == 2 && parts[0] == "parameters") parts[0] = "parameter_overrides";
    std::string stored;
    for (const auto& q : parts) stored += (stored.empty() ? "" : ".") + q;
    YAML::Node parsed;
    try {
        parsed = YAML::Load(value);
    } catch (const YAML::Exception& e) {
        throw InputError("--set '" + assignment + "': value is not valid YAML: " + e.msg);
    }
    // Walk down creating maps as needed. yaml-cpp nodes are handles: reassigning a Node variable
    // rebinds it, so keep the chain in a vector.
    std::vector<YAML::Node> chain{root};
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
        YAML::Node child = chain.back()[parts[i]];
        if (!child.IsDefined() || child.IsNull()) {
            chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
            child = chain.back()[parts[i]];
        }
        if (!child.IsMap()) {
            throw InputError("--set '" + assignment + "': '" + parts[i] + "' is not a mapping");
        }
        chain.push_back(child);
    }
    chain.back()[parts.back()] = parsed;
    return stored;
}

}  // namespace

void requireConstantTrack(const Scenario& s, const std::string& what) {
    if (s.irregularity)
        throw InputError(s.source, 0,
                         "track.irregularities: " + what +
                             " is computed at one operating point on ideal rails: leave "
                             "track.irregularities out (they are for `bogie simulate`)");
    if (s.layout.empty()) return;
    throw InputError(s.source, 0,
                     "track.layout: " + what +
                         " is computed at one operating point (a constant curve): give "
                         "track.radius_m and superelevation_deg instead of the layout (a layout "
                         "is for `bogie simulate`)");
}

OperatingProgram Scenario::program() const {
    OperatingProgram p;
    p.start.speed_mps = speed_mps;
    p.start.curvature_per_m = radius_m ? 1.0 / *radius_m : 0.0;
    p.start.superelevation_rad = superelevation_deg * kPi / 180.0;
    p.speedRate_mps2 = speedRate_mps2;
    p.radiusRate_m_per_s = radiusRate_m_per_s;
    p.superelevationRate_rad_per_s = superelevationRate_deg_per_s * kPi / 180.0;
    if (!layout.empty()) p.layout = std::make_shared<const TrackLayout>(layout);
    p.irregularity = irregularity;
    return p;
}

namespace {
Scenario loadScenarioUnchecked(const std::string& path, const std::vector<std::string>& overrides);
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
    // Any yaml-cpp conversion error left (a non-scalar key, a map where text is expected) is a user
    // error in the file too: report it with its line instead of letting it escape.
    try {
        return loadScenarioUnchecked(path, overrides);
    } catch (const YAML::Exception& e) {
        throw InputError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                         "malformed value: " + e.msg +
                             " (keys must be plain names, values numbers or text as documented)");
    }
}

namespace {
Scenario loadScenarioUnchecked(const std::string& path, const std::vector<std::string>& overrides) {
    Ctx c{path, {}};
    YAML::Node root;
    {
        std::ifstream probe(path);
        if (!probe) {
            throw InputError(path, 0,
                             "cannot open scenario file; give a path to a YAML scenario "
                             "(see examples/scenarios/)");
        }
    }
    try {
        root = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
        throw InputError(path, e.mark.line + 1, std::string("malformed YAML: ") + e.msg);
    }
    if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) throw InputError(path, 1, "a scenario must be a YAML mapping of keys");
    for (const auto& o : overrides) c.overridden.insert(applyOverride(root, o));

    c.onlyKeys(root, "",
               {"name", "description", "model", "parameters", "table", "track", "speed_mps",
                "end_time_s", "output_step_s", "initial", "ramps", "solver", "model_file",
                "analysis", "table_interpolation", "simbody_solver", "parameter_overrides"});
    Scenario s;
    s.source = path;
    s.name = std::filesystem::path(path).stem().string();
    if (root["name"]) s.name = c.text(root["name"], "name");
    if (root["description"]) s.description = c.text(root["description"], "description");
    if (root["model"]) {
        s.model = c.text(root["model"], "model");
        if (s.model != "reference" && s.model != "simbody") {
            c.fail(root["model"], "model",
                   "must be 'reference' or 'simbody', got '" + s.model + "'");
        }
    }
    if (root["parameters"]) s.parameters = c.text(root["parameters"], "parameters");
    if (root["table"]) s.table = c.text(root["table"], "table");
    if (const YAML::Node po = root["parameter_overrides"]) {
        // the keys are checked against the parameter set when the model is built
        if (!po.IsMap()) {
            c.fail(po, "parameter_overrides", "must be a mapping, e.g. {k1_N_per_m: 3.646e6}");
        }
        for (const auto& kv : po) {
            const std::string k = kv.first.as<std::string>();
            const std::string full = "parameter_overrides." + k;
            const double v = c.number(kv.second, full);
            if (!std::isfinite(v)) c.fail(kv.second, full, "must be a finite number");
            s.parameterOverrides[k] = v;
            s.parameterOverrideLines[k] = c.overridden.count(full) ? 0 : c.line(kv.first);
        }
    }
    if (root["table_interpolation"]) {
        s.tableInterpolation = c.text(root["table_interpolation"], "table_interpolation");
        if (s.tableInterpolation != "linear" && s.tableInterpolation != "cubic") {
            c.fail(root["table_interpolation"], "table_interpolation",
                   "must be 'linear' or 'cubic', got '" + s.tableInterpolation + "'");
        }
    }
    if (root["model_file"]) s.modelFile = c.text(root["model_file"], "model_file");
    if (const YAML::Node track = root["track"]) {
        c.onlyKeys(track, "track",
                   {"radius_m", "superelevation_deg", "layout", "end_at_s_m", "irregularities"});
        if (const YAML::Node lay = track["layout"]) {
            for (const char* k : {"radius_m", "superelevation_deg"})
                if (track[k])
                    c.fail(track[k], std::string("track.") + k,
                           "give either track.layout or track.radius_m/superelevation_deg");
            if (lay.IsScalar()) {
                const std::filesystem::path f = besideScenario(c.text(lay, "track.layout"), path);
                YAML::Node file;
                try {
                    file = YAML::LoadFile(f.string());
                } catch (const YAML::BadFile&) {
                    c.fail(lay, "track.layout", "cannot read layout file '" + f.string() + "'");
                } catch (const YAML::ParserException& e) {
                    throw InputError(f.string(), e.mark.line + 1,
                                     std::string("malformed YAML: ") + e.msg);
                }
                Ctx fc{f.string(), {}};
                if (file.IsMap() && file["layout"]) file = file["layout"];
                s.layout = readLayout(fc, file, "layout");
                s.layoutSource = f.string();
            } else {
                s.layout = readLayout(c, lay, "track.layout");
                s.layoutSource = path;
            }
        }
        if (track["end_at_s_m"]) {
            if (!track["layout"])
                c.fail(track["end_at_s_m"], "track.end_at_s_m",
                       "needs a track.layout (the run's end along the track)");
            const double e = c.number(track["end_at_s_m"], "track.end_at_s_m");
            if (!(e > 0) || !std::isfinite(e))
                c.fail(track["end_at_s_m"], "track.end_at_s_m", "must be positive (m)");
            s.endAt_s_m = e;
        }
        if (track["radius_m"]) {
            const double R = c.number(track["radius_m"], "track.radius_m");
            if (!(R >= kMinRadius_m) || !std::isfinite(R)) {
                c.fail(track["radius_m"], "track.radius_m",
                       "curve radius must be at least 100 m (got " + std::to_string(R) +
                           "); leave radius_m out for straight track");
            }
            s.radius_m = R;
        }
        if (track["superelevation_deg"]) {
            s.superelevation_deg =
                c.number(track["superelevation_deg"], "track.superelevation_deg");
            if (!(std::abs(s.superelevation_deg) <= kMaxSuperelevation_deg)) {
                c.fail(track["superelevation_deg"], "track.superelevation_deg",
                       "superelevation must lie within +-10 deg (got " +
                           std::to_string(s.superelevation_deg) + ")");
            }
        }
    }
    if (!root["speed_mps"]) throw InputError(path, 0, "missing required key 'speed_mps' (m/s)");
    s.speed_mps = c.number(root["speed_mps"], "speed_mps");
    if (!(s.speed_mps > 0) || !std::isfinite(s.speed_mps)) {
        c.fail(root["speed_mps"], "speed_mps", "speed must be positive (m/s)");
    }
    if (!root["end_time_s"] && s.layout.empty())
        throw InputError(path, 0, "missing required key 'end_time_s' (s)");
    if (root["end_time_s"]) {
        s.endTime_s = c.number(root["end_time_s"], "end_time_s");
        if (!(s.endTime_s > 0) || !std::isfinite(s.endTime_s)) {
            c.fail(root["end_time_s"], "end_time_s", "end time must be positive (s)");
        }
    }
    if (root["output_step_s"]) {
        s.outputStep_s = c.number(root["output_step_s"], "output_step_s");
        if (!(s.outputStep_s > 0) || !std::isfinite(s.outputStep_s)) {
            c.fail(root["output_step_s"], "output_step_s", "output step must be positive (s)");
        }
    }
    if (const YAML::Node init = root["initial"]) {
        if (!init.IsMap()) c.fail(init, "initial", "must be a mapping, e.g. {q1: 0.001}");
        for (const auto& kv : init) {
            const std::string k = kv.first.as<std::string>();
            if (k == "from") {
                s.initialFrom = c.text(kv.second, "initial.from");
                // Relative paths are relative to the scenario file's folder when that exists.
                std::filesystem::path p(s.initialFrom);
                if (p.is_relative()) {
                    const auto rel = std::filesystem::path(path).parent_path() / p;
                    if (!std::filesystem::exists(p) && std::filesystem::exists(rel)) {
                        s.initialFrom = rel.string();
                    }
                }
                continue;
            }
            // the names are checked against the model's state when the model is built
            s.initialOverrides[k] = c.number(kv.second, "initial." + k);
            s.initialLines[k] = c.line(kv.first);
        }
    }
    if (const YAML::Node ramps = root["ramps"]) {
        c.onlyKeys(ramps, "ramps", {"speed_mps", "radius_m", "superelevation_deg"});
        if (!s.layout.empty() && ramps["superelevation_deg"])
            c.fail(ramps["superelevation_deg"], "ramps.superelevation_deg",
                   "a track.layout sets the superelevation along the track; no time ramp with it");
        if (!s.endTime_s) {
            // the end along the track with a speed ramp: solved below, needs end_time_s here
            if (ramps["speed_mps"])
                c.fail(ramps["speed_mps"], "ramps.speed_mps",
                       "a speed ramp on a track.layout needs end_time_s");
        }
        auto rate = [&](const char* key) {
            const YAML::Node r = ramps[key];
            c.onlyKeys(r, std::string("ramps.") + key, {"rate"});
            if (!r["rate"]) c.fail(r, std::string("ramps.") + key, "needs 'rate' (per second)");
            return c.number(r["rate"], std::string("ramps.") + key + ".rate");
        };
        if (ramps["speed_mps"]) s.speedRate_mps2 = rate("speed_mps");
        if (ramps["radius_m"]) {
            if (!s.radius_m) {
                c.fail(ramps["radius_m"], "ramps.radius_m",
                       "a radius ramp needs a curve: set track.radius_m");
            }
            s.radiusRate_m_per_s = rate("radius_m");
        }
        if (ramps["superelevation_deg"])
            s.superelevationRate_deg_per_s = rate("superelevation_deg");
        // The ramps must keep speed and radius positive over the run.
        const double vEnd = s.speed_mps + s.speedRate_mps2 * s.endTime_s;
        if (!(vEnd > 0)) {
            c.fail(ramps["speed_mps"] ? ramps["speed_mps"] : ramps, "ramps.speed_mps.rate",
                   "the speed ramp reaches " + std::to_string(vEnd) +
                       " m/s by end_time_s; speed must stay positive");
        }
        if (s.radius_m) {
            const double REnd = *s.radius_m + s.radiusRate_m_per_s * s.endTime_s;
            if (!(REnd >= kMinRadius_m)) {
                c.fail(ramps["radius_m"], "ramps.radius_m.rate",
                       "the radius ramp reaches " + std::to_string(REnd) +
                           " m by end_time_s; it must stay at least 100 m");
            }
        }
        const double pEnd = s.superelevation_deg + s.superelevationRate_deg_per_s * s.endTime_s;
        if (!(std::abs(pEnd) <= kMaxSuperelevation_deg)) {
            c.fail(ramps["superelevation_deg"], "ramps.superelevation_deg.rate",
                   "the superelevation ramp reaches " + std::to_string(pEnd) +
                       " deg by end_time_s; it must stay within +-10 deg");
        }
    }
    if (!s.layout.empty()) {
        // the run ends at end_at_s_m or at the layout's end, at the latest at end_time_s
        const double length = TrackLayout(s.layout).length_m();
        const double sEnd = s.endAt_s_m ? *s.endAt_s_m : length;
        if (!(sEnd > 0))
            throw InputError(s.layoutSource, 0,
                             "track.layout has zero length: give its segments' lengths (m)");
        double tEnd = 0;
        if (s.speedRate_mps2 == 0) {
            tEnd = sEnd / s.speed_mps;
        } else {
            const double a = s.speedRate_mps2, v = s.speed_mps, disc = v * v + 2 * a * sEnd;
            tEnd = disc > 0 ? (-v + std::sqrt(disc)) / a : s.endTime_s;
        }
        if (s.endTime_s == 0 || tEnd < s.endTime_s) s.endTime_s = tEnd;
    }
    if (const YAML::Node track = root["track"]; track && track["irregularities"]) {
        const YAML::Node ir = track["irregularities"];
        c.onlyKeys(ir, "track.irregularities", {"file", "psd", "seed", "wavelengths_m"});
        if (ir["file"]) {
            for (const char* k : {"psd", "seed", "wavelengths_m"})
                if (ir[k])
                    c.fail(ir[k], std::string("track.irregularities.") + k,
                           "give either 'file' or 'psd' (with seed and wavelengths_m)");
            const std::filesystem::path f =
                besideScenario(c.text(ir["file"], "track.irregularities.file"), path);
            s.irregularity =
                std::make_shared<const TrackIrregularity>(TrackIrregularity::readCsv(f.string()));
            s.irregularitySource = "file " + f.string();
        } else if (ir["psd"]) {
            const std::string name = c.text(ir["psd"], "track.irregularities.psd");
            TrackClassSpectrum spectrum;
            try {
                spectrum = trackSpectrum(name);
            } catch (const InputError& e) {
                c.fail(ir["psd"], "track.irregularities.psd", e.what());
            }
            if (!ir["seed"] || !ir["wavelengths_m"])
                c.fail(ir, "track.irregularities",
                       "a synthesized track needs seed (an integer) and wavelengths_m: [min, "
                       "max] (m)");
            const double seed = c.number(ir["seed"], "track.irregularities.seed");
            if (!(seed >= 0 && seed == std::floor(seed) && seed < 9e15))
                c.fail(ir["seed"], "track.irregularities.seed", "must be a whole number >= 0");
            const YAML::Node w = ir["wavelengths_m"];
            if (!w.IsSequence() || w.size() != 2)
                c.fail(w, "track.irregularities.wavelengths_m", "must be [min, max] in m");
            const double lo = c.number(w[0], "track.irregularities.wavelengths_m[0]");
            const double hi = c.number(w[1], "track.irregularities.wavelengths_m[1]");
            if (!(lo >= 0.5 && hi > lo && hi <= 1000))
                c.fail(w, "track.irregularities.wavelengths_m",
                       "needs 0.5 m <= min < max <= 1000 m");
            // over the whole run: the vehicle's reach (+-30 m) around the distance travelled
            const double vMax = std::max(s.speed_mps, s.speed_mps + s.speedRate_mps2 * s.endTime_s);
            const double length = vMax * s.endTime_s + 60;
            s.irregularity = std::make_shared<const TrackIrregularity>(
                TrackIrregularity::synthesize(spectrum, static_cast<unsigned long>(seed), lo, hi,
                                              length, std::min(0.25, lo / 10), 1000));
            s.irregularitySource = name + " seed " + std::to_string(static_cast<long>(seed)) +
                                   " wavelengths " + formatNumber("%g", lo) + "-" +
                                   formatNumber("%g", hi) + " m";
        } else {
            c.fail(ir, "track.irregularities", "needs 'file' or 'psd'");
        }
    }
    auto readSolver = [&](const YAML::Node& solver, const std::string& key, SolverSettings& out) {
        c.onlyKeys(solver, key,
                   {"name", "rtol", "atol", "rate_scale_per_s", "max_step_s", "max_steps",
                    "stability_step_cap"});
        if (solver["name"]) out.name = c.text(solver["name"], key + ".name");
        if (solver["rtol"]) {
            out.rtol = c.number(solver["rtol"], key + ".rtol");
            if (!(out.rtol >= 1e-14 && out.rtol <= 1e-2)) {
                c.fail(solver["rtol"], key + ".rtol",
                       "relative tolerance must lie in [1e-14, 1e-2]");
            }
        }
        if (solver["atol"]) {
            out.atol = c.number(solver["atol"], key + ".atol");
            if (!(out.atol > 0 && out.atol <= 1e-2)) {
                c.fail(solver["atol"], key + ".atol", "absolute tolerance must lie in (0, 1e-2]");
            }
        }
        if (solver["rate_scale_per_s"]) {
            out.rateScale_per_s = c.number(solver["rate_scale_per_s"], key + ".rate_scale_per_s");
            if (!(out.rateScale_per_s >= 1 && out.rateScale_per_s <= 1e4))
                c.fail(solver["rate_scale_per_s"], key + ".rate_scale_per_s",
                       "must lie in [1, 1e4] 1/s (the rates' absolute tolerance is atol times it)");
        }
        if (solver["max_step_s"]) {
            out.maxStep_s = c.number(solver["max_step_s"], key + ".max_step_s");
            if (!(out.maxStep_s > 0))
                c.fail(solver["max_step_s"], key + ".max_step_s", "must be positive (s)");
        }
        if (solver["stability_step_cap"])
            out.stabilityStepCap =
                c.flag(solver["stability_step_cap"], key + ".stability_step_cap");
        if (solver["max_steps"]) {
            const double m = c.number(solver["max_steps"], key + ".max_steps");
            if (!(m >= 1)) c.fail(solver["max_steps"], key + ".max_steps", "must be >= 1");
            out.maxSteps = static_cast<long>(m);
        }
    };
    if (const YAML::Node solver = root["solver"]) readSolver(solver, "solver", s.solver);
    if (const YAML::Node solver = root["simbody_solver"]) {
        s.simbodySolver = defaultSimbodySolver();
        readSolver(solver, "simbody_solver", *s.simbodySolver);
    }
    if (const YAML::Node an = root["analysis"]) {
        c.onlyKeys(an, "analysis",
                   {"speeds_mps", "hunting_band_Hz", "hunting_energy_share", "hunting_coordinate",
                    "start_speed_mps", "settle_s", "threshold_m", "window_s", "min_speed_mps",
                    "steps_mps", "hold_s"});
        AnalysisSettings& a = s.analysis;
        auto positive = [&](const char* key, double& out) {
            if (!an[key]) return;
            out = c.number(an[key], std::string("analysis.") + key);
            if (!(out > 0) || !std::isfinite(out)) {
                c.fail(an[key], std::string("analysis.") + key, "must be positive");
            }
        };
        if (an["speeds_mps"]) {
            a.speeds = c.text(an["speeds_mps"], "analysis.speeds_mps");
            try {
                parseRange(a.speeds, "analysis.speeds_mps");
            } catch (const InputError& e) {
                c.fail(an["speeds_mps"], "analysis.speeds_mps", e.what());
            }
        }
        if (const YAML::Node b = an["hunting_band_Hz"]) {
            if (!b.IsSequence() || b.size() != 2) {
                c.fail(b, "analysis.hunting_band_Hz", "must be [min, max] in Hz");
            }
            a.bandMin_Hz = c.number(b[0], "analysis.hunting_band_Hz[0]");
            a.bandMax_Hz = c.number(b[1], "analysis.hunting_band_Hz[1]");
            if (!(a.bandMin_Hz >= 0 && a.bandMax_Hz > a.bandMin_Hz)) {
                c.fail(b, "analysis.hunting_band_Hz", "needs 0 <= min < max");
            }
        }
        if (const YAML::Node h = an["hunting_coordinate"])
            a.huntingCoordinate = c.text(h, "analysis.hunting_coordinate");
        if (const YAML::Node h = an["hunting_energy_share"]) {
            a.huntingEnergyShare = c.number(h, "analysis.hunting_energy_share");
            if (!(a.huntingEnergyShare >= 0 && a.huntingEnergyShare <= 1))
                c.fail(h, "analysis.hunting_energy_share", "must be a share in [0, 1]");
        }
        if (an["start_speed_mps"]) {
            double v = 0;
            positive("start_speed_mps", v);
            a.startSpeed_mps = v;
        }
        positive("settle_s", a.settle_s);
        positive("threshold_m", a.threshold_m);
        positive("window_s", a.window_s);
        positive("min_speed_mps", a.minSpeed_mps);
        positive("hold_s", a.hold_s);
        if (const YAML::Node st = an["steps_mps"]) {
            if (!st.IsSequence() || st.size() == 0) {
                c.fail(st, "analysis.steps_mps", "must be a list of speeds in m/s");
            }
            for (std::size_t i = 0; i < st.size(); ++i) {
                const double v = c.number(st[i], "analysis.steps_mps");
                if (!(v > 0)) c.fail(st[i], "analysis.steps_mps", "speeds must be positive");
                a.steps_mps.push_back(v);
            }
        }
    }
    return s;
}
}  // namespace

namespace {
std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    return cells;
}

std::string listNames(const std::vector<std::string>& names, const char* what,
                      std::size_t max = 8) {
    std::string s;
    for (std::size_t i = 0; i < names.size() && i < max; ++i) s += (i ? ", " : "") + names[i];
    if (names.size() > max) s += ", ... (" + std::to_string(names.size()) + " " + what + ")";
    return s;
}
}  // namespace

StateVector readStateFile(const std::string& path, const StateLayout& layout, double* t_s) {
    std::ifstream in(path);
    if (!in) {
        throw InputError(path, 0,
                         "cannot open initial-state file; give the final_state.csv (or "
                         "states.csv) of an earlier run");
    }
    std::string line, last;
    int lineNo = 0, lastNo = 0;
    std::string header;
    while (std::getline(in, line)) {
        ++lineNo;
        // A last line without its newline is a row cut by a crash (csv_writer.h): dropped.
        if (in.eof() && !header.empty()) break;
        if (line.empty() || line[0] == '#') continue;
        if (header.empty()) {
            header = line;
            continue;
        }
        last = line;
        lastNo = lineNo;
    }
    const std::vector<std::string> columns = splitCsv(header);
    if (columns.empty() || columns.front() != "t") {
        throw InputError(path, 1,
                         "not a state file: the header must start with column 't' and name the "
                         "model's states (" +
                             listNames(layout.columnNames(), "states") + ")");
    }
    if (last.empty()) throw InputError(path, 0, "state file has a header but no data row");
    std::vector<double> values;
    for (const std::string& cell : splitCsv(last)) {
        char* end = nullptr;
        const double v = std::strtod(cell.c_str(), &end);
        if (end == cell.c_str() || !std::isfinite(v)) {
            throw InputError(path, lastNo, "non-numeric or non-finite value '" + cell + "'");
        }
        values.push_back(v);
    }
    if (values.size() != columns.size()) {
        throw InputError(path, lastNo,
                         "the row has " + std::to_string(values.size()) + " values for the " +
                             std::to_string(columns.size()) + " columns of the header");
    }
    // Every state of the model by name (all of them: a missing one is not taken as zero).
    StateVector y = StateVector::Zero(layout.size());
    for (int i : layout.outputOrder()) {
        const auto it = std::find(columns.begin(), columns.end(), layout.name(i));
        if (it == columns.end()) {
            throw InputError(
                path, 1,
                "no column '" + layout.name(i) + "': the model's state is " +
                    listNames(layout.columnNames(), "states") +
                    "; this file is probably from another model (its columns: " +
                    listNames(std::vector<std::string>(columns.begin() + 1, columns.end()),
                              "columns after t") +
                    ")");
        }
        y[i] = values[static_cast<std::size_t>(it - columns.begin())];
    }
    if (t_s) *t_s = values[0];
    return y;
}

BogieParameters effectiveParameters(const Scenario& s) {
    BogieParameters p = loadParameters(s.parameters);
    std::vector<std::string> keys;
    for (const auto& kv : p.values) keys.push_back(kv.first);
    for (const auto& [key, v] : s.parameterOverrides) {
        if (!p.has(key)) {
            const auto it = s.parameterOverrideLines.find(key);
            const int line = it == s.parameterOverrideLines.end() ? 0 : it->second;
            throw InputError(s.source, line,
                             "parameter_overrides." + key + ": the parameter set '" + p.name +
                                 "' (" + p.source + ") has no key '" + key + "' (" +
                                 didYouMean(key, keys) + ")" +
                                 (line == 0 ? " (from --set parameters." + key + "=...)" : ""));
        }
        p.set(key, v);
        p.lines[key] = 0;
    }
    return p;
}

StateVector initialState(const Scenario& s, const StateLayout& layout) {
    StateVector y = StateVector::Zero(layout.size());
    if (!s.initialFrom.empty()) y = readStateFile(s.initialFrom, layout);
    for (const auto& [name, value] : s.initialOverrides) {
        const int i = layout.find(name);
        if (i < 0) {
            const auto l = s.initialLines.find(name);
            throw InputError(
                s.source, l == s.initialLines.end() ? 0 : l->second,
                "unknown key 'initial." + name + "' (" + didYouMean(name, layout.columnNames()) +
                    "): initial values are the model's states (" +
                    listNames(layout.columnNames(), "states") + "; SI units) or 'from: FILE'");
        }
        y[i] = value;
    }
    return y;
}

}  // namespace bogie
