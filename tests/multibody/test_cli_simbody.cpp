// End-to-end: `bogie simulate SCENARIO --model simbody` writes the same output files and columns as
// the reference model, plus the spin-angle columns; solver and model-file choices from the
// scenario.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "bogie/jobs/model_registry.h"
#include "support/csv_table.h"

using bogie::test::readLines;
using bogie::test::runCommand;
using ::testing::HasSubstr;

namespace {
const std::string kExe = BOGIE_EXE;
const std::string kStraight = BOGIE_SOURCE_DIR "/examples/scenarios/straight.yaml";
}  // namespace

// Both models write the same files and columns; their contents are checked: the first row is
// the scenario's initial state (q1 = 1 mm), final_state.csv is the last row of states.csv, the
// normal forces at t = 0 carry the static axle load (each wheel N0 = 66.7 kN within 1 %: the
// wheelset then starts 1 mm off centre, the table's N changes by 0.2 % there), and run.json
// records the solver settings that ran (simbody_solver for the multibody model: erk4 at rtol 1e-5,
// atol 1e-6, not the reference model's rtol 1e-8 / atol 1e-9) and the number of right-hand-side
// evaluations (classic Runge-Kutta 4 with its first-same-as-last fifth stage: 4 per accepted
// step plus the rejected steps'; at least 4 per step, where erk3 takes 3).
TEST(CliSimbody, SimulateWritesTheReferenceColumnsPlusSpinAngles) {
    bogie::test::TempDir d;
    std::string out;
    ASSERT_EQ(runCommand(kExe + " simulate " + kStraight + " --out " + d.file("mb") +
                             " --model simbody --set end_time_s=0.2 -q",
                         out),
              0)
        << out;
    EXPECT_THAT(out, HasSubstr("model: simbody"));
    EXPECT_THAT(out, HasSubstr("solver: simbody-erk4"));
    ASSERT_EQ(runCommand(kExe + " simulate " + kStraight + " --out " + d.file("ref") +
                             " --model reference --set end_time_s=0.2 --set solver.name=bdf -q",
                         out),
              0)
        << out;
    const bogie::test::CsvTable mb(d.file("mb/states.csv")), ref(d.file("ref/states.csv"));
    // the reference columns, the multibody model's spin angles, then the distance s_m
    std::vector<std::string> expected = ref.header;
    ASSERT_EQ(expected.back(), "s_m");
    expected.pop_back();
    expected.push_back("spin_f_rad");
    expected.push_back("spin_r_rad");
    expected.push_back("s_m");
    EXPECT_EQ(mb.header, expected);
    ASSERT_EQ(mb.size(), 201u);  // t = 0, 1 ms, ..., 0.2 s
    ASSERT_EQ(ref.size(), 201u);
    for (const auto* t : {&mb, &ref}) {
        EXPECT_EQ(t->number(0, "t"), 0.0);
        EXPECT_EQ(t->number(0, "q1"), 1e-3);
        EXPECT_EQ(t->number(0, "q3"), 0.0);
        EXPECT_NEAR(t->number(t->size() - 1, "t"), 0.2, 1e-12);
    }
    const bogie::test::CsvTable fin(d.file("mb/final_state.csv"));
    ASSERT_EQ(fin.size(), 1u);
    EXPECT_EQ(fin.header, mb.header);
    for (const auto& c : mb.header)  // 17 digits in final_state.csv, 12 in states.csv
        EXPECT_NEAR(fin.number(0, c), mb.number(mb.size() - 1, c),
                    1e-11 * std::max(1.0, std::fabs(fin.number(0, c))))
            << c;
    const bogie::test::CsvTable cmb(d.file("mb/contact.csv")), cref(d.file("ref/contact.csv"));
    EXPECT_EQ(cmb.header, cref.header);
    for (const char* w : {"fl_N_N", "fr_N_N", "rl_N_N", "rr_N_N"}) {
        EXPECT_NEAR(cmb.number(0, w), 66.7e3, 667) << w;
        EXPECT_NEAR(cref.number(0, w), 66.7e3, 667) << w;
    }
    const auto run = nlohmann::json::parse(bogie::test::readFile(d.file("mb/run.json")));
    EXPECT_EQ(run["model"], "simbody");
    EXPECT_EQ(run["solver"]["name"], "simbody-erk4");
    EXPECT_EQ(run["solver"]["rtol"].get<double>(), 1e-5);
    EXPECT_EQ(run["solver"]["atol"].get<double>(), 1e-6);
    EXPECT_GE(run["rhs_evaluations"].get<long>(), 4 * run["steps"].get<long>());
    const auto rr = nlohmann::json::parse(bogie::test::readFile(d.file("ref/run.json")));
    EXPECT_THAT(rr["solver"]["name"].get<std::string>(), HasSubstr("bdf"));
    EXPECT_EQ(rr["solver"]["rtol"].get<double>(), 1e-8);
    EXPECT_EQ(rr["solver"]["atol"].get<double>(), 1e-9);
}

TEST(CliSimbody, YawDamperModelFileAndSolverFromTheCommandLine) {
    bogie::test::TempDir d;
    std::string out;
    EXPECT_EQ(runCommand(kExe + " simulate " + kStraight + " --out " + d.path() +
                             " --model simbody --set model_file=cooperrider-yaw-damper"
                             " --set simbody_solver.name=rk3 --set simbody_solver.rtol=1e-6 --set "
                             "end_time_s=0.1 -q",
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
// (models/cooperrider-absorber.urdf, a 1 kg lateral absorber on the frame): it is part of the
// state, so `simulate` writes absorber_y among the coordinates and absorber_y_dot among the rates,
// and the analyses run on it: its linear critical speed lies within 0.1 m/s of the bogie's
// 116.23 m/s (1 kg against the frame's 2919 kg; 116.22 m/s seen), and the state file of a run
// restarts it by name.
TEST(CliSimbody, ExtraDegreeOfFreedomRunsThroughEveryAnalysis) {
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
    EXPECT_THAT(lines.front(), HasSubstr(",q14,absorber_y,q1_dot,"));
    EXPECT_THAT(lines.front(), HasSubstr(",q14_dot,absorber_y_dot,beta_f,beta_r,spin_f_rad,"));
    ASSERT_EQ(runCommand(kExe + " eigen " + kStraight + " --out " + d.file("eig") +
                             " --model simbody --set model_file=cooperrider-absorber"
                             " --speeds 100:1:130 -q",
                         out),
              0)
        << out;
    const auto at = out.find("linear critical speed: ");
    ASSERT_NE(at, std::string::npos) << out;
    EXPECT_NEAR(std::stod(out.substr(at + 23)), 116.23, 0.1);
    // a restart from final_state.csv reads every state by name, the absorber's too
    ASSERT_EQ(runCommand(kExe + " simulate " + kStraight + " --out " + d.file("again") +
                             " --model simbody --set model_file=cooperrider-absorber"
                             " --set end_time_s=0.01 --set initial.from=" +
                             d.file("sim/final_state.csv") + " -q",
                         out),
              0)
        << out;
    const bogie::test::CsvTable fin(d.file("sim/final_state.csv")),
        again(d.file("again/states.csv"));
    EXPECT_NEAR(again.number(0, "absorber_y"), fin.number(0, "absorber_y"), 1e-15);
    EXPECT_NE(fin.number(0, "absorber_y"), 0.0);
    // ... and a state file of the report's model lacks the absorber: an input error naming it
    EXPECT_EQ(
        runCommand(kExe + " simulate " + kStraight + " --out " + d.file("x") +
                       " --model simbody --set model_file=cooperrider-absorber"
                       " --set initial.from=" BOGIE_TEST_DIR "/data/hunting-60mps-state.csv -q",
                   out),
        1);
    EXPECT_THAT(out, HasSubstr("no column 'absorber_y'"));
}

// The flows that must be smooth in their start state (the bifurcation job's shooting and
// recordings, the settling run that seeds an equilibrium's Newton) never run on an explicit
// SUNDIALS solver, whose step control makes them rough: the multibody model maps every SUNDIALS
// name to Simbody's RK Merson at rtol 1e-6 or tighter (an implicit name too, since the multibody
// model would run erk4 for it), keeps its own integrators, and the reference model maps its
// explicit solvers to BDF.
TEST(CliSimbody, SmoothFlowsNeverRunOnAnExplicitSundialsSolver) {
    for (const char* name : {"", "erk4", "erk3", "erk", "bdf", "sdirk", "esdirk"}) {
        bogie::SolverSettings s;
        s.name = name;
        s.rtol = 1e-5;
        const bogie::SolverSettings m = bogie::smoothFlowSolver("simbody", s);
        EXPECT_EQ(m.name, "rk-merson") << "'" << name << "'";
        EXPECT_EQ(m.rtol, 1e-6) << "'" << name << "'";
    }
    bogie::SolverSettings rk3;
    rk3.name = "rk3";
    rk3.rtol = 1e-7;
    EXPECT_EQ(bogie::smoothFlowSolver("simbody", rk3).name, "rk3");
    EXPECT_EQ(bogie::smoothFlowSolver("simbody", rk3).rtol, 1e-7);
    for (const char* name : {"", "erk", "erk3", "erk4"}) {
        bogie::SolverSettings s;
        s.name = name;
        EXPECT_EQ(bogie::smoothFlowSolver("reference", s).name, "bdf") << "'" << name << "'";
    }
}
