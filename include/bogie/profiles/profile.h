#pragma once
/// @file
/// A wheel or rail cross-section profile as a smooth function z(y) with slope and curvature.
///
/// Coordinate convention after loading (every reader and generator converts to it):
/// - y [m] lateral, POSITIVE TOWARDS THE FIELD SIDE (away from the track centre). The flange of a
///   wheel and the gauge face of a rail are therefore at negative y.
/// - z [m] vertical, POSITIVE UP.
/// - Wheel: y = s of the standard (s = 0 at the measuring circle, flange back at s = -70 mm for
///   S1002), z = -F(s) where F is the radius increase over the measuring-circle radius; the rolling
///   radius at y is r0 - z(y).
/// - Rail: origin as in the source (60E1: crown point of the upright head); the profile is stored
///   already inclined (canted) as it sits in the track, so that the TOR is its highest point.
/// The right-hand wheel and rail use the same convention mirrored (field side to the right).
///
/// Representation: values z, z' = dz/dy and z'' on a uniform grid of y (default step 0.01 mm);
/// between nodes z is the cubic Hermite interpolant of (z, z') and z'' is linear. The grid is
/// sampled from an exact evaluator (analytic S1002/60E1) or from a smoothing spline through
/// measured points (see smoothing_spline.h).

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace bogie {

enum class ProfileKind { Wheel, Rail };

/// Height, slope and second derivative of a profile at one lateral position.
struct ProfileSample {
    double z_m = 0;
    double dz = 0;        ///< dz/dy [-]
    double d2z_1pm = 0;   ///< d2z/dy2 [1/m]
};

/// Raw profile points, already in the convention above (metres), with the file line of each point.
struct ProfilePoints {
    std::vector<double> y_m;
    std::vector<double> z_m;
    std::vector<int> lines;
};

class Profile {
public:
    using Evaluator = std::function<ProfileSample(double y_m)>;
    static constexpr double kDefaultStep_m = 1e-5;

    /// Samples `eval` on a uniform grid covering [yMin, yMax] (the last node is at or beyond yMax
    /// only if it is within the evaluator's domain, so the domain may shrink by less than a step).
    static Profile fromEvaluator(ProfileKind kind, const std::string& name, double yMin_m,
                                 double yMax_m, const Evaluator& eval,
                                 double step_m = kDefaultStep_m);

    ProfileKind kind() const { return m_kind; }
    const std::string& name() const { return m_name; }
    double yMin_m() const { return m_y0; }
    double yMax_m() const { return m_y0 + m_h * static_cast<double>(m_z.size() - 1); }
    double step_m() const { return m_h; }
    bool contains(double y_m) const { return y_m >= m_y0 && y_m <= yMax_m(); }

    /// Height only (fast path for the gap scan). y must be inside [yMin, yMax].
    double z(double y_m) const {
        double t;
        const std::size_t i = locate(y_m, t);
        const double t2 = t * t, t3 = t2 * t;
        return (2 * t3 - 3 * t2 + 1) * m_z[i] + (t3 - 2 * t2 + t) * m_h * m_dz[i] +
               (-2 * t3 + 3 * t2) * m_z[i + 1] + (t3 - t2) * m_h * m_dz[i + 1];
    }
    /// Height, slope and curvature term. y must be inside [yMin, yMax].
    ProfileSample evaluate(double y_m) const;

    /// Highest point of the profile (rails: top of rail, TOR).
    double topY_m() const { return m_topY; }
    double topZ_m() const { return m_topZ; }

    /// Rails: lateral position of the gauge point (gauge side, `gaugeDepth` below TOR), computed
    /// from the untrimmed outline when the profile was built. Empty for wheels.
    const std::optional<double>& gaugePointY_m() const { return m_gaugeY; }
    void setGaugePointY_m(double y_m) { m_gaugeY = y_m; }

    /// Nodes of the grid (for plots and tests).
    std::size_t nodeCount() const { return m_z.size(); }
    double nodeY_m(std::size_t i) const { return m_y0 + m_h * static_cast<double>(i); }
    double nodeZ_m(std::size_t i) const { return m_z[i]; }

private:
    std::size_t locate(double y_m, double& t) const {
        const double u = (y_m - m_y0) / m_h;
        std::size_t i = u <= 0 ? 0 : static_cast<std::size_t>(u);
        if (i >= m_z.size() - 1) i = m_z.size() - 2;
        t = u - static_cast<double>(i);
        return i;
    }

    ProfileKind m_kind = ProfileKind::Wheel;
    std::string m_name;
    double m_y0 = 0;
    double m_h = kDefaultStep_m;
    std::vector<double> m_z, m_dz, m_d2z;
    double m_topY = 0, m_topZ = 0;
    std::optional<double> m_gaugeY;
};

/// Lateral position where a rail outline, walked from its highest point towards the gauge side
/// (decreasing y), first drops `depth_m` below that highest point; linear between points.
/// @throws InputError (naming `source`) if the outline never drops that far on the gauge side.
double gaugePointFromOutline(const std::vector<double>& y_m, const std::vector<double>& z_m,
                             double depth_m, const std::string& source);

}  // namespace bogie
