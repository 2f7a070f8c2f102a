// Linearized mechanics of a prestressed pin-jointed structure about its given
// configuration: lumped mass, material + geometric stiffness of bar elements,
// clustered cables with the coupled axial stiffness of the paper's Table 1,
// supports eliminated. Matrices are dense over the free DOFs: the paper's
// structures have 72-90 free DOFs, where dense Eigen is fastest.
#pragma once

#include "solver/model/model.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace tensegrity {

// Numbering of the free degrees of freedom: node by node in file order,
// x, y, z within a node, fixed DOFs skipped.
struct DofMap {
  std::vector<std::array<int, 3>> dof;  // per node index: free DOF or -1
  int count = 0;
  explicit DofMap(const Model& model);
  int operator()(int node, int axis) const { return dof[node][axis]; }
  // Selection of free DOFs: one column per listed node, entry = direction
  // projected on the node's free axes (the L2 / S matrices).
  Eigen::MatrixXd nodal_directions(const std::vector<int>& nodes,
                                   const Eigen::Vector3d& direction) const;
  // The same, sparse (at most 3 entries a column): for selections of
  // thousands of nodes on structures of thousands of DOFs.
  Eigen::SparseMatrix<double> sparse_nodal_directions(const std::vector<int>& nodes,
                                                      const Eigen::Vector3d& direction) const;
};

// Element prestress vector, one entry per Model::elements (N, tension +).
Eigen::VectorXd given_prestress(const Model& model);

// Total length of element e (all its segments) at the model's coordinates.
double element_length(const Model& model, int e);
// d(total length of element e)/dq over the free DOFs (Table 1, step 2: a
// cluster's elongation is the sum of its segments').
Eigen::VectorXd element_length_gradient(const Model& model, const DofMap& dofs, int e);
// Rest length l0 = l / (1 + t / EA) of element e carrying force t (Table 1,
// step 3); throws ModelError when t <= -EA (no positive rest length).
double rest_length(const Model& model, int e, double t);
// Element force change per unit displacement: row e = (E A / l0) g_e^T
// (linearized: force = prestress + row q).
Eigen::MatrixXd element_force_sensitivity(const Model& model, const DofMap& dofs,
                                          const Eigen::VectorXd& prestress);

// Lumped mass over the free DOFs (diagonal): half of each segment's mass
// rho A L to each end node, plus point masses.
Eigen::VectorXd lumped_mass(const Model& model, const DofMap& dofs);

// Equilibrium matrix over ALL 3N node DOFs (rows node*3+axis) and elements:
// column e is the nodal force of a unit tension in element e (eq. 3's
// assembly of c_l). A t is the resultant nodal force of prestress t.
Eigen::MatrixXd equilibrium_matrix_full(const Model& model);
// Rows restricted to the free DOFs.
Eigen::MatrixXd equilibrium_matrix(const Model& model, const DofMap& dofs);

// Tangent stiffness over the free DOFs for element forces t (eq. 3, Table 1):
// material part (EA / l0) g g^T, l0 the rest length l / (1 + t / EA) and g the
// gradient of the element's total
// length (one segment: the bar; a cluster: all segments coupled), plus
// geometric part sum over segments of (t / l_s)(I - e e^T).
Eigen::MatrixXd stiffness(const Model& model, const DofMap& dofs,
                          const Eigen::VectorXd& t);
Eigen::MatrixXd geometric_stiffness(const Model& model, const DofMap& dofs,
                                    const Eigen::VectorXd& t);

// Rayleigh damping C = a0 M + a1 K as the model says (zero for "none").
Eigen::MatrixXd damping_matrix(const Model& model, const Eigen::VectorXd& mass,
                               const Eigen::MatrixXd& K);
// The Rayleigh coefficients (a0, a1) the model's damping resolves to.
std::pair<double, double> rayleigh_coefficients(const Model& model,
                                                const Eigen::VectorXd& mass,
                                                const Eigen::MatrixXd& K);
// The same from the squared circular frequencies of the lowest modes,
// ascending (only read when the damping is set by mode numbers; then at
// least up to the higher of the two).
std::pair<double, double> rayleigh_from_modes(const Model& model, const Eigen::VectorXd& omega2);

struct Modes {
  Eigen::VectorXd omega2;          // eigenvalues K phi = w^2 M phi, ascending
  Eigen::MatrixXd shapes;          // M-orthonormal columns (free DOFs)
  Eigen::VectorXd frequencies_hz;  // sqrt(max(w2,0)) / 2 pi
};
// Generalized symmetric eigenproblem with diagonal M (via M^-1/2 K M^-1/2).
Modes natural_modes(const Eigen::VectorXd& mass, const Eigen::MatrixXd& K);

// Dense matrices (the reference, fastest on the paper's structures) or sparse
// ones (solver/mechanics/sparse_mechanics.hpp, for large structures).
enum class Assembly { Dense, Sparse };

// Everything the dynamics needs, assembled once.
struct Mechanics {
  Assembly assembly = Assembly::Dense;
  DofMap dofs;
  Eigen::VectorXd prestress;  // element forces used for K
  Eigen::VectorXd mass;       // diagonal of M
  Eigen::MatrixXd K, C;       // dense assembly only
  Eigen::SparseMatrix<double> K_sparse;  // sparse assembly only (C = a0 M + a1 K)
  double a0 = 0.0, a1 = 0.0;  // the Rayleigh coefficients of C
  explicit Mechanics(const Model& model);  // with the given prestress
  Mechanics(const Model& model, const Eigen::VectorXd& prestress, Assembly assembly = Assembly::Dense);
};

}  // namespace tensegrity
