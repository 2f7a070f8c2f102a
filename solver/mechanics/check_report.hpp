// Every check of a model in one record (docs/check-output.md): validation
// counts, the equilibrium residual of the given prestress at every free node,
// member signs, stability (the stiffness' smallest eigenvalue), the first
// natural frequencies, the equilibrium matrix' subspaces, the closest
// self-equilibrated prestress and form-finding. Computed here;
// solver/io/check_file.hpp writes it as `check --json` / check.json and reads
// it back into the same type.
#pragma once

#include "solver/mechanics/prestress.hpp"
#include "solver/model/model.hpp"

#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tensegrity {

inline constexpr int kFormFindingMaxUnknowns = 600;

struct CheckReportOptions {
  std::string model_path;     // as the user gave it (default: the model's file)
  int frequencies = 10;       // natural frequencies to list
  double tolerance = 1e-6;    // equilibrium: max nodal residual / max member force
  bool closest_self_stress = true;
  bool form_finding = true;
  // Form-finding (dense Levenberg-Marquardt, cost ~ unknowns^3) is skipped,
  // with a note, when more coordinates than this are free; 0: no limit.
  int form_finding_max_unknowns = kFormFindingMaxUnknowns;
  bool operator==(const CheckReportOptions&) const = default;
};

struct ElementCounts {
  int nodes = 0, free_nodes = 0, members = 0, struts = 0, cables = 0, clustered_cables = 0, segments = 0;
  bool operator==(const ElementCounts&) const = default;
};

// An element as a check names it: index, labels, kind and its node ids.
struct ElementInfo {
  int element = 0;  // index into Model::elements
  std::string label, name, group;
  MemberKind kind = MemberKind::Cable;
  bool clustered = false;
  std::vector<int> node_ids;  // the path
  bool operator==(const ElementInfo&) const = default;
};

struct SignProblem {
  ElementInfo element;
  double force_N = 0.0;
  std::string problem;  // SignOffender::problem
  bool operator==(const SignProblem&) const = default;
};

struct CorrectedElement {
  ElementInfo element;
  double given_N = 0.0, corrected_N = 0.0;
  bool operator==(const CorrectedElement&) const = default;
};

// The closest self-equilibrated prestress (closest_self_stress): its status
// and, when found, how far it is from the given one and what it gives.
struct CorrectedPrestress {
  SelfStressStatus status = SelfStressStatus::NotComputed;
  std::string message;
  // Found only:
  double max_abs_change_N = 0.0, change_norm_N = 0.0, relative_change = 0.0, equilibrium_residual_max_N = 0.0;
  bool kkt_certified = false;
  StiffnessCheck stiffness;
  std::optional<std::vector<double>> frequencies_hz;  // when its stiffness is positive definite
  std::vector<CorrectedElement> elements;
  bool found() const { return status == SelfStressStatus::Found; }
  bool operator==(const CorrectedPrestress&) const = default;
};

struct FormFindingRecord {
  bool skipped = false;  // too many unknowns (message says so)
  int unknown_count = 0;
  std::string message;
  // Run only:
  bool converged = false;
  int held_count = 0;
  double initial_residual_max_N = 0.0, residual_max_N = 0.0, residual_relative = 0.0, max_node_movement_m = 0.0;
  int max_movement_node = 0;  // id
  int iterations = 0;
  std::map<int, Eigen::Vector3d> xyz;  // node id -> form found
  bool operator==(const FormFindingRecord&) const = default;
};

struct CheckReport {
  std::string model, model_name;
  ElementCounts counts;
  int dof_count = 0;
  EquilibriumCheck equilibrium;  // of the given prestress
  double tolerance = 1e-6;       // equilibrium passes at residual_relative <= tolerance
  bool signs_ok = true;
  std::vector<SignProblem> sign_offenders;
  StiffnessCheck stiffness;
  std::vector<double> frequencies_hz;   // the first ones, when stable
  double rayleigh_a0 = 0.0, rayleigh_a1 = 0.0;  // per s, s (0 when not stable)
  SubspaceCounts equilibrium_matrix;
  std::optional<CorrectedPrestress> corrected;  // null: not asked for
  std::optional<FormFindingRecord> form_finding;  // absent: not asked for

  bool equilibrium_ok() const { return equilibrium.residual_relative <= tolerance; }
  bool stable() const { return stiffness.positive_definite; }
  bool passed() const { return equilibrium_ok() && signs_ok && stable(); }
  bool operator==(const CheckReport&) const = default;
};

CheckReport check_model(const Model& model, const CheckReportOptions& options);

}  // namespace tensegrity
