#pragma once
/// @file
/// Equivalent conicity tan(gamma_e) after EN 15302 from a rolling-radius difference function.
///
/// Delta r(y) = r_left(y) - r_right(y) [m] against the lateral wheelset displacement y [m]
/// (positive to the left, as in wheelset_contact.h), linear between the given points.
///
/// Integration of the Klingel equation (EN 15302 Annex B): the kinematic wheelset follows
///   y'' + Delta r(y) / (2 e r0) = 0   (x the distance travelled, 2e the contact-point spacing).
/// For the amplitude yhat the turning points are c -+ yhat, with the centre c chosen so that both
/// have the same potential, W(c + yhat) = W(c - yhat), W(y) = integral_0^y Delta r / 2 (this is the
/// equilibrium shift of a wheelset with Delta r(0) != 0, e.g. unequal diameters). The wavelength is
/// L = 2 sqrt(e r0) J with J = integral_{c-yhat}^{c+yhat} dy / sqrt(2 (W(c+yhat) - W(y))), and
/// tan(gamma_e) = (2 pi / L)^2 e r0 = pi^2 / J^2, independent of e and r0. J is evaluated with
/// y = c + yhat sin(t), which removes the square-root singularities at the turning points
/// (midpoint rule, 4000 points). A cone Delta r = 2 lambda y gives exactly lambda.
/// Harmonic linearisation (describing function) about the same centre:
///   lambda_h = 1/(pi yhat) integral_0^{2 pi} (Delta r(c + yhat sin t) / 2) sin t dt.
/// A Delta r that decreases with y (the opposite sign convention) is negated first.

#include <string>
#include <vector>

#include "bogie/rsgeo/rsgeo_table.h"

namespace bogie {

struct ContactPosition;

class DeltaRFunction {
public:
    /// @throws InputError (naming `source`) for fewer than 3 points, non-increasing y or NaN.
    DeltaRFunction(std::vector<double> y_m, std::vector<double> dr_m,
                   const std::string& source = "<delta r>");
    /// Delta r(y) = r(y) - r(-y) of a symmetric wheelset from an RSGEO table (column 7), on the
    /// table's grid within its symmetric range.
    static DeltaRFunction fromTable(const RsgeoTable& table);
    /// Delta r = r_left - r_right of solved contact positions.
    static DeltaRFunction fromPositions(const std::vector<ContactPosition>& positions);
    /// Reads two columns y [mm], Delta r [mm] ('#' comments). @throws InputError (file and line).
    static DeltaRFunction read(const std::string& path);

    /// Allows turning points up to `margin_m` beyond the given points, with Delta r extended
    /// linearly from the end segments (for reference data tabulated only just past flange contact).
    DeltaRFunction& setExtrapolation(double margin_m) {
        m_margin = margin_m;
        return *this;
    }
    double extrapolation_m() const { return m_margin; }

    double operator()(double y_m) const;
    /// Range over which the function (with extrapolation) may be evaluated.
    double yMin_m() const { return m_y.front() - m_margin; }
    double yMax_m() const { return m_y.back() + m_margin; }
    const std::vector<double>& y_m() const { return m_y; }
    const std::vector<double>& dr_m() const { return m_dr; }
    bool negated() const { return m_negated; }
    /// W(y) = integral from yMin to y of Delta r / 2 (exact for the linear interpolant).
    double potential(double y_m) const;

private:
    std::vector<double> m_y, m_dr, m_W;
    bool m_negated = false;
    double m_margin = 0;
};

struct ConicityResult {
    double amplitude_m = 0;
    double klingel = 0;    ///< tan(gamma_e), integration of the Klingel equation
    double harmonic = 0;   ///< harmonic linearisation
    double centre_m = 0;   ///< centre of the oscillation
    bool valid = false;    ///< false if the amplitude does not fit in the Delta r range
};

ConicityResult equivalentConicity(const DeltaRFunction& dr, double amplitude_m);

/// Parses "start:step:end" in mm (e.g. "1:0.5:8") into amplitudes in metres.
/// @throws InputError for a malformed range.
std::vector<double> parseAmplitudeRange(const std::string& spec);

}  // namespace bogie
