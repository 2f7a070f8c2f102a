#include "solver/placement/placement_problem.hpp"

#include <algorithm>
#include <limits>

namespace tensegrity {

PlacementProblem::PlacementProblem(const Model& model, const PlacementObjectiveSpec& spec,
                                   const ProblemOptions& options)
    : spec_(spec) {
  if (model.control.candidates.empty())
    throw ModelError(model.file, model.version >= 2 ? "control.candidates" : "control.candidate_nodes",
                     "no actuator candidate: no node can push along the actuator direction and no member is listed");
  problem_ = std::make_unique<ControlProblem>(model, options);
  labels_ = actuator_labels(problem_->model(), problem_->candidates());
  case_ = tensegrity::case_options(model);
  if (spec.alpha) case_.alpha = *spec.alpha;
  if (spec.beta) case_.beta = *spec.beta;
  if (spec.stroke) case_.stroke = *spec.stroke;
  case_.require_stable = spec.require_stable;
  if (spec.kind == PlacementObjectiveSpec::Kind::NodeMax) {
    auto it = model.index_of_id.find(spec.node_id);
    if (it == model.index_of_id.end())
      throw ModelError(model.file, "nodes", "the objective node " + std::to_string(spec.node_id) +
                                                " is not a node of the model");
    const auto& rows = problem_->report_nodes();
    auto row = std::find(rows.begin(), rows.end(), it->second);
    if (row == rows.end())
      throw ModelError(model.file, "supports",
                       "the objective node " + std::to_string(spec.node_id) +
                           " does not move along the observed direction (it is fixed)");
    node_row_ = static_cast<int>(row - rows.begin());
  }
}

std::vector<std::string> PlacementProblem::excluded_labels() const {
  std::vector<std::string> out;
  const Model& m = problem_->model();
  for (int node : m.control.excluded_candidate_nodes) out.push_back("n" + std::to_string(m.node_id(node)));
  return out;
}

ActuatorSet PlacementProblem::actuators(const placement::Placement& slots) const {
  ActuatorSet set;
  for (int s : slots) set.push_back(problem_->candidates().at(static_cast<size_t>(s)));
  return set;
}

std::vector<std::string> PlacementProblem::labels(const placement::Placement& slots) const {
  std::vector<std::string> out;
  for (int s : slots) out.push_back(labels_.at(static_cast<size_t>(s)));
  return out;
}

RunResult PlacementProblem::run(const placement::Placement& slots) const {
  if (slots.empty()) return problem_->run_uncontrolled(case_);  // with this objective's alpha, beta
  return problem_->run_slots(slots, case_);
}

PlacementProblem::Evaluation PlacementProblem::evaluate(const placement::Placement& slots, bool count_unstable) const {
  const RunResult r = run(slots);
  if (r.unstable && count_unstable) ++*unstable_;
  if (!r.finite) return {std::numeric_limits<double>::infinity(), r.unstable};
  if (spec_.kind == PlacementObjectiveSpec::Kind::NodeMax) return {r.max_abs[node_row_], r.unstable};
  return {r.objective, r.unstable};  // eq. 40
}

}  // namespace tensegrity
