#pragma once
/// @file
/// The result folder of a simulation (same files and columns for both models):
/// - states.csv:      t, q1..q14, q1_dot..q14_dot, beta_f, beta_r [SI], then model extras
///                    (e.g. spin angles) — one row per output time;
/// - contact.csv:     t and, per wheel (fl, fr, rl, rr = front/rear left/right), the creep force
///                    components Fx, Fy, Fz and normal force components Ny, Nz in the track frame
///                    [N] (the listing's forces.dat), N [N], creepages xi_x, xi_y [-], spin
///                    xi_s [1/m], SHE saturation factor [-], contact angle [rad];
/// - final_state.csv: the last row of states.csv (usable as `initial: {from: ...}`);
/// - run.json:        scenario, model, parameter set, table, solver, statistics, wall time,
///                    simulated time, derailment.
/// CSV rows are written whole (crash-safe, see csv_writer.h); final_state.csv and run.json are
/// written atomically.

#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "bogie/analysis/simulation.h"
#include "bogie/io/csv_writer.h"

namespace bogie {

/// Column names of states.csv (without extras).
std::vector<std::string> stateColumns();
/// Column names of contact.csv.
std::vector<std::string> contactColumns();
/// Values of a contact.csv row.
std::vector<double> contactRow(double t, const ContactOutput& c);

class ResultWriter : public SimulationObserver {
public:
    /// Creates DIR (and parents) and opens states.csv and contact.csv.
    /// @param extraColumns names of the model's extra outputs (appended to states.csv)
    ResultWriter(const std::string& dir, const std::vector<std::string>& extraColumns = {});
    void onOutput(double t_s, const StateVector& y, const ContactOutput& contacts,
                  const std::vector<std::pair<std::string, double>>& extras) override;
    /// Flushes the CSVs and writes final_state.csv and run.json.
    void finish(const SimulationResult& result, const nlohmann::json& runInfo);
    const std::string& dir() const { return m_dir; }

private:
    std::string m_dir;
    std::vector<std::string> m_extraColumns;
    std::unique_ptr<CsvWriter> m_states;
    std::unique_ptr<CsvWriter> m_contact;
    std::vector<double> m_lastRow;
};

}  // namespace bogie
