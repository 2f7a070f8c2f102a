// The Gramian surrogate and its relaxation bound against independent truth:
// the Lyapunov equation, brute force over every set, the surrogate's
// monotonicity and submodularity, greedy's exactness on the modular one.
#include "solver/placement/gramian_certificate.hpp"
#include "solver/placement/lazy_greedy.hpp"
#include "uncertainty/fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace tensegrity;
using namespace tensegrity::placement;
using tensegrity::testing::braced_column;
using tensegrity::testing::load_json;

namespace {

// Modal data of a made-up structure: k damped modes, n candidates.
struct Modal {
  Eigen::VectorXd omega, c;
  Eigen::MatrixXd b;
};
Modal random_modal(int k, int n, std::uint64_t seed) {
  Rng rng = make_rng(seed, 77, 0);
  Modal m{Eigen::VectorXd(k), Eigen::VectorXd(k), Eigen::MatrixXd(k, n)};
  for (int p = 0; p < k; ++p) {
    m.omega[p] = 1.0 + 3.0 * p + uniform(rng, 0.0, 1.0);
    m.c[p] = 2.0 * uniform(rng, 0.01, 0.1) * m.omega[p];
  }
  for (int p = 0; p < k; ++p)
    for (int j = 0; j < n; ++j) m.b(p, j) = uniform(rng, -1.0, 1.0);
  return m;
}

// Every set of m out of n, with its surrogate value.
std::vector<std::pair<Placement, double>> enumerate(const GramianSurrogate& g, int m) {
  std::vector<std::pair<Placement, double>> out;
  Placement p = unrank_combination(g.candidate_count(), m, 0);
  do out.emplace_back(p, g.value(p));
  while (next_combination(p, g.candidate_count()));
  return out;
}

ControlProblem column_problem() {
  const Model m = load_json(braced_column());
  return ControlProblem(m, problem_options(m));
}

}  // namespace

TEST(GramianSurrogate, EachActuatorsGramianSolvesTheLyapunovEquation) {
  const Modal md = random_modal(4, 6, 1);
  const GramianSurrogate g(md.omega, md.c, md.b, SurrogateKind::LogDet, 2);
  const int k = 4, d = 8;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(d, d);
  for (int p = 0; p < k; ++p) A.block<2, 2>(2 * p, 2 * p) << 0.0, md.omega[p], -md.omega[p], -md.c[p];
  for (int j = 0; j < 6; ++j) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(6);
    w[j] = 1.0;
    const Eigen::MatrixXd W = g.gramian(w);
    Eigen::VectorXd B = Eigen::VectorXd::Zero(d);
    for (int p = 0; p < k; ++p) B[2 * p + 1] = md.b(p, j);
    const Eigen::MatrixXd residual = A * W + W * A.transpose() + B * B.transpose();
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-12 * W.cwiseAbs().maxCoeff()) << j;
    // One mode alone: its energy Gramian is b^2 / (2 c) on both coordinates.
    EXPECT_NEAR(W(0, 0), md.b(0, j) * md.b(0, j) / (2.0 * md.c[0]), 1e-12 * W(0, 0));
    EXPECT_NEAR(W(1, 1), W(0, 0), 1e-12 * W(0, 0));
    EXPECT_NEAR(g.single_trace(j), W.trace(), 1e-12 * W.trace());
  }
}

TEST(GramianSurrogate, LogDetIsMonotoneAndSubmodular) {
  const Modal md = random_modal(5, 9, 2);
  const GramianSurrogate g(md.omega, md.c, md.b, SurrogateKind::LogDet, 3);
  Rng rng = make_rng(5, 1, 0);
  for (int trial = 0; trial < 200; ++trial) {
    const Placement T = random_placement(rng, 9, 4);
    Placement S;
    for (int t : T)
      if (uniform01(rng) < 0.5) S.push_back(t);
    int c = uniform_int(rng, 9);
    while (std::binary_search(T.begin(), T.end(), c)) c = uniform_int(rng, 9);
    auto plus = [&](Placement p) {
      p.insert(std::upper_bound(p.begin(), p.end(), c), c);
      return p;
    };
    const double gain_S = g.value(plus(S)) - g.value(S), gain_T = g.value(plus(T)) - g.value(T);
    EXPECT_GE(gain_S, -1e-9);
    EXPECT_GE(gain_S, gain_T - 1e-9);
  }
}

TEST(RelaxationBound, NeverBelowTheBestEnumeratedSurrogate) {
  for (std::uint64_t seed : {3u, 4u, 5u, 6u})
    for (int m : {1, 2, 4}) {
      const Modal md = random_modal(4, 10, seed);
      for (SurrogateKind kind : {SurrogateKind::LogDet, SurrogateKind::Trace}) {
        const GramianSurrogate g(md.omega, md.c, md.b, kind, m);
        double best = -std::numeric_limits<double>::infinity();
        for (const auto& [p, v] : enumerate(g, m)) best = std::max(best, v);
        const RelaxationBound b = relaxation_bound(g, m);
        EXPECT_GE(b.bound, best - 1e-9 * std::abs(best)) << seed << " " << m << " " << to_string(kind);
        EXPECT_GE(b.bound, b.relaxed_value);
        EXPECT_TRUE(b.converged);
      }
    }
}

TEST(RelaxationBound, HoldsOnAStructure) {
  const ControlProblem problem = column_problem();
  const int m = 3;
  const GramianSurrogate g(problem, SurrogateKind::LogDet, m);
  EXPECT_EQ(g.candidate_count(), 12);
  EXPECT_GE(g.modes(), kMinModes);
  double best = -std::numeric_limits<double>::infinity();
  for (const auto& [p, v] : enumerate(g, m)) best = std::max(best, v);
  const Certificate c = certify(g, {0, 5, 9}, m);
  EXPECT_GE(c.bound, best - 1e-9 * std::abs(best));
  EXPECT_GE(c.gap, 0.0);
  EXPECT_EQ(c.chosen_value, g.value(Placement{0, 5, 9}));
  // Submodular and monotone: lazy greedy is plain greedy on it.
  EvaluationCache lazy([&g](const Placement& p) { return -g.value(p); });
  EvaluationCache plain([&g](const Placement& p) { return -g.value(p); });
  EXPECT_EQ(lazy_greedy_search(12, m, lazy, {}).best, greedy_search(12, m, plain, {}).best);
  EXPECT_EQ(c.surrogate_greedy, greedy_search(12, m, plain, {}).best);
}

TEST(RelaxationBound, GreedyIsExactOnTheModularSurrogate) {
  for (std::uint64_t seed : {7u, 8u, 9u}) {
    const Modal md = random_modal(3, 11, seed);
    const GramianSurrogate g(md.omega, md.c, md.b, SurrogateKind::Trace, 4);
    Placement best_set;
    double best = -std::numeric_limits<double>::infinity();
    for (const auto& [p, v] : enumerate(g, 4))
      if (v > best) best = v, best_set = p;
    const Certificate c = certify(g, best_set, 4);
    EXPECT_EQ(c.surrogate_greedy, best_set);
    EXPECT_NEAR(c.surrogate_greedy_value, best, 1e-12 * best);
    EXPECT_NEAR(c.bound, best, 1e-12 * best);  // the LP relaxation of a linear objective is tight
    EXPECT_NEAR(c.surrogate_greedy_gap, 0.0, 1e-12 * best);
  }
}

TEST(RelaxationBound, RefusesUndampedModes) {
  Modal md = random_modal(3, 4, 1);
  md.c[1] = 0.0;
  EXPECT_THROW(GramianSurrogate(md.omega, md.c, md.b, SurrogateKind::LogDet, 2), std::invalid_argument);
}

TEST(RankCorrelation, AverageRanksForTies) {
  EXPECT_DOUBLE_EQ(spearman_rank_correlation({1, 2, 3, 4}, {10, 20, 30, 40}), 1.0);
  EXPECT_DOUBLE_EQ(spearman_rank_correlation({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
  // Ranks (1, 2.5, 2.5, 4) and (1, 3, 2, 4): 4.5 / sqrt(4.5 x 5).
  EXPECT_NEAR(spearman_rank_correlation({1, 2, 2, 3}, {1, 3, 2, 4}), 4.5 / std::sqrt(22.5), 1e-15);
  EXPECT_THROW(spearman_rank_correlation({1}, {1}), std::invalid_argument);
}

TEST(SurrogateRanking, OrdersEqFortyAgainstTheNegatedSurrogate) {
  const Modal md = random_modal(4, 7, 5);
  const GramianSurrogate g(md.omega, md.c, md.b, SurrogateKind::LogDet, 3);
  const auto sets = enumerate(g, 3);
  // eq. 40 falling as the surrogate rises (any decreasing map): the same order.
  std::vector<std::pair<Placement, double>> aligned, opposed;
  for (const auto& [p, v] : sets) {
    aligned.emplace_back(p, std::exp(-v));
    opposed.emplace_back(p, v * v * v + 10.0 * v);  // increasing in v
  }
  const SurrogateRanking a = surrogate_ranking(g, aligned), o = surrogate_ranking(g, opposed);
  EXPECT_EQ(a.sets, static_cast<long>(sets.size()));
  EXPECT_NEAR(a.spearman, 1.0, 1e-12);
  EXPECT_NEAR(o.spearman, -1.0, 1e-12);
  // A diverged closed loop (+infinity) is left out, not ranked.
  aligned.front().second = std::numeric_limits<double>::infinity();
  const SurrogateRanking d = surrogate_ranking(g, aligned);
  EXPECT_EQ(d.sets, static_cast<long>(sets.size()) - 1);
  EXPECT_NEAR(d.spearman, 1.0, 1e-12);
  // Against a brute-force Spearman of an unrelated objective.
  std::vector<std::pair<Placement, double>> other;
  std::vector<double> x, y;
  for (size_t i = 0; i < sets.size(); ++i) {
    const double f = std::sin(3.7 * static_cast<double>(i)) + 0.01 * sets[i].second;
    other.emplace_back(sets[i].first, f);
    x.push_back(f);
    y.push_back(-sets[i].second);
  }
  EXPECT_DOUBLE_EQ(surrogate_ranking(g, other).spearman, spearman_rank_correlation(x, y));
}
