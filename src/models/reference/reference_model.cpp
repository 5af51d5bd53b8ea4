// The report's hand-derived equations, transcribed from its listing (model.cc, Appendix E.1).
// Y(i) is the listing's 1-based y[i]; F(i) its f[i]. Comments name the listing function each part
// comes from. Deviations from the listing: none in the equations (see docs/report-vs-listing.md for
// the places where the printed equations differ, and for parentheses lost in the printed listing).
// Their arithmetic differs where it is cheaper and equal in exact arithmetic: divisions by the
// masses, inertias and v are multiplications by reciprocals, and the sines and cosines of the
// contact angles in the track frame (delta +- phi) come from angle sums.

#include "bogie/models/reference_model.h"

#include <cmath>
#include <sstream>

#include "bogie/common/errors.h"
#include "bogie/wheel_rail/contact_law.h"

namespace bogie {

ReferenceModel::ReferenceModel(BogieParameters params, std::shared_ptr<const RsgeoTable> table)
    : ReferenceModel(std::move(params), std::move(table), Options{}) {}

ReferenceModel::ReferenceModel(BogieParameters params, std::shared_ptr<const RsgeoTable> table,
                               Options options)
    : m_p(std::move(params)), m_table(std::move(table)), m_options(options) {
    if (!m_table) throw InputError("reference model: no contact table given");
    m_p.requireReportKeys("the reference model (the report's equations)");
    m_layout = reportLayout(m_p.b_m);
    m_contacts.resize(4);
    const BogieParameters& p = m_p;
    m_inv = {1 / p.m_w_kg,     1 / p.I_wx_kg_m2, 1 / p.I_wy_kg_m2, 1 / p.I_wz_kg_m2, 1 / p.m_f_kg,
             1 / p.I_fx_kg_m2, 1 / p.I_fy_kg_m2, 1 / p.I_fz_kg_m2, 1 / p.I_cx_kg_m2};
}

namespace {

constexpr int LEFT = 0;
constexpr int RIGHT = 1;

}  // namespace

void ReferenceModel::findWheelsetTracks(double t, WheelsetTrack (&w)[2]) const {
    const double b = m_p.b_m;
    if (!m_program.layout) {
        // one cant for both wheelsets: its cosine once
        const OperatingPoint op = m_program.at(t);
        const double cosSE = std::cos(op.superelevation_rad);
        w[0] = {op, b * op.curvature_per_m, {}, cosSE};
        w[1] = {op, -b * op.curvature_per_m, {}, cosSE};
    } else {
        const double s = m_program.distance_m(t);
        const double th = m_program.layout->heading_rad(s);
        auto track = [](const OperatingPoint& op, double alpha_rad) {
            return WheelsetTrack{op, alpha_rad, {}, std::cos(op.superelevation_rad)};
        };
        w[0] = track(m_program.at(t, b), m_program.layout->heading_rad(s + b) - th);
        w[1] = track(m_program.at(t, -b), m_program.layout->heading_rad(s - b) - th);
    }
    if (m_program.irregularity)
        for (int k = 0; k < 2; ++k)
            for (int side = 0; side < 2; ++side)
                w[k].rail[side] = m_program.railUnder(t, k == 0 ? b : -b, side);
}

void ReferenceModel::findContactForces(const WheelsetTrack& track, const StateVector& y,
                                       int wheelset, ContactOutput& out) const {
    const OperatingPoint& op = track.op;
    const BogieParameters& p = m_p;
    const bool front = wheelset == 0;
    // State of this wheelset (listing: find_contact_forces, dynamic_update, SHE argument lists).
    const double y_lat = front ? y[st::q1] : y[st::q3];
    const double ydot = front ? y[st::q1_dot] : y[st::q3_dot];
    const double psi = front ? y[st::q2] : y[st::q4];
    const double psidot = front ? y[st::q2_dot] : y[st::q4_dot];
    const double z_ver = front ? y[st::q9] : y[st::q10];
    const double zdot = front ? y[st::q9_dot] : y[st::q10_dot];
    const double phi = front ? y[st::q11] : y[st::q12];
    const double phidot = front ? y[st::q11_dot] : y[st::q12_dot];
    const double beta = front ? y[st::beta_f] : y[st::beta_r];

    const double v = op.speed_mps;
    const double k = op.curvature_per_m;   // 1/R
    const double alpha = track.alpha_rad;  // +-b/R (Appendix C, psi -> psi+alpha)
    const double Omega0 = v / p.r0_m;
    const double invV = 1.0 / v;  // the creepages' 1/v, one division
    const double a = p.a_m;
    // contact damping (not in the report): vertical, at the wheel's lever aw (roll phi > 0 lifts
    // the left wheel), on the wheel's vertical velocity zdot +- aw phidot over its rail
    const double cz = m_options.contactForces ? p.c_contact_N_s_per_m : 0.0;
    // each angle's sine and cosine once (the compiler may not merge repeated calls: errno)
    const double cosSE = track.cosSuperelevation;
    // the wheelset roll's sine and cosine, for the contact angles in the track frame delta +- phi
    // (angle sums: one sine and cosine per wheelset instead of one per wheel)
    const double sinPhi = std::sin(phi), cosPhi = std::cos(phi);

    for (int side : {LEFT, RIGHT}) {
        // the wheelset's motion relative to this wheel's rail (irregularities; exact zeros
        // subtracted on ideal rails)
        const RailOffset& rail = track.rail[side];
        const double yRel = y_lat - rail.y_m, ydRel = ydot - rail.dy_ds;
        const double zRel = z_ver - rail.z_m, zdRel = zdot - rail.dz_ds;
        // find_rsgeodata: the left wheel reads the table at y, the right wheel at -y.
        const RsgeoRow g = m_table->lookup(side == LEFT ? WheelSide::Left : WheelSide::Right, yRel,
                                           m_options.interpolation);
        const double r = g.r_m;
        const double aw = g.aw_m;
        const double at = g.aR_m;
        const double delta = g.delta_rad;
        const double sinDelta = std::sin(delta), cosDelta = std::cos(delta);
        // the contact angle in the track frame: delta + phi (left), delta - phi (right)
        const double sPhi = side == LEFT ? sinPhi : -sinPhi;
        const double sinDeltaT = sinDelta * cosPhi + cosDelta * sPhi;
        const double cosDeltaT = cosDelta * cosPhi - sinDelta * sPhi;

        // dynamic_aux: additional penetration (Appendix D), Hertz update of N, a, b.
        const double dq =
            side == LEFT ? -(at - yRel - aw - phi * r) * sinDeltaT + (-zRel - phi * aw) * cosDeltaT
                         : (-at - yRel + aw - phi * r) * sinDeltaT + (-zRel + phi * aw) * cosDeltaT;
        const NormalContact nc = updateNormalContact(g, dq);

        // xi_{f,r}{l,r}{x,y,s}: creepages (ch. 2.4), with the curve terms.
        double xi_x, xi_y, xi_s;
        const double psia = psi + alpha;
        if (side == LEFT) {
            xi_x = (v + psia * ydRel + r * (psia * phidot - (Omega0 + beta)) - aw * psidot +
                    a * v * cosSE * k) *
                   invV;
            xi_y =
                ((-v * psia * (1 + a * cosSE * k) + phi * zdRel + ydRel + phidot * r) * cosDelta +
                 (-phi * ydRel + zdRel + aw * phidot) * sinDelta) *
                invV;
            xi_s = (-(Omega0 + beta - psia * phidot) * sinDelta + psidot * cosDelta) * invV;
        } else {
            xi_x = (v + psia * ydRel + r * (psia * phidot - (Omega0 + beta)) + aw * psidot -
                    a * v * cosSE * k) *
                   invV;
            xi_y =
                ((-v * psia * (1 - a * cosSE * k) + phi * zdRel + ydRel + phidot * r) * cosDelta -
                 (-phi * ydRel + zdRel - aw * phidot) * sinDelta) *
                invV;
            xi_s = ((Omega0 + beta - psia * phidot) * sinDelta + psidot * cosDelta) * invV;
        }

        // SHE: Kalker linear creep force saturated by Shen-Hedrick-Elkins.
        CreepForce cf;
        if (m_options.contactForces) {
            cf = sheCreepForce(xi_x, xi_y, xi_s, g.C11, g.C22, g.C23, nc, p.G_Pa, p.mu);
        }
        const double N = m_options.contactForces ? nc.N_N : 0.0;

        // find_contact_forces: creep and normal forces resolved in the track frame.
        WheelContactOutput& o = out[static_cast<std::size_t>(2 * wheelset + side)];
        if (side == LEFT) {
            o.Fx_N = cf.Fx_N - cf.Fy_N * psi * cosDelta;
            o.Fy_N = cf.Fx_N * psi + cf.Fy_N * cosDeltaT;
            o.Fz_N = cf.Fy_N * sinDeltaT;
            o.Ny_N = -N * sinDeltaT;
            o.Nz_N = N * cosDeltaT - cz * (zdRel + aw * phidot);
        } else {
            o.Fx_N = cf.Fx_N - cf.Fy_N * psi * cosDelta;
            o.Fy_N = cf.Fx_N * psi + cf.Fy_N * cosDeltaT;
            o.Fz_N = -cf.Fy_N * sinDeltaT;
            o.Ny_N = N * sinDeltaT;
            o.Nz_N = N * cosDeltaT - cz * (zdRel - aw * phidot);
        }
        o.N_N = N;
        o.xi_x = xi_x;
        o.xi_y = xi_y;
        o.xi_s_per_m = xi_s;
        o.saturation = cf.saturation;
        o.delta_rad = delta;
        o.r_m = r;
        o.aw_m = aw;
        o.a_m = nc.a_m;
        o.b_m = nc.b_m;
        o.dq_m = dq;
    }
}

StateVector ReferenceModel::kineticEnergyWeights() const {
    const BogieParameters& p = m_p;
    const double m[14] = {p.m_w_kg,     p.I_wz_kg_m2, p.m_w_kg,     p.I_wz_kg_m2, p.m_f_kg,
                          p.I_fz_kg_m2, p.I_fx_kg_m2, p.I_cx_kg_m2, p.m_w_kg,     p.m_w_kg,
                          p.I_wx_kg_m2, p.I_wx_kg_m2, p.m_f_kg,     p.I_fy_kg_m2};
    StateVector w = StateVector::Zero(kNumStates);
    for (int k = 1; k <= 14; ++k) w[st::qdot(k)] = m[k - 1];
    w[st::beta_f] = w[st::beta_r] = p.I_wy_kg_m2;
    return w;
}

void ReferenceModel::evaluateContacts(double t, const StateVector& y, ContactOutput& c) {
    WheelsetTrack w[2];
    findWheelsetTracks(t, w);
    evaluateContactsOn(w, t, y, c);
}

void ReferenceModel::evaluateContactsOn(const WheelsetTrack (&w)[2], double t, const StateVector& y,
                                        ContactOutput& c) const {
    if (y.size() != kNumStates)
        throw InputError("reference model: a state of " + std::to_string(y.size()) +
                         " values given, its layout has 30 (the report's states)");
    checkWheelsetsInTable(t, y, m_layout, m_table->wheelsetLimit_m(), &m_program);
    c.resize(4);
    findContactForces(w[0], y, 0, c);
    findContactForces(w[1], y, 1, c);
}

void ReferenceModel::rhs(double t, const StateVector& yv, StateVector& f) {
    // the wheelsets' own curvature and cant (the same as the centre's except on a layout), for
    // their contacts and their equations
    WheelsetTrack w[2];
    findWheelsetTracks(t, w);
    evaluateContactsOn(w, t, yv, m_contacts);
    const ContactOutput& c = m_contacts;
    if (f.size() != kNumStates) f.resize(kNumStates);
    const OperatingPoint op = m_program.at(t);
    const BogieParameters& p = m_p;
    const double k1 = p.k1_N_per_m, k2 = p.k2_N_per_m, k3 = p.k3_N_per_m, k4 = p.k4_N_per_m,
                 k5 = p.k5_N_per_m, k6 = p.k6_N_m_per_rad, D1 = p.D1_N_s_per_m, D2 = p.D2_N_s_per_m,
                 D6 = p.D6_N_m_s_per_rad;
    const double b = p.b_m, d1d1 = p.d1_m * p.d1_m, d2d2 = p.d2_m * p.d2_m;
    const double h1 = p.h1_m, h2 = p.h2_m, h3 = p.h3_m, h4 = p.h4_m;
    const double mw = p.m_w_kg, mf = p.m_f_kg, mrc = p.m_c_kg, mx = p.m_x_kg();
    const double g = p.g_m_per_s2;
    const double v = op.speed_mps;
    const double vvR = v * v * op.curvature_per_m;  // v*v/R
    const double phi_SE = op.superelevation_rad;
    const double vvR_f = v * v * w[0].op.curvature_per_m, vvR_r = v * v * w[1].op.curvature_per_m;
    const double phi_SE_f = w[0].op.superelevation_rad, phi_SE_r = w[1].op.superelevation_rad;

    auto Y = [&yv](int i) { return yv[i - 1]; };
    auto F = [&f](int i) -> double& { return f[i - 1]; };
    // Forces of the listing: c_forces[ws][wheel][FX|FY|FZ], n_forces[ws][wheel][NY|NZ].
    const auto& fl = c[0 + LEFT];
    const auto& fr = c[0 + RIGHT];
    const auto& rl = c[2 + LEFT];
    const auto& rr = c[2 + RIGHT];

    for (int i = 1; i < kNumStates - 1; i += 2) F(i) = Y(i + 1);  // q_k' = q_k_dot

    F(2) = (fl.Fy_N + fr.Fy_N + fl.Ny_N + fr.Ny_N -
            2 * k1 * (Y(1) - Y(9) - b * Y(11) - h1 * Y(13)) - mx * g * phi_SE_f + mw * vvR_f) *
           m_inv.mw;
    F(4) = (fr.aw_m * (fr.Fx_N + (fr.Fy_N + fr.Ny_N) * Y(3)) -
            fl.aw_m * (fl.Fx_N + (fl.Fy_N + fl.Ny_N) * Y(3)) - 2 * k2 * d1d1 * (Y(3) - Y(11))) *
           m_inv.Iwz;
    F(6) = (rl.Fy_N + rr.Fy_N + rl.Ny_N + rr.Ny_N -
            2 * k1 * (Y(5) - Y(9) + b * Y(11) - h1 * Y(13)) - mx * g * phi_SE_r + mw * vvR_r) *
           m_inv.mw;
    F(8) = (rr.aw_m * (rr.Fx_N + (rr.Fy_N + rr.Ny_N) * Y(7)) -
            rl.aw_m * (rl.Fx_N + (rl.Fy_N + rl.Ny_N) * Y(7)) - 2 * k2 * d1d1 * (Y(7) - Y(11))) *
           m_inv.Iwz;
    F(10) = (2 * k1 * (Y(1) + Y(5) - 2 * Y(9) - 2 * h1 * Y(13)) +
             2 * k4 * (h2 * Y(13) + h3 * Y(15) - Y(9)) +
             2 * D2 * (h2 * Y(14) + h3 * Y(16) - Y(10)) - mf * g * phi_SE + mf * vvR) *
            m_inv.mf;
    F(12) = (2 * d1d1 * k2 * (Y(3) + Y(7) - 2 * Y(11)) - k6 * Y(11) - D6 * Y(12) +
             2 * b * k1 * (Y(1) - Y(5) - 2 * b * Y(11))) *
            m_inv.Ifz;
    F(14) = (2 * k1 * h1 * (Y(1) + Y(5) - 2 * Y(9) - 2 * h1 * Y(13)) +
             2 * k4 * h2 * (Y(9) - h2 * Y(13) - h3 * Y(15)) +
             2 * D2 * h2 * (Y(10) - h2 * Y(14) - h3 * Y(16)) -
             2 * d2d2 * (k5 * (Y(13) - Y(15)) + D1 * (Y(14) - Y(16))) -
             2 * d1d1 * k3 * (2 * Y(13) - Y(21) - Y(23))) *
            m_inv.Ifx;
    F(16) = (-2 * d2d2 * (k5 * (Y(15) - Y(13)) + D1 * (Y(16) - Y(14))) +
             2 * k4 * h3 * (Y(9) - h2 * Y(13) - h3 * Y(15)) +
             2 * D2 * h3 * (Y(10) - h2 * Y(14) - h3 * Y(16)) + h4 * mrc * g * (phi_SE + Y(15)) -
             h4 * mrc * vvR) *
            m_inv.Icx;
    F(18) = (fl.Fz_N + fr.Fz_N + fl.Nz_N + fr.Nz_N - mx * g + 2 * k3 * (Y(25) - Y(17)) -
             mw * phi_SE_f * vvR_f) *
            m_inv.mw;
    F(20) = (rl.Fz_N + rr.Fz_N + rl.Nz_N + rr.Nz_N - mx * g + 2 * k3 * (Y(25) - Y(19)) -
             mw * phi_SE_r * vvR_r) *
            m_inv.mw;
    F(22) = (-fr.aw_m * (fr.Fz_N + fr.Nz_N - (fr.Fy_N + fr.Ny_N) * Y(21)) +
             fl.aw_m * (fl.Fz_N + fl.Nz_N - (fl.Fy_N + fl.Ny_N) * Y(21)) -
             2 * k3 * d1d1 * (Y(21) - Y(13))) *
            m_inv.Iwx;
    F(24) = (-rr.aw_m * (rr.Fz_N + rr.Nz_N - (rr.Fy_N + rr.Ny_N) * Y(23)) +
             rl.aw_m * (rl.Fz_N + rl.Nz_N - (rl.Fy_N + rl.Ny_N) * Y(23)) -
             2 * k3 * d1d1 * (Y(23) - Y(13))) *
            m_inv.Iwx;
    F(26) = (-2 * k3 * (2 * Y(25) - Y(17) - Y(19)) - 2 * k5 * Y(25) - 2 * D1 * Y(26) -
             mf * phi_SE * vvR) *
            m_inv.mf;
    F(28) = (-2 * b * k3 * (2 * b * Y(27) + Y(17) - Y(19))) * m_inv.Ify;
    F(29) = (-fr.r_m * (fr.Fx_N + (fr.Fy_N + fr.Ny_N) * Y(3)) -
             fl.r_m * (fl.Fx_N + (fl.Fy_N + fl.Ny_N) * Y(3)) - 2 * d1d1 * k3 * Y(3) * Y(13)) *
            m_inv.Iwy;
    F(30) = (-rr.r_m * (rr.Fx_N + (rr.Fy_N + rr.Ny_N) * Y(7)) -
             rl.r_m * (rl.Fx_N + (rl.Fy_N + rl.Ny_N) * Y(7)) - 2 * d1d1 * k3 * Y(7) * Y(13)) *
            m_inv.Iwy;
}

}  // namespace bogie
