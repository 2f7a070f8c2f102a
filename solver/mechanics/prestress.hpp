// Checks of a prestress state on the model's geometry: equilibrium residual,
// signs, tangent stiffness definiteness, the self-stress and mechanism spaces
// of the equilibrium matrix (Pellegrino-Calladine), and the self-equilibrated
// prestress closest to the given one. Plain results, no I/O: the CLI `check`
// prints them (docs/prestress-checks.md explains every number).
//
// Forces are per Model::elements (tension positive), so the segments of a
// clustered cable always share one force. "Free DOF" means a DOF not fixed by
// a support; reactions at supports are not residuals.
#pragma once

#include "solver/model/model.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tensegrity {

struct CheckOptions {
  // Singular values of the equilibrium matrix A below this times the largest
  // count as zero (rank, self-stress and mechanism counts, null spaces).
  double rank_relative_tolerance = 1e-10;
  // Eigenvalues of K at or below this many times n eps max |eigenvalue| (n free
  // DOFs, eps the double epsilon) count as non-positive: the backward-error
  // bound of a symmetric eigensolver, |computed - exact| <= p(n) eps ||K||_2
  // (Golub & Van Loan, sec. 8.4), within which an exact zero mode cannot be
  // told from a positive one (they come out at 1e-17 to 1e-16 of the largest).
  // A fixed relative tolerance is not scale aware: the smallest elastic
  // eigenvalue of a slender structure (tower, cantilever beam) falls as the
  // fourth power of its length (docs/prestress-checks.md).
  double eigenvalue_roundoff_multiple = 1.0;
  // |t_e| at or below this times max |t| counts as zero force in the sign check.
  double zero_force_relative_tolerance = 1e-12;
  // Closest self-equilibrated prestress: augmented-Lagrangian outer iterations
  // (each a bound-constrained Ceres solve) and the KKT acceptance tolerance,
  // relative to the force scale max |t0|.
  bool compute_closest = true;
  int max_outer_iterations = 60;
  double kkt_relative_tolerance = 1e-9;
};

// Out-of-balance force at one free node: (A t) on its free axes; components
// on fixed axes are 0 (the support takes them).
struct NodeResidual {
  int node_id = 0;
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  double norm_N = 0.0;
  bool operator==(const NodeResidual&) const = default;
};

// An element whose force has the wrong sign for its kind, or no force.
struct SignOffender {
  int element = 0;      // index into Model::elements
  std::string label;    // Element::label, e.g. "members[3]"
  std::string name;     // Element::name (may be empty)
  MemberKind kind = MemberKind::Cable;
  double force_N = 0.0;
  std::string problem;  // "cable in compression", "strut in tension", "cable slack (zero force)", "strut unloaded (zero force)"
};

struct EquilibriumCheck {
  std::vector<NodeResidual> nodes;       // every free node, model order
  double residual_max_N = 0.0;           // max over free nodes of |A t|_node
  int residual_max_node_id = 0;          // where (0 if no free node)
  double residual_norm_N = 0.0;          // ||A t||_2 over all free DOFs
  double max_member_force_N = 0.0;       // max |t_e|
  double residual_relative = 0.0;        // residual_max_N / max_member_force_N (0 if no force)
  bool operator==(const EquilibriumCheck&) const = default;
};

// Above this many free DOFs the stiffness check uses the sparse solvers
// (extreme eigenvalues by Lanczos, the non-positive count by inertia).
inline constexpr int kDenseStiffnessCheckDofs = 600;

struct StiffnessCheck {
  bool evaluated = false;                // false: K could not be formed (see message)
  std::string message;
  int dof_count = 0;                     // free DOFs
  double min_eigenvalue_N_per_m = 0.0;   // of K (not mass-normalized)
  double max_eigenvalue_N_per_m = 0.0;
  double tolerance_N_per_m = 0.0;        // eigenvalue_tolerance(dof_count, roundoff multiple) * max |eigenvalue|
  int nonpositive_eigenvalue_count = 0;  // eigenvalues <= tolerance_N_per_m
  bool positive_definite = false;
  bool operator==(const StiffnessCheck&) const = default;
};

// Dimensions of the four subspaces of A (free DOFs x elements), rank r:
// s = n_elements - r independent self-stress states, m = n_free_dofs - r
// independent mechanisms (infinitesimal, rigid-body motions left free by the
// supports included; their count is given separately).
struct SubspaceCounts {
  int free_dof_count = 0;
  int element_count = 0;
  int equilibrium_matrix_rank = 0;
  double smallest_singular_value = 0.0;  // of A, smallest of its min(rows, cols) values: near 0
                                         // (but above the tolerance) means nearly one more self-stress
  double largest_singular_value = 0.0;
  int self_stress_count = 0;             // s = n_elements - r
  int mechanism_count = 0;               // m = n_free_dofs - r
  int rigid_body_mode_count = 0;         // rigid motions the supports leave free
  int internal_mechanism_count = 0;      // m - rigid_body_mode_count
  bool operator==(const SubspaceCounts&) const = default;
};

enum class SelfStressStatus {
  Found,                     // a nonzero sign-feasible self-stress closest to t0
  NotComputed,               // CheckOptions::compute_closest was false
  NoSelfStress,              // s = 0: A has full column rank
  NoSignFeasibleSelfStress,  // s > 0 but every self-stress breaks a sign (only t = 0 fits)
  ClosestIsZero,             // sign-feasible self-stresses exist, the given t0 opposes them all
  NotConverged,              // the solver stopped without a KKT certificate
};
const char* to_string(SelfStressStatus status);

// The self-equilibrated prestress closest to t0:
//   min ||t - t0||^2  s.t.  A t = 0 (free DOFs),  t_cable >= 0,  t_strut <= 0.
struct ClosestSelfStress {
  SelfStressStatus status = SelfStressStatus::NotComputed;
  std::string message;             // one sentence for the engineer
  Eigen::VectorXd prestress_N;     // per element: the answer if Found, zero for the no_* statuses and
                                   // ClosestIsZero, the best uncertified attempt if NotConverged
  Eigen::VectorXd change_N;        // prestress_N - t0
  double max_abs_change_N = 0.0;
  double change_norm_N = 0.0;      // ||t - t0||_2
  double relative_change = 0.0;    // ||t - t0||_2 / ||t0||_2
  EquilibriumCheck equilibrium;    // of prestress_N (residual ~ round-off)
  std::vector<int> zero_elements;  // held at zero by their sign bound (active set)
  // KKT certificate: t - t0 + A^T lambda - S mu = 0, mu >= 0, mu_e t_e = 0,
  // S = diag(+1 cable, -1 strut). lambda per free DOF (N), mu per element (N).
  Eigen::VectorXd equilibrium_multipliers_N;
  Eigen::VectorXd bound_multipliers_N;
  double kkt_stationarity_N = 0.0;  // max |t - t0 + A^T lambda - S mu|
  double kkt_min_bound_multiplier_N = 0.0;  // min mu (>= -tolerance when certified)
  double kkt_sign_violation_N = 0.0;        // max(0, -S t)
  bool kkt_certified = false;
  int outer_iterations = 0;         // augmented-Lagrangian iterations
  int ceres_iterations = 0;         // Ceres iterations summed over them
};

struct PrestressReport {
  int element_count = 0;
  Eigen::VectorXd given_prestress_N;  // the t checked (per element)
  EquilibriumCheck equilibrium;       // of the given prestress
  std::vector<SignOffender> sign_offenders;
  bool signs_ok = true;
  StiffnessCheck stiffness;           // K(t given), what the dynamics uses
  StiffnessCheck stiffness_self_equilibrated;  // K(closest), evaluated only if Found
  SubspaceCounts subspaces;
  ClosestSelfStress closest;
};

// All checks of the model's own prestress (Element::prestress).
PrestressReport check_prestress(const Model& model, const CheckOptions& options = {});
// Same for another prestress vector t (one entry per Model::elements; a
// wrong size throws std::invalid_argument, as do the pieces below).
PrestressReport check_prestress(const Model& model, const Eigen::VectorXd& t,
                                const CheckOptions& options = {});

// The pieces, for callers that need only one.
EquilibriumCheck equilibrium_check(const Model& model, const Eigen::VectorXd& t);
std::vector<SignOffender> sign_check(const Model& model, const Eigen::VectorXd& t,
                                     double zero_force_relative_tolerance = 1e-12);
StiffnessCheck stiffness_check(const Model& model, const Eigen::VectorXd& t,
                               double eigenvalue_roundoff_multiple = 1.0);
// The relative eigenvalue tolerance of a stiffness check over n free DOFs:
// roundoff_multiple * n * eps (see CheckOptions::eigenvalue_roundoff_multiple).
double eigenvalue_relative_tolerance(int dof_count, double roundoff_multiple = 1.0);
SubspaceCounts subspace_counts(const Model& model, double rank_relative_tolerance = 1e-10);
// Orthonormal basis (columns) of the self-stress space null(A), per element.
Eigen::MatrixXd self_stress_basis(const Model& model, double rank_relative_tolerance = 1e-10);
ClosestSelfStress closest_self_stress(const Model& model, const Eigen::VectorXd& t0,
                                      const CheckOptions& options = {});

}  // namespace tensegrity
