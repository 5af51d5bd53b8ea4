// End-to-end tests of `bogie table info` and the command skeleton, running the built binary.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bogie/version.h"
#include "support/temp_dir.h"

using bogie::test::runCommand;
using ::testing::HasSubstr;

namespace {
const std::string kExe = BOGIE_EXE;
const std::string kDytsi = BOGIE_TEST_DATA_DIR "/tables/report-equivalent.dat";
}  // namespace

TEST(CliTable, InfoOnDytsi) {
    std::string out;
    ASSERT_EQ(runCommand(kExe + " table info " + kDytsi, out), 0) << out;
    EXPECT_THAT(out, HasSubstr("rows: 3402"));
    EXPECT_THAT(out, HasSubstr("y range: -0.017 m to 0.01701 m, step 1e-05 m"));
    // "close to 8.7 mm": within the 0.1 mm the issue quotes.
    const auto pos = out.find("flange contact from y = ");
    ASSERT_NE(pos, std::string::npos);
    EXPECT_NEAR(std::stod(out.substr(pos + 24)), 8.7, 0.1);
    // The shipped table's column 13 is derived as data/tables/README.md documents: a note, no
    // warning.
    EXPECT_EQ(out.find("warning:"), std::string::npos) << out;
    const auto first = out.find("note: ");
    ASSERT_NE(first, std::string::npos);
    EXPECT_EQ(out.find("note: ", first + 1), std::string::npos);
    EXPECT_THAT(out.substr(first), HasSubstr("column 13"));
}

// The same table copied elsewhere is not documented: one warning about column 13, once per run,
// however many models the command builds (the equilibrium sweep builds one per point; the
// shipped table gives none).
TEST(CliTable, Column13WarningOncePerRunAndNotForTheShippedTable) {
    bogie::test::TempDir dir;
    const std::string copy = dir.file("dytsi-copy.dat");
    std::filesystem::copy_file(kDytsi, copy);
    const std::string scenario = BOGIE_SOURCE_DIR "/examples/scenarios/curve-r1000.yaml";
    auto count = [](const std::string& text, const std::string& what) {
        int n = 0;
        for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
        return n;
    };
    std::string out;
    ASSERT_EQ(
        runCommand(kExe + " equilibrium " + scenario + " --set table=" + copy +
                       " --set end_time_s=0.5 --sweep radius=1000:500:2000 --no-plots -q --out " +
                       dir.file("a"),
                   out),
        0)
        << out;
    EXPECT_EQ(count(out, "warning:"), 1) << out;
    EXPECT_EQ(count(out, copy + ": column 13"), 1) << out;
    ASSERT_EQ(
        runCommand(kExe + " equilibrium " + scenario +
                       " --set end_time_s=0.5 --sweep radius=1000:500:2000 --no-plots -q --out " +
                       dir.file("b"),
                   out),
        0)
        << out;
    EXPECT_EQ(count(out, "warning:"), 0) << out;
}

TEST(CliTable, InfoByNameAndJson) {
    std::string out;
    ASSERT_EQ(runCommand(kExe + " table info report-equivalent --json", out, false), 0);
    const auto j = nlohmann::json::parse(out);
    EXPECT_EQ(j["rows"], 3402);
    EXPECT_NEAR(j["normal_force_at_0_N"].get<double>(), 66661, 5);
    EXPECT_NEAR(j["flange_contact_from_m"].get<double>(), 8.7e-3, 0.1e-3);
    EXPECT_TRUE(j["column13_derived"].get<bool>());
}

TEST(CliTable, CorruptedFilesFailWithFileAndLine) {
    bogie::test::TempDir dir;
    const auto good = bogie::test::readLines(kDytsi);
    struct Case {
        const char* name;
        std::function<void(std::vector<std::string>&)> corrupt;
        const char* line;
    };
    const std::vector<Case> cases = {
        {"drop-column", [](auto& l) { l[49] = l[49].substr(0, l[49].rfind(' ')); }, ":50:"},
        {"abc-cell",
         [](auto& l) {
             auto p = l[59].find(' ');
             l[59] = l[59].substr(0, p) + " abc" + l[59].substr(l[59].find(' ', p + 1));
         },
         ":60:"},
        {"swap-rows", [](auto& l) { std::swap(l[69], l[70]); }, ":71:"},
    };
    for (const auto& c : cases) {
        auto lines = good;
        c.corrupt(lines);
        const std::string path = dir.file(std::string(c.name) + ".dat");
        bogie::test::writeLines(path, lines);
        std::string out;
        const int rc = runCommand(kExe + " table info " + path, out);
        EXPECT_NE(rc, 0) << c.name;
        EXPECT_THAT(out, HasSubstr(path + c.line)) << c.name << ": " << out;
    }
}

// Every subcommand the README lists is in --help with its one-line purpose; --version prints the
// project version; usage errors exit with 2 (README "Exit status") and name what is missing.
TEST(CliSkeleton, HelpVersionAndUsageErrors) {
    std::string out;
    ASSERT_EQ(runCommand(kExe + " --help", out), 0);
    const struct {
        const char* sub;
        const char* purpose;
    } subs[] = {{"table", "Wheel/rail contact tables"},
                {"simulate", "Time simulation of a scenario"},
                {"equilibrium", "Steady state of a scenario"},
                {"eigen", "Eigenvalues at the equilibrium against speed"},
                {"critical-speed", "Nonlinear critical speed"},
                {"sweep", "Parametric studies"},
                {"compare", "Run two models on a scenario"},
                {"plot", "PNG figures"}};
    for (const auto& s : subs) {
        const auto line = out.find(std::string("  ") + s.sub + " ");
        ASSERT_NE(line, std::string::npos) << s.sub;
        EXPECT_NE(out.find(s.purpose, line), std::string::npos) << s.sub << ": " << s.purpose;
    }
    ASSERT_EQ(runCommand(kExe + " --version", out), 0);
    EXPECT_EQ(out, std::string("bogie ") + BOGIE_VERSION + "\n");
    EXPECT_EQ(runCommand(kExe + " compare", out), 2);  // SCENARIO and --out missing
    EXPECT_THAT(out, HasSubstr("SCENARIO is required"));
    EXPECT_EQ(runCommand(kExe + " no-such-command", out), 2);
    EXPECT_THAT(out, HasSubstr("unknown command 'no-such-command' (commands: table, simulate"));
    EXPECT_EQ(runCommand(kExe, out), 2);  // a subcommand is required
}

// scripts/reproduce-report.sh --out DIR puts every figure folder under DIR (checked on the list
// of commands it would run; running them takes about 15 minutes).
TEST(CliScripts, ReproduceReportWritesUnderOut) {
    std::string out;
    ASSERT_EQ(runCommand("bash " BOGIE_SOURCE_DIR "/scripts/reproduce-report.sh --dry-run --out "
                         "/tmp/elsewhere/report",
                         out),
              0)
        << out;
    int commands = 0;
    std::istringstream lines(out);
    for (std::string l; std::getline(lines, l);) {
        if (l.rfind("== ", 0) != 0) continue;
        ++commands;
        EXPECT_THAT(l, HasSubstr(" /tmp/elsewhere/report/fig5-")) << l;
        EXPECT_EQ(l.find("out/report"), std::string::npos) << l;
    }
    EXPECT_GE(commands, 20);
    EXPECT_EQ(runCommand("bash " BOGIE_SOURCE_DIR "/scripts/reproduce-report.sh --out", out), 2);
}
