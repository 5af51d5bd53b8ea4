// Tests of parametric studies: `--set parameters.KEY=VALUE` equals a copied parameter file with
// that value, `bogie sweep SCENARIO --grid ... --compute ...` gives the published critical speeds
// of the report's bogie with k1 doubled (issue 17's acceptance numbers), the grid's order, shards
// merged equal to one run on 2 threads, a killed sweep resumes, and a folder of another grid is
// refused. The reference model's eigenvalue scans take about 0.1 s a point.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "bogie/common/errors.h"
#include "bogie/jobs/grid_sweep.h"
#include "support/csv_table.h"
#include "support/kill_sweep.h"

using bogie::test::readLines;
using bogie::test::runCommand;
using ::testing::HasSubstr;

namespace {
const std::string kExe = BOGIE_EXE;
const std::string kStraight = BOGIE_SOURCE_DIR "/examples/scenarios/straight.yaml";

// sweep.csv without its last column (wall_time_s, the only one that may differ between runs).
std::vector<std::string> rowsWithoutWallTime(const std::string& csv) {
    std::vector<std::string> out;
    for (const auto& l : readLines(csv)) out.push_back(l.substr(0, l.rfind(',')));
    return out;
}

std::string linearLine(const std::string& out) {
    std::smatch m;
    const std::regex re("linear critical speed: [0-9.]+ m/s \\([0-9.]+ Hz\\)");
    return std::regex_search(out, m, re) ? m.str() : std::string("(no result line)");
}
}  // namespace

// `--set parameters.k1_N_per_m=...` must be the same model as a parameter file with that value:
// the same printed linear critical speed, to the digit. The copy is the report set with k1
// doubled (3 646 000 N/m); its critical speed, 115.72 m/s, is issue 17's acceptance value (the
// scan's bisection ends within 0.01 m/s).
TEST(ParameterOverrides, SetEqualsACopiedParameterFile) {
    bogie::test::TempDir d;
    std::ifstream in(BOGIE_TEST_DATA_DIR "/parameters/report.yaml");
    std::ofstream copy(d.file("k1x2.yaml"));
    std::string line;
    int replaced = 0;
    while (std::getline(in, line)) {
        if (line.rfind("k1_N_per_m:", 0) == 0) {
            line = "k1_N_per_m: 3646000.0";
            ++replaced;
        }
        copy << line << "\n";
    }
    copy.close();
    ASSERT_EQ(replaced, 1);
    const std::string eigen =
        kExe + " eigen " + kStraight + " --model reference --speeds 100:0.5:130 --no-plots --out ";
    std::string set, file, base;
    ASSERT_EQ(runCommand(eigen + d.file("a") + " --set parameters.k1_N_per_m=3646000", set), 0)
        << set;
    ASSERT_EQ(runCommand(eigen + d.file("b") + " --set parameters=" + d.file("k1x2.yaml"), file), 0)
        << file;
    ASSERT_EQ(runCommand(eigen + d.file("c"), base), 0) << base;
    EXPECT_EQ(linearLine(set), linearLine(file));
    EXPECT_THAT(linearLine(set), HasSubstr("115.72 m/s"));
    EXPECT_THAT(linearLine(base), HasSubstr("117.28 m/s"));  // the override did change the model
}

// run.json records the effective parameter set: the overridden value, not the file's.
TEST(ParameterOverrides, RunJsonRecordsTheEffectiveSet) {
    bogie::test::TempDir d;
    std::string out;
    ASSERT_EQ(runCommand(kExe + " simulate " + kStraight +
                             " --model reference --set end_time_s=0.01 --set "
                             "parameters.D6_N_m_s_per_rad=250000 -q --out " +
                             d.file("r"),
                         out),
              0)
        << out;
    const auto run = nlohmann::json::parse(bogie::test::readFile(d.file("r/run.json")));
    const auto& set = run.at("parameter_set");
    EXPECT_EQ(set.at("values").at("D6_N_m_s_per_rad").get<double>(), 250000.0);
    EXPECT_EQ(set.at("overrides").at("D6_N_m_s_per_rad").get<double>(), 250000.0);
    EXPECT_EQ(set.at("values").at("k1_N_per_m").get<double>(), 1823000.0);  // the file's
}

TEST(GridSweep, AxesParse) {
    const bogie::GridAxis r = bogie::parseGridAxis("parameters.k1_N_per_m=1e6:0.5e6:2e6");
    EXPECT_EQ(r.key, "parameters.k1_N_per_m");
    EXPECT_TRUE(r.numeric);
    EXPECT_EQ(r.values, (std::vector<std::string>{"1000000", "1500000", "2000000"}));
    const bogie::GridAxis l = bogie::parseGridAxis("table=a.dat|b.dat|c");
    EXPECT_FALSE(l.numeric);
    EXPECT_EQ(l.values, (std::vector<std::string>{"a.dat", "b.dat", "c"}));
    EXPECT_EQ(bogie::parseGridAxis("speed_mps=44").values, (std::vector<std::string>{"44"}));
    EXPECT_THROW(bogie::parseGridAxis("speed_mps=50:1:40"), bogie::UsageError);  // reversed
    EXPECT_THROW(bogie::parseGridAxis("speed_mps=40:0:50"), bogie::UsageError);  // empty
    EXPECT_THROW(bogie::parseGridAxis("speed_mps"), bogie::UsageError);
    EXPECT_THROW(bogie::parseQuantities("linear-critical-speed,cant"), bogie::UsageError);
    EXPECT_THROW(bogie::parseQuantities("safety"), bogie::UsageError);
}

// Issue 17's acceptance sweep: k1 from the report's value to twice it, the linear critical speed
// of each in a column named by the key; the same numbers as `eigen` (117.28 and 115.72 m/s).
TEST(GridSweep, PrimaryLateralStiffnessSweep) {
    bogie::test::TempDir d;
    std::string out;
    ASSERT_EQ(
        runCommand(kExe + " sweep " + kStraight +
                       " --model reference --grid parameters.k1_N_per_m=1823000:1823000:3646000"
                       " --compute linear-critical-speed --no-plots --out " +
                       d.file("k1"),
                   out),
        0)
        << out;
    const bogie::test::CsvTable t(d.file("k1/sweep.csv"));
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t.number(0, "parameters.k1_N_per_m"), 1823000);
    EXPECT_EQ(t.number(1, "parameters.k1_N_per_m"), 3646000);
    // bisection tolerance 0.01 m/s
    EXPECT_NEAR(t.number(0, "linear_critical_speed_mps"), 117.28, 0.01);
    EXPECT_NEAR(t.number(1, "linear_critical_speed_mps"), 115.72, 0.01);
    EXPECT_NEAR(t.number(0, "linear_frequency_Hz"), 4.687, 0.002);
}

// A 2-key grid: row-major order (the last key fastest), shards merged equal to one run on two
// threads (bit-identical numbers: every point is deterministic), the stability map's grid file,
// a rerun of a finished folder computes nothing, and a folder holding another grid is refused.
TEST(GridSweep, ShardsMergeToTheUnshardedSweep) {
    bogie::test::TempDir d;
    const std::string sweep =
        kExe + " sweep " + kStraight +
        " --model reference --grid parameters.k1_N_per_m=1e6:1e6:3e6"
        " --grid parameters.D6_N_m_s_per_rad=3e5:1e5:5e5 --compute linear-critical-speed"
        " --set analysis.speeds_mps=60:2:200 --no-plots --out ";
    std::string out;
    ASSERT_EQ(runCommand(sweep + d.file("all") + " --jobs 2", out), 0) << out;
    for (int i = 1; i <= 4; ++i) {
        ASSERT_EQ(runCommand(sweep + d.file("s" + std::to_string(i)) + " --shard " +
                                 std::to_string(i) + "/4",
                             out),
                  0)
            << out;
    }
    ASSERT_EQ(runCommand(kExe + " sweep merge " + d.file("s1") + " " + d.file("s2") + " " +
                             d.file("s3") + " " + d.file("s4") + " --out " + d.file("merged"),
                         out),
              0)
        << out;
    EXPECT_THAT(out, HasSubstr("merged 9 points"));
    const auto all = rowsWithoutWallTime(d.file("all/sweep.csv"));
    ASSERT_EQ(all.size(), 10u);  // header + 3 x 3 points
    EXPECT_EQ(rowsWithoutWallTime(d.file("merged/sweep.csv")), all);
    // shard 2 of 4 holds points 1 and 5 (index mod 4 = 1)
    const bogie::test::CsvTable s2(d.file("s2/sweep.csv"));
    ASSERT_EQ(s2.size(), 2u);
    EXPECT_EQ(s2.number(0, "index"), 1);
    EXPECT_EQ(s2.number(1, "index"), 5);
    const bogie::test::CsvTable t(d.file("all/sweep.csv"));
    EXPECT_EQ(t.number(1, "parameters.k1_N_per_m"), 1e6);  // the last key varies fastest
    EXPECT_EQ(t.number(1, "parameters.D6_N_m_s_per_rad"), 4e5);
    EXPECT_EQ(t.number(3, "parameters.k1_N_per_m"), 2e6);
    // every point found its crossing inside the scan (60..200 m/s); k1 = 2e6, D6 = 5e5 is near
    // the report's bogie (k1 1.823e6): 116.93 m/s against 117.28 (eigen, bisected to 0.01)
    for (std::size_t r = 0; r < t.size(); ++r) {
        EXPECT_GT(t.number(r, "linear_critical_speed_mps"), 60) << r;
    }
    EXPECT_NEAR(t.number(5, "linear_critical_speed_mps"), 116.93, 0.01);
    // the merge drew the stability map from the grid file: each row x = D6, y = k1, z = the
    // point's linear critical speed, as in sweep.csv
    std::vector<std::string> grid;
    for (const auto& l : readLines(d.file("merged/stability_map.dat"))) {
        if (!l.empty() && l[0] != '#') grid.push_back(l);
    }
    ASSERT_EQ(grid.size(), 9u);
    for (std::size_t r = 0; r < t.size(); ++r) {
        std::istringstream in(grid[r]);
        double x = 0, y = 0, z = 0;
        in >> x >> y >> z;
        EXPECT_EQ(x, t.number(r, "parameters.D6_N_m_s_per_rad")) << r;
        EXPECT_EQ(y, t.number(r, "parameters.k1_N_per_m")) << r;
        EXPECT_EQ(z, t.number(r, "linear_critical_speed_mps")) << r;
    }
    // a merge that misses a shard is refused, naming the missing points
    EXPECT_EQ(runCommand(kExe + " sweep merge " + d.file("s1") + " " + d.file("s2") + " " +
                             d.file("s3") + " --out " + d.file("partial"),
                         out),
              1);
    EXPECT_THAT(out, HasSubstr("2 of the grid's 9 points are in none of the folders (#3, 7)"));
    // a finished folder: nothing recomputed
    ASSERT_EQ(runCommand(sweep + d.file("all") + " --jobs 2", out), 0) << out;
    EXPECT_EQ(static_cast<int>(std::count(out.begin(), out.end(), '\n')), 9 + 1) << out;
    EXPECT_THAT(out, HasSubstr("[9/9] #8 parameters.k1_N_per_m=3000000"));
    EXPECT_EQ(rowsWithoutWallTime(d.file("all/sweep.csv")), all);
    // another grid into the same folder is refused
    EXPECT_EQ(runCommand(kExe + " sweep " + kStraight +
                             " --model reference --grid parameters.k1_N_per_m=1e6"
                             " --compute linear-critical-speed --no-plots --out " +
                             d.file("all"),
                         out),
              1);
    EXPECT_THAT(out, HasSubstr("this folder holds another sweep"));
}

// A sweep killed with SIGKILL keeps its finished points; the rerun computes only the others and
// ends with the same table as a run never interrupted.
TEST(GridSweep, KilledSweepResumes) {
    bogie::test::TempDir d;
    const std::string sweep = kExe + " sweep " + kStraight +
                              " --model reference --grid speed_mps=125:5:140"
                              " --compute limit-cycle --jobs 1 --no-plots --out ";
    const std::string dir = d.file("killed");
    const int before = bogie::test::killAfterFirstPoint(sweep + dir, dir);
    ASSERT_GE(before, 1);
    ASSERT_LT(before, 4) << "the sweep finished before it could be killed";
    std::string out;
    ASSERT_EQ(runCommand(sweep + dir, out), 0) << out;
    EXPECT_EQ(static_cast<int>(std::count(out.begin(), out.end(), '\n')) - 1, 4) << out;
    std::size_t resumed = 0;
    for (std::size_t p = out.find("already done"); p != std::string::npos;
         p = out.find("already done", p + 1))
        ++resumed;
    EXPECT_EQ(resumed, static_cast<std::size_t>(before));
    ASSERT_EQ(runCommand(sweep + d.file("whole"), out), 0) << out;
    EXPECT_EQ(rowsWithoutWallTime(dir + "/sweep.csv"),
              rowsWithoutWallTime(d.file("whole/sweep.csv")));
    // The numbers are the limit cycle's: at 130 m/s, the scenario's own speed, the same run as
    // `bogie simulate` of the scenario (10 s from q1 = 1 mm), whose summary gives q1 5.0324 mm
    // and 5.669 Hz over the last second (README; the rtol 1e-10 run gives 5.0330 mm); the sweep
    // must measure that run alike.
    const bogie::test::CsvTable t(d.file("whole/sweep.csv"));
    ASSERT_EQ(t.size(), 4u);
    ASSERT_EQ(t.number(1, "speed_mps"), 130);
    EXPECT_NEAR(t.number(1, "lc_q1_amplitude_m"), 5.0324e-3, 1e-7);
    EXPECT_NEAR(t.number(1, "lc_frequency_Hz"), 5.669, 1e-3);
    EXPECT_GT(t.number(3, "lc_q1_amplitude_m"), 3e-3);  // 140 m/s: hunting too
}

// The equilibrium quantity is `bogie equilibrium`'s: at R = 1000 m, 2 deg, 30 m/s (report
// Fig. 5.13) the front wheelset's outward shift 4.3528 mm, rear 3.5802 mm (the command's printed
// values, README's table: 4.35 / 3.58 mm), linearly stable; at R = 1500 m a smaller shift.
TEST(GridSweep, EquilibriumAgainstRadius) {
    bogie::test::TempDir d;
    std::string out;
    ASSERT_EQ(runCommand(kExe +
                             " sweep " BOGIE_SOURCE_DIR "/examples/scenarios/curve-r1000.yaml"
                             " --model reference --grid track.radius_m=1000:500:1500"
                             " --compute equilibrium --no-plots --out " +
                             d.file("eq"),
                         out),
              0)
        << out;
    const bogie::test::CsvTable t(d.file("eq/sweep.csv"));
    ASSERT_EQ(t.size(), 2u);
    EXPECT_NEAR(t.number(0, "eq_q1_m"), 4.3528e-3, 1e-7);  // printed to 0.1 um
    EXPECT_NEAR(t.number(0, "eq_q3_m"), 3.5802e-3, 1e-7);
    EXPECT_EQ(t.number(0, "eq_stable"), 1);
    EXPECT_LT(t.number(0, "eq_residual"), 1e-8);
    EXPECT_LT(t.number(1, "eq_q1_m"), t.number(0, "eq_q1_m") - 5e-4);
}

// A failed point keeps its message on a rerun; --retry-failed recomputes it (and only it). At
// 145 m/s the report's bogie derails within 20 s (the table's +-17 mm), at 140 m/s it hunts.
TEST(GridSweep, RetryFailedRecomputesOnlyFailedPoints) {
    bogie::test::TempDir d;
    const std::string sweep = kExe + " sweep " + kStraight +
                              " --model reference --grid speed_mps=140:5:145 --compute limit-cycle"
                              " --set end_time_s=20 --no-plots --out " +
                              d.file("f");
    std::string out;
    ASSERT_EQ(runCommand(sweep, out), 0) << out;
    {
        const bogie::test::CsvTable t(d.file("f/sweep.csv"));
        ASSERT_EQ(t.size(), 2u);
        EXPECT_GT(t.number(0, "lc_q1_amplitude_m"), 3e-3);
        EXPECT_TRUE(std::isnan(t.number(1, "lc_frequency_Hz")));
        EXPECT_THAT(t.text(1, "message"), HasSubstr("derailment"));
    }
    ASSERT_EQ(runCommand(sweep, out), 0) << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 3) << out;  // 2 resumed + summary
    ASSERT_EQ(runCommand(sweep + " --retry-failed", out), 0) << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 3) << out;  // 1 resumed, 1 run, summary
    EXPECT_THAT(out, HasSubstr("[1/2] #0 speed_mps=140: lc_q1_amplitude_m"));
    EXPECT_THAT(out, HasSubstr("(already done, resumed)\n[2/2] #1 speed_mps=145"));
    EXPECT_EQ(out.find("resumed"), out.rfind("resumed")) << out;  // only #0 was resumed
}
