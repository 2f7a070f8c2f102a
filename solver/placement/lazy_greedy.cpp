#include "solver/placement/lazy_greedy.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace tensegrity::placement {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Placement with(const Placement& s, int c) {
  Placement t = s;
  t.insert(std::upper_bound(t.begin(), t.end(), c), c);
  return t;
}

}  // namespace

SearchResult lazy_greedy_search(int n, int m, EvaluationCache& cache, const LazyGreedyOptions& options,
                                const Progress& progress) {
  validate_problem(n, m);
  if (options.block < 1)
    throw std::invalid_argument("lazy greedy: the block must be at least 1, got " + std::to_string(options.block));
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const long lookups0 = cache.lookups(), evals0 = cache.evaluations();
  SearchResult r;
  r.method = "lazy-greedy";
  ThreadPool pool(options.threads);

  std::vector<double> bound(static_cast<size_t>(n), kInf);  // stale gains: upper bounds on the current ones
  std::vector<char> chosen(static_cast<size_t>(n), 0);
  Placement current;
  double f_current = cache(current);  // the structure without actuators
  for (int k = 1; k <= m; ++k) {
    // Gains f(S) - f(S + c) bound the next steps' only when f(S) is a number.
    const bool usable = std::isfinite(f_current);
    std::vector<char> fresh(static_cast<size_t>(n), 0);
    std::vector<double> value(static_cast<size_t>(n), kInf), gain(static_cast<size_t>(n), -kInf);
    int best = -1;
    std::vector<int> order(static_cast<size_t>(n));
    for (;;) {
      // Stale candidates, largest bound first (ties: lower slot).
      order.clear();
      for (int c = 0; c < n; ++c)
        if (!chosen[c] && !fresh[c]) order.push_back(c);
      if (order.empty()) break;
      std::sort(order.begin(), order.end(), [&](int a, int b) { return bound[a] != bound[b] ? bound[a] > bound[b] : a < b; });
      if (best >= 0 && gain[best] > bound[order[0]]) break;  // no stale candidate can catch up
      const size_t len = std::min(order.size(), static_cast<size_t>(options.block));
      std::vector<Placement> trials(len);
      std::vector<double> values(len);
      for (size_t i = 0; i < len; ++i) trials[i] = with(current, order[i]);
      cache.prefetch(trials);
      pool.parallel_for(static_cast<long>(len), [&](long i) { values[i] = cache(trials[i]); });
      for (size_t i = 0; i < len; ++i) {
        const int c = order[i];
        fresh[c] = 1;
        value[c] = values[i];
        gain[c] = !std::isfinite(values[i]) ? -kInf : usable ? f_current - values[i] : -values[i];
        bound[c] = gain[c];
        if (best < 0 || better(values[i], trials[i], value[best], with(current, best))) best = c;
      }
    }
    current = with(current, best);
    chosen[best] = 1;
    f_current = value[best];
    if (!usable) std::fill(bound.begin(), bound.end(), kInf);  // this step's gains bound nothing
    r.history.push_back({k, cache.evaluations() - evals0, f_current, current, elapsed()});
    if (progress) progress(k, m, f_current);
  }
  r.best = current;
  r.best_objective = f_current;
  finish_result(r, cache, lookups0, evals0, elapsed());
  // The empty placement is the one evaluation plain greedy does not make.
  r.counters.emplace_back("evaluations_saved", greedy_cost(n, m) - (r.evaluations - 1));
  return r;
}

const char* automatic_method(int n, int m, std::uint64_t enumeration_limit) {
  return binomial(n, m) <= enumeration_limit ? "exhaustive" : "greedy-swap";
}

}  // namespace tensegrity::placement
