#include "solver/dynamics/nonlinear_plant.hpp"

#include "solver/dynamics/loads.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace tensegrity {

NonlinearPlantOptions nonlinear_plant_options(const Model& model) {
  NonlinearPlantOptions o;
  o.newmark.dt = model.analysis.time_step;
  o.newmark.alpha = model.analysis.newmark_alpha;
  o.newmark.delta = model.analysis.newmark_delta;
  return o;
}

namespace {

Eigen::VectorXd rest_lengths_for(const Model& model, const NonlinearPlantOptions& o) {
  return o.rest_lengths.size() ? o.rest_lengths : rest_lengths_of(model, given_prestress(model));
}

// n x m: the free-DOF force of a unit input of each nodal-force actuator
// (zero columns for rest-length actuators); validates every actuator.
Eigen::MatrixXd nodal_inputs(const Model& model, const DofMap& dofs, const ActuatorSet& actuators) {
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(dofs.count, static_cast<Eigen::Index>(actuators.size()));
  const int nodes = static_cast<int>(model.nodes.size()), elements = static_cast<int>(model.elements.size());
  for (size_t j = 0; j < actuators.size(); ++j) {
    const Actuator& a = actuators[j];
    const std::string which = "actuator " + std::to_string(j + 1);
    if (a.kind == ActuatorKind::NodalForce) {
      if (a.target < 0 || a.target >= nodes) throw std::invalid_argument(which + ": node index out of range");
      B.col(static_cast<Eigen::Index>(j)) = dofs.nodal_directions({a.target}, a.direction);
      if (!(B.col(static_cast<Eigen::Index>(j)).norm() > 1e-12))
        throw std::invalid_argument(which + ": node " + std::to_string(model.node_id(a.target)) +
                                    " has no free axis along the actuator direction");
    } else {
      if (a.target < 0 || a.target >= elements) throw std::invalid_argument(which + ": element index out of range");
      const bool clustered = model.elements[a.target].clustered;
      if (clustered != (a.kind == ActuatorKind::ClusterLength))
        throw std::invalid_argument(which + ": " + model.elements[a.target].label +
                                    (clustered ? " is a clustered cable (use a cluster-length actuator)"
                                               : " is not a clustered cable (use a member-length actuator)"));
    }
  }
  return B;
}

}  // namespace

NonlinearPlant::NonlinearPlant(const Model& model, const ActuatorSet& actuators, const NonlinearPlantOptions& options)
    : NonlinearPlant(model, actuators,
                     load_history(model, DofMap(model), options.newmark.dt, analysis_steps(model)), options) {}

NonlinearPlant::NonlinearPlant(const Model& model, const ActuatorSet& actuators, const Eigen::MatrixXd& load,
                               const NonlinearPlantOptions& options)
    : options_(options),
      dofs_(model),
      n_(dofs_.count),
      actuators_(actuators),
      structure_(model, dofs_, rest_lengths_for(model, options)),
      load_(load) {
  if (n_ < 1) throw std::invalid_argument(model.file + ": the structure has no free degree of freedom");
  if (load_.rows() != n_ || load_.cols() < 2)
    throw std::invalid_argument("load history must be n x (steps + 1) with at least one step");
  if (!load_.allFinite()) throw std::invalid_argument("load history is not finite");
  if (!(options_.residual_tolerance > 0.0) || options_.max_iterations < 1 || options_.max_halvings < 0 ||
      options_.max_substep_levels < 0 || options_.max_substep_levels > 20)
    throw std::invalid_argument("Newton tolerance must be > 0, the iteration cap >= 1, halvings >= 0 and "
                                "sub-step levels 0..20");
  nodal_input_ = nodal_inputs(model, dofs_, actuators_);
  mass_ = lumped_mass(model, dofs_);
  gravity_ = gravity_load(model, dofs_, mass_);
  basis_.dofs = n_;
  check_reference_equilibrium(model);
  C_ = damping_matrix(model, mass_, K0_);  // Rayleigh on the reference tangent, constant
  level(0);
  jacobian_.resize(n_, n_);
  // llt_ allocates on its first compute(): assigning Eigen's LLT(size) here
  // would copy its uninitialised info field (UBSan: invalid enum load).
  for (Eigen::VectorXd* v : {&q1_, &q2_, &a1_, &dq_, &step_, &f_ext_, &history_, &qs_, &vs_, &as_}) v->resize(n_);
  for (Trial* t : {&now_, &next_}) t->residual.resize(n_), t->dynamic_force.resize(n_);
  reset(Eigen::VectorXd::Zero(inputs()));
}

void NonlinearPlant::check_reference_equilibrium(const Model& model) {
  StructureState s;
  if (!structure_.evaluate(Eigen::VectorXd::Zero(n_), nullptr, true, s))
    throw std::invalid_argument(model.file + ": the reference configuration is degenerate: " + s.problem);
  K0_ = s.tangent;
  const Eigen::VectorXd residual = s.internal_force - gravity_;  // zero load at rest
  double worst = 0.0;
  int worst_node = -1;
  for (size_t node = 0; node < model.nodes.size(); ++node) {
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    for (int a = 0; a < 3; ++a)
      if (dofs_(static_cast<int>(node), a) >= 0) r[a] = residual[dofs_(static_cast<int>(node), a)];
    if (r.norm() > worst) worst = r.norm(), worst_node = static_cast<int>(node);
  }
  const double largest = s.element_force.size() ? s.element_force.cwiseAbs().maxCoeff() : 0.0;
  reference_residual_ = worst;
  if (worst <= options_.equilibrium_tolerance * largest) return;
  const double relative = largest > 0.0 ? worst / largest : std::numeric_limits<double>::infinity();
  const int id = model.node_id(worst_node);
  std::ostringstream m;
  m.precision(4);
  m << model.file << ": the nonlinear plant cannot start: the reference configuration is not in equilibrium"
    << (model.analysis.gravity ? " under gravity" : "") << ": the largest nodal residual is " << worst
    << " N at node " << id << " (" << relative << " of the largest member force " << largest
    << " N; allowed " << options_.equilibrium_tolerance
    << "); start from a self-equilibrated or settled prestress";
  throw OutOfEquilibrium(m.str(), id, worst, relative);
}

void NonlinearPlant::split_input(const Eigen::VectorXd& u, Eigen::VectorXd& force, Eigen::VectorXd& rest) const {
  force = u;  // nodal_input_ has zero columns for rest-length actuators
  rest.setZero(structure_.element_count());
  for (size_t j = 0; j < actuators_.size(); ++j)
    if (actuators_[j].kind != ActuatorKind::NodalForce) rest[actuators_[j].target] += u[static_cast<Eigen::Index>(j)];
}

void NonlinearPlant::reset(const Eigen::VectorXd& u0) {
  reset_to(Eigen::VectorXd::Zero(n_), Eigen::VectorXd::Zero(n_), u0);
}

void NonlinearPlant::reset_to(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, const Eigen::VectorXd& u0) {
  if (q0.size() != n_ || v0.size() != n_ || u0.size() != inputs())
    throw std::invalid_argument("nonlinear plant: initial state or input of the wrong size");
  k_ = 0;
  q_ = q0, v_ = v0, u_ = u0;
  a_.setZero(n_);
  z_.resize(2 * n_);
  z_ << q_, v_;
  failure_.clear();
  stats_ = NewtonStatistics{};
  split_input(u_, force_in_, rest_in_);
  evaluate_acceleration();
}

bool NonlinearPlant::fail(const std::string& why) {
  std::ostringstream m;
  m.precision(6);
  m << "nonlinear plant, step " << k_ << " -> " << k_ + 1 << " (t = " << k_ * time_step() << " s): " << why;
  failure_ = m.str();
  return false;
}

bool NonlinearPlant::evaluate_acceleration() {
  // Equilibrium at t_k (eq. 11 at one instant): M a = f_ext - C v - f_int.
  if (!structure_.evaluate(q_, &rest_in_, false, current_)) return fail(current_.problem);
  a_ = load_.col(k_) + gravity_ + nodal_input_ * force_in_ - C_ * v_ - current_.internal_force;
  a_.array() /= mass_.array();
  if (!a_.allFinite()) return fail("the acceleration is not finite");
  return true;
}

const NonlinearPlant::Level& NonlinearPlant::level(int j) {
  while (static_cast<int>(levels_.size()) <= j) {
    NewmarkParameters p = options_.newmark;
    p.dt /= double(1 << levels_.size());
    Level l{p.dt, NewmarkCoefficients(p), Eigen::MatrixXd()};
    l.dynamic = l.b.b4 * Eigen::MatrixXd(mass_.asDiagonal()) + l.b.b1 * C_;
    levels_.push_back(std::move(l));
  }
  return levels_[static_cast<size_t>(j)];
}

bool NonlinearPlant::evaluate_trial(const Level& L, const Eigen::VectorXd& q, StructureState& state, Trial& t) {
  if (!structure_.evaluate(q, &rest_end_, true, state)) return false;
  dq_ = q - qs_;
  t.dynamic_force.noalias() = L.dynamic * dq_;
  t.residual = t.dynamic_force + history_ + state.internal_force;
  // Phi = 1/2 dq' D dq + dq' h + U: r is its gradient (C symmetric).
  t.potential = dq_.dot(0.5 * t.dynamic_force + history_) + state.strain_energy;
  t.norm = t.residual.norm();
  const double inertia = (mass_.array() * (L.b.b4 * dq_ + L.b.b5 * vs_ + L.b.b6 * as_).array()).matrix().norm();
  t.allowed = options_.residual_tolerance * std::max({f_ext_.norm(), state.internal_force.norm(), inertia}) +
              2.0 * std::numeric_limits<double>::epsilon() * state.force_magnitude;
  return std::isfinite(t.norm) && std::isfinite(t.potential);
}

bool NonlinearPlant::newton_direction(const Level& L) {
  jacobian_ = L.dynamic + trial_.tangent;  // b4 M + b1 C + K_T (eq. 15 with the tangent)
  llt_.compute(jacobian_);
  if (llt_.info() == Eigen::Success) {
    step_ = -llt_.solve(now_.residual);
    return true;
  }
  // Inertia does not dominate a negative tangent (a buckling strut): shift.
  double shift = 0.0;
  return descent_direction(jacobian_, now_.residual, shift, step_);
}

bool NonlinearPlant::newton(const Level& L, int& iterations, std::string& why) {
  // h of r(q) = D (q - q_s) + h + f_int(q), D = b4 M + b1 C (eqs. 9-11).
  history_ = mass_.cwiseProduct(L.b.b5 * vs_ + L.b.b6 * as_) - f_ext_;
  history_.noalias() += C_ * (L.b.b2 * vs_ + L.b.b3 * as_);
  q1_ = qs_ + L.dt * vs_;  // predictor: constant velocity
  why.clear();
  if (!evaluate_trial(L, q1_, trial_, now_)) {
    why = trial_.valid ? "the Newton residual is not finite" : trial_.problem;
    return false;
  }
  double increment = 0.0;
  for (iterations = 0; now_.norm > now_.allowed; ++iterations) {
    if (iterations == options_.max_iterations) {
      std::ostringstream m;
      m.precision(4);
      m << "Newton did not converge in " << iterations << " iterations: residual " << now_.norm << " N (allowed "
        << now_.allowed << " N), last increment " << increment << " m";
      why = m.str();
      return false;
    }
    if (!newton_direction(L)) {
      why = "no Newton direction (the Jacobian b4 M + b1 C + K_T is singular)";
      return false;
    }
    // The correction is below what the step's own change resolves: the
    // residual left is round-off in the nodal sums of member forces.
    const double resolved = options_.increment_tolerance * (q1_ - qs_).norm() +
                            4.0 * std::numeric_limits<double>::epsilon() * q1_.norm();
    if (step_.norm() <= resolved) break;
    // Backtracking: the full step unless it raises Phi and the residual.
    const double slope = now_.residual.dot(step_);
    double alpha = 1.0;
    for (int halving = 0;; ++halving, alpha *= 0.5) {
      q2_ = q1_ + alpha * step_;
      const bool ok = evaluate_trial(L, q2_, spare_, next_);
      if (ok && (next_.potential <= now_.potential + 1e-4 * alpha * slope ||
                 next_.norm <= (1.0 - 1e-4 * alpha) * now_.norm))
        break;
      if (halving == options_.max_halvings) {
        if (!ok) {
          why = spare_.valid ? "the Newton residual is not finite" : spare_.problem;
          return false;
        }
        break;  // no decrease: take the short step and let the cap decide
      }
    }
    increment = alpha * step_.norm();
    q1_.swap(q2_);
    std::swap(trial_, spare_);
    std::swap(now_, next_);
  }
  // The sub-step's end becomes the next start (eqs. 9-10).
  dq_ = q1_ - qs_;
  a1_ = L.b.b4 * dq_ + L.b.b5 * vs_ + L.b.b6 * as_;
  vs_ = L.b.b1 * dq_ + L.b.b2 * vs_ + L.b.b3 * as_;
  as_.swap(a1_);
  qs_.swap(q1_);
  return true;
}

bool NonlinearPlant::substeps(int j, const Eigen::VectorXd& u_start, const Eigen::VectorXd& u_end,
                              int& iterations, std::string& why) {
  const Level& L = level(j);
  const int count = 1 << j;
  qs_ = q_, vs_ = v_, as_ = a_;
  iterations = 0;
  for (int i = 1; i <= count; ++i) {
    // Load and input linear over the step, as Newmark-beta assumes.
    const double theta = double(i) / count;
    u_mid_ = (1.0 - theta) * u_start + theta * u_end;
    split_input(u_mid_, force_end_, rest_end_);
    f_ext_ = (1.0 - theta) * load_.col(k_) + theta * load_.col(k_ + 1) + gravity_;
    f_ext_.noalias() += nodal_input_ * force_end_;
    int used = 0;
    const bool ok = newton(L, used, why);
    iterations += used;
    stats_.max_iterations = std::max(stats_.max_iterations, used);
    if (!ok) return false;
  }
  return true;
}

bool NonlinearPlant::step(const Eigen::VectorXd& u_start, const Eigen::VectorXd& u_end) {
  if (!failure_.empty()) return false;
  if (k_ >= steps()) return fail("the run ends at step " + std::to_string(steps()));
  if (u_start.size() != inputs() || u_end.size() != inputs())
    throw std::invalid_argument("nonlinear plant: input of the wrong size");
  if (!u_start.allFinite() || !u_end.allFinite()) return fail("the actuator input is not finite");
  if (u_start != u_) {  // the input jumps right after t_k
    u_ = u_start;
    split_input(u_, force_in_, rest_in_);
    if (!evaluate_acceleration()) return false;
  }
  // One Newmark step of dt; where Newton fails, the step again as 2, 4, ...
  // sub-steps (a fast event such as a cable going slack inside the step).
  std::string why;
  int j = 0, iterations = 0;
  for (;; ++j) {
    const bool ok = substeps(j, u_start, u_end, iterations, why);
    stats_.iterations += iterations;
    if (ok) break;
    if (j == options_.max_substep_levels) {
      std::ostringstream m;
      m << why << (j ? " (also in " + std::to_string(1 << j) + " sub-steps)" : std::string());
      return fail(m.str());
    }
  }
  ++stats_.steps;
  if (j > 0) ++stats_.substepped_steps;
  q_.swap(qs_), v_.swap(vs_), a_.swap(as_);
  ++k_;
  std::swap(current_, trial_);
  u_ = u_end;
  split_input(u_, force_in_, rest_in_);
  z_ << q_, v_;
  return true;
}

}  // namespace tensegrity
