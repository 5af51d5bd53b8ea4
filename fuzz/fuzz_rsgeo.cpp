// libFuzzer target: the RSGEO table reader, summary and interpolation.
#include "bogie/rsgeo/rsgeo_table.h"
#include "bogie/rsgeo/table_summary.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = fuzz::writeInput(data, size, ".dat");
    fuzz::expectOnlyInputErrors([&] {
        const bogie::RsgeoTable t = bogie::RsgeoTable::read(path);
        (void)bogie::formatSummaryJson(bogie::summarizeTable(t));
        for (double f : {0.1, 0.5, 0.9}) {
            const double y = t.yMin_m() + f * (t.yMax_m() - t.yMin_m());
            (void)t.interpolate(y, bogie::Interpolation::Linear);
            (void)t.interpolate(y, bogie::Interpolation::Cubic);
        }
    });
    return 0;
}
