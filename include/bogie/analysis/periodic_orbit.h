#pragma once
/// @file
/// Periodic orbits of an autonomous ODE y' = f(y; p) by single shooting, their Floquet multipliers,
/// and their pseudo-arclength continuation in the parameter p (for a vehicle: the speed, m/s).
///
/// Unknowns z = (y0, T, p): y0 a point of the orbit on the Poincare section y[k] = c (k the
/// section index, c its value; for a vehicle the leading wheelset's lateral displacement at its
/// equilibrium value, crossed outwards: y0 is where that wheelset passes the centre of its swing,
/// on the tread, far from the flange contact whose force jumps would make the start point a kink
/// of the flow), T the period [s], p the parameter. Equations (n + 2):
///   phi(y0, T; p) - y0 = 0   (n: the orbit closes; phi the flow of the ODE)
///   y0[k] - c = 0            (phase condition: y0 lies on the section)
///   tau . W (z - z_pred) = 0 (pseudo-arclength: the correction is normal to the tangent tau)
/// W is diagonal: 1 / (n scale_j^2) for the states (n of them, neutral ones aside: 0; an RMS of the
/// states relative to their scale,
/// e.g. their amplitude on the first orbit), 1 / pScale^2 for p, 0 for T. The arclength s is
/// measured in this norm.
///
/// Monitored states (all by default): Newton's unknowns are the monitored states of y0, T and p;
/// the others are set from them by the problem's project() before every flow, difference columns
/// included (bifurcation.h: a vehicle's undamped contact modes on their quasi-static manifold). The
/// equations, the Jacobian, the multipliers and the arclength are then those of the monitored
/// states (m of them) in place of n. Jacobian: the monodromy matrix M = d phi / d y0,
/// d phi / dT = f(phi(y0, T)), d phi / dp by one more flow. At a converged orbit (its multipliers,
/// its tangent) M comes from the problem's variational equations where it has them
/// (flowSensitivity: CVODES forward sensitivities for a vehicle integrated by BDF), its columns
/// split over the problem's workers (threads); Newton's chords and refreshed Jacobians, and
/// problems without them, difference m flows (step fdRelative x scale_j). Differences of an
/// adaptive integrator carry its error / step: measured on the report's bogie at 127-130 m/s,
/// the largest multiplier scatters by 2 % from point to point (1.145, 1.161, 1.182) where the
/// variational equations give 1.158, 1.158, 1.163. The corrector is a chord Newton with the
/// Jacobian of the last converged point (refreshed at the iterate when it stalls).
///
/// Floquet multipliers: the eigenvalues of the Poincare map's Jacobian on the section,
/// D = (I - f e_k^T / f_k) M restricted to the section's coordinates (all states but k; f =
/// f(phi)): the m - 1 non-trivial multipliers, the trivial one (1, along the flow) removed exactly
/// rather than guessed as M's eigenvalue nearest 1 (an error of M along the flow then reads as a
/// spurious multiplier near 1). M's eigenvalue nearest 1 is kept (OrbitPoint::trivial) as a measure
/// of M's error. The orbit is stable when every multiplier has |mu| < 1, those of neutral modes
/// (ContinuationSettings::neutral) aside.
///
/// Fold (saddle-node of cycles): the extreme p along the branch, declared once the branch has come
/// back from it by foldConfirm (so a fold is found only by following the branch past it). The
/// step length falls near a fold (dp/ds -> 0), so the extreme is located to the local spacing of
/// p; on a piecewise smooth flow the points near the fold also scatter, and the spread of p over
/// the points within foldConfirm of the extreme is reported with it (foldScatter). If every
/// step beyond the extreme fails down to dsMin (and the extreme lies foldConfirm or more from the
/// start), the end of the branch is reported as its fold (foldAtEnd).
/// Period doubling / torus (Neimark-Sacker) / branch point: the count of multipliers outside the
/// unit circle that are real and negative / complex / real and positive (without a fold between
/// the two points: p's sense along the tangent kept) changes between two points; reported between
/// them. A branch point's other branch is not followed.

#include <Eigen/Core>
#include <complex>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace bogie {

/// An autonomous ODE with a parameter, as shooting needs it.
class ShootingProblem {
  public:
    virtual ~ShootingProblem() = default;
    virtual int size() const = 0;
    /// yT = y(T) of y' = f(y; p), y(0) = y0. @throws std::exception (any) when it fails (e.g. a
    /// derailment): the corrector then takes a shorter step.
    virtual void flow(double p, const Eigen::VectorXd& y0, double T_s, Eigen::VectorXd& yT) = 0;
    virtual void rhs(double p, const Eigen::VectorXd& y, Eigen::VectorXd& f) = 0;
    /// The flow yT and its sensitivity S = (d yT / d y0) V along the columns of V (n x k, in the
    /// states' units) by the variational equations. False (nothing done) when the problem has
    /// none: the monodromy is then differenced from flows. @throws as flow().
    virtual bool flowSensitivity(double /*p*/, const Eigen::VectorXd& /*y0*/, double /*T_s*/,
                                 const Eigen::MatrixXd& /*V*/, Eigen::VectorXd& /*yT*/,
                                 Eigen::MatrixXd& /*S*/) {
        return false;
    }
    /// Sets the states that are not monitored (ContinuationSettings::monitored) from the
    /// monitored ones before every flow (e.g. onto a slow manifold). Default: leaves y alone.
    virtual void project(double /*p*/, Eigen::VectorXd& /*y*/) {}
};

struct OrbitPoint {
    double p = 0;
    double period_s = 0;
    Eigen::VectorXd y0;            ///< the orbit's point on the section
    Eigen::VectorXcd multipliers;  ///< non-trivial Floquet multipliers, by decreasing |mu|
    /// Per multiplier: its eigenvector lies mostly in the neutral states (settings.neutral).
    std::vector<bool> neutralMultiplier;
    /// M's eigenvalue nearest 1: 1 in theory, its distance from 1 a measure of M's error.
    std::complex<double> trivial;
    double maxAbsMultiplier = 0;  ///< largest |mu| of the non-trivial, non-neutral ones
    bool stable = false;          ///< every non-trivial, non-neutral |mu| < 1
    double residual = 0;          ///< max_j |phi_j - y0_j| / scale_j at the solution
    int iterations = 0;           ///< Newton iterations of its corrector
    double arclength = 0;         ///< s along the branch (the weighted norm above)
    Eigen::VectorXd tangent;      ///< unit tangent (y0, T, p), oriented along the branch
    bool corner = false;          ///< the tangent turned by more than 45 deg from the point before
};

struct BranchEvent {
    std::string kind;  ///< "fold", "period-doubling", "torus", "branch-point"
    double p = 0;      ///< where (fold: located; the others: the later point)
    double pBefore = 0;
    std::string description;
};

struct ContinuationSettings {
    int sectionIndex = 0;
    double sectionValue = 0;  ///< the section is y[sectionIndex] = sectionValue
    Eigen::VectorXd scale;    ///< per state, > 0 (e.g. the first orbit's half range)
    double pScale = 10;       ///< p unit of the arclength [p units]
    /// States that are Newton's unknowns (empty: all).
    std::vector<bool> monitored;
    /// States of modes without damping of their own (a vehicle: its undamped or nearly undamped
    /// contact and pitch modes, bifurcation.h). A multiplier whose eigenvector has more than half
    /// of its scaled norm in them lies on the unit circle by construction, up to the differences'
    /// error: it is reported, flagged, and does not decide stability (empty: none). Neutral
    /// states are solved for but weigh nothing in the arclength and in the convergence tests
    /// (their periodicity is that of a nearly undamped oscillator: noise-driven at the solver's
    /// error; measured on the report's bogie, they turned the tangent by 60-80 deg between steps
    /// of 0.01 at 128 m/s and stalled the continuation there).
    std::vector<bool> neutral;
    /// Scales of the eigenvector components for that share (empty: `scale`). A vehicle uses one
    /// scale per unit: with the nearly still contact states' own small scales every hunting
    /// multiplier's eigenvector came out "neutral" (measured at 56 m/s).
    Eigen::VectorXd neutralShareScale;
    double ds = 0.1, dsMin = 1e-4, dsMax = 0.5;
    /// Steps this short (or shorter) take a sharp turn of the tangent (more than 45 deg) as a
    /// corner of the branch; longer ones are shortened (it may be a jump to another branch).
    double dsCorner = 2e-3;
    double dpMax = 5;  ///< largest change of p in one step
    /// Steps longer than dsCorner that change the stability with a jump of the largest
    /// |multiplier| of more than this are taken for a jump to another branch (or a loss of
    /// stability to be located) and shortened, as a sharp turn of the tangent is.
    double maxMultiplierJump = 0.25;
    /// Steps longer than dsCorner whose corrector lands farther than this many step lengths from
    /// the predicted point (arclength norm) are shortened too.
    double maxCorrection = 0.5;
    double pMin = -std::numeric_limits<double>::infinity();
    double pMax = std::numeric_limits<double>::infinity();
    int maxPoints = 200;
    double newtonTolerance = 1e-6;  ///< scaled step (states / scale, T / T, p / pScale), inf-norm
    /// ... or the scaled residual max_j |phi_j - y0_j| / scale_j (monitored states) below this.
    double residualTolerance = 0;
    int maxNewtonIterations = 8;
    /// Largest Newton step (scaled, inf-norm): a vehicle's flow is only piecewise smooth (flange
    /// contact, the table's slope jumps), and a full step from a few % off can jump past the cycle.
    /// The radius widens (up to 16 times) while clipped steps achieve at least half the residual
    /// reduction they predict, and narrows back when the residual grows. The environment variable
    /// BOGIE_DEBUG_NEWTON prints every iteration on stderr.
    double maxNewtonStep = 0.05;
    double fdRelative = 1e-4;
    /// The monodromy from the problem's variational equations (flowSensitivity) where it has
    /// them; false: forward differences of flows (as problems without them always do).
    bool variational = true;
    double foldConfirm = 0.2;  ///< [p units] how far back from its extreme the branch must come
    bool stopAtFold = false;
    /// Called with every accepted point: a non-empty return
    /// stops the continuation with that reason (e.g. the cycle has shrunk to the equilibrium).
    std::function<std::string(const OrbitPoint&)> onPoint;
    /// Called with the last accepted point and a converged candidate: a non-empty return
    /// rejects the candidate (the step is halved, as when Newton fails), e.g. when the orbit
    /// collapsed onto the equilibrium, which with a section at the equilibrium's value solves the
    /// shooting equations for any period.
    std::function<std::string(const OrbitPoint& current, const OrbitPoint& candidate)> reject;
    /// Progress of rejected steps (may be empty).
    std::function<void(const std::string&)> log;
};

struct ContinuationResult {
    std::vector<OrbitPoint> points;  ///< in arclength order (the start first)
    std::vector<BranchEvent> events;
    bool foldFound = false;
    double foldP = 0;
    double foldScatter = 0;  ///< spread of p over the points within foldConfirm of the fold
    /// The fold is where the branch ends: every step beyond its extreme failed (a piecewise
    /// smooth fold, see continueOrbit), so it was not confirmed by following the branch back.
    bool foldAtEnd = false;
    OrbitPoint foldOrbit;  ///< the computed orbit nearest the fold
    std::string stopReason;
    bool failed = false;  ///< stopped by a failure (Newton, integration), not by a limit
};

/// Convergence: the scaled step of the monitored states, T and p below newtonTolerance.
/// Newton's method at fixed p from a guess (y0 near the section, T): the orbit, its multipliers
/// and its tangent (oriented so that p moves in `direction`, +1 or -1).
/// @throws SolverError with p and the residual when it does not converge.
OrbitPoint solveOrbit(const std::vector<ShootingProblem*>& workers, double p,
                      const Eigen::VectorXd& y0, double T_s, const ContinuationSettings& s,
                      double direction = -1);

/// An orbit of a given extent along a direction: Newton from y0 = yBase + shift with p and T free,
/// on the plane through y0 normal to the shift (weighted as the arclength): the orbit's extent
/// along the shift is held, which excludes yBase itself. It starts the cycle branch at a Hopf
/// point: yBase the equilibrium there, shift a small multiple of the critical eigenvector's real
/// part at the phase where it crosses the section (shift[sectionIndex] = 0), T = 2 pi / omega, p
/// the Hopf point. The tangent is oriented so that p moves in `direction`.
/// @throws SolverError with p and the residual when it does not converge.
OrbitPoint solveOrbitAlong(const std::vector<ShootingProblem*>& workers, double p,
                           const Eigen::VectorXd& yBase, const Eigen::VectorXd& shift, double T_s,
                           const ContinuationSettings& s, double direction = -1);

/// Pseudo-arclength continuation from a solved orbit along its tangent. Stops at pMin/pMax,
/// maxPoints, a confirmed fold (stopAtFold), onPoint's reason, or a failure at dsMin (failed, with
/// the speed and the residual in stopReason); the points computed so far are kept.
ContinuationResult continueOrbit(const std::vector<ShootingProblem*>& workers,
                                 const OrbitPoint& start, const ContinuationSettings& s);

}  // namespace bogie
