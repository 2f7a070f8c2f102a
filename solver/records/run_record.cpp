#include "solver/records/run_record.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tensegrity {

std::vector<std::string> SimulationResult::actuator_labels() const {
  std::vector<std::string> l;
  for (const auto& a : actuators) l.push_back(a.label);
  return l;
}

const ActuatorRecord* SimulationResult::actuator(const std::string& label) const {
  for (const auto& a : actuators)
    if (a.label == label) return &a;
  return nullptr;
}

double SimulationResult::max_abs(int node) const {
  auto it = nodes.find(node);
  return it == nodes.end() ? std::numeric_limits<double>::quiet_NaN() : it->second.max_abs_m;
}

double SimulationResult::peak_force_N() const {
  double peak = std::numeric_limits<double>::quiet_NaN();
  for (const auto& a : actuators)
    if (a.force()) peak = std::isnan(peak) ? a.peak : std::max(peak, a.peak);
  return peak;
}

double SimulationResult::rms_force_N() const {
  double sum2 = 0.0;
  int forces = 0;
  for (const auto& a : actuators)
    if (a.force()) sum2 += a.rms * a.rms, ++forces;
  return forces ? std::sqrt(sum2 / forces) : std::numeric_limits<double>::quiet_NaN();
}

const std::map<int, Eigen::Vector3d>& SimulationResult::reference_xyz() const {
  static const std::map<int, Eigen::Vector3d> none;
  return prestress && prestress->settled ? prestress->settled->reference_xyz : none;
}

int TimeHistory::node_column(int id) const {
  auto it = std::find(node_ids.begin(), node_ids.end(), id);
  return it == node_ids.end() ? -1 : static_cast<int>(it - node_ids.begin());
}

Eigen::VectorXd TimeHistory::along(int c, const Eigen::Vector3d& d) const {
  return displacement.middleCols(3 * c, 3) * d;
}

}  // namespace tensegrity
