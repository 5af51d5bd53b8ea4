#include "bogie/io/result_writer.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "bogie/common/atomic_file.h"
#include "bogie/common/errors.h"

namespace bogie {

std::vector<std::string> stateColumns() {
    std::vector<std::string> c{"t"};
    for (int i : outputOrder()) c.push_back(stateName(i));
    return c;
}

namespace {
const char* kWheels[2][2] = {{"fl", "fr"}, {"rl", "rr"}};
const char* kContactQuantities[] = {"Fx_N", "Fy_N",  "Fz_N",       "Ny_N",       "Nz_N",
                                    "N_N",  "xi_x",  "xi_y",       "xi_s_per_m", "saturation",
                                    "delta_rad"};
}  // namespace

std::vector<std::string> contactColumns() {
    std::vector<std::string> c{"t"};
    for (int w = 0; w < 2; ++w) {
        for (int s = 0; s < 2; ++s) {
            for (const char* q : kContactQuantities) c.push_back(std::string(kWheels[w][s]) + "_" + q);
        }
    }
    return c;
}

std::vector<double> contactRow(double t, const ContactOutput& c) {
    std::vector<double> v{t};
    for (int w = 0; w < 2; ++w) {
        for (int s = 0; s < 2; ++s) {
            const WheelContactOutput& o = c[w][s];
            v.insert(v.end(), {o.Fx_N, o.Fy_N, o.Fz_N, o.Ny_N, o.Nz_N, o.N_N, o.xi_x, o.xi_y,
                               o.xi_s_per_m, o.saturation, o.delta_rad});
        }
    }
    return v;
}

ResultWriter::ResultWriter(const std::string& dir, const std::vector<std::string>& extraColumns)
    : m_dir(dir), m_extraColumns(extraColumns) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError(dir, 0, "cannot create output folder (" + ec.message() + ")");
    auto cols = stateColumns();
    cols.insert(cols.end(), extraColumns.begin(), extraColumns.end());
    m_states = std::make_unique<CsvWriter>(dir + "/states.csv", cols, 12);
    m_contact = std::make_unique<CsvWriter>(dir + "/contact.csv", contactColumns(), 10);
}

void ResultWriter::onOutput(double t, const StateVector& y, const ContactOutput& contacts,
                            const std::vector<std::pair<std::string, double>>& extras) {
    std::vector<double> row{t};
    for (int i : outputOrder()) row.push_back(y[i]);
    for (const auto& name : m_extraColumns) {
        double v = 0;
        for (const auto& e : extras) {
            if (e.first == name) v = e.second;
        }
        row.push_back(v);
    }
    m_states->addRow(row);
    m_contact->addRow(contactRow(t, contacts));
    m_lastRow = std::move(row);
}

void ResultWriter::finish(const SimulationResult& result, const nlohmann::json& runInfo) {
    m_states->flush();
    m_contact->flush();
    if (!m_lastRow.empty()) {
        std::string text;
        const auto cols = stateColumns();
        for (std::size_t i = 0; i < cols.size(); ++i) text += (i ? "," : "") + cols[i];
        for (const auto& e : m_extraColumns) text += "," + e;
        text += "\n";
        char buf[40];
        for (std::size_t i = 0; i < m_lastRow.size(); ++i) {
            std::snprintf(buf, sizeof buf, "%.17g", m_lastRow[i]);
            text += (i ? "," : "") + std::string(buf);
        }
        text += "\n";
        writeFileAtomically(m_dir + "/final_state.csv", text);
    }
    nlohmann::json j = runInfo;
    j["simulated_time_s"] = result.tEnd_s - result.tStart_s;
    j["t_start_s"] = result.tStart_s;
    j["t_end_s"] = result.tEnd_s;
    j["outputs"] = result.outputs;
    j["wall_time_s"] = result.wallTime_s;
    j["steps"] = result.stats.steps;
    j["rhs_evaluations"] = result.stats.rhsEvaluations;
    j["jacobian_evaluations"] = result.stats.jacobianEvaluations;
    j["error_test_failures"] = result.stats.errorTestFailures;
    j["derailed"] = result.derailed;
    j["solver_failed"] = result.solverFailed;
    if (result.solverFailed) j["solver_message"] = result.solverMessage;
    if (result.derailed) {
        j["derailment"] = {{"time_s", result.derailmentTime_s},
                           {"wheelset", result.derailedWheelset},
                           {"message", result.derailmentMessage}};
    }
    writeFileAtomically(m_dir + "/run.json", j.dump(2) + "\n");
}

}  // namespace bogie
