#include "bogie/profiles/rail_60e1.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "bogie/common/errors.h"

namespace bogie {

namespace {

struct Element {
    bool arc = true;
    double cy = 0, cz = 0, radius = 0;  // arc (convex, centre below): z = cz + sqrt(R^2-(y-cy)^2)
    double y0 = 0, z0 = 0, y1 = 0, z1 = 0;  // end points (y0 < y1)
};

struct Point {
    double y, z;
};

Point rotate(double u, double v, double c, double s) { return {u * c - v * s, u * s + v * c}; }

std::vector<Element> buildChain(double alpha) {
    const double c = std::cos(alpha), s = std::sin(alpha);
    // upright chain for u >= 0, in mm: (centre, radius, start u, end u) and end points
    const double crownEndU = 10.228, shoulderEndU = 26.0265, cornerEndU = 35.999811;
    const double crownEndV = -300 + std::sqrt(300.0 * 300.0 - crownEndU * crownEndU);
    const double shoulderEndV = -80.127896 + std::sqrt(80.0 * 80.0 - std::pow(shoulderEndU - 7.500533, 2));
    const double cornerEndV = -14.299958;
    const double flankEndV = -30.0;
    const double flankEndU = cornerEndU + (cornerEndV - flankEndV) / 20.0;
    std::vector<Element> chain;
    auto addArc = [&](double cu, double cv, double r, double ua, double va, double ub, double vb) {
        Element e;
        const Point cc = rotate(cu, cv, c, s), a = rotate(ua, va, c, s), b = rotate(ub, vb, c, s);
        e.cy = cc.y * 1e-3;
        e.cz = cc.z * 1e-3;
        e.radius = r * 1e-3;
        e.y0 = std::min(a.y, b.y) * 1e-3;
        e.y1 = std::max(a.y, b.y) * 1e-3;
        chain.push_back(e);
    };
    auto addLine = [&](double ua, double va, double ub, double vb) {
        Element e;
        e.arc = false;
        Point a = rotate(ua, va, c, s), b = rotate(ub, vb, c, s);
        if (a.y > b.y) std::swap(a, b);
        e.y0 = a.y * 1e-3;
        e.z0 = a.z * 1e-3;
        e.y1 = b.y * 1e-3;
        e.z1 = b.z * 1e-3;
        chain.push_back(e);
    };
    // gauge side (u < 0), from the flank bottom up to the crown, then the field side
    addLine(-flankEndU, flankEndV, -cornerEndU, cornerEndV);
    addArc(-23.016030, -14.949147, 13, -cornerEndU, cornerEndV, -shoulderEndU, shoulderEndV);
    addArc(-7.500533, -80.127896, 80, -shoulderEndU, shoulderEndV, -crownEndU, crownEndV);
    addArc(0, -300, 300, -crownEndU, crownEndV, crownEndU, crownEndV);
    addArc(7.500533, -80.127896, 80, crownEndU, crownEndV, shoulderEndU, shoulderEndV);
    addArc(23.016030, -14.949147, 13, shoulderEndU, shoulderEndV, cornerEndU, cornerEndV);
    addLine(cornerEndU, cornerEndV, flankEndU, flankEndV);
    return chain;
}

ProfileSample evalChain(const std::vector<Element>& chain, double y) {
    std::size_t k = 0;
    while (k + 1 < chain.size() && y > chain[k].y1) ++k;
    const Element& e = chain[k];
    ProfileSample p;
    if (e.arc) {
        const double u = y - e.cy;
        const double w = std::sqrt(std::max(e.radius * e.radius - u * u, 1e-30));
        p.z_m = e.cz + w;
        p.dz = -u / w;
        p.d2z_1pm = -e.radius * e.radius / (w * w * w);
    } else {
        p.dz = (e.z1 - e.z0) / (e.y1 - e.y0);
        p.z_m = e.z0 + p.dz * (y - e.y0);
    }
    return p;
}

}  // namespace

Profile make60E1Profile(double inclination, double gaugeDepth_m) {
    if (!std::isfinite(inclination) || std::fabs(inclination) > 0.2)
        throw InputError("rail inclination " + std::to_string(inclination) +
                         " is out of range (expected tan(alpha) between -0.2 and 0.2, 1/40 = 0.025)");
    const double alpha = std::atan(inclination);
    const auto chain = buildChain(alpha);
    auto eval = [chain](double y) { return evalChain(chain, y); };
    const double yMin = chain.front().y0, yMax = chain.back().y1;
    Profile p = Profile::fromEvaluator(ProfileKind::Rail, "60E1", yMin, yMax, eval);
    // gauge point from a dense outline of the exact chain
    std::vector<double> ys, zs;
    for (double y = yMin; y <= yMax; y += 1e-6) {
        ys.push_back(y);
        zs.push_back(evalChain(chain, y).z_m);
    }
    p.setGaugePointY_m(gaugePointFromOutline(ys, zs, gaugeDepth_m, "60E1"));
    return p;
}

}  // namespace bogie
