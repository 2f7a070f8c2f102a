// The placement-independent half of FMPC (section 3) on a LinearDynamics, in
// its basis coordinates: the free response F = S^ .* H over the prediction
// horizon (eq. 34) and, for any input pattern, the output responses to a unit
// input (eqs. 32-33). A controller for an actuator set then needs only to
// select and stack those responses (fmpc_controller.hpp), which is what makes
// a placement search cheap: the design is built once per structure.
//
// Held-input timing: the state is x = [eta; eta'] (2r); responses to a unit
// input at t0 (through the acceleration, eq. 32) and at t1 (eq. 33).
// Next-sample timing: the state is v = [eta; eta'; eta''] (3r); only the
// response to a unit input at t1 is needed (every later input is a shift).
#pragma once

#include "solver/control/fmpc.hpp"
#include "solver/dynamics/linear_dynamics.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace tensegrity {

// Stacked outputs y_1..y_Np (Np xi rows), one column per input pattern.
struct UnitResponses {
  Eigen::MatrixXd at_t0;  // held-input timing only (eq. 32); empty otherwise
  Eigen::MatrixXd at_t1;  // eq. 33
  int count() const { return static_cast<int>(at_t1.cols()); }
  UnitResponses select(const std::vector<int>& columns) const;
};

class FmpcDesign {
 public:
  // Sbar: xi x 2n controller outputs y = Sbar [q; q'] in physical coordinates
  // (eq. 7). `dynamics` must outlive the design.
  FmpcDesign(const LinearDynamics& dynamics, const Eigen::SparseMatrix<double>& Sbar, const FmpcOptions& options);

  const LinearDynamics& dynamics() const { return d_; }
  const FmpcOptions& options() const { return o_; }
  int outputs() const { return xi_; }
  // Columns of F: 2r (hold) or 3r (next-sample), in the dynamics' basis.
  int state_size() const { return (o_.timing == InputTiming::Hold ? 2 : 3) * d_.size(); }
  // F itself: stored on the full path; formed on demand on the truncated path
  // (docs/modal-truncation.md), where it is Np xi x 2k and only products with
  // it are needed.
  Eigen::MatrixXd F() const;
  // scale W^T F for W (Np xi x c), by recursion over the horizon when F is not stored.
  Eigen::MatrixXd transposed_product(const Eigen::MatrixXd& W, double scale) const;
  // Unit responses of input patterns (n x c: force on the free DOFs per unit input).
  UnitResponses responses(const Eigen::MatrixXd& patterns) const;

 private:
  const LinearDynamics& d_;
  FmpcOptions o_;
  int xi_ = 0;
  Eigen::MatrixXd Sz_;  // xi x 2r: outputs in basis coordinates
  Eigen::MatrixXd F_;   // empty on the truncated path
  // Block k of F (k = 1..Np) by recursion: R <- R h, R starting at S^.
  Eigen::MatrixXd first_block_state() const;
  void next_block(Eigen::MatrixXd& R) const;
};

}  // namespace tensegrity
