// An actuator as tensegrity engineers build them: a force at a node, a
// member whose rest length is driven, or a clustered cable whose total rest
// length is driven (the paper's clustered tensegrities' natural actuator).
//
// Labels (CLI, model files version 2, result files, history columns):
//   n<id>  nodal force at node <id> (the model's node number) along the
//          control block's actuator direction; input u in N
//   m<k>   rest-length change of members[k-1] (1-based, file order); input
//          u = change of rest length in m (negative shortens a cable)
//   c<k>   total rest-length change of clustered_cables[k-1] (1-based);
//          input u in m, shared by all segments (frictionless pulleys)
// A bare number is a node id (version 1 files and command lines).
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tensegrity {

struct Model;

enum class ActuatorKind { NodalForce, MemberLength, ClusterLength };

struct Actuator {
  ActuatorKind kind = ActuatorKind::NodalForce;
  // NodalForce: node index (into Model::nodes); MemberLength and
  // ClusterLength: element index (into Model::elements).
  int target = 0;
  // NodalForce only: unit force direction (global axes).
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();

  bool operator==(const Actuator& o) const {
    return kind == o.kind && target == o.target && (kind != ActuatorKind::NodalForce || direction == o.direction);
  }
};

using ActuatorSet = std::vector<Actuator>;

// "m23" (members[22]) or "c2" (clustered_cables[1]): the name result files
// and rest-length actuators give elements[element].
std::string element_label(const Model& model, int element);
// "n4", "m23", "c2" for the model's numbering.
std::string actuator_label(const Model& model, const Actuator& a);
std::vector<std::string> actuator_labels(const Model& model, const ActuatorSet& set);
// The unit of the actuator's input: "N" or "m".
const char* actuator_unit(const Actuator& a);
const char* actuator_kind_name(ActuatorKind kind);  // "nodal-force", "member-length", "cluster-length"
// Those names; false for anything else.
bool parse_actuator_kind(const std::string& text, ActuatorKind& out);

// One label ("n4", "4", "m23", "c2") of `model`; a nodal force acts along
// `direction`. Throws ModelError(file, place, ...) naming what is wrong: an
// unknown node, member or cluster, a fixed node, no free axis along the
// direction, an element whose nodes are all fixed.
Actuator parse_actuator(const Model& model, const std::string& text, const Eigen::Vector3d& direction,
                        const std::string& file, const std::string& place);

}  // namespace tensegrity
