// The report's view of one simulate run: result.json and history.csv as
// solver/io/result_files.hpp reads them (the one reader of both), plus the
// frames rendered beside them. A bad file throws ModelError naming the file,
// the place and the problem (exit status 2 in the CLI).
#pragma once

#include "solver/io/result_files.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tensegrity::reports {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A run as the report uses it: its record (result.json and, when read,
// history.csv, as solver/io reads them) and where it lies, with views of
// what the tables and charts ask of it.
struct CaseResult {
  std::string dir;
  std::string model;        // the model file, resolved against the result's folder
  SimulationResult result;  // result.json as read
  std::optional<TimeHistory> history;
  std::vector<std::string> frames;  // PNG files in <dir>/frames, in order

  const std::string& label() const { return result.case_label; }
  const std::string& model_name() const { return result.model_name; }
  bool controlled() const { return result.controlled(); }
  std::vector<std::string> actuators() const { return result.actuator_labels(); }
  const std::vector<int>& observed_nodes() const { return result.observed_nodes; }
  const Eigen::Vector3d& observed_direction() const { return result.observed_direction; }
  double objective() const { return result.objective; }
  double saturation_N() const { return result.saturation_N ? *result.saturation_N : kNaN; }
  double span_s() const { return result.steps * result.time_step_s; }
  double max_abs(int node) const { return result.max_abs(node); }
  double control_rate(int node) const;  // NaN without a baseline or node
  // From the history (empty without one): time, a node's displacement along
  // the observed direction, an actuator's input.
  std::vector<double> times() const;
  std::vector<double> node_displacement(int node) const;
  std::vector<double> input(const std::string& label) const;
};

// Reads <dir>/result.json (and its history when with_history).
CaseResult read_case(const std::string& dir, bool with_history);

// Sorted PNG files of <dir>/frames (empty when there are none).
std::vector<std::string> find_frames(const std::string& dir);

}  // namespace tensegrity::reports
