#pragma once
// Internals of the multibody model (Simbody types): shared by multibody_model.cpp and
// simbody_integrator.cpp only.

#include <Simbody.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bogie/models/multibody_model.h"
#include "model_file.h"

namespace bogie::mb {

/// Speed, curvature, superelevation and their time derivatives at t, x_m ahead of the bogie
/// centre (on a track layout: at s(t) + x; otherwise the same everywhere).
struct TrackKinematics {
    double V = 0, Vdot = 0;
    double kappa = 0, kappaDot = 0, kappaDDot = 0;
    double phi = 0, phiDot = 0, phiDDot = 0;
};
TrackKinematics trackKinematics(const OperatingProgram& p, double t, double x_m = 0);

/// Yaw of the level local track frame x_m ahead of the centre relative to the centre's [rad] and
/// its first two time derivatives: x kappa on a circular curve (and its radius ramp),
/// theta(s + x) - theta(s) on a layout.
struct RelativeHeading {
    double value = 0, dot = 0, ddot = 0;
};
RelativeHeading relativeHeading(const OperatingProgram& p, double t, double x_m);

/// The wheel/rail contact element's quantities without its forces: for a state realized through
/// Velocity, writes Shared::lastContacts exactly as the element's force evaluation would (the
/// outputs need no Dynamics realization).
class ContactQuantities {
  public:
    virtual ~ContactQuantities() = default;
    virtual void evaluateQuantities(const SimTK::State& s) const = 0;
    /// The same from body poses X_GB and spatial velocities V_GB in ground (indexed by
    /// MobilizedBodyIndex, Impl::bodyKinematics) instead of a realized state; s gives the time.
    virtual void evaluateQuantities(const SimTK::State& s,
                                    const std::vector<SimTK::Transform>& X_GB,
                                    const std::vector<SimTK::SpatialVec>& V_GB) const = 0;
};

/// One mobilizer as Impl::bodyKinematics sees it: the kind of its joint, its inboard frame F on
/// the parent and its outboard frame M on the body (X_MB = ~X_BM), where its q and u sit in the
/// Simbody state and, for a track frame, the motion that prescribes them.
struct KinNode {
    enum class Kind { Planar, Pin, Slider, Universal, Gimbal, Weld, TranslationPair };
    enum class Prescribed { None, Velocity, Position };
    Kind kind = Kind::Weld;
    SimTK::MobilizedBody mob;
    SimTK::Transform X_PF, X_MB;
    /// TranslationPair: its implementation (owned by the system), whose X_FM(q) and H u are used
    const SimTK::MobilizedBody::Custom::Implementation* custom = nullptr;
    Prescribed prescribed = Prescribed::None;
    const SimTK::Motion::Custom::Implementation* motion = nullptr;  ///< owned by the system
    int parent = 0;                                                 ///< MobilizedBodyIndex
    int q0 = 0, u0 = 0, n = 0;  ///< first q and u in the state and their number (q = u here)
};

/// Data the force and motion elements read at evaluation time (stable address inside Impl).
struct Shared {
    OperatingProgram program;
    BogieParameters params;
    double mu = 0, G_Pa = 0;        ///< friction and shear modulus (contact law), from params
    double cContact_N_s_per_m = 0;  ///< contact damping per wheel (params, optional; 0: none)
    std::shared_ptr<const RsgeoTable> table;
    MultibodyModel::Options options;
    double g = 0;
    mutable ContactOutput lastContacts;  ///< contact quantities of the last evaluation, per wheel
    /// The contact element (owned by the force subsystem; null without contacts).
    const ContactQuantities* contactQuantities = nullptr;
    /// Force evaluations (realizations through Dynamics: one per right-hand-side evaluation;
    /// Simbody caches, so a realization of an already realized state does not count).
    mutable long forceEvaluations = 0;
    /// Incremented by every MultibodyModel::setProgram (elements that cache by time forget).
    long programVersion = 0;
};

struct SpringEl {
    SimTK::MobilizedBody b1, b2;
    SimTK::Vec3 point1, point2, k, c, f0;
    /// In the axes of `axes` (a track frame) instead of body1's: the spring then acts along fixed
    /// track axes, measures its deformation from the nominal offset d0 of its two points, and
    /// loads each body at its own point (the directional springs of a linear vehicle model).
    bool trackAxes = false;
    SimTK::MobilizedBody axes;
    SimTK::Vec3 d0{0};
    SimTK::Vec3 kSeries;  ///< Maxwell: series stiffness per component (0: plain damper)
    int firstZ = -1;      ///< index of its first damper-displacement z (Maxwell), else -1
    int slot1 = -1, slot2 = -1, slotAxes = -1;  ///< its bodies' slots in its force element
};
struct TorsionEl {
    SimTK::MobilizedBody b1, b2;
    SimTK::Vec3 axis;
    double k = 0, c = 0;
    int slot1 = -1, slot2 = -1;  ///< its bodies' slots in its force element
};
struct LoadEl {
    SimTK::MobilizedBody body;
    SimTK::Vec3 point;
    double mass = 0;
    bool centrifugal = false;
    SimTK::MobilizedBody level;
    int slot = -1, slotLevel = -1;  ///< its bodies' slots in its force element
};
struct ContactEl {
    SimTK::MobilizedBody wheelset, axleBox, track;
    SimTK::Transform X_BT;  ///< the local track frame in the body `track` (see Impl::offsetOf)
    double r0 = 0;
    double x_m =
        0;  ///< x of its local track frame ahead of the bogie centre (where its rails are read)
    int index = 0;  ///< wheelset index in the layout (its wheels are 2 index, 2 index + 1)
    std::string name;
    int slotWheelset = -1, slotAxleBox = -1, slotTrack = -1;  ///< slots in its force element
};

/// One coordinate of the model's state carried by one joint coordinate.
struct CoordMap {
    int state = 0;      ///< layout index of the coordinate (its rate is state + 1) or of beta
    bool spin = false;  ///< beta = u - V/r (first order)
    double spinRadius_m = 0;
    SimTK::QIndex qi;
    SimTK::UIndex ui;
    double yawOffsetX = 0;  ///< x of the joint's local track frame (yaw relative to the centre)
    std::string joint;
    std::string name;
};

/// A Maxwell element's internal state: the damper displacement of one component, a z of the
/// Simbody state and a first-order state of the layout.
struct MaxwellState {
    int state = 0;  ///< layout index
    SimTK::ZIndex zi;
};

/// The mobilizer that carries a model-file joint, and which of its coordinates.
struct JointRef {
    SimTK::MobilizedBody mob;
    int k = 0;
};

struct Impl {
    std::string path;
    Shared shared;
    mbfile::ModelFile file;
    bool curved = false;  ///< track frames built for a curve (arc offsets) or straight track
    bool canted = false;  ///< the centre track frame rolled (cant somewhere in the program)
    std::unique_ptr<SimTK::MultibodySystem> system;
    std::unique_ptr<SimTK::SimbodyMatterSubsystem> matter;
    std::unique_ptr<SimTK::GeneralForceSubsystem> forces;
    SimTK::State state;  ///< work state of rhs() and friends
    SimTK::MobilizedBody level;
    std::vector<SimTK::MobilizedBody> trackMobods;       ///< prescribed track-frame mobilizers
    std::map<std::string, SimTK::MobilizedBody> bodyOf;  ///< by link name: the body carrying it
    /// Links that are a fixed frame of the body carrying them (straight track's local track
    /// frames, translations of the centre's along x: no body of their own), by name: X_BF.
    std::map<std::string, SimTK::Transform> offsetOf;
    std::map<std::string, JointRef> jointMobod;  ///< by joint name
    std::vector<std::string> massive;
    std::vector<CoordMap> coords;
    std::vector<MaxwellState> maxwell;
    std::vector<ContactEl> contacts;
    StateLayout layout;
    int numFree = 0;
    std::optional<StateVector> kineticWeights;  ///< cached MultibodyModel::kineticEnergyWeights()
    /// Every mobilizer in MobilizedBodyIndex order (kinNodes[i] carries body i + 1).
    std::vector<KinNode> kinNodes;
    mutable std::vector<SimTK::Transform> kinX;  ///< bodyKinematics' results (index 0: ground)
    mutable std::vector<SimTK::SpatialVec> kinV;

    /// (Re)builds the Simbody system for the model file (track topology by `curved`, `canted`).
    /// Force and motion elements keep a pointer to `shared`, so an Impl must not move after
    /// build().
    void build(const mbfile::ModelFile& f);
    /// Frame of link `link` in the body carrying it (bodyOf): identity unless it is in offsetOf.
    /// Only translations are folded, so a link's axes are its body's.
    SimTK::Transform frameIn(const std::string& link) const;
    /// Heading of coordinate c's local track frame relative to the centre's (zero unless c is a
    /// yaw measured from a frame ahead of or behind the centre).
    RelativeHeading headingOf(const CoordMap& c, double t) const;
    /// Sets the work state from the model's state and, if `prescribe`, prescribes the track
    /// frames (a Position realization).
    void setState(double t, const StateVector& y, bool zeroSpinAngles, bool prescribe = true);
    /// Pose X_GB and spatial velocity V_GB (angular, linear of the body origin; ground axes)
    /// of every body of the work state set by setState(..., prescribe = false), into kinX and
    /// kinV: forward kinematics of the mobilizers' own formulas (Simbody's definitions of
    /// Planar, Pin, Slider, Universal, Gimbal, Weld; TranslationPair), with the track frames'
    /// q and u from their motions. The output's contact quantities need these only: a Simbody
    /// Position and Velocity realization costs about half a right-hand-side evaluation. Agrees
    /// with Simbody's realization to round-off (tests/multibody: MultibodyContact.*).
    void bodyKinematics() const;
    /// State derivatives from the work state realized through Acceleration.
    void readDerivatives(StateVector& ydot) const;
    /// The model's state of a Simbody state, into y (sized by the caller or resized).
    void readState(const SimTK::State& s, StateVector& y) const;
    /// @throws DerailmentError if a wheelset of state s left the table.
    void checkDerailment(const SimTK::State& s) const;
};

}  // namespace bogie::mb

namespace bogie {
mb::Impl& multibodyImpl(MultibodyModel& model);
}
