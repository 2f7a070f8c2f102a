#include "solver/model/actuator.hpp"

#include "solver/model/model.hpp"

#include <charconv>
#include <cmath>

namespace tensegrity {

std::string element_label(const Model& model, int e) {
  return model.elements.at(static_cast<size_t>(e)).clustered ? "c" + std::to_string(e - model.member_count() + 1)
                                                             : "m" + std::to_string(e + 1);
}

std::string actuator_label(const Model& model, const Actuator& a) {
  if (a.kind == ActuatorKind::NodalForce) return "n" + std::to_string(model.node_id(a.target));
  return element_label(model, a.target);
}

bool parse_actuator_kind(const std::string& text, ActuatorKind& out) {
  for (ActuatorKind k : {ActuatorKind::NodalForce, ActuatorKind::MemberLength, ActuatorKind::ClusterLength})
    if (text == actuator_kind_name(k)) {
      out = k;
      return true;
    }
  return false;
}

std::vector<std::string> actuator_labels(const Model& model, const ActuatorSet& set) {
  std::vector<std::string> labels;
  labels.reserve(set.size());
  for (const Actuator& a : set) labels.push_back(actuator_label(model, a));
  return labels;
}

const char* actuator_unit(const Actuator& a) { return a.kind == ActuatorKind::NodalForce ? "N" : "m"; }

const char* actuator_kind_name(ActuatorKind kind) {
  switch (kind) {
    case ActuatorKind::NodalForce: return "nodal-force";
    case ActuatorKind::MemberLength: return "member-length";
    case ActuatorKind::ClusterLength: return "cluster-length";
  }
  return "?";
}

Actuator parse_actuator(const Model& model, const std::string& text, const Eigen::Vector3d& direction,
                        const std::string& file, const std::string& place) {
  if (text.empty()) throw ModelError(file, place, "empty actuator label");
  const char kind = text[0];
  const bool digit = kind >= '0' && kind <= '9';
  const char* first = text.data() + (digit ? 0 : 1);
  const char* last = text.data() + text.size();
  long number = 0;
  auto [end, ec] = std::from_chars(first, last, number);
  if (ec != std::errc() || end != last || first == last || (!digit && kind != 'n' && kind != 'm' && kind != 'c'))
    throw ModelError(file, place, "'" + text + "' is not an actuator label (n<node id>, m<member>, c<clustered cable>)");
  Actuator a;
  if (digit || kind == 'n') {
    auto it = model.index_of_id.find(static_cast<int>(number));
    if (number != static_cast<int>(number) || it == model.index_of_id.end())
      throw ModelError(file, place, "node " + std::string(first, last) + " is not a node of " + model.file);
    a.kind = ActuatorKind::NodalForce;
    a.target = it->second;
    a.direction = direction;
    if (!model.is_free_node(a.target))
      throw ModelError(file, place, "node " + std::string(first, last) + " is fixed (a support) and cannot carry an actuator");
    bool along = false;
    for (int axis = 0; axis < 3; ++axis)
      if (!model.fixed[a.target][axis] && std::abs(direction[axis]) > 1e-12) along = true;
    if (!along)
      throw ModelError(file, place, "node " + std::string(first, last) + " has no free axis along the actuator direction");
    return a;
  }
  const long count = kind == 'm' ? model.member_count() : model.clustered_count();
  if (number < 1 || number > count)
    throw ModelError(file, place, "'" + text + "': the model has " + std::to_string(count) +
                                      (kind == 'm' ? " members (m1..m" : " clustered cables (c1..c") +
                                      std::to_string(count) + ")");
  a.kind = kind == 'm' ? ActuatorKind::MemberLength : ActuatorKind::ClusterLength;
  a.target = static_cast<int>(number - 1) + (kind == 'm' ? 0 : model.member_count());
  bool free_end = false;
  for (int node : model.elements[a.target].path) free_end = free_end || model.is_free_node(node);
  if (!free_end) throw ModelError(file, place, "'" + text + "' has no free node: its length cannot change");
  return a;
}

}  // namespace tensegrity
