#include "bogie/rsgeo/rsgeo_table.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string_view>

#include "bogie/common/atomic_file.h"
#include "bogie/common/errors.h"
#include "bogie/common/paths.h"

namespace bogie {

namespace {

// Member pointers in file-column order, so that the 13 columns can be looped over.
constexpr std::array<double RsgeoRow::*, kRsgeoColumns> kMembers = {
    &RsgeoRow::y_m,  &RsgeoRow::N_N,  &RsgeoRow::delta_rad, &RsgeoRow::a_m, &RsgeoRow::b_m,
    &RsgeoRow::aw_m, &RsgeoRow::r_m,  &RsgeoRow::C11,       &RsgeoRow::C22, &RsgeoRow::C23,
    &RsgeoRow::zR_m, &RsgeoRow::q0_m, &RsgeoRow::aR_m};

// The whitespace-separated tokens of [begin, end), as views into the line.
void splitWhitespace(const char* begin, const char* end, std::vector<std::string_view>& tokens) {
    tokens.clear();
    const char* p = begin;
    while (p < end) {
        while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
        const char* start = p;
        while (p < end && !std::isspace(static_cast<unsigned char>(*p))) ++p;
        if (p > start) tokens.emplace_back(start, static_cast<std::size_t>(p - start));
    }
}

// Parses a whole token as a double (strtod must consume every character). The token is copied
// into a NUL-terminated buffer first: strtod reads until a character that is not part of a number.
bool parseNumber(std::string_view tok, double& value) {
    if (tok.empty()) return false;
    char buffer[64];
    std::string longToken;
    const char* begin = buffer;
    if (tok.size() < sizeof buffer) {
        std::memcpy(buffer, tok.data(), tok.size());
        buffer[tok.size()] = '\0';
    } else {
        longToken.assign(tok);
        begin = longToken.c_str();
    }
    char* end = nullptr;
    errno = 0;
    value = std::strtod(begin, &end);
    return end == begin + tok.size();
}

std::string fmt(double v) {
    std::ostringstream s;
    s << std::setprecision(10) << v;
    return s.str();
}

}  // namespace

const std::array<const char*, kRsgeoColumns>& rsgeoColumnNames() {
    static const std::array<const char*, kRsgeoColumns> names = {
        "y_m", "N_N", "delta_rad", "a_m",  "b_m",  "aw_m", "r_m",
        "C11", "C22", "C23",       "zR_m", "q0_m", "aR_m"};
    return names;
}

const std::array<const char*, kRsgeoColumns>& rsgeoColumnUnits() {
    static const std::array<const char*, kRsgeoColumns> units = {
        "m", "N", "rad", "m", "m", "m", "m", "-", "-", "-", "m", "m", "m"};
    return units;
}

const std::array<const char*, kRsgeoColumns>& rsgeoColumnDescriptions() {
    static const std::array<const char*, kRsgeoColumns> d = {
        "lateral displacement of the wheelset",
        "static normal force in the contact",
        "contact angle between wheel axle and contact plane",
        "contact ellipse semi-axis, longitudinal",
        "contact ellipse semi-axis, lateral",
        "lateral distance wheelset centre to contact point (positive)",
        "rolling radius at the contact point (positive)",
        "Kalker coefficient C11 (longitudinal)",
        "Kalker coefficient C22 (lateral)",
        "Kalker coefficient C23 (lateral/spin)",
        "vertical position of the rail contact point from top of rail",
        "static penetration",
        "lateral position of the rail contact point from the track centre line"};
    return d;
}

RsgeoTable RsgeoTable::read(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw InputError(path, 0,
                         std::string("cannot open contact table (") + std::strerror(errno) +
                             "); give an existing RSGEO file or a table name such as "
                             "'report-equivalent'");
    }
    RsgeoTable table;
    table.m_source = path;
    std::vector<int> lineNumbers;
    std::string line;
    int lineNo = 0;
    bool dataStarted = false;
    std::vector<std::string_view> tokens;
    double values[kRsgeoColumns];
    bool parsed[kRsgeoColumns];
    while (std::getline(in, line)) {
        ++lineNo;
        const auto hash = line.find('#');
        const std::size_t length = hash == std::string::npos ? line.size() : hash;
        splitWhitespace(line.data(), line.data() + length, tokens);
        if (tokens.empty()) continue;
        // each token parsed once: the row's values, and whether the line is numeric at all
        int numeric = 0;
        for (std::size_t c = 0; c < tokens.size(); ++c) {
            double v = 0;
            const bool ok = parseNumber(tokens[c], v);
            numeric += ok ? 1 : 0;
            if (c < static_cast<std::size_t>(kRsgeoColumns)) {
                values[c] = v;
                parsed[c] = ok;
            }
        }
        if (numeric == 0 && !dataStarted) continue;  // header line (e.g. quoted Fortran names)
        if (numeric == 0) {
            throw InputError(path, lineNo,
                             "text line after the numeric data started ('" +
                                 std::string(tokens.front()) +
                                 "'); header lines must come before the first row, or start "
                                 "with '#'");
        }
        dataStarted = true;
        if (tokens.size() != kRsgeoColumns) {
            throw InputError(path, lineNo,
                             "expected " + std::to_string(kRsgeoColumns) + " columns, found " +
                                 std::to_string(tokens.size()) +
                                 " (RSGEO layout of report Table 3.1: y, N, delta, a, b, aw, r, "
                                 "C11, C22, C23, zR, q0, aR)");
        }
        RsgeoRow row;
        for (int c = 0; c < kRsgeoColumns; ++c) {
            if (!parsed[c]) {
                throw InputError(path, lineNo,
                                 "non-numeric token '" + std::string(tokens[c]) + "' in column " +
                                     std::to_string(c + 1) + " (" + rsgeoColumnNames()[c] +
                                     "); every cell of a data row must be a number");
            }
            const double v = values[c];
            if (!std::isfinite(v)) {
                throw InputError(path, lineNo,
                                 std::string("column ") + std::to_string(c + 1) + " (" +
                                     rsgeoColumnNames()[c] + ") is " + std::string(tokens[c]) +
                                     "; every value must be finite");
            }
            row.*kMembers[c] = v;
        }
        table.m_rows.push_back(row);
        lineNumbers.push_back(lineNo);
    }
    table.validateAndPrepare(lineNumbers);
    return table;
}

RsgeoTable RsgeoTable::fromRows(std::vector<RsgeoRow> rows, const std::string& source) {
    RsgeoTable table;
    table.m_source = source;
    table.m_rows = std::move(rows);
    std::vector<int> lineNumbers;  // row index + 1 stands in for a line number
    for (std::size_t i = 0; i < table.m_rows.size(); ++i) {
        const RsgeoRow& r = table.m_rows[i];
        for (int c = 0; c < kRsgeoColumns; ++c) {
            if (!std::isfinite(r.*kMembers[c])) {
                throw InputError(source, static_cast<int>(i + 1),
                                 std::string("column ") + rsgeoColumnNames()[c] + " is not finite");
            }
        }
        lineNumbers.push_back(static_cast<int>(i + 1));
    }
    table.validateAndPrepare(lineNumbers);
    return table;
}

void RsgeoTable::validateAndPrepare(const std::vector<int>& lineNumbers) {
    const std::string& path = m_source;
    const std::size_t n = m_rows.size();
    if (n < 3) {
        throw InputError(path, 0,
                         "contact table has " + std::to_string(n) +
                             " data rows; at least 3 are needed to interpolate");
    }
    for (std::size_t i = 0; i < n; ++i) {
        const RsgeoRow& r = m_rows[i];
        const int line = lineNumbers[i];
        const struct {
            double value;
            const char* name;
        } positives[] = {{r.N_N, "normal force N (column 2)"},
                         {r.a_m, "semi-axis a (column 4)"},
                         {r.b_m, "semi-axis b (column 5)"},
                         {r.r_m, "rolling radius (column 7)"},
                         {r.q0_m, "static penetration (column 12)"}};
        for (const auto& p : positives) {
            if (!(p.value > 0)) {
                throw InputError(
                    path, line,
                    std::string(p.name) + " is " + fmt(p.value) + "; it must be positive");
            }
        }
    }
    for (std::size_t i = 1; i < n; ++i) {
        if (!(m_rows[i].y_m > m_rows[i - 1].y_m)) {
            throw InputError(path, lineNumbers[i],
                             "lateral displacement y = " + fmt(m_rows[i].y_m) +
                                 " m is not greater than on the previous row (" +
                                 fmt(m_rows[i - 1].y_m) + " m, line " +
                                 std::to_string(lineNumbers[i - 1]) +
                                 "); rows must be sorted by increasing y");
        }
    }
    // The median step is the reference, so that a single missing or doubled row is named by its
    // own line (a mean step would be pulled away by it).
    std::vector<double> steps;
    for (std::size_t i = 1; i < n; ++i) steps.push_back(m_rows[i].y_m - m_rows[i - 1].y_m);
    std::vector<double> sorted = steps;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted[sorted.size() / 2];
    for (std::size_t i = 1; i < n; ++i) {
        const double dy = steps[i - 1];
        if (std::abs(dy - median) > kGridRelTolerance * median) {
            throw InputError(path, lineNumbers[i],
                             "grid step " + fmt(dy) + " m differs from the table's step " +
                                 fmt(median) + " m by more than " + fmt(kGridRelTolerance * 100) +
                                 " %; the table must be on a uniform grid of y (a row missing "
                                 "or doubled?)");
        }
    }
    m_step = (m_rows.back().y_m - m_rows.front().y_m) / static_cast<double>(n - 1);
    m_invStep = 1.0 / m_step;
    const bool col13Zero =
        std::all_of(m_rows.begin(), m_rows.end(), [](const RsgeoRow& r) { return r.aR_m == 0.0; });
    if (col13Zero) {
        for (RsgeoRow& r : m_rows) r.aR_m = r.y_m + r.aw_m;
        m_railLateralDerived = true;
        const std::string text =
            path +
            ": column 13 (lateral position of the rail contact point) is zero throughout; derived "
            "it as column 1 + column 6 (y + aw), the value that makes the report's additional "
            "penetration zero at the tabled static position";
        // A shipped table's derivation is documented (data/tables/README.md): a note, not a
        // warning; any other table warns.
        (isShippedTable(path) ? m_notes : m_warnings).push_back(text);
    }
    // Natural cubic spline moments for each column on the uniform grid (Thomas algorithm).
    m_secondDerivatives.assign(n, RsgeoRow{});
    for (int c = 0; c < kRsgeoColumns; ++c) {
        std::vector<double> cp(n, 0.0), d(n, 0.0);
        const double h = m_step;
        // Interior equations: M[i-1] + 4 M[i] + M[i+1] = 6 (f[i+1] - 2 f[i] + f[i-1]) / h^2.
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const double rhs = 6.0 *
                               (m_rows[i + 1].*kMembers[c] - 2.0 * (m_rows[i].*kMembers[c]) +
                                m_rows[i - 1].*kMembers[c]) /
                               (h * h);
            const double denom = 4.0 - cp[i - 1];
            cp[i] = 1.0 / denom;
            d[i] = (rhs - d[i - 1]) / denom;
        }
        std::vector<double> M(n, 0.0);
        for (std::size_t i = n - 2; i >= 1; --i) {
            M[i] = d[i] - cp[i] * M[i + 1];
            if (i == 1) break;
        }
        for (std::size_t i = 0; i < n; ++i) m_secondDerivatives[i].*kMembers[c] = M[i];
    }
}

RsgeoRow RsgeoTable::interpolate(double y_m, Interpolation method) const {
    const double y0 = yMin_m();
    const double y1 = yMax_m();
    if (!(y_m > y0 && y_m < y1)) {
        const double limit = y_m <= y0 ? y0 : y1;
        throw DerailmentError(y_m, limit,
                              "derailment: lateral displacement " + fmt(y_m * 1e3) +
                                  " mm reached the contact table limit " + fmt(limit * 1e3) +
                                  " mm (" + m_source + ")");
    }
    const std::size_t n = m_rows.size();
    // the cell from the grid step (its reciprocal: no division; the guards below make the index
    // exact whatever the rounding); y_m > y0, so the conversion's truncation is the floor (no
    // library call)
    std::size_t i = static_cast<std::size_t>((y_m - y0) * m_invStep);
    if (i > n - 2) i = n - 2;
    // Guard against rounding at a node: keep y within [y_i, y_i+1].
    while (i > 0 && y_m < m_rows[i].y_m) --i;
    while (i + 2 < n && y_m > m_rows[i + 1].y_m) ++i;
    const RsgeoRow& lo = m_rows[i];
    const RsgeoRow& hi = m_rows[i + 1];
    const double h = hi.y_m - lo.y_m;
    const double t = (y_m - lo.y_m) / h;
    RsgeoRow out;
    if (method == Interpolation::Linear) {
        for (auto m : kMembers) out.*m = lo.*m * (1.0 - t) + hi.*m * t;
    } else {
        const RsgeoRow& Mlo = m_secondDerivatives[i];
        const RsgeoRow& Mhi = m_secondDerivatives[i + 1];
        const double A = 1.0 - t;
        const double B = t;
        const double h2 = h * h / 6.0;
        for (auto m : kMembers) {
            out.*m = A * (lo.*m) + B * (hi.*m) +
                     ((A * A * A - A) * (Mlo.*m) + (B * B * B - B) * (Mhi.*m)) * h2;
        }
    }
    out.y_m = y_m;
    return out;
}

RsgeoRow RsgeoTable::lookup(WheelSide side, double wheelsetY_m, Interpolation method) const {
    return interpolate(side == WheelSide::Left ? wheelsetY_m : -wheelsetY_m, method);
}

double RsgeoTable::wheelsetLimit_m() const { return std::min(yMax_m(), -yMin_m()); }

void RsgeoTable::write(const std::string& path, const std::string& comment) const {
    AtomicFile file(path);
    std::ostream& out = file.stream();
    out << "# RSGEO wheel/rail contact table (report Table 3.1 layout), written by bogie\n";
    if (!comment.empty()) {
        std::istringstream c(comment);
        std::string l;
        while (std::getline(c, l)) out << "# " << l << "\n";
    }
    out << "# left wheel of a wheelset displaced laterally by y; the right wheel reads -y\n";
    for (int c = 0; c < kRsgeoColumns; ++c) {
        out << "# column " << std::setw(2) << c + 1 << ": " << std::left << std::setw(10)
            << rsgeoColumnNames()[c] << std::right << " [" << rsgeoColumnUnits()[c] << "] "
            << rsgeoColumnDescriptions()[c] << "\n";
    }
    out << "#";
    for (int c = 0; c < kRsgeoColumns; ++c) out << ' ' << rsgeoColumnNames()[c];
    out << "\n";
    char buf[64];
    for (const RsgeoRow& r : m_rows) {
        for (int c = 0; c < kRsgeoColumns; ++c) {
            std::snprintf(buf, sizeof buf, "%.17g", r.*kMembers[c]);
            out << (c ? " " : "") << buf;
        }
        out << "\n";
    }
    file.commit();
}

}  // namespace bogie
