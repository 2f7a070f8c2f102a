// The equilibrium-matrix part of check_prestress on large structures (above
// kDenseStiffnessCheckDofs free DOFs, docs/prestress-checks.md, "Large
// structures"): rank by the inertia of a Gram matrix instead of the dense SVD, and the closest
// self-equilibrated prestress as the orthogonal projection of t0 onto null(A)
// (one sparse least-squares solve), certified by the KKT conditions when it
// keeps every sign. Cost about linear in the members for banded structures,
// where the dense SVD is cubic.
#pragma once

#include "solver/mechanics/sparse_mechanics.hpp"

#include <Eigen/Core>

namespace tensegrity {

struct SparseRank {
  int rank = 0;
  double largest_singular_value = 0.0;   // Lanczos on the smaller Gram matrix (A^T A or A A^T)
  double smallest_singular_value = 0.0;  // of min(rows, cols) values, from the same Gram matrix by
                                         // shift-invert: resolved to about sqrt(eps) of the largest
  bool found = false;                    // false: a Lanczos solve did not converge
};
// Rank of A with singular values counted as zero below
// max(relative, kSparseRankRelativeFloor) * largest: the inertia of the
// smaller Gram matrix (A A^T or A^T A) shifted by the threshold squared.
inline constexpr double kSparseRankRelativeFloor = 1e-7;
SparseRank sparse_rank(const SparseMatrix& A, double relative_tolerance);

// Orthogonal projection of t0 onto null(A): t = t0 - A^T y, y from the
// regularized normal equations (A A^T + delta I) y = A t with iterative
// refinement (sparse LDL^T). `multipliers` = y, so that t - t0 + A^T y = 0
// (the KKT stationarity with no bound active).
struct NullSpaceProjection {
  Eigen::VectorXd t, multipliers;
  bool solved = false;
};
NullSpaceProjection project_on_self_stresses(const SparseMatrix& A, const Eigen::VectorXd& t0,
                                             double largest_singular_value);

}  // namespace tensegrity
