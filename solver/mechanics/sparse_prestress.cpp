#include "solver/mechanics/sparse_prestress.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsShiftSolver.h>
#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tensegrity {

SparseRank sparse_rank(const SparseMatrix& A, double relative_tolerance) {
  SparseRank out;
  if (A.rows() == 0 || A.cols() == 0) {
    out.found = true;
    return out;
  }
  const SparseMatrix At = A.transpose();
  const SparseMatrix G = A.rows() <= A.cols() ? SparseMatrix(A * At) : SparseMatrix(At * A);
  const int n = static_cast<int>(G.rows());
  if (n <= 2) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig{Eigen::MatrixXd(G)};
    out.largest_singular_value = std::sqrt(std::max(eig.eigenvalues()[n - 1], 0.0));
    out.smallest_singular_value = std::sqrt(std::max(eig.eigenvalues()[0], 0.0));
  } else {
    const int ncv = std::min(n, 30);
    Spectra::SparseSymMatProd<double> prod(G);
    Spectra::SymEigsSolver<Spectra::SparseSymMatProd<double>> top(prod, 1, ncv);
    top.init();
    top.compute(Spectra::SortRule::LargestAlge, 10000, 1e-10);
    if (top.info() != Spectra::CompInfo::Successful) return out;
    out.largest_singular_value = std::sqrt(std::max(top.eigenvalues()[0], 0.0));
    // G is positive semi-definite: G - sigma I with sigma < 0 factors, and the
    // eigenvalue nearest sigma is the smallest.
    SparseShiftInvert op(G);
    Spectra::SymEigsShiftSolver<SparseShiftInvert> low(op, 1, ncv, -1e-10 * top.eigenvalues()[0]);
    low.init();
    low.compute(Spectra::SortRule::LargestMagn, 10000, 1e-10);
    if (low.info() != Spectra::CompInfo::Successful) return out;
    out.smallest_singular_value = std::sqrt(std::max(low.eigenvalues()[0], 0.0));
  }
  // Singular values below the threshold: eigenvalues of G below its square
  // (inertia of G - threshold^2 I). G squares them, so the threshold is at
  // least kSparseRankRelativeFloor of the largest (round-off in G is eps of
  // its largest eigenvalue).
  const double threshold = std::max(relative_tolerance, kSparseRankRelativeFloor) * out.largest_singular_value;
  const int zero = eigenvalues_below(G, threshold * threshold);
  if (zero < 0) return out;
  out.rank = n - zero;
  out.found = true;
  return out;
}

NullSpaceProjection project_on_self_stresses(const SparseMatrix& A, const Eigen::VectorXd& t0,
                                             double largest_singular_value) {
  NullSpaceProjection p;
  p.t = t0;
  p.multipliers = Eigen::VectorXd::Zero(A.rows());
  if (A.rows() == 0 || A.cols() == 0) {
    p.solved = true;
    return p;
  }
  // y from (A A^T + delta I) y = A t, then t -= A^T y, repeated on what is
  // left of A t: each pass shrinks it by delta / (delta + sigma^2) on every
  // nonzero singular value sigma. A^T annihilates null(A^T), so the
  // mechanisms' directions of y (where the regularization acts) never reach
  // t, and t - t0 + A^T y = 0 holds by construction.
  const SparseMatrix At = A.transpose();
  const double delta = 1e-10 * largest_singular_value * largest_singular_value;
  SparseMatrix G = A * At;
  SparseMatrix I(G.rows(), G.cols());
  I.setIdentity();
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(G + delta * I);
  if (ldlt.info() != Eigen::Success) return p;
  double previous = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < 20; ++pass) {
    const Eigen::VectorXd r = A * p.t;
    const double size = r.lpNorm<Eigen::Infinity>();
    if (!(size < 0.5 * previous)) break;  // at round-off
    previous = size;
    const Eigen::VectorXd y = ldlt.solve(r);
    if (!y.allFinite()) return p;
    p.t -= At * y;
    p.multipliers += y;
  }
  p.solved = true;
  return p;
}

}  // namespace tensegrity
