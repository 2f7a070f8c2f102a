// How the linear model (eq. 4, about the model's prestress) answers its own
// load, without time stepping: the static displacement under the load's
// amplitude, K q_s = P, and the steady-state amplitude under the harmonic
// load, (K - w^2 M + i w C) q = P e^{i phi}, with the first natural frequency
// beside the load's. These explain a reconstruction's displacements: static
// stiffness, and dynamic amplification by the load's place against the modes.
#pragma once

#include "solver/model/model.hpp"

#include <Eigen/Core>

#include <complex>
#include <string>

namespace tensegrity {

struct LoadResponse {
  double first_mode_hz = 0.0;
  // The loads' common frequency (Hz); NaN when they are not all sinusoids of
  // one frequency (then no harmonic amplitude exists).
  double load_hz = 0.0;
  Eigen::VectorXd static_q;          // free DOFs, under the amplitudes applied at once
  Eigen::VectorXcd harmonic_q;       // free DOFs, complex amplitude (empty without load_hz)
  std::string harmonic_note;         // why harmonic_q is empty
};

// Dense (meant for the paper's sizes: a few hundred free DOFs). Throws
// ModelError when the stiffness is singular (a mechanism) or the model has
// no free DOF or no load.
LoadResponse load_response(const Model& model);

// Displacement of `node` (index) along `direction` (unit): the static value
// and the harmonic amplitude |d . q| (NaN without one).
double static_displacement(const Model& model, const LoadResponse& r, int node, const Eigen::Vector3d& direction);
double harmonic_amplitude(const Model& model, const LoadResponse& r, int node, const Eigen::Vector3d& direction);

}  // namespace tensegrity
