#include "render/result_reader.hpp"

#include "solver/io/file_names.hpp"
#include "solver/io/result_files.hpp"

#include <cmath>
#include <filesystem>

namespace tensegrity::render {

bool ResultSeries::any_nodal_actuator() const {
  for (const auto& a : actuators)
    if (a.kind == ActuatorKind::NodalForce) return true;
  return false;
}

ResultSeries read_result(const std::string& dir, const Model& model) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw ModelError(dir, "", "result directory does not exist");
  const SimulationRecord files = read_simulation(dir);
  const SimulationResult& s = files.result;
  const TimeHistory& h = files.history;
  const std::string file = (fs::path(dir) / kResultFile).string();
  const std::string hfile = (fs::path(dir) / s.history).string();
  if (s.model_name != model.name)
    throw ModelError(file, "model_name",
                     "result is for model '" + s.model_name + "', not for '" + model.name + "' (" + model.file + ")");
  ResultSeries r;
  r.dir = dir;
  r.model_name = s.model_name;
  r.case_label = s.case_label;
  r.controller = s.controller;
  r.observed_direction = s.observed_direction;
  r.time_step = s.time_step_s;
  r.steps = s.steps;
  for (size_t i = 0; i < s.observed_nodes.size(); ++i) {
    if (!model.index_of_id.count(s.observed_nodes[i]))
      throw ModelError(file, "observed_nodes[" + std::to_string(i) + "]",
                       "node " + std::to_string(s.observed_nodes[i]) + " is not in model '" + model.name + "'");
    r.observed_ids.push_back(s.observed_nodes[i]);
  }
  for (size_t a = 0; a < s.actuators.size(); ++a) {
    const ActuatorRecord& rec = s.actuators[a];
    const std::string place = "actuators[" + std::to_string(a) + "]";
    const Eigen::Vector3d d = rec.force() ? rec.direction : model.control.actuator_direction;
    if (rec.force() && !(d.norm() > 0.0)) throw ModelError(file, place + ".direction", "must not be zero");
    Actuator act = parse_actuator(model, rec.label, d.normalized(), file, place + ".label");
    r.actuators.push_back(act);
    r.actuator_labels.push_back(rec.label);
  }
  // The history must hold every free node of this model and its elements.
  std::vector<int> expected;
  for (int i : model.free_nodes()) expected.push_back(model.node_id(i));
  if (h.node_ids != expected)
    throw ModelError(hfile, "line 1", "the displacement columns are not the free nodes of model '" + model.name + "'");
  if (h.element_labels.size() != model.elements.size())
    throw ModelError(hfile, "line 1", std::to_string(h.element_labels.size()) + " element force columns, model '" +
                                          model.name + "' has " + std::to_string(model.elements.size()) + " elements");
  for (int row = 0; row < h.rows(); ++row)
    if (std::abs(h.t[row] - row * r.time_step) > 1e-6 * r.time_step)
      throw ModelError(hfile, "line " + std::to_string(row + 2) + ", column 1 (t_s)",
                       "t = " + std::to_string(h.t[row]) + " s, expected step " + std::to_string(row) + " x " +
                           std::to_string(r.time_step) + " s");
  r.free_node_ids = h.node_ids;
  r.t = h.t;
  r.displacement = h.displacement;
  r.u.resize(h.rows(), static_cast<Eigen::Index>(h.node_ids.size()));
  for (size_t j = 0; j < h.node_ids.size(); ++j) r.u.col(static_cast<Eigen::Index>(j)) = h.along(static_cast<int>(j), r.observed_direction);
  r.f = h.inputs;
  r.N = h.element_forces;
  r.reference_offset.assign(model.nodes.size(), Eigen::Vector3d::Zero());
  for (const auto& [id, xyz] : s.reference_xyz()) {
    auto it = model.index_of_id.find(id);
    if (it == model.index_of_id.end())
      throw ModelError(file, "prestress.reference_xyz." + std::to_string(id),
                       "node " + std::to_string(id) + " is not in model '" + model.name + "'");
    r.reference_offset[static_cast<size_t>(it->second)] = xyz - model.nodes[static_cast<size_t>(it->second)].xyz;
  }
  return r;
}

}  // namespace tensegrity::render
