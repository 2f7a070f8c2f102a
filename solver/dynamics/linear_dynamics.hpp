// The linear dynamics of eq. 4, M q'' + C q' + K q = f, under Newmark-beta,
// precomputed once per structure for the plants and the FMPC designs that
// step it many times. With classical (e.g. Rayleigh) damping every mode is a
// one-DOF system with the same Newmark algebra as eqs. 12-18, so every
// transition is block-diagonal (2x2 or 3x3 per mode) in modal coordinates;
// otherwise the transitions are dense over the physical state.
//
// Two forms of one step, both exact for a force varying linearly over it:
//  - two-state (acceleration eliminated through the equilibrium at t_k,
//    eq. 19 at every sample): z_{k+1} = A z_k + Hf g_k + Ww g_{k+1},
//    z = [eta; eta'], g = P^T f the force in basis coordinates (P = Phi, or
//    the identity), g_k the force right after t_k, g_{k+1} the force at t_{k+1};
//  - three-state (the paper's eq. 17): v_{k+1} = h v_k + w g_{k+1},
//    v = [eta; eta'; eta''].
#pragma once

#include "solver/dynamics/modal_truncation.hpp"
#include "solver/dynamics/newmark.hpp"
#include "solver/dynamics/plant.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>

namespace tensegrity {

// Eq. 4 on the free DOFs with its load history.
struct LinearSystem {
  SecondOrderSystem structure;
  Eigen::MatrixXd load;  // n x (N + 1): external force L1 p(t_k) at every sample
  NewmarkParameters newmark;
  int steps() const { return static_cast<int>(load.cols()) - 1; }
};

class LinearDynamics {
 public:
  // Modal when the damping is classical (Phi^T C Phi diagonal to round-off)
  // and `allow_modal`; physical otherwise. Throws std::invalid_argument on a
  // system that validate() refuses or a load of the wrong size.
  explicit LinearDynamics(const LinearSystem& system, bool allow_modal = true);
  // The truncated modal path (docs/modal-truncation.md): the retained modes
  // only; `system.structure` needs its mass (K and C may be empty). The load's
  // static residual R f(t_k) is precomputed when `modes` has one.
  LinearDynamics(const LinearSystem& system, const TruncatedModes& modes);
  LinearDynamics(const LinearDynamics&) = delete;  // the basis points into it
  LinearDynamics& operator=(const LinearDynamics&) = delete;

  const LinearSystem& system() const { return system_; }
  int dofs() const { return n_; }
  int size() const { return r_; }  // r: modes, or n
  int steps() const { return system_.steps(); }
  bool modal() const { return modal_; }
  const StateBasis& basis() const { return basis_; }
  const Eigen::MatrixXd& shapes() const { return Phi_; }          // modal: n x r
  const Eigen::VectorXd& omega2() const { return omega2_; }       // modal: squared circular frequencies
  bool truncated() const { return r_ < n_; }
  // Static correction of the truncated modes (null when every mode is kept):
  // displacement q = P eta + R f, and R L1 p(t_k) for every sample (n x (N + 1)).
  const StaticResidual* residual() const { return residual_.get(); }
  const Eigen::MatrixXd& residual_load() const { return residual_load_; }
  // rows (c x n) times R L1 p(t_k): c x (N + 1), through the load's spatial
  // patterns when it has few (truncated path), without the n x (N + 1) product.
  Eigen::MatrixXd project_residual_load(const Eigen::SparseMatrix<double>& rows) const;

  // Forces (n x c) in basis coordinates: Phi^T f, or f.
  Eigen::MatrixXd to_basis(const Eigen::MatrixXd& f) const;
  const Eigen::MatrixXd& basis_load() const { return gload_; }    // r x (N + 1)
  const Eigen::MatrixXd& load_forcing() const { return D_; }      // 2r x N: Hf g_k + Ww g_{k+1}

  // ---- two-state form
  void advance(const Eigen::VectorXd& z, Eigen::VectorXd& out) const;  // out = A z
  Eigen::MatrixXd start_map(const Eigen::MatrixXd& g) const;  // Hf g (2r x c)
  Eigen::MatrixXd end_map(const Eigen::MatrixXd& g) const;    // Ww g (2r x c)
  void right_multiply(Eigen::MatrixXd& R) const;              // R (rows x 2r) <- R A
  void left_multiply(Eigen::MatrixXd& X) const;               // X (2r x c) <- A X
  // eta'' from the equilibrium at one instant: g - C eta' - K eta in basis coordinates.
  void acceleration(const Eigen::VectorXd& z, const Eigen::VectorXd& g, Eigen::VectorXd& out) const;

  // ---- three-state form (eq. 17)
  void right_multiply3(Eigen::MatrixXd& R) const;             // R (rows x 3r) <- R h
  void left_multiply3(Eigen::MatrixXd& X) const;              // X (3r x c) <- h X
  Eigen::MatrixXd input3(const Eigen::MatrixXd& g) const;     // w g (3r x c)

 private:
  LinearSystem system_;
  int n_ = 0, r_ = 0;
  bool modal_ = false;
  StateBasis basis_;
  Eigen::MatrixXd Phi_, PhiInv_;  // modal: n x r and P^T M (r x n)
  Eigen::VectorXd omega2_, c_;    // modal: stiffness and damping of each unit-mass mode
  Eigen::MatrixXd gload_, D_;
  std::shared_ptr<const StaticResidual> residual_;
  Eigen::MatrixXd residual_load_;
  Eigen::MatrixXd residual_patterns_, load_weights_;  // residual_load_ = residual_patterns_ load_weights_
  bool load_factored_ = false;
  void set_modes(const Eigen::MatrixXd& Phi, const Eigen::VectorXd& omega2, const Eigen::VectorXd& c);
  void set_load();
  // Modal: per-mode coefficients, column j = entry of the 2x2 / 3x3 block.
  Eigen::ArrayXd a11_, a12_, a21_, a22_, hf0_, hf1_, ww0_, ww1_;
  Eigen::Array<double, Eigen::Dynamic, 9> h3_;  // row-major 3x3 per mode
  Eigen::Array<double, Eigen::Dynamic, 3> w3_;
  // Physical: dense.
  Eigen::MatrixXd A_, Hf_, Ww_, h_, w_, Minv_K_, Minv_C_;
  Eigen::VectorXd minv_;
};

}  // namespace tensegrity
