#pragma once
/// @file
/// Parameter sets: named numbers of a vehicle (stiffnesses, dampers, geometry, masses,
/// inertias, friction, the steel), one source of truth for every model that uses them.
///
/// A set (data/parameters/NAME.yaml) maps keys to numbers; every key carries its SI unit in its
/// name (k1_N_per_m, h1_m, m_c_kg). Any key may appear: the multibody model's file refers to keys
/// by name (${k1_N_per_m}); the reference model needs the report's Table 2.1 keys below and no
/// other (reportParameterKeys()), each positive. Malformed, non-numeric or non-finite values are
/// errors naming the file, line and key; so is a key a model needs and the set lacks, with the
/// closest names the set has.
///
/// Report geometry (Fig. 2.1-2.3): a is half the lateral distance of the nominal contact points,
/// b half the wheelbase, d1/d2 half the lateral spacings of primary/secondary springs; h1 is the
/// height of the frame centre of mass above the primary suspension, h2 of the secondary suspension
/// above the frame centre of mass, h3 of the car-body roll centre above the secondary suspension,
/// h4 of the car-body centre of mass above its roll centre.

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace bogie {

struct BogieParameters {
    std::string name;  ///< set name ("report", "corrected", or the file stem)
    std::string description;
    std::string source;  ///< file it was read from

    /// Every key of the set and its value, and the line it came from (0: set in code).
    std::map<std::string, double> values;
    std::map<std::string, int> lines;

    /// The value of KEY. @throws InputError naming the set's file, the key and the closest keys.
    double value(const std::string& key) const;
    bool has(const std::string& key) const { return values.count(key) != 0; }
    /// Sets KEY (and its named field below, if it is a report key).
    void set(const std::string& key, double v);

    // The report model's keys, as fields (NaN when the set does not have them).
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    double k1_N_per_m = kNaN, k2_N_per_m = kNaN, k3_N_per_m = kNaN;  ///< primary, per axle box
    double k4_N_per_m = kNaN, k5_N_per_m = kNaN;                     ///< secondary, per side
    double k6_N_m_per_rad = kNaN;                                    ///< secondary yaw stiffness
    double D1_N_s_per_m = kNaN, D2_N_s_per_m = kNaN;  ///< secondary vertical / lateral
    double D6_N_m_s_per_rad = kNaN;                   ///< secondary yaw damper
    double a_m = kNaN, b_m = kNaN, d1_m = kNaN, d2_m = kNaN;
    double h1_m = kNaN, h2_m = kNaN, h3_m = kNaN, h4_m = kNaN;
    double m_w_kg = kNaN, m_f_kg = kNaN, m_c_kg = kNaN;
    double I_wx_kg_m2 = kNaN, I_wy_kg_m2 = kNaN, I_wz_kg_m2 = kNaN;
    double I_fx_kg_m2 = kNaN, I_fy_kg_m2 = kNaN, I_fz_kg_m2 = kNaN;
    double I_cx_kg_m2 = kNaN;
    double r0_m = kNaN;
    double g_m_per_s2 = kNaN;
    double mu = kNaN;    ///< friction coefficient [-]
    double G_Pa = kNaN;  ///< shear modulus of wheel and rail steel (creep coefficients, dynamics)
    /// Young's modulus and Poisson's ratio of wheel and rail steel (the Hertz contact and Kalker's
    /// coefficients of a contact table computed by `bogie table make`). In the `corrected` set
    /// G = E/(2(1+nu)); the `report` set's G is the listing's 2.1e11/(2(1+0.027)), Poisson's ratio
    /// mistyped (0.027 for 0.27), which the report's results use: see the sets' files.
    double E_Pa = kNaN;
    double nu = kNaN;
    /// Viscous damping of each wheel's contact [N s/m]: a vertical force -c v_z at the contact
    /// point, v_z the wheel's vertical velocity over its rail (track frame), added to the normal
    /// force's vertical component Nz. Not in the report, whose contact has no damping (0, the
    /// default when the set lacks the key); its wheelset vertical and roll contact modes (246-266
    /// Hz) then carry damping ratios of 1e-5 to 5e-4 only (bifurcation_job.h says what that does to
    /// the hunting cycle).
    double c_contact_N_s_per_m = 0;

    /// Static load carried by one wheelset, m_x = m_c/4 + m_f/2 + m_w [kg] (report ch. 2.3).
    double m_x_kg() const { return 0.25 * m_c_kg + 0.5 * m_f_kg + m_w_kg; }
    /// Static axle load m_x g [N] (the load a contact table is computed for).
    double axleLoad_N() const { return m_x_kg() * g_m_per_s2; }

    /// @throws InputError unless the set has every report key (positive) and no key beyond them,
    /// E_Pa, nu and c_contact_N_s_per_m (optional, >= 0): what the reference model (`who`) needs.
    void requireReportKeys(const std::string& who) const;
};

/// Reads a parameter set: a name ("report", "corrected") in data/parameters or a YAML path.
/// @throws InputError naming the file, line and key.
BogieParameters loadParameters(const std::string& nameOrPath);

/// The report model's keys in file order, with a pointer to the member each sets.
struct ParameterKey {
    const char* key;
    double BogieParameters::*member;
    const char* description;
};
const ParameterKey* reportParameterKeys(int& count);

}  // namespace bogie
