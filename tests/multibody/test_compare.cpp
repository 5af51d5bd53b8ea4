// `bogie compare` on straight track at 100 m/s (the comparison issue's acceptance): the
// least-damped hunting eigenvalues of the two models agree within 2 %, and the linear critical
// speeds within 1 m/s, or the gap analysis names the equations that cause the gap and by how much
// (measured by switching them to the report's).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "bogie/analysis/compare.h"
#include "bogie/analysis/model_factory.h"
#include "bogie/models/multibody_model.h"
#include "bogie/scenario/scenario.h"
#include "support/temp_dir.h"

using namespace bogie;

TEST(Compare, StraightTrack100mps) {
    registerMultibodyModel();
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
    const double gap = r.linearMb_mps - r.linearRef_mps;
    if (std::abs(gap) >= 1.0) {
        // The gap table: switching the frame roll equations to the report's must close at least
        // 90 % of the gap (they carry the static loads' geometric stiffness,
        // docs/multibody-model.md).
        std::ifstream in(d.file("gap_analysis.csv"));
        std::string line;
        std::getline(in, line);
        double best = 0;
        while (std::getline(in, line)) {
            const double shift = std::stod(line.substr(line.rfind(',') + 1));
            if (std::abs(shift) > std::abs(best)) best = shift;
        }
        EXPECT_NEAR(best, -gap, 0.1 * std::abs(gap));
    }
    EXPECT_LT(std::abs(gap), 2.0);
}

// The scenario key table_interpolation reaches both models: between table nodes the cubic and the
// linear interpolation give different right-hand sides (the multibody builder once ignored it).
// At q1 = 3.185 mm (between the DYTSI nodes 3.18 and 3.19 mm) the front wheelset's lateral
// acceleration differs by more than 1e-6 m/s^2 between the two, in each model, and the two models
// see the same change to 1 % (the same table, the same contact law).
TEST(Compare, TableInterpolationReachesBothModels) {
    registerMultibodyModel();
    Scenario s;
    s.speed_mps = 30;
    StateVector y = StateVector::Zero();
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
