// `bogie compare` on straight track at 100 m/s (the comparison issue's acceptance): the
// least-damped hunting eigenvalues of the two models agree within 2 %, and the linear critical
// speeds within 1 m/s, or the gap analysis names the equations that cause the gap and by how much
// (measured by switching them to the report's).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "bogie/analysis/compare.h"
#include "bogie/models/multibody_model.h"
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
        EXPECT_LT(m.relativeDistance, 0.02) << m.dominant << " " << m.reRef << "+" << m.imRef << "i";
    }
    ASSERT_TRUE(r.linearRefFound);
    ASSERT_TRUE(r.linearMbFound);
    const double gap = r.linearMb_mps - r.linearRef_mps;
    if (std::abs(gap) >= 1.0) {
        // The gap table: switching the frame roll equations to the report's must close at least
        // 90 % of the gap (they carry the static loads' geometric stiffness, docs/multibody-model.md).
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
