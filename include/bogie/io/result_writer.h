#pragma once
/// @file
/// The result folder of a simulation (files and columns named from the model's layout):
/// - states.csv:      t, then the model's states in output order (positions, rates, first-order
///                    states; the report's: q1..q14, q1_dot..q14_dot, beta_f, beta_r) [SI], then
///                    model extras (e.g. spin angles), then s_m, the distance travelled by the
///                    bogie centre along the track [m], when a distance is given — one row per
///                    output time;
/// - contact.csv:     t and, per wheel (the wheelsets' wheel names from the model: fl, fr, rl, rr
///                    for the report's bogie, ws1_left ... for others), the creep force
///                    components Fx, Fy, Fz and normal force components Ny, Nz in the track frame
///                    [N] (the listing's forces.dat), N [N], creepages xi_x, xi_y [-], spin
///                    xi_s [1/m], SHE saturation factor [-], contact angle [rad];
/// - safety.csv:      (SafetyWriter) t, s_m and the running-safety quantities of each output
///                    (analysis/safety.h): per wheel W_Y_N, W_Q_N, W_Y_over_Q, W_dQ_over_Q0, per
///                    wheelset S_sumY_N, per bogie frame C_ddot_mps2;
/// - final_state.csv: the last row of states.csv (usable as `initial: {from: ...}`);
/// - run.json:        scenario, model, parameter set, table, solver, statistics, wall time,
///                    simulated time, derailment.
/// CSV rows are written whole (crash-safe, see csv_writer.h); final_state.csv and run.json are
/// written atomically.

#include <functional>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "bogie/analysis/safety.h"
#include "bogie/analysis/simulation.h"
#include "bogie/io/csv_writer.h"

namespace bogie {

/// Column names of states.csv (without extras): t and the layout's names in output order.
std::vector<std::string> stateColumns(const StateLayout& layout);
/// Appends a states.csv row to `row`: t, the layout's states in output order, then the extras
/// named by extraColumns (0 for one the model did not output).
void appendStateRow(std::vector<double>& row, double t, const StateVector& y,
                    const StateLayout& layout, const std::vector<std::string>& extraColumns,
                    const std::vector<std::pair<std::string, double>>& extras);
/// Column names of contact.csv: t and WHEEL_QUANTITY per wheel of each wheelset.
std::vector<std::string> contactColumns(const StateLayout& layout);
/// Values of a contact.csv row.
std::vector<double> contactRow(double t, const ContactOutput& c);
/// The same into `row` (resized; no allocation once it has the capacity).
void contactRow(double t, const ContactOutput& c, std::vector<double>& row);

/// Writes DIR/layout.json: the model's states (name, unit) in output order and its wheelsets (name,
/// lateral and yaw coordinate, wheel names), so that readers (bogie plot) need no model.
void writeLayoutJson(const std::string& dir, const StateLayout& layout);
/// The same as JSON (also in run.json).
nlohmann::json layoutJson(const StateLayout& layout);

class ResultWriter : public SimulationObserver {
  public:
    /// Creates DIR (and parents) and opens states.csv and contact.csv.
    /// @param extraColumns names of the model's extra outputs (appended to states.csv)
    /// @param distance_m   s(t) [m]: written as the last column, s_m (none if empty)
    ResultWriter(const std::string& dir, const StateLayout& layout,
                 const std::vector<std::string>& extraColumns = {},
                 std::function<double(double)> distance_m = nullptr);
    void onOutput(double t_s, const StateVector& y, const ContactOutput& contacts,
                  const std::vector<std::pair<std::string, double>>& extras) override;
    /// Flushes the CSVs and writes final_state.csv and run.json.
    void finish(const SimulationResult& result, const nlohmann::json& runInfo);
    const std::string& dir() const { return m_dir; }

  private:
    std::string m_dir;
    StateLayout m_layout;
    std::vector<std::string> m_extraColumns;
    std::vector<double> m_row;         ///< work row (no allocation per output)
    std::vector<double> m_contactRow;  ///< work row of contact.csv (the same)
    std::unique_ptr<CsvWriter> m_states;
    std::unique_ptr<CsvWriter> m_contact;
    std::vector<double> m_lastRow;
    std::function<double(double)> m_distance;
};

/// Writes DIR/safety.csv (crash-safe rows, as states.csv) from a SafetyEvaluator. A row is
/// written when the next output arrives (its frame accelerations are central differences over
/// both neighbours); finish() writes the last one.
class SafetyWriter : public SimulationObserver {
  public:
    SafetyWriter(const std::string& dir, BogieModel& model);
    void onOutput(double t_s, const StateVector& y, const ContactOutput& contacts,
                  const std::vector<std::pair<std::string, double>>& extras) override;
    /// Writes the last row (backward difference) and flushes.
    void finish();

  private:
    struct Pending {
        double t = 0;
        std::vector<double> row, rates;
    };
    void write(Pending& p, const Pending* before, const Pending* after);
    SafetyEvaluator m_eval;
    std::unique_ptr<CsvWriter> m_csv;
    std::vector<Pending> m_last;  ///< the last two outputs (the older not yet written)
    Pending m_spare;              ///< the storage of the last row written, for the next
};

}  // namespace bogie
