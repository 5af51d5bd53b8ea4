// The multibody model: Simbody system from a model file, track frames with prescribed motion,
// suspension and wheel/rail Force::Custom elements, and the map onto the report's 30 states.
// Modelling choices and every difference from the report's equations: docs/multibody-model.md.

#include "bogie/models/multibody_model.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "bogie/common/errors.h"
#include "bogie/common/format.h"
#include "bogie/wheel_rail/contact_law.h"
#include "model_file.h"
#include "multibody_impl.h"

// The hot evaluations below are flattened (every SimTK helper they call inlined: Debian's Simbody
// headers leave small-matrix code out of line without NDEBUG), except in the sanitizer build,
// where flattening makes this file take minutes to compile.
#if defined(__SANITIZE_ADDRESS__)
#define BOGIE_FLATTEN
#else
#define BOGIE_FLATTEN __attribute__((flatten))
#endif

namespace bogie {

namespace mb {

using namespace SimTK;  // inside our own namespace only (Eigen operator clash at global scope)

TrackKinematics trackKinematics(const OperatingProgram& p, double t, double x_m) {
    TrackKinematics k;
    if (p.layout) {
        k.V = p.start.speed_mps + p.speedRate_mps2 * t;
        k.Vdot = p.speedRate_mps2;
        const TrackLayout::Point q = p.layout->at(p.distance_m(t) + x_m);
        k.kappa = q.curvature_per_m;
        k.kappaDot = k.V * q.curvatureSlope_per_m2;
        k.kappaDDot = k.Vdot * q.curvatureSlope_per_m2;
        k.phi = q.superelevation_rad;
        k.phiDot = k.V * q.superelevationSlope_rad_per_m;
        k.phiDDot = k.Vdot * q.superelevationSlope_rad_per_m;
        return k;
    }
    const OperatingPoint op = p.at(t);
    k.V = op.speed_mps;
    k.Vdot = p.speedRate_mps2;
    k.kappa = op.curvature_per_m;
    if (p.start.curvature_per_m != 0 && p.radiusRate_m_per_s != 0) {
        const double R = 1.0 / k.kappa;
        const double Rd = p.radiusRate_m_per_s;
        k.kappaDot = -Rd / (R * R);
        k.kappaDDot = 2 * Rd * Rd / (R * R * R);
    }
    k.phi = op.superelevation_rad;
    k.phiDot = p.superelevationRate_rad_per_s;
    return k;
}

RelativeHeading relativeHeading(const OperatingProgram& p, double t, double x) {
    RelativeHeading h;
    if (!p.layout) {
        const TrackKinematics k = trackKinematics(p, t);
        h.value = x * k.kappa;
        h.dot = x * k.kappaDot;
        h.ddot = x * k.kappaDDot;
        return h;
    }
    const double s = p.distance_m(t);
    const double V = p.start.speed_mps + p.speedRate_mps2 * t;
    const TrackLayout::Point a = p.layout->at(s + x), c = p.layout->at(s);
    h.value = p.layout->heading_rad(s + x) - p.layout->heading_rad(s);
    h.dot = V * (a.curvature_per_m - c.curvature_per_m);
    h.ddot = p.speedRate_mps2 * (a.curvature_per_m - c.curvature_per_m) +
             V * V * (a.curvatureSlope_per_m2 - c.curvatureSlope_per_m2);
    return h;
}

namespace {

// Level bogie-centre track frame: Planar (q = heading, x, y in ground), velocity prescribed:
// it moves at V along its own x and turns at -V kappa (positive curvature: right-hand curve).
// (It reads its own heading through the matter subsystem: a MobilizedBody handle held here would
// be a reference cycle, mobilizer -> motion -> handle, and leak the system.)
class PathMotion : public Motion::Custom::Implementation {
  public:
    PathMotion(const Shared* sh, const SimbodyMatterSubsystem* matter, MobilizedBodyIndex ix)
        : m_sh(sh), m_matter(matter), m_ix(ix) {}
    Motion::Level getLevel(const State&) const override { return Motion::Velocity; }
    void calcPrescribedVelocity(const State& s, int nu, Real* u) const override {
        assert(nu == 3);
        const TrackKinematics k = trackKinematics(m_sh->program, s.getTime());
        const Real th = m_matter->getMobilizedBody(m_ix).getOneQ(s, 0);
        u[0] = -k.V * k.kappa;
        u[1] = k.V * std::cos(th);
        u[2] = k.V * std::sin(th);
    }
    void calcPrescribedVelocityDot(const State& s, int nu, Real* udot) const override {
        assert(nu == 3);
        const TrackKinematics k = trackKinematics(m_sh->program, s.getTime());
        const Real th = m_matter->getMobilizedBody(m_ix).getOneQ(s, 0);
        const Real thd = -k.V * k.kappa;
        udot[0] = -(k.Vdot * k.kappa + k.V * k.kappaDot);
        udot[1] = k.Vdot * std::cos(th) - k.V * std::sin(th) * thd;
        udot[2] = k.Vdot * std::sin(th) + k.V * std::cos(th) * thd;
    }

  private:
    const Shared* m_sh;
    const SimbodyMatterSubsystem* m_matter;
    MobilizedBodyIndex m_ix;
};

// Pose of a local track frame x ahead on the arc, relative to the level centre frame.
Vec3 localOffset(double x, double kappa) {
    const double a = x * kappa;
    if (std::abs(a) < 1e-4) {
        return Vec3(-a, x * (1 - a * a / 6), -0.5 * x * a * (1 - a * a / 12));
    }
    return Vec3(-a, std::sin(a) / kappa, (std::cos(a) - 1) / kappa);
}

// Local track frame offset on the arc: Planar (q = rotation, x, y), position prescribed.
class OffsetMotion : public Motion::Custom::Implementation {
  public:
    OffsetMotion(const Shared* sh, double x) : m_sh(sh), m_x(x) {}
    Motion::Level getLevel(const State&) const override { return Motion::Position; }
    void calcPrescribedPosition(const State& s, int nq, Real* q) const override {
        assert(nq == 3);
        const Vec3 v = at(s.getTime());
        for (int i = 0; i < 3; ++i) q[i] = v[i];
    }
    void calcPrescribedPositionDot(const State& s, int nq, Real* qd) const override {
        assert(nq == 3);
        const Vec3 v = derivative(s.getTime(), 1);
        for (int i = 0; i < 3; ++i) qd[i] = v[i];
    }
    void calcPrescribedPositionDotDot(const State& s, int nq, Real* qdd) const override {
        assert(nq == 3);
        const Vec3 v = derivative(s.getTime(), 2);
        for (int i = 0; i < 3; ++i) qdd[i] = v[i];
    }

  private:
    Vec3 at(double t) const {
        if (m_version != m_sh->programVersion) {  // a new program: forget the poses
            m_version = m_sh->programVersion;
            m_cachedT[0] = m_cachedT[1] = m_cachedT[2] = NaN;
        }
        if (t == m_cachedT[0]) return m_cached[0];
        if (t == m_cachedT[1]) return m_cached[1];
        if (t == m_cachedT[2]) return m_cached[2];
        const OperatingProgram& p = m_sh->program;
        Vec3 v;
        if (p.layout) {
            const TrackLayout::Pose X = p.layout->relativePose(p.distance_m(t), m_x);
            v = Vec3(X.yaw_rad, X.x_m, X.y_m);
        } else {
            v = localOffset(m_x, trackKinematics(p, t).kappa);
        }
        // the last three times asked: a realization asks for t, t + h and t - h, position,
        // velocity and acceleration stage each (a layout's relativePose was 6 % of an evaluation)
        m_next = (m_next + 1) % 3;
        m_cachedT[m_next] = t;
        m_cached[m_next] = v;
        return v;
    }
    // Only a radius ramp or a layout's transition moves the offset; its rate is small
    // (x^2 kappa_dot / 2), central differences in time are exact enough (h = 1e-3 s, the pose is
    // smooth in t except where a transition starts or ends, a kink in the rate).
    Vec3 derivative(double t, int order) const {
        if (!m_sh->program.layout && m_sh->program.radiusRate_m_per_s == 0) return Vec3(0);
        const double h = 1e-3;
        if (order == 1) return (at(t + h) - at(t - h)) / (2 * h);
        return (at(t + h) - 2 * at(t) + at(t - h)) / (h * h);
    }
    const Shared* m_sh;
    double m_x;
    mutable double m_cachedT[3] = {NaN, NaN, NaN};
    mutable Vec3 m_cached[3];
    mutable int m_next = 0;
    mutable long m_version = -1;
};

// Superelevation: Pin about the track x axis, position prescribed phi(t).
// (x: the distance of the rolled frame ahead of the bogie centre, where a layout's cant is read)
class RollMotion : public Motion::Custom::Implementation {
  public:
    RollMotion(const Shared* sh, double x) : m_sh(sh), m_x(x) {}
    Motion::Level getLevel(const State&) const override { return Motion::Position; }
    void calcPrescribedPosition(const State& s, int, Real* q) const override {
        q[0] = trackKinematics(m_sh->program, s.getTime(), m_x).phi;
    }
    void calcPrescribedPositionDot(const State& s, int, Real* qd) const override {
        qd[0] = trackKinematics(m_sh->program, s.getTime(), m_x).phiDot;
    }
    void calcPrescribedPositionDotDot(const State& s, int, Real* qdd) const override {
        qdd[0] = trackKinematics(m_sh->program, s.getTime(), m_x).phiDDot;
    }

  private:
    const Shared* m_sh;
    double m_x;
};

Vec3 toVec3(const mbfile::Vec3d& v) { return Vec3(v[0], v[1], v[2]); }

// Poses and spatial velocities in ground of the bodies a force element acts on, read from the
// state once per evaluation into slots. Every MobilizedBody query is a handle cast and a cache
// lookup (Debian's Simbody 3.7, built without NDEBUG, casts handles with dynamic_cast): the
// suspension made eight per spring and the contact ten per wheelset. Forces are added to the
// body-force array directly (SpatialVec(torque, force) about each body's origin, in ground).
class BodyKinematics {
  public:
    /// Slot of body b (the same slot for the same body).
    int slot(const MobilizedBody& b) {
        const MobilizedBodyIndex ix = b.getMobilizedBodyIndex();
        for (std::size_t i = 0; i < m_bodies.size(); ++i)
            if (m_ix[i] == ix) return static_cast<int>(i);
        m_bodies.push_back(b);
        m_ix.push_back(ix);
        m_X.emplace_back();
        m_V.emplace_back();
        return static_cast<int>(m_bodies.size() - 1);
    }
    /// Reads every slot's pose (and its velocity if `velocities`) from s.
    void read(const State& s, bool velocities) const {
        for (std::size_t i = 0; i < m_bodies.size(); ++i) {
            m_X[i] = m_bodies[i].getBodyTransform(s);
            if (velocities) m_V[i] = m_bodies[i].getBodyVelocity(s);
        }
    }
    /// Every slot's pose and velocity from arrays indexed by MobilizedBodyIndex.
    void read(const std::vector<Transform>& X_GB, const std::vector<SpatialVec>& V_GB) const {
        for (std::size_t i = 0; i < m_bodies.size(); ++i) {
            m_X[i] = X_GB[m_ix[i]];
            m_V[i] = V_GB[m_ix[i]];
        }
    }
    const Transform& X_GB(int i) const { return m_X[static_cast<std::size_t>(i)]; }
    const Rotation& R_GB(int i) const { return X_GB(i).R(); }
    const Vec3& w_GB(int i) const { return m_V[static_cast<std::size_t>(i)][0]; }
    /// Ground position of body point p_B.
    Vec3 station(int i, const Vec3& p_B) const { return X_GB(i) * p_B; }
    /// Ground velocity of body point p_B.
    Vec3 stationVelocity(int i, const Vec3& p_B) const {
        const SpatialVec& V = m_V[static_cast<std::size_t>(i)];
        return V[1] + V[0] % (R_GB(i) * p_B);
    }
    /// The body point at ground point p_G.
    Vec3 stationAt(int i, const Vec3& p_G) const { return ~X_GB(i) * p_G; }
    /// The body-force array's elements in memory (an element access of a Simbody Vector_ is a
    /// bounds-checked library call).
    static SpatialVec* elements(Vector_<SpatialVec>& bodyForces) {
        if (!bodyForces.hasContiguousData())
            throw std::logic_error("multibody model: Simbody's body forces are not contiguous");
        return reinterpret_cast<SpatialVec*>(bodyForces.updContiguousScalarData());
    }
    /// Force F_G (ground axes) at body point p_B, into the body forces (elements()).
    void applyForce(int i, const Vec3& p_B, const Vec3& F_G, SpatialVec* bodyForces) const {
        bodyForces[m_ix[static_cast<std::size_t>(i)]] += SpatialVec((R_GB(i) * p_B) % F_G, F_G);
    }
    /// Torque T_G (ground axes).
    void applyTorque(int i, const Vec3& T_G, SpatialVec* bodyForces) const {
        bodyForces[m_ix[static_cast<std::size_t>(i)]][0] += T_G;
    }

  private:
    std::vector<MobilizedBody> m_bodies;
    std::vector<MobilizedBodyIndex> m_ix;
    mutable std::vector<Transform> m_X;
    mutable std::vector<SpatialVec> m_V;
};

// Two translations along orthogonal unit axes a1, a2 of the joint frame F (q = u = the two
// displacements [m]): X_FM = (I, q0 a1 + q1 a2), V_FM = (0, u0 a1 + u1 a2), H constant. Two
// consecutive prismatic joints through a massless link that no element refers to, as one body
// (Simbody has no built-in two-translation mobilizer).
class TranslationPair : public MobilizedBody::Custom::Implementation {
  public:
    TranslationPair(SimbodyMatterSubsystem& matter, const Vec3& a1, const Vec3& a2)
        : Implementation(matter, 2, 2, 0), m_a1(a1), m_a2(a2) {}
    Implementation* clone() const override { return new TranslationPair(*this); }
    Transform calcMobilizerTransformFromQ(const State&, int, const Real* q) const override {
        return Transform(Vec3(q[0] * m_a1 + q[1] * m_a2));
    }
    SpatialVec multiplyByHMatrix(const State&, int, const Real* u) const override {
        return SpatialVec(Vec3(0), u[0] * m_a1 + u[1] * m_a2);
    }
    void multiplyByHTranspose(const State&, const SpatialVec& F, int, Real* f) const override {
        f[0] = dot(F[1], m_a1);
        f[1] = dot(F[1], m_a2);
    }
    SpatialVec multiplyByHDotMatrix(const State&, int, const Real*) const override {
        return SpatialVec(Vec3(0), Vec3(0));
    }
    void multiplyByHDotTranspose(const State&, const SpatialVec&, int, Real* f) const override {
        f[0] = f[1] = 0;
    }
    void setQToFitTransform(const State&, const Transform& X_FM, int, Real* q) const override {
        q[0] = dot(X_FM.p(), m_a1);
        q[1] = dot(X_FM.p(), m_a2);
    }
    void setUToFitVelocity(const State&, const SpatialVec& V_FM, int, Real* u) const override {
        u[0] = dot(V_FM[1], m_a1);
        u[1] = dot(V_FM[1], m_a2);
    }

  private:
    Vec3 m_a1, m_a2;
};

// Linear spring-dampers (translational, in body1's axes or a track frame's, with preload; a damper
// component may be in series with a spring: Maxwell element), torsion spring-dampers and carried
// loads. Forces act on the two bodies at the same spatial point (body2's attachment point), which
// makes the element exactly conservative (see docs/multibody-model.md).
class SuspensionForce : public Force::Custom::Implementation {
  public:
    SuspensionForce(const Shared* sh, const GeneralForceSubsystem* forces,
                    std::vector<SpringEl> springs, std::vector<TorsionEl> torsions,
                    std::vector<LoadEl> loads)
        : m_sh(sh),
          m_forces(forces),
          m_springs(std::move(springs)),
          m_torsions(std::move(torsions)),
          m_loads(std::move(loads)) {
        for (SpringEl& e : m_springs) {
            for (int i = 0; i < 3; ++i)
                if (e.kSeries[i] > 0) {
                    if (e.firstZ < 0) e.firstZ = m_numZ;
                    ++m_numZ;
                }
            e.slot1 = m_kin.slot(e.b1);
            e.slot2 = m_kin.slot(e.b2);
            if (e.trackAxes) e.slotAxes = m_kin.slot(e.axes);
        }
        for (TorsionEl& e : m_torsions) {
            e.slot1 = m_kin.slot(e.b1);
            e.slot2 = m_kin.slot(e.b2);
        }
        for (LoadEl& e : m_loads) {
            e.slot = m_kin.slot(e.body);
            e.slotLevel = m_kin.slot(e.level);
        }
    }

    /// Damper displacements of the Maxwell elements: z of the force subsystem from z0().
    int numZ() const { return m_numZ; }
    ZIndex z0() const { return m_z0; }

    void realizeTopology(State& s) const override {
        if (m_numZ > 0) m_z0 = m_forces->allocateZ(s, Vector(m_numZ, 0.0));
    }

    BOGIE_FLATTEN void calcForce(const State& s, Vector_<SpatialVec>& forceVector, Vector_<Vec3>&,
                                 Vector&) const override {
        SpatialVec* const bodyForces = BodyKinematics::elements(forceVector);
        const bool loads = m_sh->options.staticLoads;
        ++m_sh->forceEvaluations;
        m_kin.read(s, true);
        for (const SpringEl& e : m_springs) {
            Vec3 d, dd, s1;
            const Rotation& R = kinematics(e, true, d, dd, s1);
            Vec3 f = force(s, e, d, dd);
            for (int i = 0; i < 3; ++i)
                if (loads) f[i] += e.f0[i];
            const Vec3 F = R * f;
            m_kin.applyForce(e.slot2, e.point2, F, bodyForces);
            // body1 at the coincident point (conservative), or, in track axes, at its own point
            m_kin.applyForce(e.slot1, s1, -F, bodyForces);
        }
        const bool damp = m_sh->options.damping;
        for (const TorsionEl& e : m_torsions) {
            const Vec3 axisG = m_kin.R_GB(e.slot1) * e.axis;
            const double th = angle(e);
            const double thd = dot(m_kin.w_GB(e.slot2) - m_kin.w_GB(e.slot1), axisG);
            const double tau = -e.k * th - (damp ? e.c * thd : 0.0);
            m_kin.applyTorque(e.slot2, tau * axisG, bodyForces);
            m_kin.applyTorque(e.slot1, -tau * axisG, bodyForces);
        }
        if (loads) {
            for (const LoadEl& e : m_loads) {
                m_kin.applyForce(e.slot, e.point, loadForce(s, e), bodyForces);
            }
        }
    }

    // Maxwell elements: the damper displacement x follows c x' = ks (d - x).
    void realizeAcceleration(const State& s) const override {
        if (m_numZ == 0) return;
        const Vector& z = m_forces->getZ(s);
        Vector& zdot = m_forces->updZDot(s);
        m_kin.read(s, false);
        for (const SpringEl& e : m_springs) {
            if (e.firstZ < 0) continue;
            Vec3 d, dd, s1;
            kinematics(e, false, d, dd, s1);
            int k = e.firstZ;
            for (int i = 0; i < 3; ++i) {
                if (!(e.kSeries[i] > 0)) continue;
                const int zi = m_z0 + k++;
                zdot[zi] = m_sh->options.damping ? e.kSeries[i] * (d[i] - z[zi]) / e.c[i] : 0.0;
            }
        }
    }

    Real calcPotentialEnergy(const State& s) const override {
        const bool loads = m_sh->options.staticLoads;
        m_kin.read(s, false);
        Real pe = 0;
        for (const SpringEl& e : m_springs) {
            Vec3 d, dd, s1;
            kinematics(e, false, d, dd, s1);
            int k = e.firstZ;
            for (int i = 0; i < 3; ++i) {
                pe += 0.5 * e.k[i] * d[i] * d[i] - (loads ? e.f0[i] * d[i] : 0.0);
                if (e.kSeries[i] > 0) {  // the series spring's energy
                    const double x = m_forces->getZ(s)[m_z0 + k++];
                    pe += 0.5 * e.kSeries[i] * (d[i] - x) * (d[i] - x);
                }
            }
        }
        for (const TorsionEl& e : m_torsions) {
            const double th = angle(e);
            pe += 0.5 * e.k * th * th;
        }
        if (loads) {  // constant loads only (straight track): potential -F . p
            for (const LoadEl& e : m_loads)
                pe -= dot(loadForce(s, e), m_kin.station(e.slot, e.point));
        }
        return pe;
    }

  private:
    // Displacement d of point2 relative to point1 and (with `rates`) its rate dd, in the
    // element's axes (body1's, or a track frame's), and body1's material point s1 at point2.
    // Returns the axes' rotation. In track axes s1 is body1's own point (point1), else body1's
    // material point at point2. Reads the slots of the last m_kin.read().
    const Rotation& kinematics(const SpringEl& e, bool rates, Vec3& d, Vec3& dd, Vec3& s1) const {
        const Vec3 p2 = m_kin.station(e.slot2, e.point2);
        const Vec3 p1 = m_kin.station(e.slot1, e.point1);
        if (e.trackAxes) {
            const Rotation& R = m_kin.R_GB(e.slotAxes);
            d = ~R * (p2 - p1) - e.d0;
            s1 = e.point1;
            if (rates)
                dd = ~R * (m_kin.stationVelocity(e.slot2, e.point2) -
                           m_kin.stationVelocity(e.slot1, e.point1));
            return R;
        }
        const Rotation& R = m_kin.R_GB(e.slot1);
        d = ~R * (p2 - p1);
        s1 = m_kin.stationAt(e.slot1, p2);
        if (rates)
            dd = ~R *
                 (m_kin.stationVelocity(e.slot2, e.point2) - m_kin.stationVelocity(e.slot1, s1));
        return R;
    }
    // -K d - C dd, or for a Maxwell component -K d - ks (d - x).
    Vec3 force(const State& s, const SpringEl& e, const Vec3& d, const Vec3& dd) const {
        const bool damp = m_sh->options.damping;
        Vec3 f;
        int k = e.firstZ;
        for (int i = 0; i < 3; ++i) {
            f[i] = -e.k[i] * d[i];
            if (e.kSeries[i] > 0) {  // damping off: the series branch carries nothing
                const double x = m_forces->getZ(s)[m_z0 + k++];
                if (damp) f[i] -= e.kSeries[i] * (d[i] - x);
            } else if (damp) {
                f[i] -= e.c[i] * dd[i];
            }
        }
        return f;
    }
    double angle(const TorsionEl& e) const {
        const Rotation Rrel = ~m_kin.R_GB(e.slot1) * m_kin.R_GB(e.slot2);
        const Vec4 aa = Rrel.convertRotationToAngleAxis();
        return aa[0] * dot(Vec3(aa[1], aa[2], aa[3]), e.axis);
    }
    Vec3 loadForce(const State& s, const LoadEl& e) const {
        Vec3 F(0, 0, -e.mass * m_sh->g);
        if (e.centrifugal) {
            // on a layout: the curvature where the body is (its distance ahead of the centre)
            double x = 0;
            if (m_sh->program.layout) x = (~m_kin.X_GB(e.slotLevel) * m_kin.X_GB(e.slot).p())[0];
            const TrackKinematics k = trackKinematics(m_sh->program, s.getTime(), x);
            F += e.mass * k.V * k.V * k.kappa * (m_kin.R_GB(e.slotLevel) * Vec3(0, 1, 0));
        }
        return F;
    }
    const Shared* m_sh;
    const GeneralForceSubsystem* m_forces;
    std::vector<SpringEl> m_springs;
    std::vector<TorsionEl> m_torsions;
    std::vector<LoadEl> m_loads;
    BodyKinematics m_kin;
    int m_numZ = 0;
    mutable ZIndex m_z0{0};
};

// Wheel/rail contact: table lookup from the wheelset pose in its local track frame, additional
// penetration, Hertz normal force, creepages from the slip velocity, SHE, forces at the contact
// points. The last evaluation's contact quantities are kept in Shared::lastContacts; the outputs
// re-evaluate them without the forces (evaluateQuantities).
class WheelRailForce : public Force::Custom::Implementation, public ContactQuantities {
  public:
    WheelRailForce(Shared* sh, std::vector<ContactEl> contacts)
        : m_sh(sh), m_contacts(std::move(contacts)) {
        for (ContactEl& c : m_contacts) {
            c.slotWheelset = m_kin.slot(c.wheelset);
            c.slotAxleBox = m_kin.slot(c.axleBox);
            c.slotTrack = m_kin.slot(c.track);
        }
    }

    void calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&,
                   Vector&) const override {
        m_kin.read(s, true);
        evaluate(s, BodyKinematics::elements(bodyForces));
    }
    void evaluateQuantities(const State& s) const override {
        m_kin.read(s, true);
        evaluate(s, nullptr);
    }
    void evaluateQuantities(const State& s, const std::vector<Transform>& X_GB,
                            const std::vector<SpatialVec>& V_GB) const override {
        m_kin.read(X_GB, V_GB);
        evaluate(s, nullptr);
    }
    Real calcPotentialEnergy(const State&) const override { return 0; }

  private:
    // The contact quantities at time s.getTime() of the body kinematics read into m_kin into
    // lastContacts and, given bodyForces, the forces applied to the wheelsets.
    BOGIE_FLATTEN void evaluate(const State& s, SpatialVec* bodyForces) const {
        const TrackKinematics k = trackKinematics(m_sh->program, s.getTime());
        const RsgeoTable& table = *m_sh->table;
        const double limit = table.wheelsetLimit_m();
        for (const ContactEl& c : m_contacts) {
            const Transform X_GT = m_kin.X_GB(c.slotTrack) * c.X_BT;
            const Transform X_TA = ~X_GT * m_kin.X_GB(c.slotAxleBox);
            const double yLat = X_TA.p()[1];
            // Outside the table: evaluate at the edge; the integrator reports the derailment
            // after the step (a trial stage may overshoot).
            auto clampToTable = [limit](double y) {
                return std::max(-limit * (1 - 1e-9), std::min(limit * (1 - 1e-9), y));
            };
            for (int side = 0; side < 2; ++side) {
                const double sg = side == 0 ? 1.0 : -1.0;
                // this wheel's rail (irregularities; zeros on ideal rails): the table is read at
                // the wheelset's displacement relative to it, the rail's contact point and its
                // apparent velocity (V d/ds) follow it
                const RailOffset rl = m_sh->program.railUnder(s.getTime(), c.x_m, side);
                const RsgeoRow g =
                    table.lookup(side == 0 ? WheelSide::Left : WheelSide::Right,
                                 clampToTable(yLat - rl.y_m), m_sh->options.interpolation);
                const double sd = std::sin(g.delta_rad), cd = std::cos(g.delta_rad);
                const Vec3 pA(0, sg * g.aw_m, -g.r_m);
                const Vec3 p_TP = X_TA * pA;
                const Rotation& R_TA = X_TA.R();
                const Vec3 n = R_TA * Vec3(0, -sg * sd, cd);
                const Vec3 cx = R_TA * Vec3(1, 0, 0);
                const Vec3 cy = R_TA * Vec3(0, cd, sg * sd);
                const Vec3 rail(p_TP[0], sg * g.aR_m + rl.y_m, c.r0 - g.r_m + rl.z_m);
                const double dq = dot(rail - p_TP, n);
                const NormalContact nc = updateNormalContact(g, dq);
                // Slip: velocity of the wheel's material point at the contact point relative to
                // the rail (fixed in ground), in the local track frame.
                const Vec3 pG = X_GT * p_TP;
                const Vec3 stW = m_kin.stationAt(c.slotWheelset, pG);
                const Vec3 v = ~X_GT.R() * m_kin.stationVelocity(c.slotWheelset, stW) -
                               Vec3(0, rl.dy_ds, rl.dz_ds);
                const Vec3 w = ~X_GT.R() * m_kin.w_GB(c.slotWheelset);
                double xi_x = 0, xi_y = 0, xi_s = 0;
                if (k.V > 1e-9) {
                    xi_x = dot(v, cx) / k.V;
                    xi_y = dot(v, cy) / k.V;
                    xi_s = dot(w, n) / k.V;
                }
                CreepForce cf;
                if (m_sh->options.contactForces && k.V > 1e-9)
                    cf = sheCreepForce(xi_x, xi_y, xi_s, g.C11, g.C22, g.C23, nc, m_sh->G_Pa,
                                       m_sh->mu);
                const double N = m_sh->options.contactForces ? nc.N_N : 0.0;
                const Vec3 Fc = cf.Fx_N * cx + cf.Fy_N * cy;
                // contact damping (not in the report): vertical, on the wheel's vertical
                // velocity over its rail
                const double Fdamp =
                    m_sh->options.contactForces ? -m_sh->cContact_N_s_per_m * v[2] : 0.0;
                const Vec3 F_T = Fc + N * n + Vec3(0, 0, Fdamp);
                if (bodyForces) m_kin.applyForce(c.slotWheelset, stW, X_GT.R() * F_T, bodyForces);
                WheelContactOutput& o =
                    m_sh->lastContacts[static_cast<std::size_t>(2 * c.index + side)];
                o.Fx_N = Fc[0];
                o.Fy_N = Fc[1];
                o.Fz_N = Fc[2];
                o.Ny_N = N * n[1];
                o.Nz_N = N * n[2] + Fdamp;
                o.N_N = N;
                o.xi_x = xi_x;
                o.xi_y = xi_y;
                o.xi_s_per_m = xi_s;
                o.saturation = cf.saturation;
                o.delta_rad = g.delta_rad;
                o.r_m = g.r_m;
                o.aw_m = g.aw_m;
                o.a_m = nc.a_m;
                o.b_m = nc.b_m;
                o.dq_m = dq;
            }
        }
    }

    Shared* m_sh;
    std::vector<ContactEl> m_contacts;
    BodyKinematics m_kin;
};

Transform urdfTransform(const mbfile::Vec3d& xyz, const mbfile::Vec3d& rpy) {
    return Transform(Rotation(SpaceRotationSequence, rpy[0], XAxis, rpy[1], YAxis, rpy[2], ZAxis),
                     toVec3(xyz));
}

// Pose of a link relative to the root track frame with every joint at zero: the chain of joint
// origins (straight track, local track frames at their x offsets).
Transform nominalPose(const mbfile::ModelFile& f, const std::string& link) {
    for (const auto& [name, j] : f.joints)
        if (j.child == link) return nominalPose(f, j.parent) * urdfTransform(j.xyz_m, j.rpy_rad);
    return Transform();  // the root
}

}  // namespace

void Impl::build(const mbfile::ModelFile& f) {
    // reset everything derived from an earlier build (the Force/Motion elements die with system)
    contacts.clear();
    coords.clear();
    maxwell.clear();
    shared.contactQuantities = nullptr;
    forces.reset();
    matter.reset();
    system.reset();
    state = State();
    level = MobilizedBody();
    trackMobods.clear();
    bodyOf.clear();
    offsetOf.clear();
    jointMobod.clear();
    massive.clear();
    kinNodes.clear();
    numFree = 0;
    // the parameter set's keys the model needs beyond its file (named in the error if missing)
    shared.g = shared.params.value("g_m_per_s2");
    shared.mu = shared.params.value("mu");
    shared.cContact_N_s_per_m =
        shared.params.has("c_contact_N_s_per_m") ? shared.params.value("c_contact_N_s_per_m") : 0.0;
    if (!(shared.cContact_N_s_per_m >= 0) || !std::isfinite(shared.cContact_N_s_per_m))
        throw InputError(shared.params.source,
                         shared.params.lines.count("c_contact_N_s_per_m")
                             ? shared.params.lines.at("c_contact_N_s_per_m")
                             : 0,
                         "parameter 'c_contact_N_s_per_m' must be zero or positive and finite for "
                         "the multibody model, got " +
                             formatNumber("%g", shared.cContact_N_s_per_m) +
                             " (viscous vertical damping of each wheel's contact, N s/m)");
    shared.G_Pa = shared.params.value("G_Pa");
    system = std::make_unique<MultibodySystem>();
    matter = std::make_unique<SimbodyMatterSubsystem>(*system);
    forces = std::make_unique<GeneralForceSubsystem>(*system);

    // every mobilizer for bodyKinematics(), as it is made
    using Kind = KinNode::Kind;
    using Prescribed = KinNode::Prescribed;
    auto node = [this](const MobilizedBody& mob, Kind kind, const Transform& X_PF,
                       const Transform& X_BM,
                       const Motion::Custom::Implementation* motion = nullptr,
                       Prescribed prescribed = Prescribed::None) -> KinNode& {
        KinNode n;
        n.kind = kind;
        n.mob = mob;
        n.X_PF = X_PF;
        n.X_MB = ~X_BM;
        n.motion = motion;
        n.prescribed = prescribed;
        kinNodes.push_back(n);
        return kinNodes.back();
    };
    // Track frames.
    level = MobilizedBody::Planar(matter->updGround(), Body::Massless());
    {
        auto* pathMotion = new PathMotion(&shared, matter.get(), level.getMobilizedBodyIndex());
        Motion::Custom(level, pathMotion);
        node(level, Kind::Planar, Transform(), Transform(), pathMotion, Prescribed::Velocity);
    }
    trackMobods.push_back(level);
    const Rotation zToX(Pi / 2, YAxis);  // F's z axis along the parent's x axis
    // Straight track (no curvature in the program): the local track frames are the centre frame
    // shifted along x (welds, no prescribed motion: fewer bodies, cheaper). In a curve each local
    // frame sits on the arc (offset Planar) and is rolled about its own x axis. Without cant
    // anywhere in the program the centre frame is the level frame itself (its roll is zero
    // throughout: no roll body).
    MobilizedBody centreRoll = level;
    for (const auto& tf : f.trackFrames) {
        if (tf.x_m == 0 && (curved || canted)) {
            centreRoll =
                MobilizedBody::Pin(level, Transform(zToX), Body::Massless(), Transform(zToX));
            auto* roll = new RollMotion(&shared, 0.0);
            Motion::Custom(centreRoll, roll);
            node(centreRoll, Kind::Pin, Transform(zToX), Transform(zToX), roll,
                 Prescribed::Position);
            trackMobods.push_back(centreRoll);
        }
    }
    for (const auto& tf : f.trackFrames) {
        if (tf.x_m == 0) {
            bodyOf[tf.link] = centreRoll;
            continue;
        }
        if (!curved) {  // a frame of the centre's body: no weld body (cheaper evaluations)
            bodyOf[tf.link] = centreRoll;
            offsetOf[tf.link] = Transform(Vec3(tf.x_m, 0, 0));
            continue;
        }
        MobilizedBody::Planar off(level, Body::Massless());
        auto* offset = new OffsetMotion(&shared, tf.x_m);
        Motion::Custom(off, offset);
        node(off, Kind::Planar, Transform(), Transform(), offset, Prescribed::Position);
        trackMobods.push_back(off);
        MobilizedBody::Pin roll(off, Transform(zToX), Body::Massless(), Transform(zToX));
        auto* rolled = new RollMotion(&shared, tf.x_m);
        Motion::Custom(roll, rolled);
        node(roll, Kind::Pin, Transform(zToX), Transform(zToX), rolled, Prescribed::Position);
        trackMobods.push_back(roll);
        bodyOf[tf.link] = roll;
    }
    // Links and joints (parents first). Joints to track frames are replaced by the track chain.
    // Consecutive revolute joints through massless links that no element refers to are fused
    // into one Universal (2 axes) or Gimbal (3 axes) mobilizer: same kinematics (body-fixed
    // sequence of the joint axes), fewer bodies, faster (docs/multibody-model.md).
    std::set<std::string> referenced;
    for (const auto& e : f.springs) referenced.insert({e.body1, e.body2});
    for (const auto& e : f.torsions) referenced.insert({e.body1, e.body2});
    for (const auto& e : f.loads) referenced.insert(e.body);
    for (const auto& e : f.contacts) referenced.insert({e.wheelset, e.axleBox, e.track});
    auto unit = [](const mbfile::Vec3d& a) { return UnitVec3(toVec3(a)).asVec3(); };
    auto fusableNext = [&](const std::string& link,
                           mbfile::JointType type =
                               mbfile::JointType::Revolute) -> const mbfile::Joint* {
        const mbfile::Link& L = f.links.at(link);
        if (!L.massless || referenced.count(link) || L.childJoints.size() != 1) return nullptr;
        const mbfile::Joint& nj = f.joints.at(L.childJoints[0]);
        if (nj.type != type) return nullptr;
        for (int i = 0; i < 3; ++i)
            if (nj.xyz_m[i] != 0 || nj.rpy_rad[i] != 0) return nullptr;
        return &nj;
    };
    std::set<std::string> consumed;
    struct SelfWeight {
        std::string link;
        mbfile::Vec3d com_m;
        double mass_kg;
    };
    std::vector<SelfWeight> selfWeights;
    for (const auto& jn : f.jointOrder) {
        if (consumed.count(jn)) continue;
        const mbfile::Joint& j = f.joints.at(jn);
        if (f.trackFrame(j.child)) continue;
        std::vector<const mbfile::Joint*> chain{&j};
        if (j.type == mbfile::JointType::Revolute) {
            const Vec3 a1 = unit(j.axis);
            if (const mbfile::Joint* j2 = fusableNext(j.child);
                j2 && std::abs(dot(a1, unit(j2->axis))) < 1e-12) {
                chain.push_back(j2);
                const Vec3 a3 = cross(a1, unit(j2->axis));
                if (const mbfile::Joint* j3 = fusableNext(j2->child);
                    j3 && dot(a3, unit(j3->axis)) > 1 - 1e-12)
                    chain.push_back(j3);
            }
        } else if (j.type == mbfile::JointType::Prismatic) {
            if (const mbfile::Joint* j2 = fusableNext(j.child, mbfile::JointType::Prismatic);
                j2 && std::abs(dot(unit(j.axis), unit(j2->axis))) < 1e-12)
                chain.push_back(j2);
        }
        const std::string child = chain.back()->child;
        const mbfile::Link& l = f.links.at(child);
        MobilizedBody& parent = bodyOf.at(j.parent);
        Body body = Body::Massless();
        if (!l.massless) {
            const Rotation R_LC(SpaceRotationSequence, l.comRpy_rad[0], XAxis, l.comRpy_rad[1],
                                YAxis, l.comRpy_rad[2], ZAxis);
            const Inertia Ic =
                Inertia(Mat33(l.ixx, l.ixy, l.ixz, l.ixy, l.iyy, l.iyz, l.ixz, l.iyz, l.izz))
                    .reexpress(~R_LC);
            const Inertia Io = Ic.shiftFromMassCenter(toVec3(l.com_m), l.mass_kg);
            body = Body::Rigid(MassProperties(l.mass_kg, toVec3(l.com_m), Io));
            massive.push_back(child);
            selfWeights.push_back({child, l.com_m, l.mass_kg});
        }
        const Transform X_PJ = frameIn(j.parent) * urdfTransform(j.xyz_m, j.rpy_rad);
        MobilizedBody mob;
        if (chain.size() > 1 && j.type == mbfile::JointType::Prismatic) {
            auto* pair = new TranslationPair(*matter, unit(j.axis), unit(chain[1]->axis));
            mob = MobilizedBody::Custom(parent, pair, X_PJ, body, Transform());
            node(mob, Kind::TranslationPair, X_PJ, Transform()).custom = pair;
        } else if (chain.size() > 1) {
            const Vec3 a1 = unit(chain[0]->axis), a2 = unit(chain[1]->axis), a3 = cross(a1, a2);
            Mat33 cols;
            for (int i = 0; i < 3; ++i) {
                cols(i, 0) = a1[i];
                cols(i, 1) = a2[i];
                cols(i, 2) = a3[i];
            }
            const Transform X_JF(Rotation(cols, true));
            if (chain.size() == 2) {
                mob = MobilizedBody::Universal(parent, X_PJ * X_JF, body, X_JF);
                node(mob, Kind::Universal, X_PJ * X_JF, X_JF);
            } else {
                mob = MobilizedBody::Gimbal(parent, X_PJ * X_JF, body, X_JF);
                node(mob, Kind::Gimbal, X_PJ * X_JF, X_JF);
            }
        } else if (j.type == mbfile::JointType::Fixed) {
            mob = MobilizedBody::Weld(parent, X_PJ, body, Transform());
            node(mob, Kind::Weld, X_PJ, Transform());
        } else {
            const UnitVec3 axis(toVec3(j.axis));
            if (j.type == mbfile::JointType::Revolute) {
                const Transform X_JF(Rotation(axis, ZAxis));
                mob = MobilizedBody::Pin(parent, X_PJ * X_JF, body, X_JF);
                node(mob, Kind::Pin, X_PJ * X_JF, X_JF);
            } else {
                const Transform X_JF(Rotation(axis, XAxis));
                mob = MobilizedBody::Slider(parent, X_PJ * X_JF, body, X_JF);
                node(mob, Kind::Slider, X_PJ * X_JF, X_JF);
            }
        }
        for (std::size_t k = 0; k < chain.size(); ++k) {
            if (chain[k]->type != mbfile::JointType::Fixed)
                jointMobod[chain[k]->name] = JointRef{mob, static_cast<int>(k)};
            consumed.insert(chain[k]->name);
        }
        bodyOf[child] = mob;
    }
    // Forces. Gravity (ground -z) is each massive link's weight at its mass centre, a load of
    // the suspension element: the same force and potential as Simbody's Force::Gravity, without
    // its per-body handle queries over every body, massless ones included (4 % of an evaluation).
    std::vector<SpringEl> springs;
    for (const auto& e : f.springs) {
        SpringEl el;
        el.b1 = bodyOf.at(e.body1);
        el.b2 = bodyOf.at(e.body2);
        el.point1 = frameIn(e.body1) * toVec3(e.point1);
        el.point2 = frameIn(e.body2) * toVec3(e.point2);
        el.k = toVec3(e.stiffness);
        el.c = toVec3(e.damping);
        el.f0 = toVec3(e.preload);
        el.trackAxes = !e.axes.empty();
        if (el.trackAxes) {
            el.axes = bodyOf.at(e.axes);
            // the nominal offset of the two points in the track frame's axes (all joints at 0)
            const Transform X1 = nominalPose(f, e.body1), X2 = nominalPose(f, e.body2),
                            XA = nominalPose(f, e.axes);
            el.d0 = ~XA.R() * (X2 * toVec3(e.point2) - X1 * toVec3(e.point1));
        }
        el.kSeries = toVec3(e.seriesStiffness);
        springs.push_back(el);
    }
    std::vector<TorsionEl> torsions;
    for (const auto& e : f.torsions)
        torsions.push_back({bodyOf.at(e.body1), bodyOf.at(e.body2),
                            UnitVec3(toVec3(e.axis)).asVec3(), e.stiffness, e.damping});
    std::vector<LoadEl> loads;
    for (const auto& e : f.loads)
        loads.push_back({bodyOf.at(e.body), frameIn(e.body) * toVec3(e.point), e.mass_kg,
                         e.centrifugal, level});
    for (const auto& w : selfWeights)
        loads.push_back({bodyOf.at(w.link), toVec3(w.com_m), w.mass_kg, false, level});
    auto* suspension = new SuspensionForce(&shared, forces.get(), springs, torsions, loads);
    Force::Custom(*forces, suspension);
    contacts.clear();
    for (std::size_t i = 0; i < f.contacts.size(); ++i) {
        const auto& c = f.contacts[i];
        double x = 0;  // its track frame's x ahead of the centre
        for (const auto& tf : f.trackFrames)
            if (tf.link == c.track) x = tf.x_m;
        ContactEl el;
        el.wheelset = bodyOf.at(c.wheelset);
        el.axleBox = bodyOf.at(c.axleBox);
        el.track = bodyOf.at(c.track);
        el.X_BT = frameIn(c.track);
        el.r0 = c.nominalRadius_m;
        el.x_m = x;
        el.index = static_cast<int>(i);
        el.name = c.name;
        contacts.push_back(el);
    }
    if (!contacts.empty()) {
        if (!shared.table)
            throw InputError(f.path, f.contacts.front().line,
                             "wheel_rail_contact elements need a contact table");
        auto* element = new WheelRailForce(&shared, contacts);
        Force::Custom(*forces, element);  // the subsystem owns the element
        shared.contactQuantities = element;
    }
    shared.lastContacts.assign(2 * contacts.size(), WheelContactOutput{});

    system->realizeTopology();
    state = system->getDefaultState();
    system->realizeModel(state);
    // the mobilizers' places in the state, in body order (parents first)
    for (KinNode& n : kinNodes) {
        n.parent = n.mob.getParentMobilizedBody().getMobilizedBodyIndex();
        n.q0 = n.mob.getFirstQIndex(state);
        n.u0 = n.mob.getFirstUIndex(state);
        n.n = n.mob.getNumU(state);
        if (n.mob.getNumQ(state) != n.n)
            throw std::logic_error("multibody model: a mobilizer with nq != nu");
    }
    std::sort(kinNodes.begin(), kinNodes.end(), [](const KinNode& a, const KinNode& b) {
        return a.mob.getMobilizedBodyIndex() < b.mob.getMobilizedBodyIndex();
    });
    for (std::size_t i = 0; i < kinNodes.size(); ++i)
        if (kinNodes[i].mob.getMobilizedBodyIndex() != static_cast<int>(i + 1))
            throw std::logic_error("multibody model: a body without its mobilizer's kinematics");
    kinX.assign(kinNodes.size() + 1, Transform());
    kinV.assign(kinNodes.size() + 1, SpatialVec(Vec3(0), Vec3(0)));

    // The state: the file's coordinates in file order (a coordinate and its rate, or a spin
    // perturbation), then the Maxwell elements' damper displacements.
    layout = StateLayout();
    coords.clear();
    std::map<std::string, int> mapped;  // joint -> line of its coordinate
    for (const auto& c : f.coordinates) {
        if (mapped.count(c.joint))
            throw InputError(f.path, c.line,
                             "<coordinate name=\"" + c.name + "\">: joint '" + c.joint +
                                 "' is the joint of the coordinate of line " +
                                 std::to_string(mapped[c.joint]) + " too");
        mapped[c.joint] = c.line;
        const mbfile::Joint& j = f.joints.at(c.joint);
        CoordMap m;
        m.name = c.name;
        m.spin = c.spin;
        m.spinRadius_m = c.spinRadius_m;
        if (c.spin && j.type != mbfile::JointType::Revolute)
            throw InputError(f.path, c.line,
                             "<coordinate name=\"" + c.name +
                                 "\">: a spin coordinate needs a "
                                 "revolute (continuous) joint, '" +
                                 c.joint + "' is not one");
        m.state = c.spin ? layout.addFirstOrder(c.name, "rad/s")
                         : layout.addCoordinate(
                               c.name, j.type == mbfile::JointType::Prismatic ? "m" : "rad");
        const JointRef& jr = jointMobod.at(c.joint);
        m.qi = QIndex(jr.mob.getFirstQIndex(state) + jr.k);
        m.ui = UIndex(jr.mob.getFirstUIndex(state) + jr.k);
        m.joint = c.joint;
        if (c.yawRelativeToCentre) m.yawOffsetX = f.chainRoot(f.joints.at(c.joint).child).x_m;
        coords.push_back(m);
    }
    for (const auto& [jn, jr] : jointMobod) {
        if (!mapped.count(jn))
            throw InputError(f.path, 0,
                             "<joint name=\"" + jn +
                                 "\">: its coordinate is not mapped to a state (add "
                                 "<coordinate name=... joint=\"" +
                                 jn + "\"/>)");
    }
    maxwell.clear();
    {
        int k = 0;
        for (const auto& e : f.springs)
            for (int i = 0; i < 3; ++i)
                if (e.seriesStiffness[i] > 0) {
                    MaxwellState x;
                    x.state = layout.addFirstOrder(e.name + "_" + "xyz"[i] + "_damper", "m");
                    x.zi = ZIndex(suspension->z0() + k++);
                    maxwell.push_back(x);
                }
    }
    for (const auto& c : f.contacts) {
        WheelsetInfo w;
        w.name = c.name;
        w.lateral = layout.findCoordinate(c.lateral);
        w.yaw = layout.findCoordinate(c.yaw);
        w.wheels = {c.wheels[0], c.wheels[1]};
        for (const CoordMap& m : coords)
            if (m.name == c.yaw) w.radialYawLever_m = m.yawOffsetX;
        w.x_m = contacts[layout.wheelsets.size()].x_m;  // its track frame's x (same order)
        layout.wheelsets.push_back(w);
    }
    numFree = static_cast<int>(jointMobod.size());
}

Transform Impl::frameIn(const std::string& link) const {
    const auto it = offsetOf.find(link);
    return it == offsetOf.end() ? Transform() : it->second;
}

RelativeHeading Impl::headingOf(const CoordMap& c, double t) const {
    // the centre's own frame (x = 0, every coordinate but a yaw): no relative heading
    if (c.yawOffsetX == 0) return RelativeHeading{};
    return relativeHeading(shared.program, t, c.yawOffsetX);
}

void Impl::setState(double t, const StateVector& y, bool zeroSpinAngles, bool prescribe) {
    if (y.size() != layout.size())
        throw InputError(path, 0,
                         "a state of " + std::to_string(y.size()) + " values for a model of " +
                             std::to_string(layout.size()) + " states");
    state.setTime(t);
    const TrackKinematics k = trackKinematics(shared.program, t);
    // the state's vectors fetched once (each upd call invalidates the stages that depend on it)
    Vector& q = state.updQ();
    Vector& u = state.updU();
    level.setQToFitTransform(state, Transform());
    for (const CoordMap& c : coords) {
        if (c.spin) {
            if (zeroSpinAngles) q[c.qi] = 0;
            u[c.ui] = k.V / c.spinRadius_m + y[c.state];
        } else {
            const RelativeHeading h = headingOf(c, t);
            q[c.qi] = y[c.state] + h.value;
            u[c.ui] = y[c.state + 1] + h.dot;
        }
    }
    if (!maxwell.empty()) {
        Vector& z = forces->updZ(state);
        for (const MaxwellState& x : maxwell) z[x.zi] = y[x.state];
    }
    if (prescribe) system->prescribe(state);
}

namespace {
// Rotation by angle a about z, [c -s 0; s c 0; 0 0 1]: Simbody's Rotation(a, ZAxis) from its
// matrix (inlined into a flattened function, that constructor's strided row views trip GCC's
// -Warray-bounds under the sanitizer build)
Rotation rotationAboutZ(double a) {
    const double s = std::sin(a), c = std::cos(a);
    return Rotation(Mat33(c, -s, 0, s, c, 0, 0, 0, 1), true);
}
}  // namespace

BOGIE_FLATTEN void Impl::bodyKinematics() const {
    using Kind = KinNode::Kind;
    const Vector& Q = state.getQ();
    const Vector& U = state.getU();
    kinX[0] = Transform();
    kinV[0] = SpatialVec(Vec3(0), Vec3(0));
    for (std::size_t i = 0; i < kinNodes.size(); ++i) {
        const KinNode& n = kinNodes[i];
        Real q[3] = {0, 0, 0}, u[3] = {0, 0, 0};
        for (int k = 0; k < n.n; ++k) {
            q[k] = Q[n.q0 + k];
            u[k] = U[n.u0 + k];
        }
        // a track frame's q and u as System::prescribe() sets them (u = qdot for these kinds)
        if (n.prescribed == KinNode::Prescribed::Position) {
            n.motion->calcPrescribedPosition(state, n.n, q);
            n.motion->calcPrescribedPositionDot(state, n.n, u);
        } else if (n.prescribed == KinNode::Prescribed::Velocity) {
            n.motion->calcPrescribedVelocity(state, n.n, u);
        }
        // X_FM and V_FM (M's angular velocity and its origin's velocity in F, F's axes)
        Transform X_FM;
        Vec3 w_FM(0), v_FM(0);
        switch (n.kind) {
            case Kind::Planar:
                X_FM = Transform(rotationAboutZ(q[0]), Vec3(q[1], q[2], 0));
                w_FM = Vec3(0, 0, u[0]);
                v_FM = Vec3(u[1], u[2], 0);
                break;
            case Kind::Pin:
                X_FM = Transform(rotationAboutZ(q[0]));
                w_FM = Vec3(0, 0, u[0]);
                break;
            case Kind::Slider:
                X_FM = Transform(Vec3(q[0], 0, 0));
                v_FM = Vec3(u[0], 0, 0);
                break;
            case Kind::Universal: {  // body-fixed x then y, u = qdot
                X_FM = Transform(Rotation(BodyRotationSequence, q[0], XAxis, q[1], YAxis));
                const double s0 = std::sin(q[0]), c0 = std::cos(q[0]);
                w_FM = Vec3(u[0], c0 * u[1], s0 * u[1]);
                break;
            }
            case Kind::Gimbal: {  // body-fixed x, y, z, u = qdot
                X_FM = Transform(
                    Rotation(BodyRotationSequence, q[0], XAxis, q[1], YAxis, q[2], ZAxis));
                const double s0 = std::sin(q[0]), c0 = std::cos(q[0]);
                const double s1 = std::sin(q[1]), c1 = std::cos(q[1]);
                w_FM =
                    Vec3(u[0] + s1 * u[2], c0 * u[1] - s0 * c1 * u[2], s0 * u[1] + c0 * c1 * u[2]);
                break;
            }
            case Kind::Weld:
                break;
            case Kind::TranslationPair:  // the mobilizer's own X_FM(q) and V_FM = H u
                X_FM = n.custom->calcMobilizerTransformFromQ(state, n.n, q);
                v_FM = n.custom->multiplyByHMatrix(state, n.n, u)[1];
                break;
        }
        const Transform& X_GP = kinX[static_cast<std::size_t>(n.parent)];
        const SpatialVec& V_GP = kinV[static_cast<std::size_t>(n.parent)];
        const Transform X_GF = X_GP * n.X_PF;
        const Transform X_GM = X_GF * X_FM;
        const Transform X_GB = X_GM * n.X_MB;
        const Vec3 w_GB = V_GP[0] + X_GF.R() * w_FM;
        // M's origin moves with the parent (F fixed in it) and by v_FM; B's origin with M
        const Vec3 v_GM = V_GP[1] + V_GP[0] % (X_GM.p() - X_GP.p()) + X_GF.R() * v_FM;
        kinX[i + 1] = X_GB;
        kinV[i + 1] = SpatialVec(w_GB, v_GM + w_GB % (X_GB.p() - X_GM.p()));
    }
}

void Impl::readDerivatives(StateVector& ydot) const {
    if (ydot.size() != layout.size()) ydot.resize(layout.size());
    const TrackKinematics k = trackKinematics(shared.program, state.getTime());
    const Vector& u = state.getU();
    const Vector& udot = state.getUDot();
    for (const CoordMap& c : coords) {
        if (c.spin) {
            ydot[c.state] = udot[c.ui] - k.Vdot / c.spinRadius_m;
        } else {
            const RelativeHeading h = headingOf(c, state.getTime());
            ydot[c.state] = u[c.ui] - h.dot;
            ydot[c.state + 1] = udot[c.ui] - h.ddot;
        }
    }
    if (!maxwell.empty()) {
        const Vector& zdot = forces->getZDot(state);
        for (const MaxwellState& x : maxwell) ydot[x.state] = zdot[x.zi];
    }
}

void Impl::readState(const State& s, StateVector& y) const {
    if (y.size() != layout.size()) y.resize(layout.size());
    const TrackKinematics k = trackKinematics(shared.program, s.getTime());
    for (const CoordMap& c : coords) {
        if (c.spin) {
            y[c.state] = s.getU()[c.ui] - k.V / c.spinRadius_m;
        } else {
            const RelativeHeading h = headingOf(c, s.getTime());
            y[c.state] = s.getQ()[c.qi] - h.value;
            y[c.state + 1] = s.getU()[c.ui] - h.dot;
        }
    }
    for (const MaxwellState& x : maxwell) y[x.state] = forces->getZ(s)[x.zi];
}

void Impl::checkDerailment(const State& s) const {
    if (contacts.empty()) return;
    const double limit = shared.table->wheelsetLimit_m();
    system->realize(s, Stage::Position);
    for (const ContactEl& c : contacts) {
        const Transform X_TA =
            ~(c.track.getBodyTransform(s) * c.X_BT) * c.axleBox.getBodyTransform(s);
        double y = X_TA.p()[1];
        if (shared.program.irregularity) {  // relative to the rail it is farther from
            const double yl = y - shared.program.railUnder(s.getTime(), c.x_m, 0).y_m;
            const double yr = y - shared.program.railUnder(s.getTime(), c.x_m, 1).y_m;
            y = std::abs(yl) > std::abs(yr) ? yl : yr;
        }
        if (!(std::abs(y) < limit)) {
            std::ostringstream m;
            m << "derailment: " << c.name << " wheelset lateral displacement " << y * 1e3
              << " mm reached the contact table limit +-" << limit * 1e3 << " mm";
            DerailmentError e(y, limit, m.str());
            e.setContext(s.getTime(), c.name);
            throw e;
        }
    }
}

}  // namespace mb

// ---- MultibodyModel ---------------------------------------------------------------------------

struct MultibodyModel::Impl : mb::Impl {};

MultibodyModel::MultibodyModel(const std::string& modelFile, BogieParameters params,
                               std::shared_ptr<const RsgeoTable> table)
    : MultibodyModel(modelFile, std::move(params), std::move(table), Options{}) {}

MultibodyModel::MultibodyModel(const std::string& modelFile, BogieParameters params,
                               std::shared_ptr<const RsgeoTable> table, Options options)
    : m(std::make_unique<Impl>()) {
    m->path = mbfile::resolveModelPath(modelFile);
    m->shared.params = std::move(params);
    m->shared.table = std::move(table);
    m->shared.options = options;
    m->file = mbfile::readModelFile(m->path, m->shared.params);
    if (m->file.contacts.empty() && options.requireWheelsets)
        throw InputError(
            m->path, m->file.robotLine,
            "<robot>: no <wheel_rail_contact>: a vehicle model needs its wheelsets "
            "on the rails; add one element per wheelset (see models/cooperrider.urdf)");
    try {
        m->build(m->file);
    } catch (const SimTK::Exception::Base& e) {
        // Anything Simbody itself rejects (a body or joint it cannot represent) is an error in the
        // model file: report it as such instead of letting a Simbody exception escape.
        throw InputError(m->path, 0,
                         std::string("Simbody rejected the model: ") + e.getMessage() +
                             " (check the links' <inertial> and the joints)");
    }
}

MultibodyModel::~MultibodyModel() = default;

void MultibodyModel::setProgram(const OperatingProgram& program) {
    m->shared.program = program;
    ++m->shared.programVersion;
    const bool curved = program.layout
                            ? program.layout->isCurved()
                            : program.start.curvature_per_m != 0 || program.radiusRate_m_per_s != 0;
    // (a layout's isCurved() includes its cant)
    const bool canted = program.layout ? curved
                                       : program.start.superelevation_rad != 0 ||
                                             program.superelevationRate_rad_per_s != 0;
    if (curved != m->curved || canted != m->canted) {  // rebuild the track-frame topology
        m->curved = curved;
        m->canted = canted;
        const mbfile::ModelFile f = m->file;
        m->build(f);
    }
}
const OperatingProgram& MultibodyModel::program() const { return m->shared.program; }
const std::string& MultibodyModel::modelFile() const { return m->path; }

double MultibodyModel::derailmentLimit_m() const {
    return m->shared.table ? m->shared.table->wheelsetLimit_m()
                           : std::numeric_limits<double>::infinity();
}

const StateLayout& MultibodyModel::layout() const { return m->layout; }

void MultibodyModel::rhs(double t, const StateVector& y, StateVector& ydot) {
    checkWheelsetsInTable(t, y, m->layout, derailmentLimit_m(), &m->shared.program);
    m->setState(t, y, true);
    m->system->realize(m->state, SimTK::Stage::Acceleration);
    m->readDerivatives(ydot);
}

void MultibodyModel::evaluateContacts(double t, const StateVector& y, ContactOutput& out) {
    checkWheelsetsInTable(t, y, m->layout, derailmentLimit_m(), &m->shared.program);
    // The contact element's quantities need the bodies' poses and velocities only: from the
    // mobilizers' own kinematics (no Simbody realization: a Position and a Velocity realization
    // cost about half a right-hand-side evaluation).
    m->setState(t, y, true, false);
    if (m->shared.contactQuantities) {
        m->bodyKinematics();
        m->shared.contactQuantities->evaluateQuantities(m->state, m->kinX, m->kinV);
    }
    out = m->shared.lastContacts;
}

int MultibodyModel::numFreeMobilities() const { return m->numFree; }
int MultibodyModel::numCoordinates() const { return m->state.getNQ(); }
int MultibodyModel::numMobilities() const { return m->state.getNU(); }
int MultibodyModel::numAuxiliaryStates() const { return m->state.getNZ(); }

std::vector<MultibodyModel::BodyInfo> MultibodyModel::bodies() const {
    std::vector<BodyInfo> out;
    for (const auto& name : m->massive) {
        const SimTK::MobilizedBody& b = m->bodyOf.at(name);
        const SimTK::MassProperties& mp = b.getDefaultMassProperties();
        BodyInfo i;
        i.name = name;
        i.mass_kg = mp.getMass();
        const SimTK::Vec3 c = mp.getMassCenter();
        i.com_m = {c[0], c[1], c[2]};
        const SimTK::Inertia Ic = mp.calcCentralInertia();
        const SimTK::Vec3 d = Ic.getMoments();
        i.inertia_kg_m2 = {d[0], d[1], d[2]};
        out.push_back(i);
    }
    return out;
}

std::string spinAngleColumn(const std::string& coordinate) {
    // beta_f -> spin_f_rad (the report's names); ws1_beta -> ws1_spin_rad; NAME -> NAME_spin_rad
    if (coordinate.rfind("beta_", 0) == 0) return "spin_" + coordinate.substr(5) + "_rad";
    const std::string suffix = "_beta";
    if (coordinate.size() > suffix.size() &&
        coordinate.compare(coordinate.size() - suffix.size(), suffix.size(), suffix) == 0)
        return coordinate.substr(0, coordinate.size() - suffix.size()) + "_spin_rad";
    return coordinate + "_spin_rad";
}

std::vector<std::string> MultibodyModel::extraColumns() const {
    std::vector<std::string> c;
    for (const auto& x : m->coords)
        if (x.spin) c.push_back(spinAngleColumn(x.name));
    return c;
}

::Eigen::VectorXd MultibodyModel::generalizedForces(double t, const StateVector& y) {
    using namespace SimTK;
    m->setState(t, y, true);
    m->system->realize(m->state, Stage::Acceleration);
    const Vector& mobF = m->system->getMobilityForces(m->state, Stage::Dynamics);
    const Vector_<SpatialVec>& bodyF = m->system->getRigidBodyForces(m->state, Stage::Dynamics);
    Vector knownUdot(m->state.getNU(), 0.0);
    for (const MobilizedBody& tb : m->trackMobods) {
        for (int i = 0; i < tb.getNumU(m->state); ++i) {
            const int ui = tb.getFirstUIndex(m->state) + i;
            knownUdot[ui] = m->state.getUDot()[ui];
        }
    }
    Vector residual;
    m->matter->calcResidualForceIgnoringConstraints(m->state, mobF, bodyF, knownUdot, residual);
    ::Eigen::VectorXd Q(static_cast<int>(m->coords.size()));
    for (std::size_t k = 0; k < m->coords.size(); ++k)
        Q[static_cast<int>(k)] = -residual[m->coords[k].ui];
    return Q;
}

::Eigen::VectorXd MultibodyModel::massDiagonal(double t, const StateVector& y) {
    using namespace SimTK;
    m->setState(t, y, true);
    m->system->realize(m->state, Stage::Position);
    Matrix M;
    m->matter->calcM(m->state, M);
    ::Eigen::VectorXd d(static_cast<int>(m->coords.size()));
    for (std::size_t k = 0; k < m->coords.size(); ++k)
        d[static_cast<int>(k)] = M(m->coords[k].ui, m->coords[k].ui);
    return d;
}

StateVector MultibodyModel::kineticEnergyWeights() const {
    if (!m->kineticWeights) {
        // The mass matrix depends on the state only through the small rotations: the centred
        // state's diagonal is the weight (the same for straight and curved track topologies).
        const ::Eigen::VectorXd d =
            const_cast<MultibodyModel*>(this)->massDiagonal(0, StateVector::Zero(m->layout.size()));
        StateVector w = StateVector::Zero(m->layout.size());
        for (std::size_t k = 0; k < m->coords.size(); ++k) {
            const mb::CoordMap& c = m->coords[k];
            w[c.spin ? c.state : m->layout[c.state].partner] = d[static_cast<int>(k)];
        }
        m->kineticWeights = w;
    }
    return *m->kineticWeights;
}

double MultibodyModel::energy(double t, const StateVector& y) {
    m->setState(t, y, true);
    m->system->realize(m->state, SimTK::Stage::Dynamics);
    return m->system->calcEnergy(m->state);
}

mb::Impl& multibodyImpl(MultibodyModel& model) { return model.impl(); }

double evaluateModelExpression(const std::string& expr, const BogieParameters& p) {
    return mbfile::evaluateExpression(expr, p);
}

}  // namespace bogie
