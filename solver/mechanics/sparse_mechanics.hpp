// Sparse assembly of the linearized mechanics (the same M, K, C as
// mechanics.hpp, eq. 3 and Table 1) and the lowest natural modes by a sparse
// shift-invert Lanczos solver (Spectra with Eigen's SimplicialLDLT). Cost is
// linear in the members for the assembly and about linear in the DOFs for a
// few modes of a banded structure, where the dense path is cubic.
#pragma once

#include "solver/mechanics/mechanics.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace tensegrity {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Tangent stiffness over the free DOFs (the entries of stiffness(), summed
// from triplets): material part (EA / l0) g g^T on the element's nodes plus
// the geometric part of every segment.
SparseMatrix sparse_stiffness(const Model& model, const DofMap& dofs, const Eigen::VectorXd& t);

// Equilibrium matrix A over the free DOFs (rows) and elements (columns), the
// entries of equilibrium_matrix(): column e is the nodal force of a unit
// tension in element e (eq. 3), summed over a clustered cable's segments.
SparseMatrix sparse_equilibrium_matrix(const Model& model, const DofMap& dofs);

// Element force change per unit displacement (rows as element_force_sensitivity).
SparseMatrix sparse_force_sensitivity(const Model& model, const DofMap& dofs, const Eigen::VectorXd& t);

// A - sigma I.
SparseMatrix shifted(const SparseMatrix& A, double sigma);

// (A - sigma I)^-1 x for Spectra's shift-invert solvers, factored once per
// shift by a sparse LDL^T; std::runtime_error when the factorization fails.
// `A` must outlive the operator.
class SparseShiftInvert {
 public:
  using Scalar = double;
  explicit SparseShiftInvert(const SparseMatrix& A) : A_(A) {}
  Eigen::Index rows() const { return A_.rows(); }
  Eigen::Index cols() const { return A_.cols(); }
  void set_shift(double sigma);
  void perform_op(const double* x, double* y) const;

 private:
  const SparseMatrix& A_;
  Eigen::SimplicialLDLT<SparseMatrix> ldlt_;
};

// Number of eigenvalues of K phi = w^2 M phi below omega2 (Sylvester's law of
// inertia on the LDL^T factors of M^-1/2 K M^-1/2 - omega2 I). -1 when the
// factorization fails.
int modes_below(const Eigen::VectorXd& mass, const SparseMatrix& K, double omega2);

// The `count` lowest modes of K phi = w^2 M phi (M diagonal), ascending,
// M-orthonormal, by shift-invert about a small negative shift (so that a
// singular K still factors). Throws std::runtime_error when the solver does
// not converge.
Modes lowest_modes(const Eigen::VectorXd& mass, const SparseMatrix& K, int count);

// Smallest and largest eigenvalue of a symmetric sparse matrix (Lanczos);
// found = false when the solver does not converge.
struct ExtremeEigenvalues {
  double min = 0.0, max = 0.0;
  bool found = false;
};
ExtremeEigenvalues extreme_eigenvalues(const SparseMatrix& A);
// How many eigenvalues of the symmetric A lie below `value` (inertia of
// A - value I); -1 when the factorization fails.
int eigenvalues_below(const SparseMatrix& A, double value);

// The Rayleigh coefficients (a0, a1) of the model's damping, computing only
// the modes that "damping.modes" names.
std::pair<double, double> sparse_rayleigh_coefficients(const Model& model, const Eigen::VectorXd& mass,
                                                       const SparseMatrix& K);

}  // namespace tensegrity
