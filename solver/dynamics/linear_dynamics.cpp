#include "solver/dynamics/linear_dynamics.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace tensegrity {

namespace {

// P = Q W with Q orthonormal (n x p), when P's columns span at most max_rank
// directions: a model's load history is a few spatial patterns (one per
// load) times their time functions. Column-pivoted Gram-Schmidt (twice
// orthogonalized), then P - Q W verified column by column at round-off;
// false when the rank is larger or the check fails.
bool low_rank_columns(const Eigen::MatrixXd& P, int max_rank, Eigen::MatrixXd& Q, Eigen::MatrixXd& W) {
  const Eigen::Index n = P.rows(), N = P.cols();
  const Eigen::VectorXd norms = P.colwise().norm().transpose();
  const double largest = N ? norms.maxCoeff() : 0.0;
  Q.resize(n, 0);
  W.resize(0, N);
  if (!(largest > 0.0)) return true;
  Eigen::VectorXd left2 = norms.cwiseAbs2();  // squared norm of each column outside span(Q)
  std::vector<Eigen::VectorXd> basis;
  while (static_cast<int>(basis.size()) <= max_rank) {
    Eigen::Index j;
    if (std::sqrt(std::max(left2.maxCoeff(&j), 0.0)) <= 1e-6 * largest) break;
    if (static_cast<int>(basis.size()) == max_rank) return false;
    Eigen::VectorXd q = P.col(j);
    for (int pass = 0; pass < 2; ++pass)
      for (const Eigen::VectorXd& b : basis) q -= b.dot(q) * b;
    const double qn = q.norm();
    if (!(qn > 0.0)) break;
    q /= qn;
    const Eigen::RowVectorXd w = q.transpose() * P;
    left2 -= w.transpose().cwiseAbs2();
    left2(j) = 0.0;
    basis.push_back(q);
  }
  Q.resize(n, static_cast<Eigen::Index>(basis.size()));
  for (size_t b = 0; b < basis.size(); ++b) Q.col(static_cast<Eigen::Index>(b)) = basis[b];
  W = Q.transpose() * P;
  const Eigen::VectorXd error = (P - Q * W).colwise().norm().transpose();
  return error.size() == 0 || error.maxCoeff() <= 1e-13 * largest;
}

}  // namespace

LinearDynamics::LinearDynamics(const LinearSystem& system, bool allow_modal) : system_(system) {
  system_.structure.validate();
  const NewmarkCoefficients valid(system_.newmark);  // throws on a bad dt, alpha or delta
  n_ = system_.structure.dofs();
  const int n = n_;
  if (system_.load.rows() != n || system_.load.cols() < 2)
    throw std::invalid_argument("load history must be n x (steps + 1) with at least one step");
  if (!system_.load.allFinite()) throw std::invalid_argument("load history is not finite");
  const Eigen::VectorXd& mass = system_.structure.mass;

  // Modes: K phi = w^2 M phi with M-orthonormal phi (via M^-1/2 K M^-1/2).
  const Eigen::VectorXd s = mass.cwiseSqrt().cwiseInverse();
  Eigen::MatrixXd Kt = s.asDiagonal() * system_.structure.K * s.asDiagonal();
  Kt = 0.5 * (Kt + Kt.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Kt);
  if (es.info() != Eigen::Success) throw std::invalid_argument("modal decomposition failed");
  const Eigen::MatrixXd Phi = s.asDiagonal() * es.eigenvectors();
  const Eigen::MatrixXd Dm = Phi.transpose() * system_.structure.C * Phi;
  const double off = (Dm - Eigen::MatrixXd(Dm.diagonal().asDiagonal())).norm();
  modal_ = allow_modal && (Dm.norm() == 0.0 || off <= 1e-10 * Dm.norm());

  if (modal_) {
    set_modes(Phi, es.eigenvalues(), Dm.diagonal());
  } else {
    r_ = n;
    const NewmarkTransition t = newmark_transition(system_.structure, system_.newmark);
    A_ = (t.h * t.f1).topRows(2 * n);
    Hf_ = (t.h * t.f2).topRows(2 * n);
    Ww_ = t.w.topRows(2 * n);
    h_ = t.h;
    w_ = t.w;
    minv_ = mass.cwiseInverse();
    Minv_K_ = minv_.asDiagonal() * system_.structure.K;
    Minv_C_ = minv_.asDiagonal() * system_.structure.C;
  }
  set_load();
}

LinearDynamics::LinearDynamics(const LinearSystem& system, const TruncatedModes& t) : system_(system) {
  const NewmarkCoefficients valid(system_.newmark);  // throws on a bad dt, alpha or delta
  n_ = system_.structure.dofs();
  const Eigen::VectorXd& mass = system_.structure.mass;
  if (n_ < 1 || !(mass.array() > 0.0).all() || !mass.allFinite())
    throw std::invalid_argument("masses must be positive and finite");
  if (t.dofs() != n_ || t.count() < 1 || t.modes.omega2.size() != t.count())
    throw std::invalid_argument("the retained modes must have one row per DOF");
  if (system_.load.rows() != n_ || system_.load.cols() < 2)
    throw std::invalid_argument("load history must be n x (steps + 1) with at least one step");
  if (!system_.load.allFinite()) throw std::invalid_argument("load history is not finite");
  modal_ = true;
  // Rayleigh damping is diagonal in the modes: c_i = a0 + a1 w_i^2.
  const Eigen::VectorXd c = (t.a0 + t.a1 * t.modes.omega2.array()).matrix();
  set_modes(t.modes.shapes, t.modes.omega2, c);
  residual_ = t.residual;
  // The load's forcing and static residual from its few spatial patterns
  // (P = Q W): Phi^T P = (Phi^T Q) W and R P = (R Q) W, one solve per pattern.
  Eigen::MatrixXd Q, W;
  if (!low_rank_columns(system_.load, 64, Q, W)) {
    set_load();
    if (residual_) residual_load_ = residual_->apply(system_.load);
    return;
  }
  const int N = steps();
  basis_.dofs = n_;
  gload_ = to_basis(Q) * W;
  D_ = start_map(gload_.leftCols(N)) + end_map(gload_.rightCols(N));
  if (residual_) {
    residual_patterns_ = residual_->apply(Q);
    load_weights_ = W;
    load_factored_ = true;
    residual_load_ = residual_patterns_ * W;
  }
}

Eigen::MatrixXd LinearDynamics::project_residual_load(const Eigen::SparseMatrix<double>& rows) const {
  if (!residual_) return Eigen::MatrixXd();
  if (load_factored_)
    return (rows * residual_patterns_) * load_weights_;
  return rows * residual_load_;
}

void LinearDynamics::set_modes(const Eigen::MatrixXd& Phi, const Eigen::VectorXd& omega2, const Eigen::VectorXd& c) {
  const Eigen::VectorXd& mass = system_.structure.mass;
  r_ = static_cast<int>(Phi.cols());
  Phi_ = Phi;
  PhiInv_ = Phi.transpose() * mass.asDiagonal();
  omega2_ = omega2;
  c_ = c;
  a11_.resize(r_), a12_.resize(r_), a21_.resize(r_), a22_.resize(r_);
  hf0_.resize(r_), hf1_.resize(r_), ww0_.resize(r_), ww1_.resize(r_);
  h3_.resize(r_, 9), w3_.resize(r_, 3);
  SecondOrderSystem mode;
  mode.mass = Eigen::VectorXd::Ones(1);
  for (int i = 0; i < r_; ++i) {
    // Each mode is one DOF with unit mass: the same algebra (eqs. 12-18).
    mode.C = Eigen::MatrixXd::Constant(1, 1, c_[i]);
    mode.K = Eigen::MatrixXd::Constant(1, 1, omega2_[i]);
    const NewmarkTransition t = newmark_transition(mode, system_.newmark);
    const Eigen::Matrix2d A = (t.h * t.f1).topRows(2);  // v_k = f1 x_k + f2 f_k
    a11_[i] = A(0, 0), a12_[i] = A(0, 1), a21_[i] = A(1, 0), a22_[i] = A(1, 1);
    hf0_[i] = t.h(0, 2), hf1_[i] = t.h(1, 2);  // h f2 with f2 = [0; 0; 1]
    ww0_[i] = t.w(0, 0), ww1_[i] = t.w(1, 0);
    for (int a = 0; a < 3; ++a) {
      w3_(i, a) = t.w(a, 0);
      for (int b = 0; b < 3; ++b) h3_(i, 3 * a + b) = t.h(a, b);
    }
  }
  basis_.shapes = &Phi_;
  basis_.shapes_inverse = &PhiInv_;
}

void LinearDynamics::set_load() {
  const int N = steps();
  basis_.dofs = n_;
  gload_ = to_basis(system_.load);
  D_ = start_map(gload_.leftCols(N)) + end_map(gload_.rightCols(N));
}

Eigen::MatrixXd LinearDynamics::to_basis(const Eigen::MatrixXd& f) const {
  if (f.rows() != n_) throw std::invalid_argument("force must have one row per DOF");
  return modal_ ? Eigen::MatrixXd(Phi_.transpose() * f) : f;
}

void LinearDynamics::advance(const Eigen::VectorXd& z, Eigen::VectorXd& out) const {
  if (!modal_) {
    out.noalias() = A_ * z;
    return;
  }
  const int r = r_;
  out.resize(2 * r);
  const auto eta = z.head(r).array(), etad = z.tail(r).array();
  out.head(r) = a11_ * eta + a12_ * etad;
  out.tail(r) = a21_ * eta + a22_ * etad;
}

Eigen::MatrixXd LinearDynamics::start_map(const Eigen::MatrixXd& g) const {
  if (!modal_) return Hf_ * g;
  Eigen::MatrixXd out(2 * r_, g.cols());
  out.topRows(r_) = hf0_.matrix().asDiagonal() * g;
  out.bottomRows(r_) = hf1_.matrix().asDiagonal() * g;
  return out;
}

Eigen::MatrixXd LinearDynamics::end_map(const Eigen::MatrixXd& g) const {
  if (!modal_) return Ww_ * g;
  Eigen::MatrixXd out(2 * r_, g.cols());
  out.topRows(r_) = ww0_.matrix().asDiagonal() * g;
  out.bottomRows(r_) = ww1_.matrix().asDiagonal() * g;
  return out;
}

void LinearDynamics::right_multiply(Eigen::MatrixXd& R) const {
  if (!modal_) {
    R = (R * A_).eval();
    return;
  }
  const int r = r_;
  const Eigen::MatrixXd left = R.leftCols(r), right = R.rightCols(r);
  R.leftCols(r) = left * a11_.matrix().asDiagonal() + right * a21_.matrix().asDiagonal();
  R.rightCols(r) = left * a12_.matrix().asDiagonal() + right * a22_.matrix().asDiagonal();
}

void LinearDynamics::left_multiply(Eigen::MatrixXd& X) const {
  if (!modal_) {
    X = (A_ * X).eval();
    return;
  }
  const int r = r_;
  const Eigen::MatrixXd top = X.topRows(r), bottom = X.bottomRows(r);
  X.topRows(r) = a11_.matrix().asDiagonal() * top + a12_.matrix().asDiagonal() * bottom;
  X.bottomRows(r) = a21_.matrix().asDiagonal() * top + a22_.matrix().asDiagonal() * bottom;
}

void LinearDynamics::acceleration(const Eigen::VectorXd& z, const Eigen::VectorXd& g,
                                  Eigen::VectorXd& out) const {
  const int r = r_;
  if (modal_) {
    out = g.array() - c_.array() * z.tail(r).array() - omega2_.array() * z.head(r).array();
  } else {
    out.noalias() = minv_.asDiagonal() * g;
    out.noalias() -= Minv_C_ * z.tail(r);
    out.noalias() -= Minv_K_ * z.head(r);
  }
}

void LinearDynamics::right_multiply3(Eigen::MatrixXd& R) const {
  if (!modal_) {
    R = (R * h_).eval();
    return;
  }
  const int r = r_;
  const Eigen::MatrixXd old = R;
  for (int b = 0; b < 3; ++b) {  // column block b of R h: sum over a of R_a h_ab
    auto out = R.middleCols(b * r, r);
    out.setZero();
    for (int a = 0; a < 3; ++a) out += old.middleCols(a * r, r) * h3_.col(3 * a + b).matrix().asDiagonal();
  }
}

void LinearDynamics::left_multiply3(Eigen::MatrixXd& X) const {
  if (!modal_) {
    X = (h_ * X).eval();
    return;
  }
  const int r = r_;
  const Eigen::MatrixXd old = X;
  for (int a = 0; a < 3; ++a) {  // row block a of h X: sum over b of h_ab X_b
    auto out = X.middleRows(a * r, r);
    out.setZero();
    for (int b = 0; b < 3; ++b) out += h3_.col(3 * a + b).matrix().asDiagonal() * old.middleRows(b * r, r);
  }
}

Eigen::MatrixXd LinearDynamics::input3(const Eigen::MatrixXd& g) const {
  if (!modal_) return w_ * g;
  Eigen::MatrixXd out(3 * r_, g.cols());
  for (int a = 0; a < 3; ++a) out.middleRows(a * r_, r_) = w3_.col(a).matrix().asDiagonal() * g;
  return out;
}

}  // namespace tensegrity
