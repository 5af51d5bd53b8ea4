// Model files: topology (16 DOF + 2 spin coordinates), Table 2.1 masses and inertias, parameter
// substitution, the second model file, and a clear error for each kind of bad file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "bogie/analysis/equilibrium.h"
#include "bogie/common/errors.h"
#include "mb_support.h"
#include "support/temp_dir.h"

using namespace bogie;
using namespace bogie::test;
using ::testing::HasSubstr;

namespace {

std::string readText(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Loads a model text written to a temporary file; returns the InputError message ("" if none).
std::string loadError(const std::string& text) {
    TempDir d;
    const std::string f = d.file("bad.urdf");
    std::ofstream(f) << text;
    try {
        MultibodyModel m(f, reportParameters(), reportTable());
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::string cooperrider() { return readText(kCooperrider); }

std::string replaceOnce(std::string s, const std::string& from, const std::string& to) {
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    if (p != std::string::npos) s.replace(p, from.size(), to);
    return s;
}

}  // namespace

TEST(MultibodyModelFile, CooperriderHas16DofAndTwoSpinCoordinates) {
    MultibodyModel m(kCooperrider, reportParameters(), reportTable());
    // 16 DOF: wheelsets 2 x (lateral, vertical, yaw, roll, spin), frame 5, car body roll 1.
    EXPECT_EQ(m.numFreeMobilities(), 16);
    // The 30 report states are 14 (q, qdot) pairs and 2 spin speeds; the Simbody state adds the
    // 2 spin angles: 16 free q + 16 free u = 32 = 30 + 2.
    EXPECT_EQ(m.extraColumns(), (std::vector<std::string>{"spin_f_rad", "spin_r_rad"}));
    EXPECT_EQ(m.numAuxiliaryStates(), 0);  // our spring-dampers carry no z (LinearBushing would)
    // Prescribed track frames on straight level track: the centre Planar (3) only; the local
    // frames of the wheelsets are frames of it.
    EXPECT_EQ(m.numMobilities(), 16 + 3);
    // In a curve: centre Planar (3) + 2 offset Planars on the arc (3 each) + 3 roll pins.
    m.setProgram(program(30, 1000));
    EXPECT_EQ(m.numFreeMobilities(), 16);
    EXPECT_EQ(m.numMobilities(), 16 + 3 + 6 + 3);
    // Straight and canted: the centre's roll pin (the local frames are frames of it); straight
    // and level again: no pin.
    m.setProgram(program(30, 0, 0.01));
    EXPECT_EQ(m.numMobilities(), 16 + 3 + 1);
    m.setProgram(program(30, 0));
    EXPECT_EQ(m.numMobilities(), 16 + 3);
}

TEST(MultibodyModelFile, MassesAndInertiasAreTable21) {
    const BogieParameters& p = reportParameters();
    MultibodyModel m(kCooperrider, p, reportTable());
    const auto bodies = m.bodies();
    ASSERT_EQ(bodies.size(), 4u);
    int found = 0;
    for (const auto& b : bodies) {
        std::array<double, 3> I{};
        double mass = 0;
        std::array<double, 3> com{0, 0, 0};
        if (b.name == "wheelset_front" || b.name == "wheelset_rear") {
            mass = p.m_w_kg;
            I = {p.I_wx_kg_m2, p.I_wy_kg_m2, p.I_wz_kg_m2};
        } else if (b.name == "frame") {
            mass = p.m_f_kg;
            I = {p.I_fx_kg_m2, p.I_fy_kg_m2, p.I_fz_kg_m2};
        } else if (b.name == "carbody") {
            mass = p.m_c_kg;
            I = {p.I_cx_kg_m2, p.I_cx_kg_m2, p.I_cx_kg_m2};
            com = {0, 0, p.h4_m};
        } else {
            ADD_FAILURE() << "unexpected body " << b.name;
            continue;
        }
        ++found;
        // Exact up to the %.17g round trip of the substitution and Simbody's inertia shifts.
        EXPECT_NEAR(b.mass_kg, mass, 1e-12 * mass) << b.name;
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(b.com_m[i], com[i], 1e-14) << b.name;
        }
        // Principal moments come out of an eigen-decomposition in any order: compare sorted.
        auto a = b.inertia_kg_m2;
        std::sort(a.begin(), a.end());
        std::sort(I.begin(), I.end());
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], I[i], 1e-9 * I[i]) << b.name;
    }
    EXPECT_EQ(found, 4);
}

// One source of truth: every number of a parameter set enters a model file through ${...}. Every
// numeric literal left in every model file in models/ (comments and ${...} removed), in any
// spelling ("1823000", "1.823e6", "1823000.0"), is parsed and compared with every value of every
// parameter set in data/parameters/ to 1e-9 relative (either sign). Literals 0 and +-1 are
// structure (axes, zero offsets, joint limits) and cannot be told from a parameter of that value;
// parameters whose value is 0 or +-1 are therefore not checked, and a test below makes sure the
// check sees a repeated value at all.
namespace {
std::vector<std::string> repeatedParameters(const std::string& modelText,
                                            const std::vector<BogieParameters>& sets) {
    std::string text = std::regex_replace(modelText, std::regex("<!--[\\s\\S]*?-->"), "");
    text = std::regex_replace(text, std::regex("\\$\\{[^}]*\\}"), " ");
    // a number not glued to a name (link names such as "ws1_lat" hold digits)
    const std::regex number("(^|[^A-Za-z0-9_.])([-+]?(\\d+\\.?\\d*|\\.\\d+)([eE][-+]?\\d+)?)");
    std::vector<std::string> found;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), number);
         it != std::sregex_iterator(); ++it) {
        const double v = std::strtod((*it)[2].str().c_str(), nullptr);
        for (const BogieParameters& p : sets) {
            for (const auto& [key, q] : p.values) {
                if (q == 0 || std::fabs(q) == 1) continue;
                if (std::fabs(std::fabs(v) - std::fabs(q)) <= 1e-9 * std::fabs(q))
                    found.push_back(key + " = " + (*it)[2].str() + " (" + p.name + ")");
            }
        }
    }
    return found;
}

std::vector<BogieParameters> allParameterSets() {
    std::vector<BogieParameters> sets;
    for (const auto& e : std::filesystem::directory_iterator(BOGIE_TEST_DATA_DIR "/parameters"))
        if (e.path().extension() == ".yaml") sets.push_back(loadParameters(e.path().string()));
    return sets;
}
}  // namespace

TEST(MultibodyModelFile, NoParameterValueIsRepeatedInTheModelFiles) {
    const auto sets = allParameterSets();
    ASSERT_GE(sets.size(), 2u);
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(kModels)) {
        if (e.path().extension() != ".urdf") continue;
        ++files;
        for (const std::string& r : repeatedParameters(readText(e.path().string()), sets))
            ADD_FAILURE() << e.path().filename().string() << " repeats " << r;
    }
    EXPECT_GE(files, 3);
}

// The check above finds a parameter value however it is spelled, and not inside names or
// ${...} expressions.
TEST(MultibodyModelFile, RepeatedParameterCheckFindsEverySpelling) {
    const std::vector<BogieParameters> sets{reportParameters()};
    for (const char* spelling : {"1823000", "1823000.0", "1.823e6", "1.823E+06", "-1823000"}) {
        const std::string text =
            std::string("<x stiffness=\"0 ") + spelling + " 0\"/><!-- 1823000 -->";
        EXPECT_EQ(repeatedParameters(text, sets).size(), 1u) << spelling;
    }
    EXPECT_TRUE(repeatedParameters("<x a=\"${k1_N_per_m}\" link=\"ws1823000\"/>", sets).empty());
    EXPECT_EQ(repeatedParameters("<x xyz=\"0 0.425 0\"/>", sets).size(), 1u);  // r0_m
}

TEST(MultibodyModelFile, ExpressionsOverParameterKeys) {
    const BogieParameters& p = reportParameters();
    EXPECT_DOUBLE_EQ(evaluateModelExpression("r0_m + h1_m", p), p.r0_m + p.h1_m);
    EXPECT_DOUBLE_EQ(evaluateModelExpression("-(m_f_kg/4 + m_c_kg/8) * g_m_per_s2", p),
                     -(p.m_f_kg / 4 + p.m_c_kg / 8) * p.g_m_per_s2);
    EXPECT_DOUBLE_EQ(evaluateModelExpression("2*3-4/8", p), 5.5);
    EXPECT_THROW(evaluateModelExpression("r0_m +", p), InputError);
    EXPECT_THROW(evaluateModelExpression("nonsense_key", p), InputError);
}

TEST(MultibodyModelFile, YawDamperVariantLoadsAndRunsWithoutCodeChanges) {
    MultibodyModel m(kModels + "/cooperrider-yaw-damper.urdf", reportParameters(), reportTable());
    EXPECT_EQ(m.numFreeMobilities(), 16);
    m.setProgram(program(60));
    auto integ = makeSimbodyIntegrator(m, solver("rk-merson", 1e-5));
    StateVector y0 = reportState();
    y0[st::q1] = 1e-3;
    auto run = simulate(m, *integ, y0, 0.5);
    EXPECT_FALSE(run->result.derailed);
    EXPECT_TRUE(run->result.finalState.allFinite());
    // The extra dampers act on the frame yaw relative to the car body: its yaw rate responds.
    StateVector y = reportState();
    y[st::q6_dot] = 0.01;
    MultibodyModel base(kCooperrider, reportParameters(), reportTable());
    base.setProgram(program(60));
    StateVector f1, f2;
    m.rhs(0, y, f1);
    base.rhs(0, y, f2);
    const double D6 = reportParameters().D6_N_m_s_per_rad;
    // Twice the yaw damping: the extra angular deceleration is D6 * 0.01 / Ifz.
    EXPECT_NEAR(f2[st::q6_dot] - f1[st::q6_dot], D6 * 0.01 / reportParameters().I_fz_kg_m2,
                1e-6 * D6 * 0.01 / reportParameters().I_fz_kg_m2);
}

TEST(MultibodyModelFile, MalformedXmlIsAnErrorWithTheLine) {
    const std::string e = loadError(
        replaceOnce(cooperrider(), "<link name=\"frame_lat\"/>", "<link name=\"frame_lat\">"));
    EXPECT_THAT(e, HasSubstr("malformed XML"));
    EXPECT_THAT(e, HasSubstr("bad.urdf:"));
}

TEST(MultibodyModelFile, UnknownElementIsAnErrorNamingIt) {
    const std::string e =
        loadError(replaceOnce(cooperrider(), "<link name=\"frame_lat\"/>",
                              "<link name=\"frame_lat\"/><yaw_dampr name=\"x\"/>"));
    EXPECT_THAT(e, HasSubstr("unknown element <yaw_dampr>"));
}

TEST(MultibodyModelFile, MissingMassIsAnErrorNamingTheLink) {
    const std::string e = loadError(replaceOnce(cooperrider(), "<mass value=\"${m_f_kg}\"/>", ""));
    EXPECT_THAT(e, HasSubstr("<link name=\"frame\">: <inertial> without <mass"));
}

TEST(MultibodyModelFile, JointToMissingLinkIsAnErrorNamingTheJoint) {
    const std::string e = loadError(replaceOnce(cooperrider(), "<parent link=\"frame_rolled\"/>",
                                                "<parent link=\"frame_roled\"/>"));
    EXPECT_THAT(
        e, HasSubstr("<joint name=\"frame_pitch\">: parent link 'frame_roled' does not exist"));
}

TEST(MultibodyModelFile, CycleIsAnError) {
    // frame_lat's parent becomes frame (its own descendant): frame_lat -> ... -> frame ->
    // frame_lat.
    const std::string e =
        loadError(replaceOnce(cooperrider(), "<parent link=\"track\"/> <child link=\"frame_lat\"/>",
                              "<parent link=\"frame\"/> <child link=\"frame_lat\"/>"));
    EXPECT_THAT(e, HasSubstr("cycle"));
}

TEST(MultibodyModelFile, SecondParentIsAnError) {
    const std::string e = loadError(replaceOnce(
        cooperrider(), "<link name=\"frame_lat\"/>",
        "<link name=\"frame_lat\"/><joint name=\"extra\" type=\"fixed\"><parent link=\"track\"/>"
        "<child link=\"frame_vert\"/></joint>"));
    EXPECT_THAT(e, HasSubstr("already has a parent joint"));
}

TEST(MultibodyModelFile, SuspensionElementErrorsNameTheElement) {
    EXPECT_THAT(
        loadError(replaceOnce(cooperrider(), "body2=\"carbody\" point2=\"0 ${d2_m}",
                              "body2=\"car_body\" point2=\"0 ${d2_m}")),
        HasSubstr("<spring_damper name=\"secondary_left\">: body2 'car_body' is not a link"));
    EXPECT_THAT(
        loadError(replaceOnce(cooperrider(), "stiffness=\"${k6_N_m_per_rad}\"", "")),
        HasSubstr("<torsion_spring_damper name=\"secondary_yaw\">: missing attribute 'stiffness'"));
    EXPECT_THAT(loadError(replaceOnce(cooperrider(), "axis=\"0 0 1\"\n",
                                      "axis=\"0 0 1\" stifness=\"1\"\n")),
                HasSubstr("unknown attribute 'stifness'"));
    EXPECT_THAT(loadError(replaceOnce(cooperrider(), "${k1_N_per_m}", "${k1_N_per_mm}")),
                HasSubstr("unknown parameter key 'k1_N_per_mm'"));
    EXPECT_THAT(loadError(replaceOnce(cooperrider(),
                                      "<coordinate name=\"q8\" joint=\"carbody_roll\"/>", "")),
                HasSubstr("<joint name=\"carbody_roll\">: its coordinate is not mapped"));
    // carried_load once parsed a track= attribute and ignored it; it is not part of the schema
    EXPECT_THAT(
        loadError(replaceOnce(cooperrider(), "<carried_load name=\"half_car_left\"",
                              "<carried_load track=\"track_front\" name=\"half_car_left\"")),
        HasSubstr("<carried_load name=\"half_car_left\">: unknown attribute 'track' "
                  "(allowed: name, body, point, mass, centrifugal)"));
}

TEST(MultibodyModelFile, MasslessTerminalLinkIsAnError) {
    const std::string e = loadError(replaceOnce(
        cooperrider(), "<link name=\"frame_lat\"/>",
        "<link name=\"frame_lat\"/><joint name=\"dangling\" type=\"fixed\"><parent link=\"frame\"/>"
        "<child link=\"tip\"/></joint><link name=\"tip\"/>"));
    EXPECT_THAT(e, HasSubstr("<link name=\"tip\">: a massless link must not be terminal"));
}

// Findings of the model-file fuzzer (fuzz/fuzz_model_file.cpp), fixed: malformed or out-of-range
// numbers and unbounded nesting in ${...} are model-file errors, never library exceptions or a
// stack overflow.
TEST(MultibodyModelFile, FuzzFindingsAreInputErrors) {
    const BogieParameters& p = reportParameters();
    EXPECT_THROW(evaluateModelExpression(".", p), InputError);      // std::stod threw here
    EXPECT_THROW(evaluateModelExpression("1e999", p), InputError);  // out of range
    EXPECT_THROW(evaluateModelExpression(std::string(100000, '-') + "1", p), InputError);
    EXPECT_THROW(evaluateModelExpression(std::string(100000, '(') + "1", p), InputError);
    EXPECT_DOUBLE_EQ(evaluateModelExpression("--1", p), 1.0);
    for (const auto& e :
         std::filesystem::directory_iterator(BOGIE_TEST_DIR "/fuzz_regressions/model_file")) {
        try {
            MultibodyModel m(e.path().string(), reportParameters(), reportTable());
        } catch (const InputError&) {
        } catch (const std::exception& ex) {
            ADD_FAILURE() << e.path() << ": " << ex.what();
        }
    }
}

namespace {
// models/cooperrider-absorber.urdf: the Cooperrider model plus a lateral vibration absorber on the
// frame, 1 kg on a 1e4 N/m spring (100 rad/s), damping ratio 0.3, along the frame's own y axis: a
// degree of freedom beyond the report's 30 states, added by the model file alone.
const std::string kAbsorber = kModels + "/cooperrider-absorber.urdf";
std::string withAbsorber() { return readText(kAbsorber); }
}  // namespace

// Settled in the R = 1000 m, 2 deg curve at 30 m/s, the absorber sits where its spring balances
// the lateral acceleration along the frame's y axis: x = m (V^2/R cos(phi) - g sin(phi)) / k =
// 5.567e-5 m outwards (+y in a right-hand curve), with phi the superelevation plus the frame's
// own roll q7 (about 1 mrad, 2 % of the result). Tolerance 0.5 % (0.14 % seen): after 4 s the
// lightly damped car-body roll mode (0.22 Hz) still moves the frame a little. The extra
// coordinate is part of the model's state: absorber_y [m] and absorber_y_dot [m/s] after the
// report's 30 states, and every analysis sees it (the equilibrium by Newton gives the same).
TEST(MultibodyModelFile, ExtraDegreeOfFreedomFromTheModelFileAlone) {
    MultibodyModel m(kAbsorber, reportParameters(), reportTable());
    EXPECT_EQ(m.numFreeMobilities(), 17);
    ASSERT_EQ(m.layout().size(), 32);
    const int x0 = m.layout().findCoordinate("absorber_y");
    ASSERT_EQ(x0, 30);
    EXPECT_EQ(m.layout()[x0].unit, "m");
    EXPECT_EQ(m.layout().name(x0 + 1), "absorber_y_dot");
    EXPECT_EQ(m.extraColumns(), (std::vector<std::string>{"spin_f_rad", "spin_r_rad"}));
    const double V = 30, R = 1000, phi = 2 * M_PI / 180;
    m.setProgram(program(V, R, phi));
    auto integ = makeSimbodyIntegrator(m, solver("rk-merson", 1e-7));
    auto run = simulate(m, *integ, StateVector::Zero(32), 4.0, 0.01);
    ASSERT_FALSE(run->result.derailed);
    const double x = run->result.finalState[x0], xdot = run->result.finalState[x0 + 1];
    const double g = reportParameters().g_m_per_s2;
    // The frame's y axis is the track's, rolled by the frame roll q7 (positive q7 lifts the left).
    const double tilt = phi + run->result.finalState[st::q7];
    const double expected = (V * V / R * std::cos(tilt) - g * std::sin(tilt)) / 1e4;
    std::printf("absorber in the curve: %.6g m (expected %.6g m; frame roll %.4g mrad)\n", x,
                expected, run->result.finalState[st::q7] * 1e3);
    EXPECT_NEAR(x, expected, 5e-3 * expected);
    EXPECT_LT(std::fabs(xdot), 1e-5);
    // Newton on the 32 states from the settled run (every analysis sees the absorber): at the
    // equilibrium, free of the settling run's slow car-body roll, the absorber sits at the
    // formula's value for the equilibrium's frame roll to 1e-3 (the geometric coupling of the
    // frame's other small rotations is of that order)
    const EquilibriumResult eq = findEquilibrium(m, 0, run->result.finalState);
    const double tiltEq = phi + eq.y[st::q7];
    const double expectedEq = (V * V / R * std::cos(tiltEq) - g * std::sin(tiltEq)) / 1e4;
    std::printf("absorber at the equilibrium: %.6g m (expected %.6g m)\n", eq.y[x0], expectedEq);
    EXPECT_NEAR(eq.y[x0], expectedEq, 1e-3 * expectedEq);
}

// Coordinate names are state (CSV) names: each is unique, letters, digits and _.
TEST(MultibodyModelFile, CoordinateNamesAreUniqueStateNames) {
    const std::string twice = replaceOnce(cooperrider(), "<coordinate name=\"q2\" joint",
                                          "<coordinate name=\"q1\" joint");
    EXPECT_THAT(loadError(twice), HasSubstr("<coordinate name=\"q1\">: the name is used by the "
                                            "coordinate of line"));
    const std::string rate = replaceOnce(cooperrider(), "<coordinate name=\"q2\" joint",
                                         "<coordinate name=\"q1_dot\" joint");
    EXPECT_THAT(loadError(rate), HasSubstr("the name is used by the coordinate of line"));
    const std::string badName = replaceOnce(withAbsorber(), "name=\"absorber_y\"", "name=\"a,b\"");
    EXPECT_THAT(loadError(badName), HasSubstr("use letters, digits and _"));
    const std::string none =
        replaceOnce(cooperrider(), "<coordinate name=\"q1\" joint", "<coordinate joint");
    EXPECT_THAT(loadError(none), HasSubstr("missing attribute 'name'"));
}

// A vehicle model needs its wheelsets, each with its own name and existing coordinates.
TEST(MultibodyModelFile, WheelsetErrorsNameTheElement) {
    std::string noContacts = cooperrider();
    for (const char* name : {"front", "rear"}) {
        const auto p = noContacts.find(std::string("<wheel_rail_contact name=\"") + name);
        ASSERT_NE(p, std::string::npos);
        noContacts.erase(p, noContacts.find("/>", p) + 2 - p);
    }
    EXPECT_THAT(loadError(noContacts), HasSubstr("no <wheel_rail_contact>: a vehicle model needs"));
    EXPECT_THAT(loadError(replaceOnce(cooperrider(), "<wheel_rail_contact name=\"rear\"",
                                      "<wheel_rail_contact name=\"front\"")),
                HasSubstr("<wheel_rail_contact name=\"front\">: the name is used by the "
                          "wheel_rail_contact of line"));
    EXPECT_THAT(loadError(replaceOnce(cooperrider(), "lateral=\"q3\"", "lateral=\"q33\"")),
                HasSubstr("<wheel_rail_contact name=\"rear\">: lateral coordinate 'q33' is not a "
                          "<coordinate> of the model"));
}
