#include "reports/result_reader.hpp"

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

namespace tensegrity::reports {

std::vector<std::string> find_frames(const std::string& dir) {
  std::vector<std::string> out;
  fs::path frames = fs::path(dir) / "frames";
  std::error_code ec;
  if (!fs::is_directory(frames, ec)) return out;
  for (const auto& entry : fs::directory_iterator(frames, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".png") out.push_back(entry.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

double CaseResult::control_rate(int node) const {
  auto it = result.nodes.find(node);
  return it == result.nodes.end() || !it->second.control_rate ? kNaN : *it->second.control_rate;
}

std::vector<double> CaseResult::times() const {
  if (!history) return {};
  return std::vector<double>(history->t.data(), history->t.data() + history->t.size());
}

std::vector<double> CaseResult::node_displacement(int node) const {
  if (!history) return {};
  const int c = history->node_column(node);
  if (c < 0) return {};
  const Eigen::VectorXd u = history->along(c, result.observed_direction);
  return std::vector<double>(u.data(), u.data() + u.size());
}

std::vector<double> CaseResult::input(const std::string& label) const {
  if (!history) return {};
  for (size_t a = 0; a < history->actuator_labels.size(); ++a)
    if (history->actuator_labels[a] == label) {
      const auto col = history->inputs.col(static_cast<Eigen::Index>(a));
      return std::vector<double>(col.data(), col.data() + col.size());
    }
  return {};
}

CaseResult read_case(const std::string& dir, bool with_history) {
  CaseResult c;
  c.dir = dir;
  if (with_history) {
    SimulationRecord f = read_simulation(dir);
    c.result = std::move(f.result);
    c.history = std::move(f.history);
  } else {
    c.result = read_simulation_result(dir);
  }
  c.model = c.result.model;
  c.frames = find_frames(dir);
  return c;
}

}  // namespace tensegrity::reports
