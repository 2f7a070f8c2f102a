#include "solver/mechanics/actuation.hpp"

#include <stdexcept>
#include <vector>

namespace tensegrity {

double rest_length_force_rate(const Model& model, int e, double t) {
  const Element& el = model.elements.at(e);
  const double EA = model.materials[el.material].E * el.area;
  const double l0 = rest_length(model, e, t);
  return -EA * element_length(model, e) / (l0 * l0);
}

SparseActuation sparse_linear_actuation(const Model& model, const DofMap& dofs, const Eigen::VectorXd& prestress,
                                        const ActuatorSet& actuators) {
  const auto m = static_cast<Eigen::Index>(actuators.size());
  std::vector<Eigen::Triplet<double>> pattern, change;
  auto add_column = [&pattern](Eigen::Index j, const Eigen::VectorXd& column) {
    for (Eigen::Index i = 0; i < column.size(); ++i)
      if (column[i] != 0.0) pattern.emplace_back(static_cast<int>(i), static_cast<int>(j), column[i]);
  };
  for (Eigen::Index j = 0; j < m; ++j) {
    const Actuator& act = actuators[static_cast<size_t>(j)];
    if (act.kind == ActuatorKind::NodalForce) {
      add_column(j, dofs.nodal_directions({act.target}, act.direction).col(0));
      continue;
    }
    const int e = act.target;
    if (e < 0 || e >= static_cast<int>(model.elements.size()))
      throw std::logic_error("linear_actuation: element index out of range");
    const double rate = rest_length_force_rate(model, e, prestress[e]);
    change.emplace_back(e, static_cast<int>(j), rate);
    add_column(j, -rate * element_length_gradient(model, dofs, e));
  }
  SparseActuation a;
  a.patterns.resize(dofs.count, m);
  a.patterns.setFromTriplets(pattern.begin(), pattern.end());
  a.force_change.resize(static_cast<Eigen::Index>(model.elements.size()), m);
  a.force_change.setFromTriplets(change.begin(), change.end());
  return a;
}

Actuation linear_actuation(const Model& model, const DofMap& dofs, const Eigen::VectorXd& prestress,
                           const ActuatorSet& actuators) {
  const SparseActuation s = sparse_linear_actuation(model, dofs, prestress, actuators);
  return {Eigen::MatrixXd(s.patterns), Eigen::MatrixXd(s.force_change)};
}

}  // namespace tensegrity
