#include "solver/control/fmpc_design.hpp"

#include <stdexcept>

namespace tensegrity {

UnitResponses UnitResponses::select(const std::vector<int>& columns) const {
  UnitResponses r;
  const auto rows = at_t1.rows();
  r.at_t1.resize(rows, static_cast<Eigen::Index>(columns.size()));
  if (at_t0.size()) r.at_t0.resize(rows, static_cast<Eigen::Index>(columns.size()));
  for (size_t j = 0; j < columns.size(); ++j) {
    const int c = columns[j];
    if (c < 0 || c >= count()) throw std::logic_error("UnitResponses::select: column out of range");
    r.at_t1.col(static_cast<Eigen::Index>(j)) = at_t1.col(c);
    if (at_t0.size()) r.at_t0.col(static_cast<Eigen::Index>(j)) = at_t0.col(c);
  }
  return r;
}

FmpcDesign::FmpcDesign(const LinearDynamics& dynamics, const Eigen::SparseMatrix<double>& Sbar,
                       const FmpcOptions& options)
    : d_(dynamics), o_(options) {
  o_.validate();
  const int n = d_.dofs(), r = d_.size(), Np = o_.prediction_horizon;
  if (Sbar.cols() != 2 * n || Sbar.rows() < 1)
    throw std::invalid_argument("output matrix must be xi x 2n with at least one output");
  xi_ = static_cast<int>(Sbar.rows());
  // y = Sbar [P eta; P eta'].
  Sz_.resize(xi_, 2 * r);
  const StateBasis& b = d_.basis();
  if (b.identity()) {
    Sz_ = Eigen::MatrixXd(Sbar);
  } else {
    Sz_.leftCols(r) = Sbar.leftCols(n) * *b.shapes;
    Sz_.rightCols(r) = Sbar.rightCols(n) * *b.shapes;
  }
  if (d_.truncated()) return;  // F is formed block by block when needed
  F_.resize(Np * xi_, state_size());
  Eigen::MatrixXd R = first_block_state();
  for (int k = 1; k <= Np; ++k) {  // eq. 34: y_k = S^ h^k f1 x0 (held input) or S^ h^k v0 (next-sample)
    next_block(R);
    F_.middleRows((k - 1) * xi_, xi_) = R;
  }
}

Eigen::MatrixXd FmpcDesign::first_block_state() const {
  if (o_.timing == InputTiming::Hold) return Sz_;
  const int r = d_.size();
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(xi_, 3 * r);  // S^ = [Sbar 0] (eq. 24)
  R.leftCols(2 * r) = Sz_;
  return R;
}

void FmpcDesign::next_block(Eigen::MatrixXd& R) const {
  if (o_.timing == InputTiming::Hold)
    d_.right_multiply(R);
  else
    d_.right_multiply3(R);
}

Eigen::MatrixXd FmpcDesign::F() const {
  if (F_.size() || o_.prediction_horizon < 1) return F_;
  Eigen::MatrixXd F(o_.prediction_horizon * xi_, state_size());
  Eigen::MatrixXd R = first_block_state();
  for (int k = 1; k <= o_.prediction_horizon; ++k) {
    next_block(R);
    F.middleRows((k - 1) * xi_, xi_) = R;
  }
  return F;
}

Eigen::MatrixXd FmpcDesign::transposed_product(const Eigen::MatrixXd& W, double scale) const {
  if (W.rows() != o_.prediction_horizon * xi_) throw std::invalid_argument("W must have Np xi rows");
  if (F_.size()) return scale * W.transpose() * F_;
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(W.cols(), state_size());
  Eigen::MatrixXd R = first_block_state();
  for (int k = 1; k <= o_.prediction_horizon; ++k) {
    next_block(R);
    out.noalias() += W.middleRows((k - 1) * xi_, xi_).transpose() * R;
  }
  return scale * out;
}

UnitResponses FmpcDesign::responses(const Eigen::MatrixXd& patterns) const {
  if (patterns.rows() != d_.dofs()) throw std::invalid_argument("input patterns must have one row per DOF");
  const int Np = o_.prediction_horizon;
  const Eigen::MatrixXd g = d_.to_basis(patterns);
  UnitResponses u;
  u.at_t1.resize(Np * xi_, patterns.cols());
  if (o_.timing == InputTiming::Hold) {
    u.at_t0.resize(Np * xi_, patterns.cols());
    const Eigen::MatrixXd start = d_.start_map(g);
    Eigen::MatrixXd X0 = start;         // eq. 32: unit input at t0 (through the acceleration)
    Eigen::MatrixXd X1 = d_.end_map(g); // eq. 33: unit input at t1
    for (int k = 1; k <= Np; ++k) {
      u.at_t0.middleRows((k - 1) * xi_, xi_) = Sz_ * X0;
      u.at_t1.middleRows((k - 1) * xi_, xi_) = Sz_ * X1;
      d_.left_multiply(X0);
      d_.left_multiply(X1);
      if (k == 1) X1 += start;  // the force at t1 also acts at the start of the second step
    }
  } else {
    const int r = d_.size();
    Eigen::MatrixXd V = d_.input3(g);  // v_1 = w u_1 (eq. 17 from v_0 = 0)
    for (int k = 1; k <= Np; ++k) {
      u.at_t1.middleRows((k - 1) * xi_, xi_) = Sz_ * V.topRows(2 * r);
      d_.left_multiply3(V);
    }
  }
  return u;
}

}  // namespace tensegrity
