#include "bogie/io/result_writer.h"

#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "bogie/common/atomic_file.h"
#include "bogie/common/errors.h"

namespace bogie {

std::vector<std::string> stateColumns(const StateLayout& layout) {
    std::vector<std::string> c{"t"};
    for (const auto& n : layout.columnNames()) c.push_back(n);
    return c;
}

namespace {
const char* kContactQuantities[] = {"Fx_N", "Fy_N", "Fz_N",       "Ny_N",       "Nz_N",     "N_N",
                                    "xi_x", "xi_y", "xi_s_per_m", "saturation", "delta_rad"};
}  // namespace

std::vector<std::string> contactColumns(const StateLayout& layout) {
    std::vector<std::string> c{"t"};
    for (const WheelsetInfo& w : layout.wheelsets) {
        for (const std::string& wheel : w.wheels) {
            for (const char* q : kContactQuantities) c.push_back(wheel + "_" + q);
        }
    }
    return c;
}

std::vector<double> contactRow(double t, const ContactOutput& c) {
    std::vector<double> v;
    contactRow(t, c, v);
    return v;
}

void contactRow(double t, const ContactOutput& c, std::vector<double>& v) {
    v.clear();
    v.push_back(t);
    for (const WheelContactOutput& o : c) {
        v.insert(v.end(), {o.Fx_N, o.Fy_N, o.Fz_N, o.Ny_N, o.Nz_N, o.N_N, o.xi_x, o.xi_y,
                           o.xi_s_per_m, o.saturation, o.delta_rad});
    }
}

nlohmann::json layoutJson(const StateLayout& layout) {
    nlohmann::json states = nlohmann::json::array(), wheelsets = nlohmann::json::array();
    for (int i : layout.outputOrder())
        states.push_back({{"name", layout.name(i)}, {"unit", layout[i].unit}});
    for (const WheelsetInfo& w : layout.wheelsets)
        wheelsets.push_back({{"name", w.name},
                             {"lateral", layout.name(w.lateral)},
                             {"yaw", layout.name(w.yaw)},
                             {"wheels", {w.wheels[0], w.wheels[1]}}});
    return {{"states", states}, {"wheelsets", wheelsets}};
}

void writeLayoutJson(const std::string& dir, const StateLayout& layout) {
    writeFileAtomically(dir + "/layout.json", layoutJson(layout).dump(2) + "\n");
}

void appendStateRow(std::vector<double>& row, double t, const StateVector& y,
                    const StateLayout& layout, const std::vector<std::string>& extraColumns,
                    const std::vector<std::pair<std::string, double>>& extras) {
    row.push_back(t);
    for (int i : layout.outputOrder()) row.push_back(y[i]);
    for (const auto& name : extraColumns) {
        double v = 0;
        for (const auto& e : extras) {
            if (e.first == name) v = e.second;
        }
        row.push_back(v);
    }
}

ResultWriter::ResultWriter(const std::string& dir, const StateLayout& layout,
                           const std::vector<std::string>& extraColumns,
                           std::function<double(double)> distance_m)
    : m_dir(dir),
      m_layout(layout),
      m_extraColumns(extraColumns),
      m_distance(std::move(distance_m)) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError(dir, 0, "cannot create output folder (" + ec.message() + ")");
    auto cols = stateColumns(layout);
    cols.insert(cols.end(), extraColumns.begin(), extraColumns.end());
    if (m_distance) cols.push_back("s_m");
    m_states = std::make_unique<CsvWriter>(dir + "/states.csv", cols, 12);
    m_contact = std::make_unique<CsvWriter>(dir + "/contact.csv", contactColumns(layout), 10);
    writeLayoutJson(dir, layout);
}

void ResultWriter::onOutput(double t, const StateVector& y, const ContactOutput& contacts,
                            const std::vector<std::pair<std::string, double>>& extras) {
    m_row.clear();
    appendStateRow(m_row, t, y, m_layout, m_extraColumns, extras);
    if (m_distance) m_row.push_back(m_distance(t));
    m_states->addRow(m_row);
    contactRow(t, contacts, m_contactRow);
    m_contact->addRow(m_contactRow);
    m_lastRow = m_row;
}

void ResultWriter::finish(const SimulationResult& result, const nlohmann::json& runInfo) {
    m_states->flush();
    m_contact->flush();
    if (!m_lastRow.empty()) {
        std::string text;
        const auto cols = stateColumns(m_layout);
        for (std::size_t i = 0; i < cols.size(); ++i) text += (i ? "," : "") + cols[i];
        for (const auto& e : m_extraColumns) text += "," + e;
        if (m_distance) text += ",s_m";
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
    // The state as the model declared it, so that readers (bogie plot) need no model.
    const nlohmann::json l = layoutJson(m_layout);
    j["states"] = l["states"];
    j["wheelsets"] = l["wheelsets"];
    j["simulated_time_s"] = result.tEnd_s - result.tStart_s;
    j["t_start_s"] = result.tStart_s;
    j["t_end_s"] = result.tEnd_s;
    j["outputs"] = result.outputs;
    j["wall_time_s"] = result.wallTime_s;
    j["steps"] = result.stats.steps;
    j["rhs_evaluations"] = result.stats.rhsEvaluations;
    j["jacobian_evaluations"] = result.stats.jacobianEvaluations;
    j["error_test_failures"] = result.stats.errorTestFailures;
    // the explicit solvers' step cap at the stability limit of the linearized start (0: none)
    j["stability_step_cap_s"] = result.stats.stabilityStepCap_s;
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

SafetyWriter::SafetyWriter(const std::string& dir, BogieModel& model) : m_eval(model) {
    m_csv = std::make_unique<CsvWriter>(dir + "/safety.csv", m_eval.columns(), 10);
}

void SafetyWriter::onOutput(double t, const StateVector& y, const ContactOutput& contacts,
                            const std::vector<std::pair<std::string, double>>&) {
    Pending p = std::move(m_spare);  // the buffers of the row written last: no allocation
    p.t = t;
    m_eval.evaluate(t, y, contacts, p.row);
    m_eval.frameRates(y, p.rates);
    m_last.push_back(std::move(p));
    const std::size_t n = m_last.size();
    if (n == 2) write(m_last[0], nullptr, &m_last[1]);  // the first row: forward difference
    if (n == 3) {
        write(m_last[1], &m_last[0], &m_last[2]);
        m_spare = std::move(m_last.front());
        m_last.erase(m_last.begin());
    }
}

void SafetyWriter::write(Pending& p, const Pending* before, const Pending* after) {
    const Pending& a = before ? *before : p;
    const Pending& b = after ? *after : p;
    const std::size_t k0 = p.row.size() - p.rates.size();
    for (std::size_t k = 0; k < p.rates.size(); ++k)
        p.row[k0 + k] = b.t > a.t ? (b.rates[k] - a.rates[k]) / (b.t - a.t)
                                  : std::numeric_limits<double>::quiet_NaN();
    m_csv->addRow(p.row);
}

void SafetyWriter::finish() {
    const std::size_t n = m_last.size();
    if (n == 1) write(m_last[0], nullptr, nullptr);  // one output: no difference (NaN)
    if (n >= 2) write(m_last[n - 1], &m_last[n - 2], nullptr);
    m_last.clear();
    m_csv->flush();
}

}  // namespace bogie
