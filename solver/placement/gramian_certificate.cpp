#include "solver/placement/gramian_certificate.hpp"

#include "solver/dynamics/modal_truncation.hpp"
#include "solver/placement/lazy_greedy.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace tensegrity::placement {

const char* to_string(SurrogateKind k) { return k == SurrogateKind::LogDet ? "logdet" : "trace"; }

SurrogateKind parse_surrogate(const std::string& text) {
  if (text == "logdet") return SurrogateKind::LogDet;
  if (text == "trace") return SurrogateKind::Trace;
  throw std::invalid_argument("'" + text + "' is not a surrogate (logdet or trace)");
}

namespace {

// K solving A_p K + K A_q^T + e2 e2^T = 0 for the oscillators
// A = [0 w; -w -c] in the energy coordinates [w eta, eta'].
Eigen::Matrix2d sylvester_block(double wp, double cp, double wq, double cq) {
  Eigen::Matrix2d Ap, Aq;
  Ap << 0.0, wp, -wp, -cp;
  Aq << 0.0, wq, -wq, -cq;
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  Eigen::Matrix4d L;  // vec(Ap X) + vec(X Aq^T) = (I x Ap + Aq x I) vec(X), column-major vec
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      L.block<2, 2>(2 * i, 2 * j) = I(i, j) * Ap + Aq(i, j) * I;
    }
  Eigen::Vector4d rhs(0.0, 0.0, 0.0, -1.0);
  const Eigen::Vector4d x = L.partialPivLu().solve(rhs);
  Eigen::Matrix2d X;
  X << x[0], x[2], x[1], x[3];
  return X;
}

}  // namespace

GramianSurrogate::GramianSurrogate(const Eigen::VectorXd& omega, const Eigen::VectorXd& damping,
                                   const Eigen::MatrixXd& b, SurrogateKind kind, int actuator_count)
    : kind_(kind), b_(b) {
  build(omega, damping, actuator_count);
}

GramianSurrogate::GramianSurrogate(const ControlProblem& problem, SurrogateKind kind, int actuator_count)
    : kind_(kind) {
  const LinearDynamics& dyn = problem.core().dynamics();
  if (!dyn.modal())
    throw std::invalid_argument("the Gramian surrogate needs a modal linear model (classical damping)");
  const Eigen::VectorXd& w2 = dyn.omega2();
  const Eigen::MatrixXd& Phi = dyn.shapes();
  const Model& model = problem.model();
  const double cutoff =
      cutoff_hz({load_frequency_hz(model), problem.time_step(), problem.options().fmpc.prediction_horizon});
  std::vector<int> order(static_cast<size_t>(w2.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return w2[a] < w2[b]; });
  int k = 0;
  for (int i : order) k += std::sqrt(std::max(w2[i], 0.0)) / (2.0 * M_PI) < cutoff ? 1 : 0;
  k = std::min(std::max(k, kMinModes), static_cast<int>(order.size()));
  const auto [a0, a1] = problem.rayleigh();
  Eigen::VectorXd omega(k), c(k);
  Eigen::MatrixXd shapes(Phi.rows(), k);
  for (int p = 0; p < k; ++p) {
    const int i = order[static_cast<size_t>(p)];
    if (!(w2[i] > 0.0)) throw std::invalid_argument("the Gramian surrogate needs a stable structure (a mode of zero frequency)");
    omega[p] = std::sqrt(w2[i]);
    c[p] = a0 + a1 * w2[i];
    shapes.col(p) = Phi.col(i);
  }
  b_ = shapes.transpose() * Eigen::MatrixXd(problem.core().data().candidate_patterns);
  build(omega, c, actuator_count);
}

void GramianSurrogate::build(const Eigen::VectorXd& omega, const Eigen::VectorXd& c, int actuator_count) {
  const int k = static_cast<int>(omega.size());
  if (b_.rows() != k || c.size() != k) throw std::invalid_argument("Gramian surrogate: sizes disagree");
  for (int p = 0; p < k; ++p)
    if (!(c[p] > 0.0) || !(omega[p] > 0.0))
      throw std::invalid_argument("the Gramian surrogate needs every mode damped (the infinite-horizon Gramian of an "
                                  "undamped mode is unbounded): give the model a damping");
  kernel_.resize(2 * k, 2 * k);
  for (int p = 0; p < k; ++p)
    for (int q = 0; q < k; ++q) kernel_.block<2, 2>(2 * p, 2 * q) = sylvester_block(omega[p], c[p], omega[q], c[q]);
  const int n = candidate_count();
  trace_.resize(n);
  for (int j = 0; j < n; ++j) {
    double t = 0.0;
    for (int p = 0; p < k; ++p) t += b_(p, j) * b_(p, j) * (kernel_(2 * p, 2 * p) + kernel_(2 * p + 1, 2 * p + 1));
    trace_[j] = t;
  }
  const double mean_weight = n > 0 ? static_cast<double>(actuator_count) / n : 0.0;
  eps_ = kLogDetRegularization * mean_weight * trace_.sum() / std::max(2 * k, 1);
  if (!(eps_ > 0.0)) eps_ = kLogDetRegularization;  // no candidate drives any mode
}

double GramianSurrogate::single_trace(int j) const { return trace_[j]; }

Eigen::MatrixXd GramianSurrogate::gramian(const Eigen::VectorXd& w) const {
  const int k = modes();
  const Eigen::MatrixXd P = b_ * w.asDiagonal() * b_.transpose();
  Eigen::MatrixXd W(2 * k, 2 * k);
  for (int q = 0; q < k; ++q)
    for (int p = 0; p < k; ++p) W.block<2, 2>(2 * p, 2 * q) = P(p, q) * kernel_.block<2, 2>(2 * p, 2 * q);
  return 0.5 * (W + W.transpose());  // symmetric to round-off: make it exactly
}

double GramianSurrogate::value(const Eigen::VectorXd& w) const {
  if (kind_ == SurrogateKind::Trace) return trace_.dot(w);
  Eigen::MatrixXd W = gramian(w);
  W.diagonal().array() += eps_;
  const Eigen::LLT<Eigen::MatrixXd> llt(W);
  if (llt.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  return 2.0 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
}

double GramianSurrogate::value(const Placement& slots) const {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(candidate_count());
  for (int s : slots) w[s] = 1.0;
  return value(w);
}

Eigen::VectorXd GramianSurrogate::gradient(const Eigen::VectorXd& w) const {
  if (kind_ == SurrogateKind::Trace) return trace_;
  const int k = modes();
  Eigen::MatrixXd W = gramian(w);
  W.diagonal().array() += eps_;
  const Eigen::MatrixXd X = W.llt().solve(Eigen::MatrixXd::Identity(2 * k, 2 * k));
  // d/dw_j log det = tr(X W_j) = b_j^T Y b_j, Y_pq = sum over the 2 x 2 block of X .* K.
  Eigen::MatrixXd Y(k, k);
  for (int q = 0; q < k; ++q)
    for (int p = 0; p < k; ++p) Y(p, q) = X.block<2, 2>(2 * p, 2 * q).cwiseProduct(kernel_.block<2, 2>(2 * p, 2 * q)).sum();
  return (b_.array() * (Y * b_).array()).colwise().sum().transpose();
}

namespace {

// The vertex of {0 <= w <= 1, sum w = m} maximizing g . w: the m largest entries (ties: lower index).
Eigen::VectorXd top_vertex(const Eigen::VectorXd& g, int m) {
  std::vector<int> idx(static_cast<size_t>(g.size()));
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return g[a] > g[b]; });
  Eigen::VectorXd s = Eigen::VectorXd::Zero(g.size());
  for (int i = 0; i < m; ++i) s[idx[static_cast<size_t>(i)]] = 1.0;
  return s;
}

}  // namespace

namespace {

// Euclidean projection onto {0 <= w <= 1, sum w = m}: w = clamp(v - tau, 0, 1)
// with tau found by bisection (the sum falls as tau grows).
Eigen::VectorXd project(const Eigen::VectorXd& v, int m) {
  double lo = v.minCoeff() - 1.0, hi = v.maxCoeff();
  for (int k = 0; k < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++k) {
    const double tau = 0.5 * (lo + hi);
    ((v.array() - tau).cwiseMax(0.0).cwiseMin(1.0).sum() > m ? lo : hi) = tau;
  }
  return (v.array() - 0.5 * (lo + hi)).cwiseMax(0.0).cwiseMin(1.0).matrix();
}

}  // namespace

RelaxationBound relaxation_bound(const GramianSurrogate& g, int m, const RelaxationOptions& options) {
  const int n = g.candidate_count();
  validate_problem(n, m);
  RelaxationBound out;
  Eigen::VectorXd w = Eigen::VectorXd::Constant(n, static_cast<double>(m) / n);
  out.bound = std::numeric_limits<double>::infinity();
  if (g.kind() == SurrogateKind::Trace) {
    // Linear: the maximum over the polytope is at the vertex of the m largest.
    const Eigen::VectorXd s = top_vertex(g.gradient(w), m);
    out.bound = out.relaxed_value = g.value(s);
    out.weights = s;
    out.converged = true;
    return out;
  }
  // Projected gradient ascent with Armijo backtracking; at every iterate the
  // Frank-Wolfe gap certifies: for concave g, max g <= g(w) + grad . (s - w).
  double value = g.value(w), step = 0.0;
  for (int it = 0; it < options.max_iterations; ++it) {
    const Eigen::VectorXd grad = g.gradient(w);
    const double gap = std::max(grad.dot(top_vertex(grad, m) - w), 0.0);
    out.bound = std::min(out.bound, value + gap);
    out.relaxed_value = value;
    out.iterations = it + 1;
    if (gap <= options.relative_gap * std::max(1.0, std::abs(value))) {
      out.converged = true;
      break;
    }
    if (step == 0.0) step = 1.0 / std::max(grad.cwiseAbs().maxCoeff(), 1e-300);
    step *= 2.0;
    for (int k = 0; k < options.line_search_steps; ++k, step *= 0.5) {
      const Eigen::VectorXd next = project(w + step * grad, m);
      const Eigen::VectorXd d = next - w;
      const double v = g.value(next);
      if (v >= value + grad.dot(d) - d.squaredNorm() / (2.0 * step)) {
        w = next;
        value = v;
        break;
      }
    }
  }
  out.weights = w;
  return out;
}

Certificate certify(const GramianSurrogate& g, const Placement& chosen, int m, const RelaxationOptions& options) {
  Certificate c;
  c.kind = g.kind();
  c.modes = g.modes();
  c.regularization = g.regularization();
  c.chosen = chosen;
  c.chosen_value = g.value(chosen);
  const RelaxationBound b = relaxation_bound(g, m, options);
  c.bound = b.bound;
  c.relaxation_iterations = b.iterations;
  c.relaxation_converged = b.converged;
  EvaluationCache cache([&g](const Placement& p) { return -g.value(p); });  // the searches minimize
  LazyGreedyOptions lo;
  lo.threads = 1;
  const SearchResult r = lazy_greedy_search(g.candidate_count(), m, cache, lo);
  c.surrogate_greedy = r.best;
  c.surrogate_greedy_value = -r.best_objective;
  c.gap = c.bound - c.chosen_value;
  c.surrogate_greedy_gap = c.bound - c.surrogate_greedy_value;
  return c;
}

namespace {

std::vector<double> average_ranks(const std::vector<double>& x) {
  std::vector<size_t> idx(x.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return x[a] < x[b]; });
  std::vector<double> r(x.size());
  for (size_t i = 0; i < idx.size();) {
    size_t j = i;
    while (j + 1 < idx.size() && x[idx[j + 1]] == x[idx[i]]) ++j;
    const double rank = 0.5 * static_cast<double>(i + j) + 1.0;
    for (size_t k = i; k <= j; ++k) r[idx[k]] = rank;
    i = j + 1;
  }
  return r;
}

}  // namespace

double spearman_rank_correlation(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) throw std::invalid_argument("rank correlation: needs two equal lists of 2 or more");
  const std::vector<double> rx = average_ranks(x), ry = average_ranks(y);
  const double n = static_cast<double>(x.size()), mean = (n + 1.0) / 2.0;
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxy += (rx[i] - mean) * (ry[i] - mean);
    sxx += (rx[i] - mean) * (rx[i] - mean);
    syy += (ry[i] - mean) * (ry[i] - mean);
  }
  return sxx > 0.0 && syy > 0.0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

SurrogateRanking surrogate_ranking(const GramianSurrogate& g, const std::vector<std::pair<Placement, double>>& evaluated) {
  std::vector<double> objective, negated_surrogate;
  for (const auto& [slots, value] : evaluated) {
    if (!std::isfinite(value)) continue;
    objective.push_back(value);
    negated_surrogate.push_back(-g.value(slots));
  }
  SurrogateRanking r;
  r.sets = static_cast<long>(objective.size());
  r.spearman = spearman_rank_correlation(objective, negated_surrogate);
  return r;
}

}  // namespace tensegrity::placement
