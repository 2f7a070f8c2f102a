// Small structural systems for the control tests: a chain of masses and
// springs with random coupling, with Rayleigh, non-classical or no damping.
#pragma once

#include "solver/control/control_core.hpp"
#include "solver/control/fmpc.hpp"
#include "solver/dynamics/newmark.hpp"

#include <Eigen/Core>

#include <cmath>
#include <random>

namespace tensegrity::testing {

enum class DampingKind { None, Rayleigh, NonClassical };

inline double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const double scale = std::max(a.norm(), b.norm());
  return scale == 0.0 ? 0.0 : (a - b).norm() / scale;
}

inline SecondOrderSystem small_system(int n, DampingKind damping, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SecondOrderSystem s;
  s.mass.resize(n);
  for (int i = 0; i < n; ++i) s.mass[i] = 1.0 + 2.0 * u(rng);
  // Chain springs to ground and between neighbours, plus a random SPD part:
  // frequencies spread over about two decades, like a real structure.
  s.K = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const double k = 50.0 + 400.0 * u(rng) * (i + 1);
    s.K(i, i) += k;
    if (i + 1 < n) {
      s.K(i, i) += k, s.K(i + 1, i + 1) += k;
      s.K(i, i + 1) -= k, s.K(i + 1, i) -= k;
    }
  }
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = u(rng) - 0.5;
  s.K += 20.0 * A.transpose() * A;
  switch (damping) {
    case DampingKind::None: s.C = Eigen::MatrixXd::Zero(n, n); break;
    case DampingKind::Rayleigh: s.C = 0.05 * Eigen::MatrixXd(s.mass.asDiagonal()) + 2e-3 * s.K; break;
    case DampingKind::NonClassical: {
      Eigen::MatrixXd B(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) B(i, j) = u(rng) - 0.5;
      s.C = 0.5 * B.transpose() * B + 0.01 * Eigen::MatrixXd(s.mass.asDiagonal());
      break;
    }
  }
  return s;
}

// Unit actuator at DOF i for each listed i; outputs = displacements at DOFs.
inline Eigen::MatrixXd dof_columns(int n, const std::vector<int>& dofs) {
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(dofs.size()));
  for (size_t j = 0; j < dofs.size(); ++j) L(dofs[j], static_cast<Eigen::Index>(j)) = 1.0;
  return L;
}

inline Eigen::MatrixXd displacement_outputs(int n, const std::vector<int>& dofs) {
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(dofs.size()), 2 * n);
  S.leftCols(n) = dof_columns(n, dofs).transpose();
  return S;
}

// A harmonic load on every DOF, like the paper's P(t) = A sin(w t + phi).
inline Eigen::MatrixXd harmonic_load(int n, int steps, double dt, double amplitude = 100.0) {
  Eigen::MatrixXd P(n, steps + 1);
  for (int k = 0; k <= steps; ++k)
    for (int i = 0; i < n; ++i) P(i, k) = amplitude * (1.0 + 0.1 * i) * std::sin(2.0 * k * dt + 40.0);
  return P;
}

// A complete plain-matrix study: candidates at every DOF, outputs and report
// rows = every DOF's displacement.
inline ControlData small_plant(int n, DampingKind damping, int steps, const NewmarkParameters& p,
                               unsigned seed = 1) {
  ControlData d;
  d.system.structure = small_system(n, damping, seed);
  d.system.newmark = p;
  std::vector<int> all;
  for (int i = 0; i < n; ++i) all.push_back(i);
  d.candidate_patterns = dof_columns(n, all).sparseView();
  d.Sbar = displacement_outputs(n, all).sparseView();
  d.observation.report = dof_columns(n, all).transpose().sparseView();
  d.observation.objective_weight = Eigen::VectorXd::Ones(n);
  d.system.load = harmonic_load(n, steps, p.dt);
  return d;
}

// Run options with one input limit for m inputs.
inline RunOptions limited(SaturationMode mode, double limit, int m, bool record = true) {
  RunOptions ro;
  ro.record_history = record;
  ro.saturation.mode = mode;
  ro.saturation.limit = Eigen::VectorXd::Constant(m, limit);
  return ro;
}

inline RunOptions recorded() {
  RunOptions ro;
  ro.record_history = true;
  return ro;
}

}  // namespace tensegrity::testing
