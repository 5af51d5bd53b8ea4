// libFuzzer target: parameter-set files (YAML).
#include "bogie/parameters/bogie_parameters.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = fuzz::writeInput(data, size, ".yaml");
    fuzz::expectOnlyInputErrors([&] { (void)bogie::loadParameters(path).m_x_kg(); });
    return 0;
}
