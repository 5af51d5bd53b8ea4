// The bad-input bank (tests/bad_inputs/cases.tsv): every malformed or out-of-range input across
// the file types and command-line options gives a non-zero exit status and the exact message that
// names the file and line, or the key, and says what is wrong. One ctest per case.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "support/temp_dir.h"

namespace {

struct Case {
    std::string id;
    int exitCode;
    std::string message;
    std::string command;
};

std::vector<Case> loadCases() {
    std::vector<Case> cases;
    std::ifstream in(BOGIE_TEST_DIR "/bad_inputs/cases.tsv");
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> f;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, '\t')) f.push_back(cell);
        if (f.size() != 4) continue;
        cases.push_back({f[0], std::stoi(f[1]), f[2], f[3]});
    }
    return cases;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
    for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) {
        s.replace(p, from.size(), to);
    }
    return s;
}

// Shown by GoogleTest instead of the raw bytes of the struct.
void PrintTo(const Case& c, std::ostream* os) { *os << c.id; }

class BadInput : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(BadInput, ExitsWithMessage) {
    const Case& c = GetParam();
    bogie::test::TempDir tmp;
    std::string cmd = replaceAll(c.command, "{exe}", BOGIE_EXE);
    cmd = replaceAll(cmd, "{tmp}", tmp.path());
    std::string out;
    const int rc = bogie::test::runCommand(
        "cd " BOGIE_TEST_DIR "/bad_inputs/files && " + cmd, out);
    EXPECT_EQ(rc, c.exitCode) << cmd << "\n" << out;
    EXPECT_NE(out.find(c.message), std::string::npos)
        << "expected message: " << c.message << "\ngot: " << out;
}

INSTANTIATE_TEST_SUITE_P(Bank, BadInput, ::testing::ValuesIn(loadCases()),
                         [](const ::testing::TestParamInfo<Case>& p) {
                             std::string n = p.param.id;
                             for (char& ch : n) {
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             }
                             return n;
                         });

TEST(BadInputBank, HasAtLeastFiftyCases) { EXPECT_GE(loadCases().size(), 50u); }
