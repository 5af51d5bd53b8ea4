#include "bogie/parameters/bogie_parameters.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "bogie/common/errors.h"
#include "bogie/common/format.h"
#include "bogie/common/names.h"
#include "bogie/common/paths.h"

namespace bogie {

namespace {
const ParameterKey kKeys[] = {
    {"k1_N_per_m", &BogieParameters::k1_N_per_m, "primary lateral stiffness per axle box"},
    {"k2_N_per_m", &BogieParameters::k2_N_per_m, "primary longitudinal stiffness per axle box"},
    {"k3_N_per_m", &BogieParameters::k3_N_per_m, "primary vertical stiffness per axle box"},
    {"k4_N_per_m", &BogieParameters::k4_N_per_m, "secondary lateral stiffness per side"},
    {"k5_N_per_m", &BogieParameters::k5_N_per_m, "secondary vertical stiffness per side"},
    {"k6_N_m_per_rad", &BogieParameters::k6_N_m_per_rad, "secondary yaw stiffness"},
    {"D1_N_s_per_m", &BogieParameters::D1_N_s_per_m, "secondary vertical damping per side"},
    {"D2_N_s_per_m", &BogieParameters::D2_N_s_per_m, "secondary lateral damping per side"},
    {"D6_N_m_s_per_rad", &BogieParameters::D6_N_m_s_per_rad, "secondary yaw damping"},
    {"a_m", &BogieParameters::a_m, "half distance of the nominal contact points"},
    {"b_m", &BogieParameters::b_m, "half wheelbase"},
    {"d1_m", &BogieParameters::d1_m, "half spacing of the primary springs"},
    {"d2_m", &BogieParameters::d2_m, "half spacing of the secondary springs"},
    {"h1_m", &BogieParameters::h1_m, "frame centre of mass above the primary suspension"},
    {"h2_m", &BogieParameters::h2_m, "secondary suspension above the frame centre of mass"},
    {"h3_m", &BogieParameters::h3_m, "car body roll centre above the secondary suspension"},
    {"h4_m", &BogieParameters::h4_m, "car body centre of mass above its roll centre"},
    {"m_w_kg", &BogieParameters::m_w_kg, "wheelset mass"},
    {"m_f_kg", &BogieParameters::m_f_kg, "bogie frame mass"},
    {"m_c_kg", &BogieParameters::m_c_kg, "car body mass"},
    {"I_wx_kg_m2", &BogieParameters::I_wx_kg_m2, "wheelset roll inertia"},
    {"I_wy_kg_m2", &BogieParameters::I_wy_kg_m2, "wheelset spin inertia"},
    {"I_wz_kg_m2", &BogieParameters::I_wz_kg_m2, "wheelset yaw inertia"},
    {"I_fx_kg_m2", &BogieParameters::I_fx_kg_m2, "frame roll inertia"},
    {"I_fy_kg_m2", &BogieParameters::I_fy_kg_m2, "frame pitch inertia"},
    {"I_fz_kg_m2", &BogieParameters::I_fz_kg_m2, "frame yaw inertia"},
    {"I_cx_kg_m2", &BogieParameters::I_cx_kg_m2, "car body roll inertia"},
    {"r0_m", &BogieParameters::r0_m, "nominal rolling radius"},
    {"g_m_per_s2", &BogieParameters::g_m_per_s2, "gravity"},
    {"mu", &BogieParameters::mu, "wheel/rail friction coefficient"},
    {"G_Pa", &BogieParameters::G_Pa, "shear modulus"},
    {"E_Pa", &BogieParameters::E_Pa, "Young's modulus of wheel and rail (contact tables)"},
    {"nu", &BogieParameters::nu, "Poisson's ratio of wheel and rail (contact tables)"},
    {"c_contact_N_s_per_m", &BogieParameters::c_contact_N_s_per_m,
     "viscous vertical damping of each wheel's contact, N s/m; optional, 0 (none) as in the "
     "report"},
};
}  // namespace

const ParameterKey* reportParameterKeys(int& count) {
    count = static_cast<int>(sizeof kKeys / sizeof kKeys[0]);
    return kKeys;
}

namespace {
std::vector<std::string> keysOf(const BogieParameters& p) {
    std::vector<std::string> k;
    for (const auto& kv : p.values) k.push_back(kv.first);
    return k;
}
bool isIdentifier(const std::string& k) {
    if (k.empty() || !(std::isalpha(static_cast<unsigned char>(k[0])) || k[0] == '_')) return false;
    for (char c : k)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    return true;
}
}  // namespace

double BogieParameters::value(const std::string& key) const {
    const auto it = values.find(key);
    if (it != values.end()) return it->second;
    throw InputError(source, 0,
                     "parameter set '" + name + "' has no key '" + key + "' (" +
                         didYouMean(key, keysOf(*this)) + ")");
}

void BogieParameters::set(const std::string& key, double v) {
    values[key] = v;
    for (const auto& k : kKeys)
        if (key == k.key) this->*(k.member) = v;
}

void BogieParameters::requireReportKeys(const std::string& who) const {
    for (const auto& k : kKeys) {
        if (std::string(k.key) == "E_Pa" || std::string(k.key) == "nu") continue;
        if (std::string(k.key) == "c_contact_N_s_per_m") {  // optional, zero allowed
            if (has(k.key) && !(values.at(k.key) >= 0 && std::isfinite(values.at(k.key))))
                throw InputError(source, lines.count(k.key) ? lines.at(k.key) : 0,
                                 "parameter 'c_contact_N_s_per_m' must be zero or positive and "
                                 "finite for " +
                                     who + ", got " + formatNumber("%g", values.at(k.key)) + " (" +
                                     k.description + ")");
            continue;
        }
        if (!has(k.key)) {
            throw InputError(source, 0,
                             "missing parameter '" + std::string(k.key) + "' (" + k.description +
                                 ") that " + who + " needs (" + didYouMean(k.key, keysOf(*this)) +
                                 ")");
        }
        const double v = values.at(k.key);
        if (!(v > 0) || !std::isfinite(v)) {
            throw InputError(source, lines.count(k.key) ? lines.at(k.key) : 0,
                             "parameter '" + std::string(k.key) +
                                 "' must be positive and finite "
                                 "for " +
                                 who + ", got " + std::to_string(v));
        }
    }
    for (const auto& [key, v] : values) {
        bool known = false;
        for (const auto& k : kKeys) known = known || key == k.key;
        if (!known) {
            std::vector<std::string> names;
            for (const auto& k : kKeys) names.push_back(k.key);
            throw InputError(
                source, lines.count(key) ? lines.at(key) : 0,
                "unknown parameter key '" + key + "' for " + who + " (" + didYouMean(key, names) +
                    " It reads the report's keys only, see data/parameters/report.yaml)");
        }
    }
}

namespace {
BogieParameters loadParametersUnchecked(const std::string& path);
}

BogieParameters loadParameters(const std::string& nameOrPath) {
    const std::string path = resolveParameterPath(nameOrPath);
    try {
        return loadParametersUnchecked(path);
    } catch (const YAML::Exception& e) {
        throw InputError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                         "malformed value: " + e.msg +
                             " (a parameter set is a mapping of plain keys to numbers)");
    }
}

namespace {
BogieParameters loadParametersUnchecked(const std::string& path) {
    YAML::Node root;
    try {
        root = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
        throw InputError(path, e.mark.line + 1, std::string("malformed YAML: ") + e.msg);
    }
    if (!root.IsMap()) throw InputError(path, 1, "a parameter set must be a YAML mapping of keys");
    BogieParameters p;
    p.source = path;
    p.name = std::filesystem::path(path).stem().string();
    for (const auto& kv : root) {
        const std::string key = kv.first.as<std::string>();
        const int line = kv.first.Mark().line + 1;
        if (key == "name") {
            p.name = kv.second.as<std::string>();
            continue;
        }
        if (key == "description") {
            p.description = kv.second.as<std::string>();
            continue;
        }
        if (!isIdentifier(key)) {
            throw InputError(path, line,
                             "parameter key '" + key +
                                 "' is not a name (letters, digits and _, not starting with a "
                                 "digit; the unit goes into the name: k1_N_per_m)");
        }
        double v = 0;
        try {
            v = kv.second.as<double>();
        } catch (const YAML::Exception&) {
            throw InputError(path, line,
                             "parameter '" + key + "' must be a number, got '" +
                                 (kv.second.IsScalar() ? kv.second.as<std::string>()
                                                       : std::string("a non-scalar")) +
                                 "'");
        }
        if (!std::isfinite(v)) {
            throw InputError(
                path, line,
                "parameter '" + key + "' must be finite, got " + kv.second.as<std::string>());
        }
        // The report's keys are physical magnitudes (stiffness, mass, length): positive; the
        // contact damping (not the report's) may be zero.
        for (const auto& k : kKeys) {
            const bool zeroAllowed = key == "c_contact_N_s_per_m";
            if (key == k.key && !(v > 0) && !(zeroAllowed && v == 0)) {
                throw InputError(path, line,
                                 "parameter '" + key + "' must be positive and finite, got " +
                                     kv.second.as<std::string>());
            }
        }
        p.set(key, v);
        p.lines[key] = line;
    }
    return p;
}

}  // namespace

}  // namespace bogie
