// Wheel/rail contact and whole-model behaviour of the multibody model against the reference model:
// creepages to first order, stability at 40 m/s and hunting at 130 m/s (frequency), curving
// equilibrium at R = 1000 m, 2 deg, 30 m/s, derailment.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "bogie/common/errors.h"
#include "bogie/jobs/compare.h"
#include "bogie/jobs/model_registry.h"
#include "bogie/scenario/scenario.h"
#include "mb_support.h"
#include "models/multibody/multibody_impl.h"
#include "support/reductions.h"
#include "support/temp_dir.h"

using namespace bogie;
using namespace bogie::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

double maxCreepageDifference(const ContactOutput& a, const ContactOutput& b) {
    double d = 0;
    for (int w = 0; w < 2; ++w)
        for (int s = 0; s < 2; ++s) {
            d = maxAbs(d, a[2 * w + s].xi_x - b[2 * w + s].xi_x);
            d = maxAbs(d, a[2 * w + s].xi_y - b[2 * w + s].xi_y);
            // spin creepage [1/m] times a typical semi-axis 5 mm -> dimensionless
            d = maxAbs(d, 5e-3 * (a[2 * w + s].xi_s_per_m - b[2 * w + s].xi_s_per_m));
        }
    return d;
}

// Contact force components in the track frame (creep and normal), divided by 66.7 kN (N0).
double maxForceDifference(const ContactOutput& a, const ContactOutput& b) {
    double d = 0;
    for (int w = 0; w < 2; ++w)
        for (int s = 0; s < 2; ++s)
            for (double x :
                 {a[2 * w + s].Fx_N - b[2 * w + s].Fx_N, a[2 * w + s].Fy_N - b[2 * w + s].Fy_N,
                  a[2 * w + s].Fz_N - b[2 * w + s].Fz_N, a[2 * w + s].Ny_N - b[2 * w + s].Ny_N,
                  a[2 * w + s].Nz_N - b[2 * w + s].Nz_N})
                d = maxAbs(d, x / 66.7e3);
    return d;
}

// Additional penetration [m] (Appendix D), divided by a typical static penetration of 0.1 mm.
double maxPenetrationDifference(const ContactOutput& a, const ContactOutput& b) {
    double d = 0;
    for (int w = 0; w < 2; ++w)
        for (int s = 0; s < 2; ++s) d = maxAbs(d, (a[2 * w + s].dq_m - b[2 * w + s].dq_m) / 1e-4);
    return d;
}

}  // namespace

// The creepages from the slip velocity of the wheel's material point equal the report's linearised
// formulas (ch. 2.4, Appendix C) to first order: scaling a random state by s, the difference
// shrinks like s^2 (straight track: on a curve the report's nominal a and the curve terms differ at
// first order in kappa times the state, see docs/multibody-model.md).
TEST(MultibodyContact, CreepagesEqualTheReportsToFirstOrder) {
    MultibodyModel mb(kCooperrider, reportParameters(), reportTable());
    ReferenceModel ref(reportParameters(), reportTable());
    mb.setProgram(program(50));
    ref.setProgram(program(50));
    std::mt19937 rng(7);
    for (int trial = 0; trial < 5; ++trial) {
        const StateVector y = typicalState(rng);
        double prev = 0;
        for (const double s : {1.0, 0.1, 0.01}) {
            const StateVector ys = s * y;
            const double d = maxCreepageDifference(mb.contacts(0, ys), ref.contacts(0, ys));
            // first-order size of the creepages at this scale, for the record
            const double size = maxCreepageDifference(ref.contacts(0, ys), ref.contacts(0, 0 * ys));
            if (s < 1.0) {
                const double ratio = d / prev;
                std::printf(
                    "trial %d scale %.2g: difference %.3g (creepage size %.3g), ratio %.3g\n",
                    trial, s, d, size, ratio);
                // second order: ratio ~ 0.01 per factor 10 (allow 0.03: the table's piecewise
                // linear columns add kinks). The smallest difference seen at scale 0.01 is
                // 6e-12, far above round-off (1e-16 of creepages of 1e-5), so the ratio is
                // meaningful at every scale; a difference of exactly 0 would be suspicious too.
                EXPECT_GT(d, 0) << "trial " << trial << " scale " << s;
                EXPECT_LT(ratio, 0.03) << "trial " << trial << " scale " << s;
            }
            prev = d;
        }
        // The contact forces in the track frame, from the same creepages and penetrations: the
        // difference is second order too (ratio ~0.01 per factor 10 of the state; seen 5.8e-8 of
        // N0 at the smallest scale, far above round-off).
        const double f1 = maxForceDifference(mb.contacts(0, 0.1 * y), ref.contacts(0, 0.1 * y));
        const double f2 = maxForceDifference(mb.contacts(0, 0.01 * y), ref.contacts(0, 0.01 * y));
        std::printf("trial %d forces: difference %.3g -> %.3g of N0\n", trial, f1, f2);
        EXPECT_GT(f2, 0);
        EXPECT_LT(f2 / f1, 0.03);
    }
}

// The additional penetration from the exact projection equals the report's small-angle formula
// (Appendix D, listing dynamic_aux) to first order: on straight track the difference shrinks like
// s^2. In a curve the centred report state has the wheelsets yawed by -+b/R against their local
// track, and the exact projection keeps the second-order effect of that yaw: the contact point
// moves in by a_w (b/R)^2/2, i.e. a_w (b/R)^2/2 sin(delta) ~ 1e-8 m of penetration at R = 1000 m
// (1e-4 of the static penetration), independent of the state's scale.
TEST(MultibodyContact, PenetrationEqualsTheReportsToFirstOrder) {
    for (const double R : {0.0, 1000.0}) {
        MultibodyModel mb(kCooperrider, reportParameters(), reportTable());
        ReferenceModel ref(reportParameters(), reportTable());
        mb.setProgram(program(50, R, R > 0 ? 0.035 : 0.0));
        ref.setProgram(program(50, R, R > 0 ? 0.035 : 0.0));
        std::mt19937 rng(11);
        for (int trial = 0; trial < 5; ++trial) {
            const StateVector y = typicalState(rng);
            const double d1 = maxPenetrationDifference(mb.contacts(0, y), ref.contacts(0, y));
            const double d2 =
                maxPenetrationDifference(mb.contacts(0, 0.1 * y), ref.contacts(0, 0.1 * y));
            std::printf("R %g trial %d: penetration difference %.3g -> %.3g (x 0.1 mm)\n", R, trial,
                        d1, d2);
            if (R == 0) {
                // second order (seen: 1.2e-6 of 0.1 mm at the smaller scale, far above round-off)
                EXPECT_GT(d2, 0);
                EXPECT_LT(d2 / d1, 0.03);
            } else {
                EXPECT_LT(d1, 3e-3);  // first-order part times small y plus the constant below
                EXPECT_LT(d2, 2e-4);  // the b/R yaw effect: <= 2e-8 m
            }
        }
    }
}

TEST(MultibodyContact, StableAt40mps) {
    MultibodyModel mb(kCooperrider, reportParameters(), reportTable());
    mb.setProgram(program(40));
    auto integ = makeSimbodyIntegrator(mb, solver("rk-merson", 1e-6));
    StateVector y0 = reportState();
    y0[st::q1] = 1e-3;
    auto run = simulate(mb, *integ, y0, 3.0);
    const double a = run->amplitude(st::q1, 2.5, 3.0);
    std::printf("40 m/s: q1 amplitude in 2.5..3 s %.4g mm (from 1 mm)\n", a * 1e3);
    EXPECT_LT(a, 0.05e-3);  // decayed to under 5 % of the initial offset
}

// Simbody's CPodes (BDF, Newton) runs in the same process as SUNDIALS 6 (linked statically with
// hidden symbols, see src/CMakeLists.txt) and gives the same trajectory as RK Merson: 2 s at
// 130 m/s from q1 = 1 mm (growing towards hunting), both at rtol 1e-7; the q1 histories agree to
// 1 um (1e-3 of the ~1 mm amplitude; both solvers' local errors are ~1e-7 relative per step).
TEST(MultibodyContact, CPodesAgreesWithRungeKuttaMerson) {
    StateVector y0 = reportState();
    y0[st::q1] = 1e-3;
    auto run = [&](const char* name) {
        MultibodyModel mb(kCooperrider, reportParameters(), reportTable());
        mb.setProgram(program(130));
        auto integ = makeSimbodyIntegrator(mb, solver(name, 1e-7));
        EXPECT_EQ(integ->name(), std::string("simbody-") + name);
        return simulate(mb, *integ, y0, 2.0, 0.01);
    };
    const auto rk = run("rk-merson");
    const auto cp = run("cpodes");
    ASSERT_FALSE(cp->result.solverFailed) << cp->result.solverMessage;
    ASSERT_EQ(rk->rec.t.size(), cp->rec.t.size());
    const auto a = rk->rec.series(st::q1), b = cp->rec.series(st::q1);
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = maxAbs(worst, a[i] - b[i]);
    std::printf("CPodes against RK Merson, 2 s at 130 m/s: largest q1 difference %.3g um\n",
                worst * 1e6);
    EXPECT_LT(worst, 1e-6);
}

// Outputs between the integrator's steps are interpolated (simbody_integrator.cpp: cubic Hermite
// in Simbody's state between the step ends, from the states and their derivatives). On the
// hunting cycle at 130 m/s (0.5 s from tests/data/hunting-130mps-state.csv, outputs every 1 ms,
// steps of about 0.5 ms) the outputs of RK Merson at rtol 1e-6 stay within 1e-3 of q1's amplitude
// of an rtol 1e-10 run (measured 1.5e-4: the integration error; a Hermite interpolant without
// its end-slope term measured 2.9e-3, a linear one would be worse).
TEST(MultibodyContact, OutputsBetweenStepsAreInterpolatedToTheIntegrationAccuracy) {
    MultibodyModel mb(kCooperrider, reportParameters(), reportTable());
    mb.setProgram(program(130));
    const StateVector y0 =
        readStateFile(BOGIE_TEST_DIR "/data/hunting-130mps-state.csv", mb.layout());
    auto run = [&](double rtol) {
        auto integ = makeSimbodyIntegrator(mb, solver("rk-merson", rtol));
        auto r = simulate(mb, *integ, y0, 0.5, 1e-3);
        EXPECT_FALSE(r->result.solverFailed || r->result.derailed);
        return std::make_pair(std::move(r), integ->stats().steps);
    };
    const auto [loose, looseSteps] = run(1e-6);
    const auto [tight, tightSteps] = run(1e-10);
    ASSERT_EQ(loose->rec.t.size(), tight->rec.t.size());
    const auto a = loose->rec.series(st::q1), b = tight->rec.series(st::q1);
    double worst = 0, amplitude = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        worst = maxAbs(worst, a[i] - b[i]);
        amplitude = maxAbs(amplitude, b[i]);
    }
    std::printf(
        "outputs every 1 ms over %ld steps (rtol 1e-6): q1 within %.3g of its amplitude "
        "(%.3f mm) of the rtol 1e-10 run (%ld steps)\n",
        looseSteps, worst / amplitude, amplitude * 1e3, tightSteps);
    EXPECT_GT(amplitude, 4e-3);  // on the cycle
    EXPECT_LT(worst / amplitude, 1e-3);
}

// The contact quantities written at an output (contact.csv, safety.csv) come from the model's
// own forward kinematics of its mobilizers (Impl::bodyKinematics, no Simbody realization) and the
// contact element's evaluation without its forces: they must be those of the force evaluation of
// a right-hand side at the same state (Simbody's realization) to round-off, each quantity
// relative to its own magnitude over the four wheels (1e-12: the two paths compose the same
// transforms in a different order, about 1e-15 apart; a wrong mobilizer formula, frame or
// velocity term is off by far more). On the hunting cycle at 130 m/s with contact damping, so
// that every term is non-zero; a different state evaluated in between, so that a stale copy of
// the last evaluation would fail.
TEST(MultibodyContact, OutputContactQuantitiesAreTheForceEvaluations) {
    BogieParameters p = reportParameters();
    p.set("c_contact_N_s_per_m", 3e4);
    MultibodyModel mb(kCooperrider, p, reportTable());
    mb.setProgram(program(130));
    const StateVector y =
        readStateFile(BOGIE_TEST_DIR "/data/hunting-130mps-state.csv", mb.layout());
    StateVector ydot(y.size()), y2 = y;
    y2[st::q1] += 1e-3;
    y2[st::q9_dot] += 1e-2;
    MultibodyModel undamped(kCooperrider, reportParameters(), reportTable());
    undamped.setProgram(program(130));
    const ContactOutput noDamping = undamped.contacts(0.1, y);
    mb.rhs(0.1, y, ydot);
    const ContactOutput viaForces = multibodyImpl(mb).shared.lastContacts;
    mb.rhs(0.1, y2, ydot);
    const ContactOutput viaOutput = mb.contacts(0.1, y);
    ASSERT_EQ(viaOutput.size(), 4u);
    ASSERT_EQ(viaForces.size(), 4u);
    // every quantity of a wheel's output, in one order
    auto quantities = [](const WheelContactOutput& o) {
        return std::array<double, 16>{
            o.Fx_N,       o.Fy_N,       o.Fz_N,      o.Ny_N, o.Nz_N, o.N_N, o.xi_x, o.xi_y,
            o.xi_s_per_m, o.saturation, o.delta_rad, o.dq_m, o.a_m,  o.b_m, o.r_m,  o.aw_m};
    };
    std::array<double, 16> scale{};
    for (std::size_t w = 0; w < 4; ++w) {
        const auto fa = quantities(viaForces[w]);
        for (std::size_t k = 0; k < fa.size(); ++k) scale[k] = maxAbs(scale[k], fa[k]);
    }
    for (std::size_t w = 0; w < 4; ++w) {
        EXPECT_NE(viaForces[w].Nz_N, noDamping[w].Nz_N) << "no damping share";
        const auto fa = quantities(viaForces[w]), fb = quantities(viaOutput[w]);
        for (std::size_t k = 0; k < fa.size(); ++k) {
            ASSERT_GT(scale[k], 0) << "quantity " << k << " zero on every wheel";
            EXPECT_LE(std::abs(fa[k] - fb[k]), 1e-12 * scale[k])
                << "wheel " << w << " quantity " << k << ": " << fa[k] << " against " << fb[k];
        }
    }
}

// Impl::bodyKinematics (the outputs' poses and velocities) against Simbody's Position and
// Velocity realization of the same state, for every body of every topology the track builds:
// straight level track (the centre frame only), a canted curve (the centre roll pin, the local
// frames' prescribed offsets on the arc and their rolls, radius and cant ramping so that the
// prescribed rates are non-zero), the model with a Maxwell yaw damper, and the full car (Gimbal
// frames, four wheelsets), and the clothoid of a track layout. Random states of typical magnitude
// (1 mm or 1 mrad; 1 cm/s or 10 mrad/s; spin perturbations 0.1 rad/s) at t = 0.7 s (the
// layout: 3 s). Tolerance: 1e-12 m and 1e-12 of the
// rotation matrix entries, 1e-9 m/s and 1e-9 rad/s against speeds of 130 m/s and spin rates of
// 280 rad/s (round-off; a wrong axis, sign or frame is off by 1e-6 or more).
TEST(MultibodyContact, OwnBodyKinematicsAgreeWithSimbodysRealization) {
    struct Case {
        std::string name;
        std::unique_ptr<MultibodyModel> model;
    };
    std::vector<Case> cases;
    {
        auto m = std::make_unique<MultibodyModel>(kCooperrider, reportParameters(), reportTable());
        m->setProgram(program(130));
        cases.push_back({"straight", std::move(m)});
    }
    {
        auto m = std::make_unique<MultibodyModel>(kCooperrider, reportParameters(), reportTable());
        OperatingProgram pr = program(50, 600, 0.1);
        pr.radiusRate_m_per_s = 20;
        pr.superelevationRate_rad_per_s = 0.01;
        pr.speedRate_mps2 = 0.5;
        m->setProgram(pr);
        cases.push_back({"canted curve", std::move(m)});
    }
    {
        auto m = std::make_unique<MultibodyModel>(kModels + "/cooperrider-yaw-damper-series.urdf",
                                                  reportParameters(), reportTable());
        m->setProgram(program(70, 1500, 0.05));
        cases.push_back({"Maxwell yaw damper", std::move(m)});
    }
    ModelSetup fullCar =
        buildModel(loadScenario(BOGIE_SOURCE_DIR "/examples/scenarios/full-car.yaml"));
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    int compared = 0;
    auto check = [&](const std::string& name, MultibodyModel& model, double t) {
        mb::Impl& m = multibodyImpl(model);
        for (int trial = 0; trial < 3; ++trial) {
            StateVector y(model.layout().size());
            for (int i = 0; i < model.layout().size(); ++i) {
                const StateInfo& x = model.layout()[i];
                y[i] = u(rng) * (x.kind == StateKind::Position ? 1e-3
                                 : x.kind == StateKind::Rate   ? 1e-2
                                 : x.unit == "m"               ? 1e-3  // a damper displacement
                                                               : 0.1);               // a spin perturbation
            }
            m.setState(t, y, true, false);
            m.bodyKinematics();
            m.setState(t, y, true);
            m.system->realize(m.state, SimTK::Stage::Velocity);
            for (int b = 1; b < m.matter->getNumBodies(); ++b) {
                const SimTK::MobilizedBody& mob =
                    m.matter->getMobilizedBody(SimTK::MobilizedBodyIndex(b));
                const SimTK::Transform& X = mob.getBodyTransform(m.state);
                const SimTK::SpatialVec& V = mob.getBodyVelocity(m.state);
                const SimTK::Transform& Xo = m.kinX[static_cast<std::size_t>(b)];
                const SimTK::SpatialVec& Vo = m.kinV[static_cast<std::size_t>(b)];
                const double dp = (X.p() - Xo.p()).norm();
                double dR = 0;
                for (int r = 0; r < 3; ++r)
                    for (int c = 0; c < 3; ++c) dR = maxAbs(dR, X.R()[r][c] - Xo.R()[r][c]);
                EXPECT_LT(dp, 1e-12) << name << " body " << b;
                EXPECT_LT(dR, 1e-12) << name << " body " << b;
                EXPECT_LT((V[0] - Vo[0]).norm(), 1e-9)
                    << name << " body " << b << " w " << V[0] << " against " << Vo[0];
                EXPECT_LT((V[1] - Vo[1]).norm(), 1e-9)
                    << name << " body " << b << " v " << V[1] << " against " << Vo[1];
                ++compared;
            }
        }
    };
    for (Case& c : cases) check(c.name, *c.model, 0.7);
    auto* car = dynamic_cast<MultibodyModel*>(fullCar.model.get());
    ASSERT_NE(car, nullptr);
    check("full car", *car, 0.7);
    // a layout: at 3 s the bogie is in the clothoid (front and rear frames at different
    // curvature and cant, each local frame's pose from the layout)
    ModelSetup entry = buildModel(
        loadScenario(BOGIE_SOURCE_DIR "/examples/scenarios/curve-entry.yaml"), "simbody");
    auto* onLayout = dynamic_cast<MultibodyModel*>(entry.model.get());
    ASSERT_NE(onLayout, nullptr);
    check("curve entry (layout)", *onLayout, 3.0);
    EXPECT_GT(compared, 100);
}

// The default solver, erk4 (ARKODE's explicit classic Runge-Kutta 4 with Simbody as its
// right-hand side: rtol 1e-5, atol 1e-6 m, rates x 100 1/s, each spin speed carried as its
// perturbation from rolling), against Simbody's RK Merson at rtol 1e-8 on the hunting cycle at
// 130 m/s (2 s from tests/data/hunting-130mps-state.csv, outputs every 1 ms): q1's amplitude
// (half peak-to-peak) within 0.2 % and its frequency within 0.1 % (the accuracy aimed at for the
// defaults; measured 1.1e-4 and 1.2e-5, erk3 4e-5 and 3e-5), q1 within 1 % of the amplitude at
// every output (the phase drift of 2 s; measured 1.6e-3), the spin angles integrated along with the
// rest (within 1 mrad after 2 s, of about 570 rad), the energy of the two output states within
// 1e-5.
TEST(MultibodyContact, DefaultSolverAgreesWithTightRungeKuttaMersonOnTheHuntingCycle) {
    MultibodyModel mb(kCooperrider, reportParameters(), reportTable());
    mb.setProgram(program(130));
    const StateVector y0 =
        readStateFile(BOGIE_TEST_DIR "/data/hunting-130mps-state.csv", mb.layout());
    struct Out {
        std::unique_ptr<test::Run> run;
        std::vector<std::pair<std::string, double>> extras;
        double energy = 0;
        long steps = 0;
    };
    auto run = [&](const SolverSettings& s) {
        auto integ = makeSimbodyIntegrator(mb, s);
        Out o;
        o.run = simulate(mb, *integ, y0, 2.0, 1e-3);
        EXPECT_FALSE(o.run->result.solverFailed || o.run->result.derailed);
        o.extras = integ->extraOutputs();
        o.energy = dynamic_cast<SimbodyTimeIntegrator&>(*integ).energy();
        o.steps = integ->stats().steps;
        return o;
    };
    const Out fast = run(defaultSimbodySolver());
    const Out tight = run(solver("rk-merson", 1e-8));
    ASSERT_EQ(fast.run->rec.t.size(), tight.run->rec.t.size());
    const auto a = fast.run->rec.series(st::q1), b = tight.run->rec.series(st::q1);
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = maxAbs(worst, a[i] - b[i]);
    const double Aa = fast.run->amplitude(st::q1, 0.0, 2.0);
    const double Ab = tight.run->amplitude(st::q1, 0.0, 2.0);
    const double fa = fast.run->frequency(st::q1, 2.0), fb = tight.run->frequency(st::q1, 2.0);
    std::printf(
        "erk4 (defaults, %ld steps) against RK Merson at 1e-8 (%ld steps), 2 s at 130 m/s: q1 "
        "amplitude %.5f against %.5f mm, frequency %.5f against %.5f Hz, every output within "
        "%.3g of the amplitude\n",
        fast.steps, tight.steps, Aa * 1e3, Ab * 1e3, fa, fb, worst / Ab);
    EXPECT_GT(Ab, 4e-3);  // on the cycle
    EXPECT_NEAR(Aa / Ab, 1.0, 2e-3);
    EXPECT_NEAR(fa / fb, 1.0, 1e-3);
    EXPECT_LT(worst / Ab, 1e-2);
    ASSERT_EQ(fast.extras.size(), 2u);
    ASSERT_EQ(tight.extras.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_EQ(fast.extras[k].first, tight.extras[k].first);
        EXPECT_GT(std::fabs(tight.extras[k].second), 500.0) << tight.extras[k].first;
        EXPECT_NEAR(fast.extras[k].second, tight.extras[k].second, 1e-3) << fast.extras[k].first;
    }
    EXPECT_NEAR(fast.energy / tight.energy, 1.0, 1e-5)
        << fast.energy << " J against " << tight.energy << " J";
}

// Why the default is erk4 and not Bogacki-Shampine (erk3, the default before): on the hunting
// cycle at 130 m/s both take steps at the stability limit of the wheelset contact modes (230-270
// Hz, almost undamped), sqrt(3) / |lambda| for erk3 with three evaluations a step, 2 sqrt(2) /
// |lambda| for classic Runge-Kutta 4 with four. erk4 at its default tolerances then takes at
// most 90 % of the evaluations of erk3 at the same tolerances over 10 s (measured 88 %: 27.3 k
// against 31.1 k, both with the step cap at their stability limits; 83 % over 2 s before the
// cap, which saves erk3 more rejected steps than erk4), with longer steps (at least 1.3 times,
// measured 1.53; without erk4's stability interval the same steps), both within the
// accuracy aims of q1's amplitude (0.2 %) of each other. A count, not a time: the evaluations
// are what the wall time of the multibody model is made of. Seen failing with erk3's table in
// erk4's place.
TEST(MultibodyContact, DefaultSolverTakesFewerEvaluationsThanBogackiShampineOnTheHuntingCycle) {
    MultibodyModel mb(kCooperrider, reportParameters(), reportTable());
    mb.setProgram(program(130));
    const StateVector y0 =
        readStateFile(BOGIE_TEST_DIR "/data/hunting-130mps-state.csv", mb.layout());
    auto run = [&](const std::string& name, IntegratorStats& st) {
        SolverSettings s = defaultSimbodySolver();
        s.name = name;
        auto integ = makeSimbodyIntegrator(mb, s);
        auto r = simulate(mb, *integ, y0, 10.0, 1e-3);
        EXPECT_FALSE(r->result.solverFailed || r->result.derailed) << name;
        st = integ->stats();
        return r->amplitude(st::q1, 9.0, 10.0);
    };
    IntegratorStats s4, s3;
    const double a4 = run("erk4", s4), a3 = run("erk3", s3);
    std::printf(
        "10 s at 130 m/s, default tolerances: erk4 %ld steps, %ld evaluations, q1 %.5f mm; "
        "erk3 %ld steps, %ld evaluations, q1 %.5f mm\n",
        s4.steps, s4.rhsEvaluations, a4 * 1e3, s3.steps, s3.rhsEvaluations, a3 * 1e3);
    EXPECT_EQ(defaultSimbodySolver().name, "erk4");
    EXPECT_LT(static_cast<double>(s4.rhsEvaluations), 0.9 * static_cast<double>(s3.rhsEvaluations));
    EXPECT_GT(static_cast<double>(s3.steps), 1.3 * static_cast<double>(s4.steps));
    EXPECT_NEAR(a4 / a3, 1.0, 2e-3);
}

// The step cap at the stability limit of the linearized start (time_integrator.h,
// stability_step.h) on the hunting cycle at 130 m/s: the limit of erk4 on the wheelset contact
// modes is 1.69 ms (2 sqrt 2 / |lambda|, |lambda| = 1673 1/s), within 2 % of 2 sqrt 2 / (2 pi
// 266 Hz), the fastest contact mode's frequency (README); without the cap the error control
// finds the limit by rejecting steps. Over 10 s: with the cap at most half the rejected steps and
// at most 95 % of the evaluations (measured 75 against 759 rejected, 25.6 k against 28.5 k
// evaluations), q1's amplitude over the last second within 0.2 % of each other (measured 4.8299
// against 4.8297 mm; RK Merson at 1e-9: 4.8292). Seen failing with the cap off by default.
TEST(MultibodyContact, StepCapAtTheStabilityLimitSavesTheRejectedSteps) {
    MultibodyModel mb(kCooperrider, reportParameters(), reportTable());
    mb.setProgram(program(130));
    StateVector y0 = StateVector::Zero(mb.layout().size());
    y0[mb.layout().find("q1")] = 1e-3;
    auto run = [&](bool cap, IntegratorStats& st) {
        SolverSettings s = defaultSimbodySolver();
        if (!cap) s.stabilityStepCap = false;
        auto integ = makeSimbodyIntegrator(mb, s);
        auto r = simulate(mb, *integ, y0, 10.0, 1e-3);
        EXPECT_FALSE(r->result.solverFailed || r->result.derailed);
        st = integ->stats();
        return r->amplitude(st::q1, 9.0, 10.0);
    };
    IntegratorStats on, off;
    const double aOn = run(true, on), aOff = run(false, off);
    std::printf(
        "10 s at 130 m/s, erk4: cap %.4f ms, %ld evaluations, %ld rejected, q1 %.5f mm; "
        "without: %ld evaluations, %ld rejected, q1 %.5f mm\n",
        on.stabilityStepCap_s * 1e3, on.rhsEvaluations, on.errorTestFailures, aOn * 1e3,
        off.rhsEvaluations, off.errorTestFailures, aOff * 1e3);
    EXPECT_NEAR(on.stabilityStepCap_s, 2 * std::sqrt(2.0) / (2 * M_PI * 266), 0.02 * 1.69e-3);
    EXPECT_EQ(off.stabilityStepCap_s, 0.0);
    EXPECT_LT(2 * on.errorTestFailures, off.errorTestFailures);
    EXPECT_LT(static_cast<double>(on.rhsEvaluations),
              0.95 * static_cast<double>(off.rhsEvaluations));
    EXPECT_NEAR(aOn / aOff, 1.0, 2e-3);
}

// The solver a name selects: the empty name is the default (erk4), a reference-model implicit
// name (bdf, sdirk, esdirk) falls back to it with a warning that names the choices, erk3 and the
// others stay themselves. Seen failing with the fallback left at erk3.
TEST(MultibodyContact, EmptyAndImplicitSolverNamesSelectTheDefault) {
    MultibodyModel mb(kCooperrider, reportParameters(), reportTable());
    mb.setProgram(program(130));
    for (const char* name : {"", "bdf", "sdirk", "esdirk", "erk4", "erk3", "rk-merson"}) {
        SolverSettings s = defaultSimbodySolver();
        s.name = name;
        std::string warning;
        auto integ = makeSimbodyIntegrator(mb, s, &warning);
        const std::string n = name;
        const bool implicitName = n == "bdf" || n == "sdirk" || n == "esdirk";
        const std::string expected =
            "simbody-" + (n.empty() || implicitName ? std::string("erk4") : n);
        EXPECT_EQ(integ->name(), expected) << "'" << n << "'";
        if (implicitName) {
            EXPECT_NE(warning.find("uses erk4"), std::string::npos) << warning;
            EXPECT_NE(warning.find("erk4 | erk3 | erk"), std::string::npos) << warning;
        } else {
            EXPECT_TRUE(warning.empty()) << "'" << n << "': " << warning;
        }
    }
}

// During a speed ramp the default solver carries each spin speed as beta = u - V(t)/r0, so its
// derivative takes -dV/dt / r0: 2 s from the 60 m/s limit cycle
// (tests/data/hunting-60mps-state.csv, flange contact) braking at 2 m/s per s, against Simbody's RK
// Merson at rtol 1e-8 (which integrates u itself): the mean of each spin perturbation over the 2 s
// within 1e-3 rad/s of RK Merson's (measured 9e-5; without the -dV/dt / r0 term, which the
// longitudinal creep forces then balance at an offset, 1.5e-2 and 8e-3 rad/s, and q1 3.3 % off), q1
// within 1 % of its amplitude at every output (measured 3.6e-3: the phase drift of 2 s of
// flange-contact hunting; pointwise the spin perturbations' spikes at each flange contact differ by
// up to 2 % of their range for that reason).
TEST(MultibodyContact, DefaultSolverFollowsASpeedRampLikeRungeKuttaMerson) {
    MultibodyModel mb(kCooperrider, reportParameters(), reportTable());
    OperatingProgram p = program(60);
    p.speedRate_mps2 = -2;
    mb.setProgram(p);
    const StateVector y0 =
        readStateFile(BOGIE_TEST_DIR "/data/hunting-60mps-state.csv", mb.layout());
    auto run = [&](const SolverSettings& s) {
        auto integ = makeSimbodyIntegrator(mb, s);
        auto r = simulate(mb, *integ, y0, 2.0, 1e-3);
        EXPECT_FALSE(r->result.solverFailed || r->result.derailed);
        return r;
    };
    const auto fast = run(defaultSimbodySolver());
    const auto tight = run(solver("rk-merson", 1e-8));
    ASSERT_EQ(fast->rec.t.size(), tight->rec.t.size());
    double worstQ1 = 0, amplitude = 0;
    for (std::size_t i = 0; i < fast->rec.t.size(); ++i) {
        worstQ1 = maxAbs(worstQ1, fast->rec.y[i][st::q1] - tight->rec.y[i][st::q1]);
        amplitude = maxAbs(amplitude, tight->rec.y[i][st::q1]);
    }
    auto mean = [](const std::vector<double>& v) {
        double sum = 0;
        for (double x : v) sum += x;
        return sum / static_cast<double>(v.size());
    };
    for (const char* name : {"beta_f", "beta_r"}) {
        const int b = mb.layout().find(name);
        ASSERT_GE(b, 0) << name;
        const double mf = mean(fast->rec.series(b)), mt = mean(tight->rec.series(b));
        std::printf(
            "braking from 60 m/s at 2 m/s per s, mean %s over 2 s: erk4 %.5f, RK Merson "
            "1e-8 %.5f rad/s\n",
            name, mf, mt);
        EXPECT_NEAR(mf, mt, 1e-3) << name;
    }
    std::printf("q1 within %.3g of its amplitude (%.3f mm)\n", worstQ1 / amplitude,
                amplitude * 1e3);
    EXPECT_GT(amplitude, 1e-3);  // hunting
    EXPECT_LT(worstQ1 / amplitude, 1e-2);
}

// A model whose program changes must forget what its track frames cached for the earlier one
// (OffsetMotion keeps its last three poses by time; `bogie equilibrium --sweep` reuses one model
// for every radius): after R = 600 m, the right-hand side at R = 1000 m is a fresh model's, bit
// for bit, at the same t and state. (Measured without the program-version check: the sweep's
// equilibria at 650-3000 m off by up to 1.4 mrad.)
TEST(MultibodyContact, AModelGivenAnotherCurveForgetsTheFormerOne) {
    std::mt19937 rng(7);
    const StateVector y = typicalState(rng);
    const double phi = 2 * kPi / 180;
    MultibodyModel reused(kCooperrider, reportParameters(), reportTable());
    StateVector f600, fReused, fFresh;
    reused.setProgram(program(30, 600, phi));
    reused.rhs(0.0, y, f600);
    reused.setProgram(program(30, 1000, phi));
    reused.rhs(0.0, y, fReused);
    MultibodyModel fresh(kCooperrider, reportParameters(), reportTable());
    fresh.setProgram(program(30, 1000, phi));
    fresh.rhs(0.0, y, fFresh);
    EXPECT_GT((f600 - fFresh).cwiseAbs().maxCoeff(), 1e-6);  // the radius matters here
    for (int i = 0; i < fFresh.size(); ++i)
        EXPECT_EQ(fReused[i], fFresh[i]) << reused.layout().name(i);
}

// 130 m/s, from q1 = 1 mm: both models reach the hunting limit cycle; frequency over the last 2 s
// of 10 s. The reference model hunts at about 5.7 Hz (report: just under 6 Hz).
TEST(MultibodyContact, HuntsAt130mpsAtTheReferenceFrequency) {
    StateVector y0 = reportState();
    y0[st::q1] = 1e-3;
    MultibodyModel mb(kCooperrider, reportParameters(), reportTable());
    mb.setProgram(program(130));
    auto mi = makeSimbodyIntegrator(mb, solver("rk-merson", 1e-5));
    auto runM = simulate(mb, *mi, y0, 10.0);
    ReferenceModel ref(reportParameters(), reportTable());
    ref.setProgram(program(130));
    auto ri = makeSundialsIntegrator(ref, solver("bdf", 1e-8));
    auto runR = simulate(ref, *ri, y0, 10.0);
    const double fM = runM->frequency(st::q1, 2.0), fR = runR->frequency(st::q1, 2.0);
    const double aM = runM->amplitude(st::q1, 8, 10), aR = runR->amplitude(st::q1, 8, 10);
    std::printf(
        "130 m/s hunting: multibody %.4f Hz, %.3f mm; reference %.4f Hz, %.3f mm; "
        "frequency difference %.2f %%\n",
        fM, aM * 1e3, fR, aR * 1e3, 100 * (fM / fR - 1));
    EXPECT_GT(aM, 3e-3);  // grown from 1 mm to a limit cycle of several mm
    EXPECT_GT(aR, 3e-3);
    EXPECT_NEAR(fM, fR, 0.05 * fR);
}

namespace {

struct Equilibrium {
    StateVector y;
};

// Settles by simulation (6 s), then Newton on the right-hand side (the lightly damped modes of
// the report's equations would need a long run); central-difference Jacobian over the 30 states.
StateVector settle(BogieModel& model, TimeIntegrator& integ, double tEnd) {
    auto run = simulate(model, integ, reportState(), tEnd, 0.01);
    StateVector y = run->result.finalState;
    StateVector f;
    for (int it = 0; it < 10; ++it) {
        model.rhs(0, y, f);
        Eigen::MatrixXd J(kNumStates, kNumStates);
        for (int j = 0; j < kNumStates; ++j) {
            const double h = 1e-7 * std::max(1e-3, std::abs(y[j]));
            StateVector yp = y, ym = y, fp(kNumStates), fm(kNumStates);
            yp[j] += h;
            ym[j] -= h;
            model.rhs(0, yp, fp);
            model.rhs(0, ym, fm);
            J.col(j) = (fp - fm) / (2 * h);
        }
        const StateVector dy = J.fullPivLu().solve(-f);
        y += dy;
        if (dy.cwiseAbs().maxCoeff() < 1e-12) break;
    }
    model.rhs(0, y, f);
    // the equilibrium near the settled state (lateral displacements within 0.1 mm; the car-body
    // roll is still swinging slowly after 6 s), residual accelerations tiny
    for (int k : {st::q1, st::q3, st::q5})
        EXPECT_LT(std::abs(y[k] - run->result.finalState[k]), 1e-4) << stateName(k);
    EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-6);
    return y;
}

std::string readText(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

// Curve R = 1000 m, 2 deg, 30 m/s. The wheelsets agree within 0.5 mm. The frame does not, and the
// difference is explained term by term (docs/multibody-model.md, "Curve equilibrium"):
//  (1) load path of the carried half car: here its weight enters the frame at the secondary
//      suspension, so its lateral component m_c/2 g sin(phi) shifts the frame against the
//      wheelsets by that force over the four primary lateral springs; the report adds it to the
//      wheelsets (m_x g Phi_se). Moving the carried load onto the axle boxes in the model file
//      (no code change) removes this part;
//  (2) the chord offset: the wheelsets are measured in their own local track frames on the arc,
//      the report springs them to the frame as if on the chord, b^2/(2R) = 0.58 mm.
TEST(MultibodyContact, CurveEquilibriumMatchesTheReferenceModel) {
    const BogieParameters& p = reportParameters();
    const double R = 1000, phi = 2 * kPi / 180, V = 30;
    ReferenceModel ref(p, reportTable());
    ref.setProgram(program(V, R, phi));
    auto ri = makeSundialsIntegrator(ref, solver("bdf", 1e-8));
    const StateVector yr = settle(ref, *ri, 6);

    MultibodyModel mb(kCooperrider, p, reportTable());
    mb.setProgram(program(V, R, phi));
    auto mi = makeSimbodyIntegrator(mb, solver("rk-merson", 1e-7));
    const StateVector ym = settle(mb, *mi, 6);

    // Variant: the report's load path (half car on the axle boxes; primary preload frame only).
    std::string text = readText(kCooperrider);
    text = std::regex_replace(text, std::regex("\\(m_f_kg/4 \\+ m_c_kg/8\\) \\* g_m_per_s2"),
                              "m_f_kg/4 * g_m_per_s2");
    text = std::regex_replace(
        text,
        std::regex("body=\"frame\" point=\"0 (\\$\\{-?d2_m\\}) \\$\\{h2_m\\}\" "
                   "mass=\"\\$\\{m_c_kg/4\\}\""),
        "body=\"axlebox_front\" point=\"0 $1 0\" mass=\"${m_c_kg/8}\"/>"
        "<carried_load name=\"x$1\" body=\"axlebox_rear\" point=\"0 $1 0\" mass=\"${m_c_kg/8}\"");
    TempDir dir;
    const std::string variant = dir.file("report-load-path.urdf");
    std::ofstream(variant) << text;
    MultibodyModel mv(variant, p, reportTable());
    mv.setProgram(program(V, R, phi));
    auto vi = makeSimbodyIntegrator(mv, solver("rk-merson", 1e-7));
    const StateVector yv = settle(mv, *vi, 6);

    auto mm = [](double x) { return x * 1e3; };
    std::printf(
        "curve equilibrium [mm]      q1 front   q3 rear    q5 frame   (q8 car body [mrad])\n");
    std::printf("  reference                %9.4f  %9.4f  %9.4f  %9.4f\n", mm(yr[st::q1]),
                mm(yr[st::q3]), mm(yr[st::q5]), mm(yr[st::q8]));
    std::printf("  multibody                %9.4f  %9.4f  %9.4f  %9.4f\n", mm(ym[st::q1]),
                mm(ym[st::q3]), mm(ym[st::q5]), mm(ym[st::q8]));
    std::printf("  multibody, report loads  %9.4f  %9.4f  %9.4f  %9.4f\n", mm(yv[st::q1]),
                mm(yv[st::q3]), mm(yv[st::q5]), mm(yv[st::q8]));
    EXPECT_NEAR(ym[st::q1], yr[st::q1], 0.5e-3);
    EXPECT_NEAR(ym[st::q3], yr[st::q3], 0.5e-3);
    EXPECT_NEAR(yv[st::q1], yr[st::q1], 0.5e-3);
    EXPECT_NEAR(yv[st::q3], yr[st::q3], 0.5e-3);
    // (1) the load-path shift of the frame: m_c/2 g sin(phi) over 4 k1 (0.1 mm: the primary
    // lateral springs are not the only path, the secondary and the wheelset motion share it).
    const double loadPath = p.m_c_kg / 2 * p.g_m_per_s2 * std::sin(phi) / (4 * p.k1_N_per_m);
    EXPECT_NEAR(yv[st::q5] - ym[st::q5], loadPath, 0.1e-3);
    // (2) the remaining frame difference is the chord offset b^2/(2R), within 0.1 mm.
    const double chord = p.b_m * p.b_m / (2 * R);
    EXPECT_NEAR(yr[st::q5] - yv[st::q5], chord, 0.1e-3);
}

TEST(MultibodyContact, DerailmentIsReportedWithTimeAndWheelset) {
    MultibodyModel mb(kCooperrider, reportParameters(), reportTable());
    mb.setProgram(program(30));
    StateVector y = reportState();
    y[st::q3] = -1.0;  // far outside the table
    StateVector f;
    try {
        mb.rhs(1.5, y, f);
        FAIL() << "no derailment";
    } catch (const DerailmentError& e) {
        EXPECT_EQ(e.wheelset(), "rear");
        EXPECT_DOUBLE_EQ(e.time_s(), 1.5);
    }
    // in a simulation: a large initial lateral velocity throws the front wheelset off the table
    StateVector y0 = reportState();
    y0[st::q1_dot] = 5.0;
    auto integ = makeSimbodyIntegrator(mb, solver("rk-merson", 1e-6));
    auto run = simulate(mb, *integ, y0, 1.0);
    EXPECT_TRUE(run->result.derailed);
    EXPECT_EQ(run->result.derailedWheelset, "front");
}

// Where the 1.05 m/s gap between the linear critical speeds (reference 117.28, multibody
// 116.23 m/s, README) comes from, at the models' real equilibria (Newton at every speed; the
// centred state is no equilibrium of either model: its wheels creep at 1 - r(0)/r0 = 2.75e-4).
// docs/multibody-model.md, "Linear stability": the frame-roll equation, which carries the static
// loads' geometric stiffness (-162 287 N m/rad) that the report leaves out, makes the gap; taking
// that one row from the report's equations moves the multibody critical speed by +1.07 m/s, onto
// the reference model's. Every other group moves it by at most 0.1 m/s, and all rows together
// give the reference model's critical speed. Tolerances: 0.05 m/s for a critical speed (five
// times the 0.01 m/s bisection), 0.15 m/s on the frame-roll shift (the other groups' small
// opposite shifts, wheelset yaw -0.08 and wheelset roll +0.08 m/s, do not add exactly).
TEST(MultibodyContact, CriticalSpeedGapComesFromTheFrameRollEquation) {
    MultibodyModel mb(kCooperrider, reportParameters(), reportTable());
    ReferenceModel ref(reportParameters(), reportTable());
    const GapAnalysis gap =
        analyseCriticalSpeedGap(ref, mb, program(100).start, HuntingBand{}, 113.0, 120.0);
    std::printf("gap analysis: multibody %.2f m/s, all rows from the report %.2f m/s\n",
                gap.multibody_mps, gap.allReplaced_mps);
    for (const GapRow& r : gap.groups)
        std::printf("  %-42s %.2f m/s (%+.2f)\n", r.group.c_str(), r.linearCriticalSpeed_mps,
                    r.shift_mps);
    EXPECT_NEAR(gap.multibody_mps, 116.23, 0.05);
    EXPECT_NEAR(gap.allReplaced_mps, 117.28, 0.05);
    ASSERT_EQ(gap.groups.size(), reportEquationGroups().size());
    for (const GapRow& r : gap.groups) {
        if (r.group == "frame roll (q7)") {
            EXPECT_NEAR(r.shift_mps, gap.allReplaced_mps - gap.multibody_mps, 0.15) << r.group;
            EXPECT_NEAR(r.shift_mps, 1.07, 0.05) << r.group;
        } else {
            EXPECT_LE(std::fabs(r.shift_mps), 0.1) << r.group;  // also fails on NaN
        }
    }
}

// The report's ramped run (v = 35 + 0.1 t m/s, R = 1500 - 20 t m, superelevation 2 + 0.2 t deg),
// short variant (6 s of the report's 50): the ramps of speed, radius and superelevation drive the
// track frames (path motion, arc offsets, roll) and the wheelsets follow the reference model's
// within 0.5 mm at every output after the first second's transient.
TEST(MultibodyContact, RampedRunFollowsTheReferenceModel) {
    OperatingProgram prog = program(35, 1500, 2 * kPi / 180);
    prog.speedRate_mps2 = 0.1;
    prog.radiusRate_m_per_s = -20;
    prog.superelevationRate_rad_per_s = 0.2 * kPi / 180;
    MultibodyModel mb(kCooperrider, reportParameters(), reportTable());
    mb.setProgram(prog);
    ReferenceModel ref(reportParameters(), reportTable());
    ref.setProgram(prog);
    auto mi = makeSimbodyIntegrator(mb, solver("rk-merson", 1e-7));
    auto ri = makeSundialsIntegrator(ref, solver("bdf", 1e-8));
    auto rm = simulate(mb, *mi, reportState(), 6.0, 0.05);
    auto rr = simulate(ref, *ri, reportState(), 6.0, 0.05);
    ASSERT_EQ(rm->rec.t.size(), rr->rec.t.size());
    double worst = 0;
    for (std::size_t k = 0; k < rm->rec.t.size(); ++k) {
        if (rm->rec.t[k] < 1.0) continue;
        for (int s : {st::q1, st::q3}) worst = maxAbs(worst, rm->rec.y[k][s] - rr->rec.y[k][s]);
    }
    const StateVector& a = rm->result.finalState;
    const StateVector& b = rr->result.finalState;
    std::printf(
        "ramped run at 6 s: q1 %.4f / %.4f mm, q3 %.4f / %.4f mm (multibody / reference); "
        "largest wheelset difference after 1 s %.4f mm\n",
        a[st::q1] * 1e3, b[st::q1] * 1e3, a[st::q3] * 1e3, b[st::q3] * 1e3, worst * 1e3);
    EXPECT_LT(worst, 0.5e-3);
}
