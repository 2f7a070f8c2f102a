// Actuator placement over a model: search slot k is the k-th actuator
// candidate of the model (control.candidates: nodal forces in ascending node
// id, then member and clustered-cable rest lengths), so that AFSA's Visual
// and Step are in slot units. The objective is the FMPC closed loop (eq. 40,
// or one node's peak displacement) on the linear model. Built once per model
// (the control problem precomputes every candidate's unit responses);
// evaluating is const and thread-safe.
#pragma once

#include "solver/control/control_problem.hpp"
#include "solver/model/model.hpp"
#include "solver/placement/placement_search.hpp"

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tensegrity {

struct PlacementObjectiveSpec {
  enum class Kind { Eq40, NodeMax };
  Kind kind = Kind::Eq40;
  int node_id = 0;                      // NodeMax: the node whose peak is minimized
  std::optional<double> alpha, beta;    // Eq40: override the model's weights
  std::optional<double> stroke;         // the rest-length stroke (fraction; infinity: none); absent: the model's
  // A placement whose nominal closed loop is unstable (spectral radius > 1)
  // rates +infinity without its run: a search never prefers a loop that
  // diverges, or drifts away after the run's end (optimize's default).
  bool require_stable = false;
};

class PlacementProblem {
 public:
  // Bad candidates or objective node: ModelError naming the file and field.
  PlacementProblem(const Model& model, const PlacementObjectiveSpec& spec, const ProblemOptions& options);
  PlacementProblem(const Model& model, const PlacementObjectiveSpec& spec)
      : PlacementProblem(model, spec, problem_options(model)) {}

  int candidate_count() const { return static_cast<int>(labels_.size()); }
  const std::vector<std::string>& candidate_labels() const { return labels_; }
  // Free nodes left out because they cannot push along the actuator direction.
  std::vector<std::string> excluded_labels() const;

  ActuatorSet actuators(const placement::Placement& slots) const;
  std::vector<std::string> labels(const placement::Placement& slots) const;
  // The objective of a placement of slots; +infinity if the loop diverged.
  // The empty placement is the uncontrolled structure.
  double operator()(const placement::Placement& slots) const { return evaluate(slots).value; }
  // The same and whether the placement was rated unstable (require_stable);
  // count_unstable false: not counted here (its caller counts it, e.g. rank
  // 0 of an MPI run for a value computed by any rank).
  struct Evaluation {
    double value = 0.0;
    bool unstable = false;
  };
  Evaluation evaluate(const placement::Placement& slots, bool count_unstable = true) const;
  // Counts a placement rated unstable without evaluating it here (its value
  // read from the evaluation store), so that unstable_count() is the same.
  void note_unstable() const { ++*unstable_; }
  RunResult run(const placement::Placement& slots) const;

  const PlacementObjectiveSpec& spec() const { return spec_; }
  const CaseOptions& case_options() const { return case_; }
  // Placements rated +infinity so far because their closed loop is unstable (require_stable).
  long unstable_count() const { return unstable_->load(); }
  const ControlProblem& problem() const { return *problem_; }
  int objective_row() const { return node_row_; }  // NodeMax: report row of the node

 private:
  PlacementObjectiveSpec spec_;
  std::unique_ptr<ControlProblem> problem_;
  CaseOptions case_;
  std::vector<std::string> labels_;
  int node_row_ = -1;
  std::unique_ptr<std::atomic<long>> unstable_ = std::make_unique<std::atomic<long>>(0);
};

}  // namespace tensegrity
