// libFuzzer target: scenario files (YAML) with their initial state, and --set overrides taken from
// the first line of the input.
#include "bogie/scenario/scenario.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = fuzz::writeInput(data, size, ".yaml");
    fuzz::expectOnlyInputErrors([&] {
        const bogie::Scenario s = bogie::loadScenario(path);
        (void)s.program().at(s.endTime_s);
        if (s.initialFrom.empty()) (void)bogie::initialState(s);
        (void)bogie::parseRange(s.analysis.speeds, "analysis.speeds_mps");
    });
    // The same bytes as one --set override.
    const std::string good = fuzz::tempPath("-good.yaml");
    std::ofstream(good) << "speed_mps: 30\nend_time_s: 1\n";
    fuzz::expectOnlyInputErrors([&] {
        bogie::loadScenario(good, {std::string(reinterpret_cast<const char*>(data), size)});
    });
    return 0;
}
