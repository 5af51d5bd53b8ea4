#pragma once
/// @file
/// Running-safety quantities of a run, in the vocabulary of EN 14363 / UIC 518.
///
/// Per output, from the wheel/rail forces of the model (components in the local track frame T of
/// the wheelset, on the wheel) and its state:
/// - Y = Fy + Ny [N] lateral and Q = Fz + Nz [N] vertical wheel/rail force of each wheel;
/// - Y/Q = |Y| / Q [-] (the derailment quotient; Q <= 0, a lifted wheel, gives +inf);
/// - dQ/Q0 = (Q0 - Q) / Q0 [-] wheel unloading against the static wheel load Q0 (Q at the model's
///   centred state on straight level track, where the penetration is zero and the table's static
///   load N0 acts);
/// - sum Y = Y_left + Y_right [N] of each wheelset (the track-shifting force, on the wheelset);
/// - the lateral acceleration of each bogie frame [m/s^2]: the second time derivative of its
///   lateral coordinate in its track frame, as the central difference of its rate over the
///   neighbouring outputs (one-sided at the ends; relative error (2 pi f dt)^2 / 6 at frequency f:
///   2e-4 for the 5.7 Hz hunting at dt = 1 ms; the quasi-static centripetal part of the track
///   frame is not in it, and the criterion's f0 +- 2 Hz band-pass removes it anyway).
///
/// Post-processing (bogie safety): sliding means over a distance window (Y/Q and sum Y: 2 m),
/// the sliding RMS of a band-passed signal over a distance window (frame acceleration: 100 m),
/// and the limits:
/// - Nadal: (Y/Q)_lim = (tan g - mu) / (1 + mu tan g), g the flange angle [rad], mu the friction;
///   EN 14363's (Y/Q)_2m limit 0.8 beside it;
/// - Prud'homme: (sum Y_2m)_lim = alpha (10 kN + P0 / 3), P0 the static axle load (2 Q0),
///   alpha = 1 (passenger vehicles; 0.85 freight);
/// - wheel unloading: dQ/Q0 <= 0.6;
/// - bogie frame instability: sliding RMS of the f0 +- 2 Hz band-passed frame acceleration over
///   100 m <= (12 - m_b / 5 t) / 2 m/s^2, m_b the bogie mass in tonnes.

#include <string>
#include <vector>

#include "bogie/models/bogie_model.h"

namespace bogie {

/// Coordinates taken as bogie-frame lateral displacements: "q5" (the report's layout), or every
/// position coordinate named bf<N>_y or frame_y (model files). Indices of the position states.
std::vector<int> frameLateralCoordinates(const StateLayout& layout);

/// Per-output safety quantities of one model.
class SafetyEvaluator {
  public:
    /// Reads the static wheel loads Q0 from the model (its centred state on straight level track at
    /// the program's start speed; a curved program is swapped and restored, which rebuilds a
    /// multibody model's track frames: construct this before an integrator is initialized).
    explicit SafetyEvaluator(BogieModel& model);
    SafetyEvaluator(const SafetyEvaluator&) = delete;
    /// Column names: t, s_m, then per wheel W: W_Y_N, W_Q_N, W_Y_over_Q, W_dQ_over_Q0; per
    /// wheelset S: S_sumY_N; per frame coordinate C: C_ddot_mps2.
    std::vector<std::string> columns() const;
    /// One row (values in the order of columns()) into `row` (resized); the frame accelerations
    /// (the last frameCount() values) are left NaN: frameRates() gives what they are the central
    /// differences of (SafetyWriter fills them in).
    void evaluate(double t_s, const StateVector& y, const ContactOutput& contacts,
                  std::vector<double>& row) const;
    std::size_t frameCount() const { return m_frames.size(); }
    /// The rates of the frames' lateral coordinates [m/s].
    std::vector<double> frameRates(const StateVector& y) const;
    /// The same into `rates` (resized; no allocation once it has the capacity).
    void frameRates(const StateVector& y, std::vector<double>& rates) const;
    const std::vector<double>& staticWheelLoads_N() const { return m_Q0; }

  private:
    BogieModel& m_model;
    std::vector<double> m_Q0;
    std::vector<int> m_frames;
};

/// Mean of x over the window [s - w/2, s + w/2] of each sample (s increasing) [unit of x].
std::vector<double> slidingMeanOverDistance(const std::vector<double>& s_m,
                                            const std::vector<double>& x, double window_m);
/// RMS of x over the window [s - w/2, s + w/2] of each sample.
std::vector<double> slidingRmsOverDistance(const std::vector<double>& s_m,
                                           const std::vector<double>& x, double window_m);
/// Ideal band-pass [f1, f2] Hz of a uniformly sampled signal (FFT, the bins outside set to zero;
/// the mean removed).
std::vector<double> bandPass(const std::vector<double>& x, double dt_s, double f1_Hz, double f2_Hz);

double nadalLimit(double flangeAngle_rad, double mu);
/// alpha (10 kN + P0/3) [N]; P0 static axle load [N].
double prudhommeLimit_N(double staticAxleLoad_N, double alpha = 1.0);
/// (12 - m_b/5) / 2 [m/s^2], m_b bogie mass [kg] (the formula takes tonnes).
double frameAccelerationRmsLimit_mps2(double bogieMass_kg);

}  // namespace bogie
