#include "bogie/profiles/profile_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "bogie/common/errors.h"
#include "bogie/profiles/rail_60e1.h"
#include "bogie/profiles/s1002.h"
#include "bogie/profiles/smoothing_spline.h"

namespace bogie {

namespace {

constexpr std::size_t kMinPoints = 10;

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r\n");
    return s.substr(b, e - b + 1);
}

std::vector<std::string> readAllLines(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, "cannot open the profile file for reading");
    std::vector<std::string> lines;
    std::string l;
    while (std::getline(in, l)) lines.push_back(l);
    if (in.bad()) throw InputError(path, 0, "read error");
    return lines;
}

/// Parses "a b" or "a,b" (more columns allowed if `allowMore`). Returns false if the line does not
/// start with a number; throws for a bad second column or a non-finite value.
bool parsePair(const std::string& raw, const std::string& path, int line, double& a, double& b,
               bool allowMore = true) {
    std::string s = raw;
    std::replace(s.begin(), s.end(), ',', ' ');
    std::replace(s.begin(), s.end(), '\t', ' ');
    std::istringstream is(s);
    std::string ta, tb;
    if (!(is >> ta)) return false;
    char* end = nullptr;
    a = std::strtod(ta.c_str(), &end);
    if (end == ta.c_str()) return false;
    if (*end != '\0') throw InputError(path, line, "not a number: '" + ta + "'");
    if (!(is >> tb)) throw InputError(path, line, "expected two columns (y, z), found one");
    b = std::strtod(tb.c_str(), &end);
    if (end == tb.c_str() || *end != '\0')
        throw InputError(path, line, "not a number: '" + tb + "'");
    std::string extra;
    if (!allowMore && (is >> extra))
        throw InputError(path, line, "expected two columns (y, z), found more");
    if (!std::isfinite(a) || !std::isfinite(b))
        throw InputError(path, line, "non-finite coordinate (NaN or inf)");
    return true;
}

void addPoint(RawProfile& r, double y_m, double z_m, int line) {
    r.points.y_m.push_back(y_m);
    r.points.z_m.push_back(z_m);
    r.points.lines.push_back(line);
}

RawProfile readPlain(const std::string& path) {
    const auto lines = readAllLines(path);
    RawProfile r;
    r.source = path;
    int kind = -1, lateral = 0, vertical = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string t = trim(lines[i]);
        const int ln = static_cast<int>(i + 1);
        if (t.empty()) continue;
        if (t[0] == '#') {
            const std::string l = lower(t);
            if (l.find("profile:") != std::string::npos) {
                if (l.find("wheel") != std::string::npos)
                    kind = 0;
                else if (l.find("rail") != std::string::npos)
                    kind = 1;
                else
                    throw InputError(path, ln, "'# profile:' must say wheel or rail");
            } else if (l.find("lateral:") != std::string::npos) {
                if (l.find("field") != std::string::npos)
                    lateral = 1;
                else if (l.find("flange") != std::string::npos ||
                         l.find("gauge") != std::string::npos)
                    lateral = -1;
                else
                    throw InputError(
                        path, ln,
                        "'# lateral:' must say 'positive towards field' or 'towards flange/gauge'");
            } else if (l.find("vertical:") != std::string::npos) {
                if (l.find("up") != std::string::npos)
                    vertical = 1;
                else if (l.find("down") != std::string::npos)
                    vertical = -1;
                else
                    throw InputError(path, ln,
                                     "'# vertical:' must say 'positive up' or 'positive down'");
            } else if (l.find("inclined:") != std::string::npos) {
                r.inclined = l.find("no") == std::string::npos;
            }
            continue;
        }
        if (kind < 0 || lateral == 0 || vertical == 0)
            throw InputError(
                path, ln,
                "plain profile without its convention header: before the points give "
                "'# profile: wheel|rail', '# lateral: mm, positive towards field|flange' "
                "and '# vertical: mm, positive up|down'");
        double a, b;
        if (!parsePair(t, path, ln, a, b, false))
            throw InputError(path, ln, "not a number: '" + t + "'");
        addPoint(r, lateral * a * 1e-3, vertical * b * 1e-3, ln);
    }
    r.kind = kind == 1 ? ProfileKind::Rail : ProfileKind::Wheel;
    if (kind < 0) throw InputError(path, 0, "no profile points and no convention header");
    return r;
}

RawProfile readSimpack(const std::string& path) {
    const auto lines = readAllLines(path);
    RawProfile r;
    r.source = path;
    std::map<std::string, double> keys;
    bool inPoints = false, sawBegin = false, inHeader = false;
    int type = -1;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const int ln = static_cast<int>(i + 1);
        std::string t = lines[i];
        const auto bang = t.find('!');
        if (bang != std::string::npos) t = t.substr(0, bang);
        t = trim(t);
        if (t.empty()) continue;
        if (t == "header.begin" || t == "header.end") {
            inHeader = t == "header.begin";
            continue;
        }
        if (t == "point.begin") {
            inPoints = sawBegin = true;
            continue;
        }
        if (t == "point.end") {
            inPoints = false;
            continue;
        }
        if (inPoints) {
            double a, b;
            if (!parsePair(t, path, ln, a, b))
                throw InputError(path, ln, "not a number: '" + t + "'");
            addPoint(r, a, b, ln);  // converted below
            continue;
        }
        const auto eq = t.find('=');
        if (eq != std::string::npos) {
            const std::string k = trim(t.substr(0, eq));
            const std::string v = trim(t.substr(eq + 1));
            char* end = nullptr;
            const double d = std::strtod(v.c_str(), &end);
            if (end != v.c_str()) keys[k] = d;
            if (inHeader && k == "type" && end != v.c_str()) type = static_cast<int>(d);
        }
    }
    if (!sawBegin) throw InputError(path, 0, "SIMPACK profile without a 'point.begin' block");
    const std::string ext = lower(std::filesystem::path(path).extension().string());
    if (type == 0 || (type < 0 && ext == ".prr"))
        r.kind = ProfileKind::Rail;
    else
        r.kind = ProfileKind::Wheel;
    auto key = [&](const char* k, double def) {
        const auto it = keys.find(k);
        return it == keys.end() ? def : it->second;
    };
    const double f = key("units.len.f", 1000.0);
    const double my = key("mirror.y", 0) != 0 ? -1.0 : 1.0,
                 mz = key("mirror.z", 0) != 0 ? -1.0 : 1.0;
    const double sy = key("shift.y", 0), sz = key("shift.z", 0);
    if (!(f > 0)) throw InputError(path, 0, "units.len.f must be positive");
    if (key("rotate", 0) != 0)
        throw InputError(path, 0,
                         "SIMPACK 'rotate' processing is not supported; give the points unrotated");
    // SIMPACK's processing order: 2 shift, 3 rotate, 5 mirror (6 inversion only reorders)
    for (std::size_t i = 0; i < r.points.y_m.size(); ++i) {
        const double y = my * (r.points.y_m[i] + sy),
                     z = mz * (r.points.z_m[i] + sz);  // SIMPACK frame
        r.points.y_m[i] = y / f;
        r.points.z_m[i] = -z / f;  // z down -> up
    }
    return r;
}

RawProfile readMiniProf(const std::string& path) {
    const auto lines = readAllLines(path);
    RawProfile r;
    r.source = path;
    r.kind = ProfileKind::Rail;
    bool data = false;
    long declared = -1;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const int ln = static_cast<int>(i + 1);
        std::string t = trim(lines[i]);
        if (!data) {
            const auto eq = t.find('=');
            if (eq != std::string::npos) {
                const std::string k = lower(trim(t.substr(0, eq)));
                if (k == "xypoints") declared = std::strtol(t.substr(eq + 1).c_str(), nullptr, 10);
                if (k == "columndef") data = true;
            }
            continue;
        }
        while (!t.empty() && t[0] == '"') t = trim(t.substr(1));
        if (t.empty()) continue;
        double x, yv;
        if (!parsePair(t, path, ln, x, yv)) throw InputError(path, ln, "not a number: '" + t + "'");
        addPoint(r, -x * 1e-3, -yv * 1e-3, ln);  // X towards gauge, Y down
    }
    if (!data) throw InputError(path, 0, "MiniProf file without a 'ColumnDef=' line");
    if (declared >= 0 && static_cast<std::size_t>(declared) != r.points.y_m.size())
        throw InputError(path, 0,
                         "XYPoints=" + std::to_string(declared) + " but " +
                             std::to_string(r.points.y_m.size()) + " points follow");
    return r;
}

RawProfile readEn15302(const std::string& path) {
    const auto lines = readAllLines(path);
    RawProfile r;
    r.source = path;
    const std::string base = lower(std::filesystem::path(path).filename().string());
    r.kind = base.rfind("suic", 0) == 0 ? ProfileKind::Rail : ProfileKind::Wheel;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const int ln = static_cast<int>(i + 1);
        const std::string t = trim(lines[i]);
        if (t.empty() || t[0] == '#') continue;
        double a, b;
        if (!parsePair(t, path, ln, a, b, false))
            throw InputError(path, ln, "not a number: '" + t + "'");
        addPoint(r, a * 1e-3, b * 1e-3, ln);  // wheels: (s, -F); rails: (y, z up)
    }
    return r;
}

/// Checks count and monotonicity; reverses decreasing data.
void validate(RawProfile& r) {
    auto& p = r.points;
    if (p.y_m.size() < kMinPoints)
        throw InputError(
            r.source, 0,
            "only " + std::to_string(p.y_m.size()) + " profile points; at least 10 are needed");
    const bool decreasing = p.y_m.back() < p.y_m.front();
    if (decreasing) {
        std::reverse(p.y_m.begin(), p.y_m.end());
        std::reverse(p.z_m.begin(), p.z_m.end());
        std::reverse(p.lines.begin(), p.lines.end());
    }
    for (std::size_t i = 1; i < p.y_m.size(); ++i)
        if (!(p.y_m[i] > p.y_m[i - 1]))
            throw InputError(r.source, p.lines[i],
                             "lateral coordinate is not strictly monotone here (" +
                                 std::to_string(p.y_m[i - 1] * 1e3) + " mm, then " +
                                 std::to_string(p.y_m[i] * 1e3) +
                                 " mm); a profile must be a function of the lateral coordinate");
}

}  // namespace

ProfileFormat profileFormatFromName(const std::string& path) {
    const std::filesystem::path p(path);
    const std::string ext = lower(p.extension().string());
    const std::string base = lower(p.filename().string());
    if (ext == ".prw" || ext == ".prr") return ProfileFormat::Simpack;
    if (ext == ".ban") return ProfileFormat::MiniProf;
    if (base.rfind("ruic519", 0) == 0 || base.rfind("suic519", 0) == 0)
        return ProfileFormat::En15302;
    if (ext == ".txt" || ext == ".csv" || ext == ".dat" || ext == ".prof")
        return ProfileFormat::Plain;
    throw InputError(
        path, 0,
        "unknown profile format '" + ext +
            "': expected .prw/.prr (SIMPACK), .ban (MiniProf), RUIC519*/SUIC519* "
            "(EN 15302) or a plain .txt/.csv/.dat/.prof file with a convention header");
}

RawProfile readProfilePoints(const std::string& path, ProfileFormat format) {
    if (format == ProfileFormat::Auto) format = profileFormatFromName(path);
    if (!std::filesystem::is_regular_file(path))
        throw InputError(path, 0, "cannot open the profile file for reading (no such file)");
    RawProfile r;
    switch (format) {
        case ProfileFormat::Simpack:
            r = readSimpack(path);
            break;
        case ProfileFormat::MiniProf:
            r = readMiniProf(path);
            break;
        case ProfileFormat::En15302:
            r = readEn15302(path);
            break;
        default:
            r = readPlain(path);
            break;
    }
    validate(r);
    return r;
}

Profile profileFromPoints(const RawProfile& raw, const ProfileOptions& o) {
    std::vector<double> y = raw.points.y_m, z = raw.points.z_m;
    if (raw.kind == ProfileKind::Rail && !raw.inclined) {
        const double a = std::atan(o.railInclination), c = std::cos(a), s = std::sin(a);
        for (std::size_t i = 0; i < y.size(); ++i) {
            const double u = y[i], v = z[i];
            y[i] = u * c - v * s;
            z[i] = u * s + v * c;
        }
        for (std::size_t i = 1; i < y.size(); ++i)
            if (!(y[i] > y[i - 1]))
                throw InputError(raw.source, raw.points.lines[i],
                                 "after canting the rail, the lateral coordinate is not monotone");
    }
    std::optional<double> gauge;
    if (raw.kind == ProfileKind::Rail)
        gauge = gaugePointFromOutline(y, z, o.gaugeDepth_m, raw.source);
    // cut the near-vertical ends
    const double maxSlope = std::tan(o.maxSlope_deg * M_PI / 180.0);
    std::size_t first = 0, last = y.size() - 1;
    auto steep = [&](std::size_t i) {
        return std::fabs((z[i + 1] - z[i]) / (y[i + 1] - y[i])) > maxSlope;
    };
    while (first + 1 < last && steep(first)) ++first;
    while (last > first + 1 && steep(last - 1)) --last;
    if (last - first + 1 < kMinPoints)
        throw InputError(raw.source, 0,
                         "fewer than 10 points left after cutting the near-vertical ends");
    std::vector<double> ys(y.begin() + static_cast<long>(first),
                           y.begin() + static_cast<long>(last) + 1);
    std::vector<double> zs(z.begin() + static_cast<long>(first),
                           z.begin() + static_cast<long>(last) + 1);
    // A wheel or rail cross-section is about 150 mm wide; anything beyond half a metre is a unit
    // mistake (and would be sampled on ~1e5 nodes per metre).
    constexpr double kMaxWidth_m = 0.5;
    if (!(ys.back() - ys.front() <= kMaxWidth_m)) {
        throw InputError(raw.source, 0,
                         "the profile spans " + std::to_string((ys.back() - ys.front()) * 1e3) +
                             " mm laterally, more than the 500 mm any wheel or rail profile has: "
                             "check the length unit (or unit factor) of the file");
    }
    const SmoothingSpline spline(ys, zs, o.smoothing_m);
    auto eval = [&spline](double yy) {
        ProfileSample s;
        spline.evaluate(yy, s.z_m, s.dz, s.d2z_1pm);
        return s;
    };
    const std::string name = std::filesystem::path(raw.source).filename().string();
    Profile p = Profile::fromEvaluator(raw.kind, name, ys.front(), ys.back(), eval);
    if (gauge) p.setGaugePointY_m(*gauge);
    return p;
}

Profile loadProfile(const std::string& spec, ProfileKind expected, const ProfileOptions& o) {
    const std::string l = lower(spec);
    if (l == "s1002") {
        if (expected != ProfileKind::Wheel)
            throw InputError("'S1002' is a wheel profile, not a rail");
        return makeS1002Profile();
    }
    if (l == "60e1" || l == "uic60") {
        if (expected != ProfileKind::Rail)
            throw InputError("'60E1' is a rail profile, not a wheel");
        return make60E1Profile(o.railInclination, o.gaugeDepth_m);
    }
    const RawProfile raw = readProfilePoints(spec);
    if (raw.kind != expected)
        throw InputError(
            spec, 0,
            std::string("this file holds a ") +
                (raw.kind == ProfileKind::Wheel ? "wheel" : "rail") + " profile, but a " +
                (expected == ProfileKind::Wheel ? "wheel" : "rail") + " was asked for");
    return profileFromPoints(raw, o);
}

}  // namespace bogie
