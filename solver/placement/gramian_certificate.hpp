// A certificate against a bound for actuator placement, on a surrogate
// whose optimum can be bounded: the controllability Gramian of the linear
// model in its modal coordinates.
//
// Modes: the structure's modes below the truncation rule's cut-off
// (modal_truncation.hpp: max(10 x the load frequency, 1 / (Np dt)), at least
// kMinModes), among those the linear model keeps. Each mode is a damped
// oscillator with state x_p = [w_p eta_p, eta_p'] (so |x|^2 / 2 is its
// energy) driven by the modal force b_jp = phi_p^T B_j of candidate j. The
// infinite-horizon Gramian of a set S is additive over its actuators,
//   W(S) = sum_{j in S} W_j,   block (p, q) of W_j = b_jp b_jq K_pq,
// where K_pq solves A_p K + K A_q^T + e2 e2^T = 0 (a 2 x 2 Sylvester
// equation). Surrogates, maximized:
//   trace   tr W(S): modular, so greedy (the m largest tr W_j) is exact;
//   logdet  log det(W(S) + eps I), eps = kLogDetRegularization x tr W(w_bar) / d
//           (w_bar: every candidate at weight m / n; d = 2 x modes): monotone
//           and submodular (Summers, Cortesi & Lygeros 2016); modes no
//           candidate drives add the same log eps to every set.
// The relaxation lets the 0/1 choice be weights w in [0, 1] summing to m
// (Joshi & Boyd 2009); W(w) = sum w_j W_j is concave under log det, so its
// maximum is an upper bound on every set's surrogate. Projected gradient
// ascent approaches it, and every iterate certifies a bound through its
// Frank-Wolfe gap: for concave g, max g <= g(w) + max_s grad g(w) . (s - w),
// s over the polytope's vertices (the m largest gradient entries). The bound
// is on the SURROGATE, not on eq. 40.
#pragma once

#include "solver/control/control_problem.hpp"
#include "solver/placement/placement_search.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tensegrity::placement {

enum class SurrogateKind { LogDet, Trace };
const char* to_string(SurrogateKind k);
SurrogateKind parse_surrogate(const std::string& text);  // "logdet" | "trace"; std::invalid_argument

inline constexpr double kLogDetRegularization = 1e-6;

class GramianSurrogate {
 public:
  // Needs classical damping with every kept mode damped (0 < zeta); otherwise
  // std::invalid_argument saying why.
  GramianSurrogate(const ControlProblem& problem, SurrogateKind kind, int actuator_count);
  // From modal data directly (tests): omega (rad/s) and modal damping
  // c_p = 2 zeta_p omega_p of each mode, b (modes x candidates).
  GramianSurrogate(const Eigen::VectorXd& omega, const Eigen::VectorXd& damping, const Eigen::MatrixXd& b,
                   SurrogateKind kind, int actuator_count);

  SurrogateKind kind() const { return kind_; }
  int candidate_count() const { return static_cast<int>(b_.cols()); }
  int modes() const { return static_cast<int>(b_.rows()); }
  double regularization() const { return eps_; }

  double value(const Placement& slots) const;       // of a set
  double value(const Eigen::VectorXd& w) const;     // of weights (the relaxation)
  Eigen::VectorXd gradient(const Eigen::VectorXd& w) const;
  Eigen::MatrixXd gramian(const Eigen::VectorXd& w) const;  // W(w), d x d
  double single_trace(int j) const;                 // tr W_j

 private:
  void build(const Eigen::VectorXd& omega, const Eigen::VectorXd& damping, int actuator_count);
  SurrogateKind kind_;
  Eigen::MatrixXd b_;       // modes x candidates
  Eigen::MatrixXd kernel_;  // d x d: the K_pq blocks
  Eigen::VectorXd trace_;   // tr W_j per candidate
  double eps_ = 0.0;
};

struct RelaxationOptions {
  int max_iterations = 5000;
  double relative_gap = 1e-6;  // stop when the certificate is this close (relative)
  int line_search_steps = 40;  // halvings of the step (Armijo backtracking)
};

struct RelaxationBound {
  double bound = 0.0;           // >= the surrogate of every set of m actuators
  double relaxed_value = 0.0;   // g(w) at the last iterate (<= the relaxed optimum)
  Eigen::VectorXd weights;      // the last iterate
  int iterations = 0;
  bool converged = false;       // the gap reached RelaxationOptions::relative_gap
};
RelaxationBound relaxation_bound(const GramianSurrogate& g, int m, const RelaxationOptions& options = {});

// For one chosen set: its surrogate, the bound, the gap; and the surrogate's
// own greedy set (lazy greedy: on trace it is the optimum).
struct Certificate {
  SurrogateKind kind = SurrogateKind::LogDet;
  int modes = 0;
  double regularization = 0.0;
  Placement chosen;
  double chosen_value = 0.0;
  double bound = 0.0;
  double gap = 0.0;             // bound - chosen_value (>= 0)
  Placement surrogate_greedy;
  double surrogate_greedy_value = 0.0;
  double surrogate_greedy_gap = 0.0;
  int relaxation_iterations = 0;
  bool relaxation_converged = false;
};
Certificate certify(const GramianSurrogate& g, const Placement& chosen, int m, const RelaxationOptions& options = {});

// Spearman's rank correlation (Pearson's on average ranks, ties shared).
double spearman_rank_correlation(const std::vector<double>& x, const std::vector<double>& y);

// How the surrogate orders placements against eq. 40 over the sets of
// `evaluated` (placement, eq. 40; non-finite values left out): Spearman's
// rank correlation of eq. 40 with the negated surrogate, so that both read
// "lower is better" and 1 means the same order. The measure of how far the
// certificate (a bound on the surrogate) speaks for eq. 40.
struct SurrogateRanking {
  long sets = 0;
  double spearman = 0.0;
};
SurrogateRanking surrogate_ranking(const GramianSurrogate& g, const std::vector<std::pair<Placement, double>>& evaluated);

}  // namespace tensegrity::placement
