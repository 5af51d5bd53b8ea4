#pragma once
/// @file
/// The reference model: the report's hand-derived equations (ch. 2.3), 14 second-order and 2
/// first-order ODEs written as 30 first-order ODEs, exactly as the report's listing (model.cc)
/// codes them: `rhs`, `find_contact_forces`, `find_rsgeodata`, `dynamic_update`/`dynamic_aux`,
/// `SHE` and the creepage functions `xi_*` (ch. 2.4 / Appendix C, with the curve terms).
///
/// Where the printed equations and the listing disagree, the listing is followed; every such place
/// is listed in docs/report-vs-listing.md.
///
/// Frames and units: see bogie_model.h (track frame T, SI units). Small-angle equations: the
/// report's linearisation of every rotation is kept on purpose; this is the reference.

#include <memory>

#include "bogie/models/bogie_model.h"
#include "bogie/parameters/bogie_parameters.h"
#include "bogie/rsgeo/rsgeo_table.h"

namespace bogie {

class ReferenceModel : public BogieModel {
  public:
    /// Switches for tests and for the model comparison (all on = the report's model).
    struct Options {
        bool contactForces = true;  ///< false: no wheel/rail forces (suspension-only tests)
        Interpolation interpolation = Interpolation::Linear;
    };

    ReferenceModel(BogieParameters params, std::shared_ptr<const RsgeoTable> table);
    ReferenceModel(BogieParameters params, std::shared_ptr<const RsgeoTable> table,
                   Options options);

    std::string name() const override { return "reference"; }
    const StateLayout& layout() const override { return m_layout; }
    void setProgram(const OperatingProgram& program) override { m_program = program; }
    const OperatingProgram& program() const override { return m_program; }
    void rhs(double t, const StateVector& y, StateVector& ydot) override;
    void evaluateContacts(double t, const StateVector& y, ContactOutput& out) override;
    double derailmentLimit_m() const override { return m_table->wheelsetLimit_m(); }
    /// The masses the report's equations divide by: m_w (q1, q3, q9, q10), I_wz (q2, q4), m_f (q5,
    /// q13), I_fz (q6), I_fx (q7), I_cx (q8), I_wx (q11, q12), I_fy (q14), I_wy (beta).
    StateVector kineticEnergyWeights() const override;

    const BogieParameters& parameters() const { return m_p; }
    const RsgeoTable& table() const { return *m_table; }

  private:
    /// The operating point at each wheelset (front +b, rear -b ahead of the bogie centre) and
    /// the yaw of its local track frame relative to the centre's, alpha [rad] (+-b kappa on a
    /// circular curve, theta(s +- b) - theta(s) on a layout).
    struct WheelsetTrack {
        OperatingPoint op;
        double alpha_rad = 0;
        RailOffset rail[2];            ///< its left and right rail (irregularities; rates in m/s)
        double cosSuperelevation = 1;  ///< cos(op.superelevation_rad), once per evaluation
    };
    void findWheelsetTracks(double t, WheelsetTrack (&w)[2]) const;
    /// evaluateContacts() on the wheelsets' tracks found already.
    void evaluateContactsOn(const WheelsetTrack (&w)[2], double t, const StateVector& y,
                            ContactOutput& out) const;
    /// The listing's find_contact_forces for one wheelset (0 front, 1 rear) on its track.
    void findContactForces(const WheelsetTrack& track, const StateVector& y, int wheelset,
                           ContactOutput& out) const;

    BogieParameters m_p;
    /// 1 / mass [1/kg] and 1 / inertia [1/(kg m^2)] of the parameter set: the equations of
    /// motion multiply by them (a multiplication instead of a division per equation)
    struct Inverses {
        double mw, Iwx, Iwy, Iwz, mf, Ifx, Ify, Ifz, Icx;
    } m_inv{};
    std::shared_ptr<const RsgeoTable> m_table;
    Options m_options;
    OperatingProgram m_program;
    StateLayout m_layout;
    ContactOutput m_contacts;  ///< rhs()'s work space (no allocation per evaluation)
};

}  // namespace bogie
