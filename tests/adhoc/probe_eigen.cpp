#include <cstdio>
#include <memory>
#include "bogie/analysis/eigen_analysis.h"
#include "bogie/models/reference_model.h"
using namespace bogie;
int main(int argc, char** argv) {
    auto t = std::make_shared<const RsgeoTable>(RsgeoTable::read(BOGIE_TEST_DATA_DIR "/tables/report-equivalent.dat"));
    ReferenceModel m(loadParameters(argc > 1 ? argv[1] : "report"), t);
    OperatingPoint op; 
    std::vector<double> speeds; for (double v = 60; v <= 200; v += 5) speeds.push_back(v);
    auto r = findLinearCriticalSpeed(m, op, speeds, StateVector::Zero());
    for (auto& e : r.scan) { auto h = leastDampedHunting(e.modes); std::printf("%6.1f  re %10.4f f %7.3f dom %s | top: ", e.speed_mps, h? h->lambda.real():0, h?h->frequency_Hz:0, h?stateName(h->dominantState).c_str():"-");
      for (int i=0;i<3;++i) std::printf("(%g%+gi %s) ", e.modes[i].lambda.real(), e.modes[i].lambda.imag(), stateName(e.modes[i].dominantState).c_str()); std::printf("\n"); }
    std::printf("found %d v=%.3f f=%.3f\n", r.found, r.speed_mps, r.frequency_Hz);
    for (auto& s: r.otherCrossings) std::printf("%s\n", s.c_str());
}
