#include "bogie/models/bogie_model.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "bogie/common/errors.h"

namespace bogie {

namespace {
std::array<std::string, kNumStates> makeNames() {
    std::array<std::string, kNumStates> n;
    for (int k = 1; k <= 14; ++k) {
        n[st::q(k)] = "q" + std::to_string(k);
        n[st::qdot(k)] = "q" + std::to_string(k) + "_dot";
    }
    n[st::beta_f] = "beta_f";
    n[st::beta_r] = "beta_r";
    return n;
}
}  // namespace

const std::string& stateName(int i) {
    static const auto names = makeNames();
    return names.at(static_cast<std::size_t>(i));
}

int stateIndex(const std::string& name) {
    for (int i = 0; i < kNumStates; ++i) {
        if (stateName(i) == name) return i;
    }
    return -1;
}

const std::array<int, kNumStates>& outputOrder() {
    static const std::array<int, kNumStates> order = [] {
        std::array<int, kNumStates> o{};
        int j = 0;
        for (int k = 1; k <= 14; ++k) o[j++] = st::q(k);
        for (int k = 1; k <= 14; ++k) o[j++] = st::qdot(k);
        o[j++] = st::beta_f;
        o[j++] = st::beta_r;
        return o;
    }();
    return order;
}

void checkWheelsetsInTable(double t, const StateVector& y, double limit) {
    const struct {
        int index;
        const char* name;
    } ws[] = {{st::q1, "front"}, {st::q3, "rear"}};
    for (const auto& w : ws) {
        if (!std::isfinite(y[w.index])) {
            std::ostringstream m;
            m << "the state is not finite at t = " << t << " s (" << w.name
              << " wheelset lateral displacement " << y[w.index]
              << "): the solution went bad; check the initial state and the parameters";
            throw SolverError(m.str());
        }
        if (!(std::abs(y[w.index]) < limit)) {
            std::ostringstream m;
            m << "derailment: " << w.name << " wheelset lateral displacement "
              << y[w.index] * 1e3 << " mm reached the contact table limit +-" << limit * 1e3
              << " mm";
            DerailmentError e(y[w.index], limit, m.str());
            e.setContext(t, w.name);
            throw e;
        }
    }
}

OperatingPoint OperatingProgram::at(double t) const {
    OperatingPoint p = start;
    p.speed_mps = start.speed_mps + speedRate_mps2 * t;
    if (start.curvature_per_m != 0 && radiusRate_m_per_s != 0) {
        const double R = 1.0 / start.curvature_per_m + radiusRate_m_per_s * t;
        p.curvature_per_m = 1.0 / R;
    }
    p.superelevation_rad = start.superelevation_rad + superelevationRate_rad_per_s * t;
    return p;
}

}  // namespace bogie
