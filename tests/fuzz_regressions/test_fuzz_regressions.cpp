// Every input the fuzzers (fuzz/, scripts/fuzz.sh) found to crash, hang or escape with an
// unexpected exception, replayed through the same readers: each must now be accepted or rejected
// with an InputError, nothing else. Files: tests/fuzz_regressions/<parser>/<finding>.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bogie/common/errors.h"
#include "bogie/parameters/bogie_parameters.h"
#include "bogie/profiles/profile_io.h"
#include "bogie/scenario/scenario.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;

namespace {

std::vector<std::string> findings(const std::string& parser) {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(BOGIE_TEST_DIR "/fuzz_regressions/" + parser, ec)) {
        files.push_back(e.path().string());
    }
    return files;
}

template <typename F>
void acceptedOrInputError(const std::string& file, F&& f) {
    try {
        f();
    } catch (const bogie::InputError&) {
    } catch (const std::exception& e) {
        ADD_FAILURE() << file << ": unexpected exception " << e.what();
    }
}

}  // namespace

TEST(FuzzRegressions, Scenarios) {
    const auto files = findings("scenario");
    EXPECT_FALSE(files.empty());
    for (const auto& f : files) acceptedOrInputError(f, [&] { bogie::loadScenario(f); });
}

TEST(FuzzRegressions, ParameterSets) {
    const auto files = findings("parameters");
    EXPECT_FALSE(files.empty());
    for (const auto& f : files) acceptedOrInputError(f, [&] { bogie::loadParameters(f); });
}

TEST(FuzzRegressions, Profiles) {
    // As fuzz_profile: the first byte picks the format (file suffix), the rest is the file.
    static const char* kSuffix[] = {".txt", ".prw", ".prr", ".ban", "-RUIC519A.dat",
                                    "-SUIC519A.dat"};
    bogie::test::TempDir d;
    for (const auto& f : findings("profile")) {
        std::ifstream in(f, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        ASSERT_FALSE(bytes.empty());
        const std::string path =
            d.file("p" + std::string(kSuffix[static_cast<unsigned char>(bytes[0]) % 6]));
        std::ofstream(path, std::ios::binary) << bytes.substr(1);
        acceptedOrInputError(f, [&] {
            bogie::profileFromPoints(bogie::readProfilePoints(path));
        });
    }
}
