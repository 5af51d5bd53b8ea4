// `bogie compare` on straight track at 100 m/s (the comparison issue's acceptance): the
// least-damped hunting-band modes of the two models agree within 2 %; the linear critical speeds
// are 117.28 (reference) and 116.23 m/s (multibody), 1.05 m/s apart (README), and the gap table
// that `compare` always writes (gap_analysis.csv, one row per group of equations) names the
// equations that make the gap: the group with the largest shift is the frame roll, and it closes
// the gap to within 0.15 m/s (test MultibodyContact.CriticalSpeedGapComesFromTheFrameRollEquation
// has the reasons and the other groups).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bogie/analysis/eigen_analysis.h"
#include "bogie/jobs/compare.h"
#include "bogie/jobs/model_registry.h"
#include "bogie/models/multibody_model.h"
#include "bogie/scenario/scenario.h"
#include "support/csv_table.h"

using namespace bogie;

TEST(Compare, StraightTrack100mps) {
    test::TempDir d;
    CompareSettings s;
    s.scenarioPath = BOGIE_SOURCE_DIR "/examples/scenarios/straight.yaml";
    s.overrides = {"speed_mps=100"};
    s.outDir = d.path();
    s.simulate = false;
    s.plots = false;
    const ComparisonResult r = compareModels(s);
    // The hunting-band modes: every matched mode below 20 Hz lies within 2 % (the frame-roll mode,
    // moved by the multibody model's geometric stiffness of the static loads, is the largest).
    ASSERT_FALSE(r.modes.empty());
    for (const ModeMatch& m : r.modes) {
        EXPECT_LT(m.relativeDistance, 0.02)
            << m.dominant << " " << m.reRef << "+" << m.imRef << "i";
    }
    ASSERT_TRUE(r.linearRefFound);
    ASSERT_TRUE(r.linearMbFound);
    EXPECT_NEAR(r.linearRef_mps, 117.28, 0.02);
    EXPECT_NEAR(r.linearMb_mps, 116.23, 0.02);
    const double gap = r.linearMb_mps - r.linearRef_mps;
    const test::CsvTable rows(d.file("gap_analysis.csv"));
    ASSERT_EQ(rows.size(), reportEquationGroups().size() + 2);  // none, each group, all
    std::string largest;
    double best = 0;
    for (std::size_t i = 1; i + 1 < rows.size(); ++i) {
        const double shift = rows.number(i, "shift_mps");
        ASSERT_FALSE(std::isnan(shift)) << rows.text(i, "group");
        if (std::abs(shift) > std::abs(best)) best = shift, largest = rows.text(i, "group");
    }
    EXPECT_EQ(rows.text(0, "group"), "none (multibody)");
    EXPECT_EQ(rows.text(rows.size() - 1, "group"), "all (= reference)");
    EXPECT_EQ(largest, "frame roll (q7)");
    EXPECT_NEAR(best, -gap, 0.15);
    EXPECT_NEAR(rows.number(rows.size() - 1, "linear_critical_speed_mps"), r.linearRef_mps, 0.05);
}

// The scenario key table_interpolation reaches both models: between table nodes the cubic and the
// linear interpolation give different right-hand sides (the multibody builder once ignored it).
// At q1 = 3.185 mm (between the DYTSI nodes 3.18 and 3.19 mm) the front wheelset's lateral
// acceleration differs by more than 1e-6 m/s^2 between the two, in each model, and the two models
// see the same change to 1 % (the same table, the same contact law).
TEST(Compare, TableInterpolationReachesBothModels) {
    Scenario s;
    s.speed_mps = 30;
    StateVector y = reportState();
    y[st::q1] = 3.185e-3;
    double change[2];
    int i = 0;
    for (const char* model : {"reference", "simbody"}) {
        StateVector f[2];
        for (int k = 0; k < 2; ++k) {
            s.tableInterpolation = k ? "cubic" : "linear";
            ModelSetup m = buildModel(s, model);
            m.model->rhs(0, y, f[k]);
        }
        change[i] = f[1][st::q1_dot] - f[0][st::q1_dot];
        EXPECT_GT(std::fabs(change[i]), 1e-6) << model;
        ++i;
    }
    EXPECT_NEAR(change[1], change[0], 0.01 * std::fabs(change[0]));
}

// Mode identification on both models (straight track, 100:2:130 m/s): the hunting mode is
// followed by shape continuity (MAC) and classified by its kinetic energy in the wheelsets'
// lateral and yaw motion. Between 104 and 106 m/s the hunting mode passes the frame-roll mode
// (4.1-4.7 Hz); the old classification by the largest unweighted eigenvector component
// called the hunting mode frame-roll dominated there, dropped it, and least_damped.csv jumped
// from -2.0 to -9.9 1/s and back (multibody). Now: the followed mode's real part changes by at
// most 2 1/s between neighbouring speeds (it changes by 0.5 1/s at most; the jump was 7.9), it
// is a hunting candidate at every speed (wheelset share >= 0.1: 0.12-0.21 seen), the frame-roll
// mode beside it is not (share <= 0.07), and its crossing gives the README's critical speed.
TEST(ModeTracking, HuntingBranchIsContinuousInBothModels) {
    Scenario s = loadScenario(BOGIE_SOURCE_DIR "/examples/scenarios/straight.yaml");
    std::vector<double> speeds;
    for (double v = 100; v <= 130 + 1e-9; v += 2) speeds.push_back(v);
    const struct {
        const char* model;
        double critical_mps;
    } cases[] = {{"reference", 117.28}, {"simbody", 116.23}};
    for (const auto& c : cases) {
        ModelSetup m = buildModel(s, c.model);
        const CriticalSpeedResult r = findLinearCriticalSpeed(*m.model, s.program().start, speeds,
                                                              reportState(), HuntingBand{});
        ASSERT_TRUE(r.found) << c.model;
        EXPECT_NEAR(r.speed_mps, c.critical_mps, 0.02) << c.model;
        ASSERT_GE(r.huntingBranch, 0) << c.model;
        ASSERT_EQ(r.scan.size(), speeds.size()) << c.model;
        for (std::size_t j = 0; j < r.scan.size(); ++j) {
            const EigenPoint& e = r.scan[j];
            const Mode* h = branchMode(e, r.huntingBranch);
            ASSERT_NE(h, nullptr) << c.model << " at " << e.speed_mps;
            EXPECT_TRUE(h->huntingCandidate) << c.model << " at " << e.speed_mps;
            EXPECT_GE(h->wheelsetEnergyShare, 0.1) << c.model << " at " << e.speed_mps;
            // the real part against the previous speed's (the first against itself)
            const Mode* before = branchMode(r.scan[j == 0 ? 0 : j - 1], r.huntingBranch);
            ASSERT_NE(before, nullptr);
            EXPECT_LE(std::fabs(h->lambda.real() - before->lambda.real()), 2.0)
                << c.model << " at " << e.speed_mps;
            // the frame-roll mode: frame roll dominant, within 1 Hz of the hunting mode
            int rollModes = 0;
            for (const Mode& md : e.modes) {
                if (md.branch < 0 || md.branch == r.huntingBranch) continue;
                if (md.dominantState == st::q7 &&
                    std::fabs(md.frequency_Hz - h->frequency_Hz) < 1.0) {
                    EXPECT_FALSE(md.huntingCandidate) << c.model << " at " << e.speed_mps;
                    EXPECT_LE(md.wheelsetEnergyShare, 0.07) << c.model << " at " << e.speed_mps;
                    ++rollModes;
                }
            }
            EXPECT_EQ(rollModes, 1) << c.model << " at " << e.speed_mps;
        }
    }
}

// The comparison report tells the reader what was compared and in which units: differences in
// mm / mrad by state name, the initial condition and both solvers, a link to the modelling
// differences that resolves from any output folder, and modes matched one to one (no multibody
// mode paired with two reference modes).
TEST(Compare, ReportStatesUnitsInitialConditionSolversAndALinkThatResolves) {
    test::TempDir d;
    CompareSettings s;
    s.scenarioPath = BOGIE_SOURCE_DIR "/examples/scenarios/straight.yaml";
    s.overrides = {"speed_mps=100", "end_time_s=0.2"};
    s.outDir = d.file("a/b/c");  // a folder of any depth
    s.criticalSpeeds = false;
    s.plots = true;
    const ComparisonResult r = compareModels(s);
    const test::CsvTable diff(d.file("a/b/c/differences.csv"));
    // the overlays carry the difference of the two models on the right-hand axis
    const test::CsvTable ov(d.file("a/b/c/overlay.csv"));
    ASSERT_EQ(ov.size(), 201u);
    // (to the CSV's 10 significant digits of each column)
    EXPECT_NEAR(ov.number(100, "q1_difference_mm"),
                ov.number(100, "q1_multibody_mm") - ov.number(100, "q1_reference_mm"), 1e-9);
    EXPECT_NE(test::readFile(d.file("a/b/c/overlay_q1.gp"))
                  .find("title 'difference simbody (cooperrider.urdf) - reference [mm] (right "
                        "axis)'"),
              std::string::npos);
    ASSERT_EQ(diff.size(), 30u);
    EXPECT_EQ(diff.text(0, "state"), "q1");
    EXPECT_EQ(diff.text(0, "unit"), "mm");
    EXPECT_EQ(diff.text(1, "unit"), "mrad");
    EXPECT_EQ(diff.text(14, "state"), "q1_dot");
    EXPECT_EQ(diff.text(14, "unit"), "mm/s");
    EXPECT_EQ(diff.text(29, "state"), "beta_r");
    EXPECT_EQ(diff.text(29, "unit"), "rad/s");
    // the reference q1 starts at 1 mm: its half range is in mm, about 0.5 mm over 0.2 s
    EXPECT_GT(diff.number(0, "reference_half_range"), 0.1);
    EXPECT_LT(diff.number(0, "reference_half_range"), 1.0);
    const std::string md = test::readFile(d.file("a/b/c/report.md"));
    EXPECT_NE(md.find("- Initial condition: q1 = 1 mm, others zero."), std::string::npos) << md;
    EXPECT_NE(md.find("simbody (cooperrider.urdf): simbody-erk4, rtol 1e-05, atol 1e-06"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("rtol 1e-08, atol 1e-09"), std::string::npos) << md;
    const auto at = md.find("[docs/multibody-model.md](");
    ASSERT_NE(at, std::string::npos);
    const auto start = at + std::string("[docs/multibody-model.md](").size();
    const std::string link = md.substr(start, md.find(')', start) - start);
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(d.file("a/b/c")) / link)) << link;
    ASSERT_GE(r.modes.size(), 5u);
    for (std::size_t i = 0; i < r.modes.size(); ++i)
        for (std::size_t j = i + 1; j < r.modes.size(); ++j)
            EXPECT_FALSE(r.modes[i].reMb == r.modes[j].reMb && r.modes[i].imMb == r.modes[j].imMb)
                << "multibody mode " << r.modes[i].reMb << "+" << r.modes[i].imMb
                << "i matched twice";
}
