#pragma once
/// @file
/// RSGEO wheel/rail contact table: the 13-column layout of the report's Table 3.1.
///
/// The table holds, for a rigid wheelset displaced laterally by y (no yaw) on the track, the
/// quantities of the contact on the LEFT wheel. The right wheel of a symmetric wheelset reads the
/// same table at -y (the mirror rule of the report's `find_rsgeodata`).
///
/// Frames and signs (report Fig. 2.6-2.8): y is the lateral displacement of the wheelset centre
/// in the track frame T, positive towards the LEFT rail, so the left wheel's flange approaches its
/// rail for y > 0 (contact angle grows). Lengths in m, forces in N, angles in rad; C11, C22, C23
/// are dimensionless.
///
/// | col | member      | quantity                                                        | unit |
/// |-----|-------------|-----------------------------------------------------------------|------|
/// |  1  | y_m         | lateral displacement of the wheelset                            | m    |
/// |  2  | N_N         | static normal force in the contact                              | N    |
/// |  3  | delta_rad   | contact angle (between wheel axle and contact plane)            | rad  |
/// |  4  | a_m         | contact-ellipse semi-axis, longitudinal                         | m    |
/// |  5  | b_m         | contact-ellipse semi-axis, lateral                              | m    |
/// |  6  | aw_m        | lateral distance wheelset centre to contact point (positive)   | m    |
/// |  7  | r_m         | rolling radius at the contact point (positive)                  | m    |
/// |  8  | C11         | Kalker coefficient, longitudinal                                | -    |
/// |  9  | C22         | Kalker coefficient, lateral                                     | -    |
/// | 10  | C23         | Kalker coefficient, lateral/spin                                | -    |
/// | 11  | zR_m        | vertical position of the rail contact point from top of rail   | m    |
/// | 12  | q0_m        | static penetration                                              | m    |
/// | 13  | aR_m        | lateral position of the rail contact point (track centre line) | m    |
///
/// Column 13 all zero (as in the DYTSI table): the report's dynamic penetration update (Appendix D,
/// `dynamic_aux`) needs it. The value that makes the additional penetration zero at the tabled
/// static position (z = 0, phi = 0) is a_R = y + a_w, i.e. column 1 + column 6 (also the DYTSI
/// header's own expression `BJA(2,1,1)+0.75+rh(51)`). The reader fills it in and records one
/// warning.

#include <array>
#include <string>
#include <vector>

namespace bogie {

/// One row (or one interpolated point) of an RSGEO table. See the file comment for the columns.
struct RsgeoRow {
    double y_m = 0;
    double N_N = 0;
    double delta_rad = 0;
    double a_m = 0;
    double b_m = 0;
    double aw_m = 0;
    double r_m = 0;
    double C11 = 0;
    double C22 = 0;
    double C23 = 0;
    double zR_m = 0;
    double q0_m = 0;
    double aR_m = 0;
};

constexpr int kRsgeoColumns = 13;

/// Column names and units, in file order (used by the writer's header and by CSV output).
const std::array<const char*, kRsgeoColumns>& rsgeoColumnNames();
const std::array<const char*, kRsgeoColumns>& rsgeoColumnUnits();
const std::array<const char*, kRsgeoColumns>& rsgeoColumnDescriptions();

/// Interpolation between table rows. Linear is the report's `find_rsgeodata`.
enum class Interpolation { Linear, Cubic };

/// Which wheel of the wheelset reads the table.
enum class WheelSide { Left, Right };

/// An immutable, validated RSGEO table on a uniform, increasing grid of y.
class RsgeoTable {
  public:
    /// Relative tolerance on the grid: every step must lie within this fraction of the mean step.
    /// Tables printed with 8 or more significant digits pass; a missing, doubled or swapped row
    /// fails.
    static constexpr double kGridRelTolerance = 1e-3;

    /// Reads a whitespace-separated 13-column file. Header lines before the numbers are allowed:
    /// lines starting with '#' and lines that hold no number at all (such as DYTSI's row of quoted
    /// Fortran expressions). '#' comments are allowed anywhere.
    /// @throws InputError naming the file and line: unreadable file, wrong column count,
    /// non-numeric
    ///         token, NaN/inf, non-increasing or non-uniform grid, fewer than 3 rows, non-positive
    ///         normal force, semi-axis, rolling radius or penetration.
    static RsgeoTable read(const std::string& path);

    /// Builds a table from rows (validated as read() does; `source` names it in messages).
    static RsgeoTable fromRows(std::vector<RsgeoRow> rows, const std::string& source = "<rows>");

    /// Writes the same 13-column layout with a '#' header naming every column and its unit.
    /// Numbers are written with 17 significant digits, so read(write(t)) reproduces t bit for bit.
    /// The file is written to a temporary name and renamed, so it is never seen half-written.
    void write(const std::string& path, const std::string& comment = "") const;

    std::size_t size() const { return m_rows.size(); }
    const std::vector<RsgeoRow>& rows() const { return m_rows; }
    const std::string& source() const { return m_source; }
    double yMin_m() const { return m_rows.front().y_m; }
    double yMax_m() const { return m_rows.back().y_m; }
    /// Mean grid step [m].
    double step_m() const { return m_step; }

    /// Interpolates all 13 columns at lateral displacement y (left-wheel convention).
    /// @throws DerailmentError if y <= yMin or y >= yMax: the wheel has left the table.
    RsgeoRow interpolate(double y_m, Interpolation method = Interpolation::Linear) const;

    /// The contact of one wheel of a wheelset whose centre is displaced by y: the left wheel reads
    /// the table at y, the right wheel at -y (mirror rule). The returned row's y_m is the abscissa
    /// that was read.
    RsgeoRow lookup(WheelSide side, double wheelsetY_m,
                    Interpolation method = Interpolation::Linear) const;

    /// The largest |y| for which both wheels of a wheelset are inside the table:
    /// min(yMax, -yMin). A wheelset at |y| >= this is derailed.
    double wheelsetLimit_m() const;

    /// True if column 13 was all zero in the file and was derived as column 1 + column 6.
    bool railLateralDerived() const { return m_railLateralDerived; }
    /// Warnings collected while reading (printed by the caller, once each).
    const std::vector<std::string>& warnings() const { return m_warnings; }
    /// Informational messages (what was derived from a shipped table, as its README documents).
    const std::vector<std::string>& notes() const { return m_notes; }

  private:
    RsgeoTable() = default;
    void validateAndPrepare(const std::vector<int>& lineNumbers);

    std::string m_source;
    std::vector<RsgeoRow> m_rows;
    std::vector<RsgeoRow> m_secondDerivatives;  ///< natural cubic spline moments, per column
    double m_step = 0;
    double m_invStep = 0;  ///< 1 / m_step [1/m]
    bool m_railLateralDerived = false;
    std::vector<std::string> m_warnings;
    std::vector<std::string> m_notes;
};

}  // namespace bogie
