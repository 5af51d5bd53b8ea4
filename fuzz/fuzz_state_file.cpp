// libFuzzer target: initial-state files (states.csv / final_state.csv layout).
#include "bogie/scenario/scenario.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = fuzz::writeInput(data, size, ".csv");
    fuzz::expectOnlyInputErrors([&] {
        double t = 0;
        (void)bogie::readStateFile(path, &t);
    });
    return 0;
}
