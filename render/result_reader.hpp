// The simulation output the renderer draws: result.json and history.csv as
// solver/io/result_files.hpp reads them, checked against the model the
// frames are drawn for (name, free nodes, element labels, actuators), so a
// history written for another model, or cut short, is refused with a message
// instead of being drawn wrongly.
#pragma once

#include "solver/model/model.hpp"
#include "solver/records/vocabulary.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tensegrity::render {

// One simulated case: the summary and the whole time history.
struct ResultSeries {
  std::string dir;           // the result directory as given
  std::string model_name;
  std::string case_label;
  Controller controller = Controller::None;
  ActuatorSet actuators;     // resolved against the model, one per input column
  std::vector<std::string> actuator_labels;
  std::vector<int> observed_ids;
  Eigen::Vector3d observed_direction = Eigen::Vector3d::UnitZ();
  double time_step = 0.0;
  int steps = 0;

  // history.csv, one row per time step from t = 0 (steps + 1 rows).
  std::vector<int> free_node_ids;  // order of the displacement columns
  Eigen::VectorXd t;               // s
  Eigen::MatrixXd u;               // rows x free nodes: displacement along observed_direction, m
  Eigen::MatrixXd f;               // rows x actuators: input (N for a force, m for a rest length)
  Eigen::MatrixXd displacement;    // rows x 3*free nodes: (ux, uy, uz) per free node, m
  Eigen::MatrixXd N;               // rows x elements: element force, N (tension +)
  // Per node index of the model: where the run's reference configuration
  // (a settled prestress) lies from the model file's coordinates; all zero
  // when the displacements are about the file's coordinates.
  std::vector<Eigen::Vector3d> reference_offset;

  int rows() const { return static_cast<int>(t.size()); }
  double end_time() const { return t.size() ? t[t.size() - 1] : 0.0; }
  bool any_nodal_actuator() const;
};

// Reads <dir>/result.json and its history through the solver's reader and
// checks both against the model. Throws ModelError naming the file, the
// place and the problem.
ResultSeries read_result(const std::string& dir, const Model& model);

}  // namespace tensegrity::render
