// The files of one simulated case (docs/result-format.md): result.json
// (format "tensegrity-result", version 2) and history.csv. The one reader and
// the one writer of both: `simulate` and `paper` write through here, the
// renderer, the reports and `export` read through here. Writing is atomic
// (temporary names, then rename; result.json last, so a result.json always
// has its history). Readers check the format and version and name the file,
// the place and the problem (ModelError) on a bad document.
#pragma once

#include "solver/model/json_reader.hpp"
#include "solver/records/run_record.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace tensegrity {

inline constexpr const char* kResultFormat = "tensegrity-result";
inline constexpr int kResultVersion = 2;

nlohmann::json to_json(const SimulationResult& r);
// Throws ModelError(file, field, problem) on a bad document.
SimulationResult simulation_result_from_json(const nlohmann::json& j, const std::string& file);

// result.json's `prestress` block, also the settle of a plant comparison.
nlohmann::json prestress_json(const PrestressRecord& p);
PrestressRecord prestress_from_json(const nlohmann::json& j, const JsonReader& reader, const std::string& place);

// Column names in the documented order.
std::vector<std::string> history_columns(const TimeHistory& h);

// history.csv's displacements, inputs and element forces are written at this
// many significant digits (a relative rounding of at most 5e-10, far below any
// figure the report computes from them, in a much smaller file than the
// 17 digits of an exact form); times stay exact (t_k = k dt).
inline constexpr int kHistorySignificantDigits = 10;
// What that rounding may move a value by, relative to it: half a unit of the
// 10th significant digit.
inline constexpr double kHistoryRelativeRounding = 5e-10;

// Writes DIR/history.csv and DIR/result.json atomically (DIR is created if
// needed). Throws std::runtime_error naming the path on I/O failure, leaving
// no partial file behind; std::logic_error on inconsistent sizes.
void write_simulation(const std::string& dir, const SimulationRecord& record);

SimulationResult read_simulation_result(const std::string& dir);  // DIR/result.json
// A history.csv. At most kMaxHistoryBytesPerField bytes per expected field
// (expected_rows, or the most steps a model may ask for, times the header's
// columns), checked on the file's size before any row is read.
inline constexpr double kMaxHistoryBytesPerField = 64;
TimeHistory read_history(const std::string& path, double expected_rows = 0);
// DIR/result.json and the history it names, checked against each other
// (rows = steps + 1, actuator columns = result.json's actuators).
SimulationRecord read_simulation(const std::string& dir);

}  // namespace tensegrity
