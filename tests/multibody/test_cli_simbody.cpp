// End-to-end: `bogie simulate SCENARIO --model simbody` writes the same output files and columns as
// the reference model, plus the spin-angle columns; solver and model-file choices from the scenario.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/temp_dir.h"

using ::testing::HasSubstr;
using bogie::test::readLines;
using bogie::test::runCommand;

namespace {
const std::string kExe = BOGIE_EXE;
const std::string kStraight = BOGIE_SOURCE_DIR "/examples/scenarios/straight.yaml";
}  // namespace

TEST(CliSimbody, SimulateWritesTheReferenceColumnsPlusSpinAngles) {
    bogie::test::TempDir d;
    std::string out;
    ASSERT_EQ(runCommand(kExe + " simulate " + kStraight + " --out " + d.file("mb") +
                             " --model simbody --set end_time_s=0.2 -q",
                         out),
              0)
        << out;
    EXPECT_THAT(out, HasSubstr("model: simbody"));
    EXPECT_THAT(out, HasSubstr("solver: simbody-rk-merson"));
    EXPECT_THAT(out, HasSubstr("solver: simbody-rk-merson"));
    ASSERT_EQ(runCommand(kExe + " simulate " + kStraight + " --out " + d.file("ref") +
                             " --model reference --set end_time_s=0.2 --set solver.name=bdf -q",
                         out),
              0)
        << out;
    for (const char* f : {"states.csv", "contact.csv", "final_state.csv", "run.json"}) {
        EXPECT_FALSE(readLines(d.file("mb/") + f).empty()) << f;
    }
    const auto mbStates = readLines(d.file("mb/states.csv"));
    const auto refStates = readLines(d.file("ref/states.csv"));
    ASSERT_FALSE(mbStates.empty());
    ASSERT_FALSE(refStates.empty());
    EXPECT_EQ(mbStates.front(), refStates.front() + ",spin_f_rad,spin_r_rad");
    EXPECT_EQ(mbStates.size(), refStates.size());
    EXPECT_EQ(readLines(d.file("mb/contact.csv")).front(), readLines(d.file("ref/contact.csv")).front());
}

TEST(CliSimbody, YawDamperModelFileAndSolverFromTheCommandLine) {
    bogie::test::TempDir d;
    std::string out;
    EXPECT_EQ(runCommand(kExe + " simulate " + kStraight + " --out " + d.path() +
                             " --model simbody --set model_file=cooperrider-yaw-damper"
                             " --set simbody_solver.name=rk3 --set simbody_solver.rtol=1e-6 --set end_time_s=0.1 -q",
                         out),
              0)
        << out;
    EXPECT_THAT(out, HasSubstr("solver: simbody-rk3"));
}

TEST(CliSimbody, BadSolverAndBadModelFileAreInputErrors) {
    bogie::test::TempDir d;
    std::string out;
    EXPECT_EQ(runCommand(kExe + " simulate " + kStraight + " --out " + d.file("a") +
                             " --model simbody --set simbody_solver.name=verlet -q",
                         out),
              1);
    EXPECT_THAT(out, HasSubstr("unknown simbody solver 'verlet'"));
    EXPECT_EQ(runCommand(kExe + " simulate " + kStraight + " --out " + d.file("b") +
                             " --model simbody --set model_file=nonexistent.urdf -q",
                         out),
              1);
    EXPECT_THAT(out, HasSubstr("model file 'nonexistent.urdf' not found"));
}

// A model file with a degree of freedom beyond the report's 30 states
// (models/cooperrider-absorber.urdf): `simulate` writes its value and rate as named columns; an
// analysis on the 30 report states refuses it with exit status 1 and says why.
TEST(CliSimbody, ExtraDegreeOfFreedomRunsInSimulationsOnly) {
    bogie::test::TempDir d;
    std::string out;
    ASSERT_EQ(runCommand(kExe + " simulate " + kStraight + " --out " + d.file("sim") +
                             " --model simbody --set model_file=cooperrider-absorber"
                             " --set end_time_s=0.2 -q",
                         out),
              0)
        << out;
    const auto lines = bogie::test::readLines(d.file("sim/states.csv"));
    ASSERT_GE(lines.size(), 3u);
    EXPECT_THAT(lines.front(), HasSubstr(",spin_r_rad,absorber_y,absorber_y_dot"));
    EXPECT_EQ(runCommand(kExe + " eigen " + kStraight + " --out " + d.file("eig") +
                             " --model simbody --set model_file=cooperrider-absorber -q",
                         out),
              1);
    EXPECT_THAT(out, HasSubstr("beyond the report's 30 states (absorber_y)"));
}
