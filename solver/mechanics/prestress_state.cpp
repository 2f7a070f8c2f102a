#include "solver/mechanics/prestress_state.hpp"

#include "solver/dynamics/loads.hpp"
#include "solver/dynamics/nonlinear_structure.hpp"
#include "solver/mechanics/form_finding.hpp"
#include "solver/mechanics/mechanics.hpp"
#include "solver/mechanics/prestress.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <sstream>

namespace tensegrity {

namespace {

std::string place_of(PrestressMode mode) { return std::string("prestress (") + prestress_mode_name(mode) + ")"; }

// Largest nodal norm of a free-DOF vector, and the node index where it is.
double largest_nodal_norm(const Model& model, const DofMap& dofs, const Eigen::VectorXd& r, int& node_out) {
  double worst = 0.0;
  node_out = -1;
  for (size_t node = 0; node < model.nodes.size(); ++node) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int a = 0; a < 3; ++a)
      if (dofs(static_cast<int>(node), a) >= 0) v[a] = r[dofs(static_cast<int>(node), a)];
    if (v.norm() > worst || node_out < 0) worst = v.norm(), node_out = static_cast<int>(node);
  }
  return worst;
}

void set_forces(Model& m, const Eigen::VectorXd& t) {
  for (size_t e = 0; e < m.elements.size(); ++e) m.elements[e].prestress = t[static_cast<Eigen::Index>(e)];
}

PrestressState self_equilibrated(const Model& model) {
  const ClosestSelfStress closest = closest_self_stress(model, given_prestress(model));
  if (closest.status != SelfStressStatus::Found)
    throw ModelError(model.file, place_of(PrestressMode::SelfEquilibrated), closest.message);
  PrestressState s;
  s.mode = PrestressMode::SelfEquilibrated;
  s.model = model;
  set_forces(s.model, closest.prestress_N);
  s.rest_lengths = rest_lengths_of(s.model, closest.prestress_N);
  std::ostringstream m;
  m.precision(4);
  m << "nearest self-equilibrated prestress: forces changed by up to " << closest.max_abs_change_N
    << " N (relative change " << closest.relative_change << "), residual " << closest.equilibrium.residual_max_N
    << " N";
  s.summary = m.str();
  return s;
}

// Total potential of the released structure: strain energy minus the work
// of gravity. Newton's step minimizes it; the line search keeps it falling.
double potential(const StructureState& s, const Eigen::VectorXd& fg, const Eigen::VectorXd& q) {
  return s.strain_energy - fg.dot(q);
}

PrestressState settled(const Model& model, const SettleOptions& o) {
  const std::string place = place_of(PrestressMode::Settled);
  const DofMap dofs(model);
  const Eigen::VectorXd rest = rest_lengths_of(model, given_prestress(model));
  const NonlinearStructure structure(model, dofs, rest);
  const Eigen::VectorXd fg = gravity_load(model, dofs, lumped_mass(model, dofs));
  const double size = structure.size();
  const int n = dofs.count;

  Eigen::VectorXd q = Eigen::VectorXd::Zero(n), step(n), trial_q(n);
  StructureState s, trial;
  double shift = 0.0, residual = 0.0;
  int iterations = 0, worst_node = -1;
  auto fail = [&](const std::string& why) {
    std::ostringstream m;
    m.precision(4);
    m << why << " after " << iterations << " Newton iterations (largest residual " << residual << " N at node "
      << (worst_node >= 0 ? model.node_id(worst_node) : 0) << ")";
    throw ModelError(model.file, place, m.str());
  };
  if (!structure.evaluate(q, nullptr, true, s)) fail("the given geometry is degenerate: " + s.problem);
  for (;; ++iterations) {
    const Eigen::VectorXd R = s.internal_force - fg;
    residual = largest_nodal_norm(model, dofs, R, worst_node);
    const double largest = s.element_force.cwiseAbs().maxCoeff();
    if (residual <= o.residual_relative_tolerance * largest) break;
    if (iterations == o.max_iterations) fail("the static settle did not converge");
    if (!descent_direction(s.tangent, R, shift, step)) fail("no descent direction (the tangent cannot be shifted)");
    // A correction below the round-off of the node positions: what residual
    // is left is round-off of member forces computed from absolute lengths.
    if (shift == 0.0 && step.norm() <= std::sqrt(double(n)) * std::numeric_limits<double>::epsilon() * size) break;
    // Backtracking on the potential, or on the residual where the potential's
    // change is below its round-off near the solution.
    const double p0 = potential(s, fg, q), slope = R.dot(step), r0 = R.norm();
    double alpha = 2.0;
    bool accepted = false;
    for (int ls = 0; ls < 40 && !accepted; ++ls) {
      alpha *= 0.5;
      trial_q = q + alpha * step;
      if (!structure.evaluate(trial_q, nullptr, true, trial)) continue;
      accepted = potential(trial, fg, trial_q) <= p0 + 1e-4 * alpha * slope ||
                 (trial.internal_force - fg).norm() <= (1.0 - 1e-4 * alpha) * r0;
    }
    if (!accepted) fail("the line search found no decrease of the potential");
    q.swap(trial_q);
    std::swap(s, trial);
    shift = alpha >= 1.0 ? (shift > 1e-11 ? 0.1 * shift : 0.0) : std::max(10.0 * shift, 1e-12);
    if (q.cwiseAbs().maxCoeff() > o.collapse_relative_movement * size)
      fail("the structure collapsed (a node moved more than the structure's size " + std::to_string(size) + " m)");
  }
  PrestressState out;
  out.mode = PrestressMode::Settled;
  out.iterations = iterations;
  out.residual_max_N = residual;
  Eigen::MatrixXd K = 0.5 * (s.tangent + s.tangent.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(K, Eigen::EigenvaluesOnly);
  out.min_tangent_eigenvalue_N_per_m = eig.eigenvalues()[0];
  const double largest_eig = eig.eigenvalues().cwiseAbs().maxCoeff();
  if (!(out.min_tangent_eigenvalue_N_per_m >
        eigenvalue_relative_tolerance(static_cast<int>(K.rows())) * largest_eig))  // check's stability rule
    fail("the settled equilibrium is not stable (a mechanism: smallest tangent eigenvalue " +
         std::to_string(out.min_tangent_eigenvalue_N_per_m) + " N/m)");

  std::vector<Eigen::Vector3d> x;
  structure.positions(q, x);
  out.model = with_coordinates(model, x);
  set_forces(out.model, s.element_force);
  out.rest_lengths = rest;
  out.node_movement_m.resize(model.nodes.size());
  for (size_t node = 0; node < model.nodes.size(); ++node) {
    out.node_movement_m[node] = (x[node] - model.nodes[node].xyz).norm();
    if (out.node_movement_m[node] > out.max_node_movement_m) {
      out.max_node_movement_m = out.node_movement_m[node];
      out.max_movement_node_id = model.nodes[node].id;
    }
  }
  for (int e = 0; e < structure.element_count(); ++e) {
    if (s.slack[e]) out.slack_cables.push_back(e);
    if (!structure.is_cable(e) && s.element_force[e] > 0.0) out.struts_in_tension.push_back(e);
  }
  std::ostringstream m;
  m.precision(4);
  m << "settled in " << iterations << " Newton iterations: nodes moved up to " << out.max_node_movement_m
    << " m (node " << out.max_movement_node_id << "), " << out.slack_cables.size() << " slack cable(s)";
  for (size_t i = 0; i < out.slack_cables.size(); ++i)
    m << (i ? ", " : " (") << model.elements[out.slack_cables[i]].label << (i + 1 == out.slack_cables.size() ? ")" : "");
  m << ", " << out.struts_in_tension.size() << " strut(s) in tension, largest residual " << residual << " N";
  out.summary = m.str();
  return out;
}

}  // namespace

PrestressState prestress_state(const Model& model, PrestressMode mode, const SettleOptions& options) {
  PrestressState s;
  switch (mode) {
    case PrestressMode::AsGiven:
      s.model = model;
      s.rest_lengths = rest_lengths_of(model, given_prestress(model));
      s.summary = "the model's prestress as given";
      break;
    case PrestressMode::SelfEquilibrated: s = self_equilibrated(model); break;
    case PrestressMode::Settled: s = settled(model, options); break;
  }
  s.mode = mode;
  s.force_change_N = given_prestress(s.model) - given_prestress(model);
  s.max_force_change_N = s.force_change_N.size() ? s.force_change_N.cwiseAbs().maxCoeff() : 0.0;
  return s;
}

}  // namespace tensegrity
