#include "bogie/profiles/profile.h"

#include <cmath>

#include "bogie/common/errors.h"

namespace bogie {

Profile Profile::fromEvaluator(ProfileKind kind, const std::string& name, double yMin_m,
                               double yMax_m, const Evaluator& eval, double step_m) {
    if (!(yMax_m > yMin_m) || !(step_m > 0))
        throw InputError(name + ": empty profile domain");
    Profile p;
    p.m_kind = kind;
    p.m_name = name;
    p.m_y0 = yMin_m;
    p.m_h = step_m;
    const auto n = static_cast<std::size_t>(std::floor((yMax_m - yMin_m) / step_m + 1e-9)) + 1;
    if (n < 3) throw InputError(name + ": profile domain shorter than two grid steps");
    p.m_z.resize(n);
    p.m_dz.resize(n);
    p.m_d2z.resize(n);
    p.m_topZ = -1e300;
    for (std::size_t i = 0; i < n; ++i) {
        const double y = yMin_m + step_m * static_cast<double>(i);
        const ProfileSample s = eval(y);
        if (!std::isfinite(s.z_m) || !std::isfinite(s.dz) || !std::isfinite(s.d2z_1pm))
            throw InputError(name + ": profile evaluates to a non-finite value at y = " +
                             std::to_string(y * 1e3) + " mm");
        p.m_z[i] = s.z_m;
        p.m_dz[i] = s.dz;
        p.m_d2z[i] = s.d2z_1pm;
        if (s.z_m > p.m_topZ) {
            p.m_topZ = s.z_m;
            p.m_topY = y;
        }
    }
    return p;
}

ProfileSample Profile::evaluate(double y_m) const {
    double t;
    const std::size_t i = locate(y_m, t);
    const double t2 = t * t, t3 = t2 * t;
    ProfileSample s;
    s.z_m = (2 * t3 - 3 * t2 + 1) * m_z[i] + (t3 - 2 * t2 + t) * m_h * m_dz[i] +
            (-2 * t3 + 3 * t2) * m_z[i + 1] + (t3 - t2) * m_h * m_dz[i + 1];
    s.dz = ((6 * t2 - 6 * t) * m_z[i] + (-6 * t2 + 6 * t) * m_z[i + 1]) / m_h +
           (3 * t2 - 4 * t + 1) * m_dz[i] + (3 * t2 - 2 * t) * m_dz[i + 1];
    s.d2z_1pm = (1 - t) * m_d2z[i] + t * m_d2z[i + 1];
    return s;
}

double gaugePointFromOutline(const std::vector<double>& y_m, const std::vector<double>& z_m,
                             double depth_m, const std::string& source) {
    std::size_t top = 0;
    for (std::size_t i = 1; i < z_m.size(); ++i)
        if (z_m[i] > z_m[top]) top = i;
    const double target = z_m[top] - depth_m;
    // Points are ordered by increasing y; walk towards smaller y.
    for (std::size_t i = top; i > 0; --i) {
        if (z_m[i - 1] <= target) {
            const double f = (z_m[i] - target) / (z_m[i] - z_m[i - 1]);
            return y_m[i] + f * (y_m[i - 1] - y_m[i]);
        }
    }
    throw InputError(source + ": the rail profile does not reach " + std::to_string(depth_m * 1e3) +
                     " mm below its top on the gauge side, so the gauge point is undefined");
}

}  // namespace bogie
