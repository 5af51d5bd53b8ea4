// Tests of `bogie sweep critical-speeds`: parallel points equal the same points run one by one,
// and a sweep killed with SIGKILL resumes without recomputing finished points. The scenario
// (tests/data/scenarios/sweep-fast.yaml) is coarse and fast on purpose: these test the sweep's
// mechanics; the physics of each point is tested in test_stability.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "support/csv_table.h"
#include "support/kill_sweep.h"

using bogie::test::readLines;
using bogie::test::runCommand;
using ::testing::HasSubstr;

namespace {
const std::string kExe = BOGIE_EXE;
const std::string kScenario = BOGIE_TEST_DIR "/data/scenarios/sweep-fast.yaml";

// critical_speeds.csv without the wall-time column (the only column that may differ).
std::vector<std::string> rowsWithoutWallTime(const std::string& csv) {
    std::vector<std::string> out;
    for (const auto& l : readLines(csv)) out.push_back(l.substr(0, l.rfind(',')));
    return out;
}
// `sweep critical-speeds` of the fast scenario at R = 2000 m into `dir`, with extra options;
// returns the exit status, the output in `out`.
int sweepAt2000(const std::string& dir, const std::string& extra, std::string& out) {
    return runCommand(kExe + " sweep critical-speeds " + kScenario + " --radii 2000 " + extra +
                          " --no-plots --out " + dir,
                      out);
}
}  // namespace

TEST(Sweep, ParallelEqualsOneByOne) {
    bogie::test::TempDir d;
    std::string out;
    ASSERT_EQ(runCommand(kExe + " sweep critical-speeds " + kScenario +
                             " --radii 1000:250:2000 --jobs 2 --no-plots --out " + d.file("par"),
                         out),
              0)
        << out;
    const auto par = rowsWithoutWallTime(d.file("par/critical_speeds.csv"));
    ASSERT_EQ(par.size(), 6u);  // header + 5 radii
    std::vector<std::string> single{par.front()};
    for (int R = 1000; R <= 2000; R += 250) {
        const std::string dir = d.file("one" + std::to_string(R));
        ASSERT_EQ(runCommand(kExe + " sweep critical-speeds " + kScenario + " --radii " +
                                 std::to_string(R) + " --jobs 1 --no-plots --out " + dir,
                             out),
                  0)
            << out;
        single.push_back(rowsWithoutWallTime(dir + "/critical_speeds.csv").at(1));
    }
    EXPECT_EQ(par, single);  // bit-identical numbers: each point is deterministic
    // The comparison must hold points with real results: the R = 2000 m point (the report's
    // hysteresis case) found both critical speeds, measured, and a subcritical bifurcation
    // (bifurcation_code 1); read by column name, not by a substring any field could match.
    const bogie::test::CsvTable table(d.file("par/critical_speeds.csv"));
    ASSERT_EQ(table.size(), 5u);
    ASSERT_EQ(table.number(4, "radius_m"), 2000);
    EXPECT_GT(table.number(4, "linear_critical_speed_mps"), 0);
    EXPECT_GT(table.number(4, "nonlinear_critical_speed_mps"), 0);
    EXPECT_EQ(table.number(4, "bifurcation_code"), 1);
}

TEST(Sweep, KilledSweepResumes) {
    bogie::test::TempDir d;
    const std::string dir = d.file("sw");
    const std::string cmd = kExe + " sweep critical-speeds " + kScenario +
                            " --radii 1000:125:2000 --jobs 1 --no-plots --out " + dir;
    // Start the sweep, wait for its first finished point, kill it with SIGKILL.
    const int before = bogie::test::killAfterFirstPoint(cmd, dir);
    ASSERT_GE(before, 1);
    if (before == 9) GTEST_SKIP() << "the sweep finished before it could be killed";
    // No temporary files are left visible as points; every point file is complete JSON.
    std::string out;
    ASSERT_EQ(runCommand(cmd, out), 0) << out;
    EXPECT_THAT(out, HasSubstr("(already done, resumed)"));
    EXPECT_EQ(bogie::test::countPointFiles(dir), 9);
    EXPECT_EQ(readLines(dir + "/critical_speeds.csv").size(), 10u);
}

TEST(Sweep, BadInput) {
    bogie::test::TempDir d;
    std::string out;
    EXPECT_NE(runCommand(kExe + " sweep critical-speeds " + kScenario +
                             " --radii 2000:100:1000 --out " + d.file("x"),
                         out),
              0);
    EXPECT_THAT(out, HasSubstr("reversed"));
    EXPECT_NE(runCommand(kExe + " sweep critical-speeds " + kScenario + " --radii 50:10:80 --out " +
                             d.file("y"),
                         out),
              0);
    EXPECT_THAT(out, HasSubstr("below 100 m"));
    EXPECT_NE(runCommand(kExe + " sweep critical-speeds " + kScenario +
                             " --radii 1000 --shard 3/2 --out " + d.file("z"),
                         out),
              0);
    EXPECT_THAT(out, HasSubstr("--shard"));
}

// A sweep folder holds one model's points: resuming it with the other model is refused, naming
// the point file, instead of mixing the two models' critical speeds in one table.
TEST(Sweep, ResumingWithAnotherModelIsRefused) {
    bogie::test::TempDir d;
    std::string out;
    ASSERT_EQ(sweepAt2000(d.file("m"), "--model reference", out), 0) << out;
    EXPECT_THAT(bogie::test::readFile(d.file("m/points/R2000.json")),
                HasSubstr("\"model\": \"reference\""));
    EXPECT_EQ(sweepAt2000(d.file("m"), "--model simbody", out), 1);
    EXPECT_THAT(out, HasSubstr("R2000.json: this point was computed with the reference model, "
                               "but the sweep runs the simbody model"));
}

// Likewise a folder of one method: a ramp sweep's point is not resumed by a continuation sweep
// (whose nonlinear critical speeds are folds), and the refusal names the point file.
TEST(Sweep, ResumingWithAnotherMethodIsRefused) {
    bogie::test::TempDir d;
    std::string out;
    ASSERT_EQ(sweepAt2000(d.file("m"), "", out), 0) << out;
    EXPECT_EQ(sweepAt2000(d.file("m"), "--method continuation", out), 1);
    EXPECT_THAT(out, HasSubstr("R2000.json: this point's nonlinear critical speed was found by "
                               "the ramp method, but the sweep runs --method continuation"));
}

// A merge joins the shards of one sweep: a point found by the other method (here a copy of a ramp
// point marked as a continuation's) is refused, naming both point files.
TEST(Sweep, MergingAnotherMethodsPointIsRefused) {
    bogie::test::TempDir d;
    std::string out;
    ASSERT_EQ(sweepAt2000(d.file("a"), "", out), 0) << out;
    std::filesystem::create_directories(d.file("b/points"));
    std::string json = bogie::test::readFile(d.file("a/points/R2000.json"));
    const std::string ramp = "\"method\": \"ramp\"";
    ASSERT_NE(json.find(ramp), std::string::npos) << json;
    json.replace(json.find(ramp), ramp.size(), "\"method\": \"continuation\"");
    json.replace(json.find("\"radius_m\": 2000"), 16, "\"radius_m\": 2100");
    {
        std::ofstream f(d.file("b/points/R2100.json"));
        f << json;
    }
    EXPECT_EQ(runCommand(kExe + " sweep merge " + d.file("a") + " " + d.file("b") + " --out " +
                             d.file("c"),
                         out),
              1);
    EXPECT_THAT(out, HasSubstr("R2100.json: this point (reference model, continuation method) "
                               "does not match"));
}
