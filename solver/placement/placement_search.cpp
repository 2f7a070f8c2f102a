#include "solver/placement/placement_search.hpp"

#include "solver/placement/lazy_greedy.hpp"

#include "solver/model/limits.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace tensegrity::placement {

std::string to_string(const Placement& p) {
  std::ostringstream s;
  for (size_t i = 0; i < p.size(); ++i) s << (i ? " " : "") << p[i];
  return s.str();
}

void validate_problem(int candidate_count, int actuator_count) {
  if (candidate_count < 1)
    throw std::invalid_argument("there are no candidate nodes to place actuators on");
  if (actuator_count < 1)
    throw std::invalid_argument("actuator count must be at least 1, got " +
                                std::to_string(actuator_count));
  if (actuator_count > candidate_count)
    throw std::invalid_argument("actuator count " + std::to_string(actuator_count) +
                                " is larger than the " + std::to_string(candidate_count) +
                                " candidate nodes");
}

std::uint64_t binomial(int n, int k) {
  if (k < 0 || n < 0 || k > n) return 0;
  k = std::min(k, n - k);
  unsigned __int128 r = 1;
  for (int i = 1; i <= k; ++i) {
    r = r * static_cast<unsigned>(n - k + i) / static_cast<unsigned>(i);  // exact
    if (r > std::numeric_limits<std::uint64_t>::max())
      return std::numeric_limits<std::uint64_t>::max();
  }
  return static_cast<std::uint64_t>(r);
}

// ---------------------------------------------------------------------------
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

Rng make_rng(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  std::uint64_t s = splitmix64(splitmix64(splitmix64(seed) ^ stream) ^ index);
  return Rng(s);
}

double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

int uniform_int(Rng& rng, int n) {
  // Rejection of the incomplete last block keeps it exactly uniform.
  const std::uint64_t un = static_cast<std::uint64_t>(n);
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                              std::numeric_limits<std::uint64_t>::max() % un;
  std::uint64_t x;
  do x = rng();
  while (x >= limit);
  return static_cast<int>(x % un);
}

Placement random_placement(Rng& rng, int n, int k) {
  // Floyd: for j = n-k .. n-1 pick t in [0, j]; take t, or j if t is taken.
  Placement p;
  p.reserve(k);
  for (int j = n - k; j < n; ++j) {
    int t = uniform_int(rng, j + 1);
    if (std::find(p.begin(), p.end(), t) != p.end()) t = j;
    p.push_back(t);
  }
  std::sort(p.begin(), p.end());
  return p;
}

// ---------------------------------------------------------------------------
ThreadPool::ThreadPool(int threads) : ThreadPool(threads, [](std::function<void()> run) { return std::thread(std::move(run)); }) {}

ThreadPool::ThreadPool(int threads, const ThreadStarter& start) {
  threads = limits::resolve_thread_count(threads, "threads");
  workers_.reserve(static_cast<size_t>(threads - 1));
  for (int t = 1; t < threads; ++t) {
    try {
      workers_.push_back(start([this] { worker_loop(); }));
    } catch (const std::system_error& e) {
      // A process or memory limit: stop and join the workers that did start
      // (only those: waiting for the others would never end), then say so.
      stop_workers();
      throw std::runtime_error("thread pool: could not start worker thread " + std::to_string(t + 1) + " of " +
                               std::to_string(threads) + " (" + e.what() +
                               "); a process or memory limit is in the way: ask for fewer --threads");
    }
  }
}

ThreadPool::~ThreadPool() { stop_workers(); }

void ThreadPool::stop_workers() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& w : workers_)
    if (w.joinable()) w.join();
  workers_.clear();
}

void ThreadPool::run_items() {
  for (;;) {
    const long i = next_.fetch_add(1);
    if (i >= count_) return;
    try {
      (*body_)(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (error_index_ < 0 || i < error_index_) {
        error_index_ = i;
        error_ = std::current_exception();
      }
      // Indices below i were handed out already and still finish, so the
      // lowest failing index is always among those run.
      next_.store(count_);
    }
  }
}

void ThreadPool::worker_loop() {
  std::uint64_t seen = 0;
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait(lock, [&] { return stop_ || round_ != seen; });
    if (stop_) return;
    seen = round_;
    lock.unlock();
    run_items();
    lock.lock();
    if (--busy_ == 0) done_.notify_all();
  }
}

void ThreadPool::parallel_for(long n, const std::function<void(long)>& body) {
  if (n <= 0) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    body_ = &body;
    count_ = n;
    next_.store(0);
    error_index_ = -1;
    error_ = nullptr;
    busy_ = static_cast<int>(workers_.size());
    ++round_;
  }
  wake_.notify_all();
  run_items();
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return busy_ == 0; });
  body_ = nullptr;
  if (error_) {
    auto e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

// ---------------------------------------------------------------------------
std::size_t EvaluationCache::Hash::operator()(const Placement& p) const {
  std::uint64_t h = 0x84222325cbf29ce4ULL;
  for (int v : p) h = splitmix64(h ^ static_cast<std::uint64_t>(v));
  return static_cast<std::size_t>(h);
}

EvaluationCache::EvaluationCache(Objective objective) : objective_(std::move(objective)) {}

std::vector<std::pair<Placement, double>> EvaluationCache::best(int k) {
  std::vector<std::pair<Placement, double>> all;
  for (Shard& s : shards_) {
    std::lock_guard<std::mutex> lock(s.mutex);
    for (const auto& [p, f] : s.map) {
      const double v = f.get();
      if (std::isfinite(v)) all.emplace_back(p, v);
    }
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return better(a.second, a.first, b.second, b.first); });
  if (static_cast<int>(all.size()) > k) all.resize(static_cast<size_t>(std::max(k, 0)));
  return all;
}

double EvaluationCache::operator()(const Placement& p) {
  for (size_t i = 1; i < p.size(); ++i)
    if (p[i - 1] >= p[i])
      throw std::invalid_argument("placement {" + to_string(p) + "} is not sorted and distinct");
  lookups_.fetch_add(1);
  Shard& shard = shards_[(Hash{}(p) >> 56) % kShards];
  std::shared_future<double> result;
  std::promise<double> promise;
  bool mine = false;
  {
    std::lock_guard<std::mutex> lock(shard.mutex);
    auto it = shard.map.find(p);
    if (it != shard.map.end()) {
      result = it->second;
    } else {
      result = promise.get_future().share();
      shard.map.emplace(p, result);
      mine = true;
    }
  }
  if (mine) {
    evaluations_.fetch_add(1);
    try {
      const double v = objective_(p);
      if (std::isnan(v) || v == -std::numeric_limits<double>::infinity())
        throw std::runtime_error("the objective of placement {" + to_string(p) + "} is " +
                                 std::to_string(v));
      promise.set_value(v);
    } catch (...) {
      promise.set_exception(std::current_exception());
    }
  }
  return result.get();
}

void EvaluationCache::prefetch(const std::vector<Placement>& list) {
  if (!batch_ || list.empty()) return;
  std::vector<Placement> todo;
  std::vector<std::promise<double>> promises;
  for (const Placement& p : list) {
    for (size_t i = 1; i < p.size(); ++i)
      if (p[i - 1] >= p[i])
        throw std::invalid_argument("placement {" + to_string(p) + "} is not sorted and distinct");
    Shard& shard = shards_[(Hash{}(p) >> 56) % kShards];
    std::lock_guard<std::mutex> lock(shard.mutex);
    if (shard.map.count(p)) continue;
    promises.emplace_back();
    shard.map.emplace(p, promises.back().get_future().share());
    todo.push_back(p);
  }
  if (todo.empty()) return;
  evaluations_.fetch_add(static_cast<long>(todo.size()));
  try {
    const std::vector<double> values = batch_(todo);
    if (values.size() != todo.size()) throw std::logic_error("EvaluationCache: a batch returned another count of values");
    for (size_t i = 0; i < todo.size(); ++i) {
      const double v = values[i];
      if (std::isnan(v) || v == -std::numeric_limits<double>::infinity())
        throw std::runtime_error("the objective of placement {" + to_string(todo[i]) + "} is " + std::to_string(v));
    }
    for (size_t i = 0; i < todo.size(); ++i) promises[i].set_value(values[i]);
  } catch (...) {
    for (auto& pr : promises) {
      try {
        pr.set_exception(std::current_exception());
      } catch (const std::future_error&) {
      }
    }
    throw;
  }
}

// ---------------------------------------------------------------------------
bool better(double a, const Placement& pa, double b, const Placement& pb) {
  if (pb.empty()) return true;  // nothing yet: even an infeasible placement is a result
  if (a != b) return a < b;
  return pa < pb;
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

long default_block(std::uint64_t total, long block) {
  if (block > 0) return block;
  return static_cast<long>(std::max<std::uint64_t>(1, (total + 149) / 150));
}

// Evaluates `list` (in parallel) in blocks, keeping history after each
// block; the best-so-far follows list order.
void evaluate_in_blocks(const std::vector<Placement>& list, long block, EvaluationCache& cache,
                        ThreadPool& pool, SearchResult& r, long evals0, Clock::time_point t0,
                        const Progress& progress) {
  std::vector<double> values(list.size());
  const long total = static_cast<long>(list.size());
  for (long start = 0; start < total; start += block) {
    const long end = std::min(total, start + block);
    cache.prefetch(std::vector<Placement>(list.begin() + start, list.begin() + end));
    pool.parallel_for(end - start, [&](long k) { values[start + k] = cache(list[start + k]); });
    for (long k = start; k < end; ++k)
      if (better(values[k], list[k], r.best_objective, r.best)) {
        r.best_objective = values[k];
        r.best = list[k];
      }
    r.history.push_back({end, cache.evaluations() - evals0, r.best_objective, r.best,
                         seconds_since(t0)});
    if (progress) progress(end, total, r.best_objective);
  }
}

}  // namespace

void finish_result(SearchResult& r, const EvaluationCache& cache, long lookups0,
                   long evaluations0, double wall_time_s) {
  r.lookups = cache.lookups() - lookups0;
  r.evaluations = cache.evaluations() - evaluations0;
  r.cache_hits = r.lookups - r.evaluations;
  r.wall_time_s = wall_time_s;
  r.convergence_step = r.history.empty() ? 0 : r.history.back().step;
  for (const auto& h : r.history)
    if (h.best_objective == r.best_objective && h.best == r.best) {
      r.convergence_step = h.step;
      break;
    }
}

Placement unrank_combination(int n, int m, std::uint64_t rank) {
  Placement p;
  p.reserve(m);
  int v = 0;
  for (int i = 0; i < m; ++i) {
    for (;; ++v) {
      const std::uint64_t c = binomial(n - v - 1, m - i - 1);
      if (rank < c) break;
      rank -= c;
    }
    p.push_back(v++);
  }
  return p;
}

bool next_combination(Placement& p, int n) {
  const int m = static_cast<int>(p.size());
  int i = m - 1;
  while (i >= 0 && p[i] == n - m + i) --i;
  if (i < 0) return false;
  ++p[i];
  for (int j = i + 1; j < m; ++j) p[j] = p[j - 1] + 1;
  return true;
}

SearchResult exhaustive_search(int n, int m, EvaluationCache& cache,
                               const ExhaustiveOptions& options, const Progress& progress) {
  validate_problem(n, m);
  const std::uint64_t total = binomial(n, m);
  if (total > options.max_evaluations)
    throw std::invalid_argument(
        "exhaustive search over C(" + std::to_string(n) + ", " + std::to_string(m) + ") = " +
        (total == std::numeric_limits<std::uint64_t>::max() ? std::string("more than 2^64")
                                                            : std::to_string(total)) +
        " placements exceeds the limit of " + std::to_string(options.max_evaluations) +
        " evaluations (--max-evaluations)");
  const auto t0 = Clock::now();
  const long lookups0 = cache.lookups(), evals0 = cache.evaluations();
  SearchResult r;
  r.method = "exhaustive";
  ThreadPool pool(options.threads);
  const long block = default_block(total, options.block);
  // Enumerated one block at a time so that memory stays at one block.
  std::vector<Placement> list;
  Placement p = unrank_combination(n, m, 0);
  bool more = true;
  long done = 0;
  while (more) {
    list.clear();
    while (more && static_cast<long>(list.size()) < block) {
      list.push_back(p);
      more = next_combination(p, n);
    }
    std::vector<double> values(list.size());
    cache.prefetch(list);
    pool.parallel_for(static_cast<long>(list.size()),
                      [&](long k) { values[k] = cache(list[k]); });
    for (size_t k = 0; k < list.size(); ++k)
      if (better(values[k], list[k], r.best_objective, r.best)) {
        r.best_objective = values[k];
        r.best = list[k];
      }
    done += static_cast<long>(list.size());
    r.history.push_back({done, cache.evaluations() - evals0, r.best_objective, r.best,
                         seconds_since(t0)});
    if (progress) progress(done, static_cast<long>(total), r.best_objective);
  }
  finish_result(r, cache, lookups0, evals0, seconds_since(t0));
  return r;
}

SearchResult random_search(int n, int m, EvaluationCache& cache, const RandomOptions& options,
                           const Progress& progress) {
  validate_problem(n, m);
  if (options.evaluations < 1)
    throw std::invalid_argument("random search needs at least 1 evaluation, got " +
                                std::to_string(options.evaluations));
  const std::uint64_t total = binomial(n, m);
  const long count = static_cast<long>(
      std::min<std::uint64_t>(total, static_cast<std::uint64_t>(options.evaluations)));
  const auto t0 = Clock::now();
  const long lookups0 = cache.lookups(), evals0 = cache.evaluations();
  SearchResult r;
  r.method = "random";
  Rng rng = make_rng(options.seed, kStreamRandomSearch, 0);
  std::vector<Placement> list;
  list.reserve(count);
  if (static_cast<std::uint64_t>(count) * 2 > total) {
    // Most of the space: shuffle the whole enumeration (Fisher-Yates) rather
    // than wait for rejection sampling to find the last few.
    std::vector<Placement> all;
    all.reserve(total);
    Placement p = unrank_combination(n, m, 0);
    do all.push_back(p);
    while (next_combination(p, n));
    for (long i = static_cast<long>(all.size()) - 1; i > 0; --i)
      std::swap(all[i], all[uniform_int(rng, static_cast<int>(i + 1))]);
    all.resize(count);
    list = std::move(all);
  } else {
    std::set<Placement> seen;
    while (static_cast<long>(list.size()) < count) {
      Placement p = random_placement(rng, n, m);
      if (seen.insert(p).second) list.push_back(std::move(p));
    }
  }
  ThreadPool pool(options.threads);
  evaluate_in_blocks(list, default_block(count, options.block), cache, pool, r, evals0, t0,
                     progress);
  finish_result(r, cache, lookups0, evals0, seconds_since(t0));
  return r;
}

SearchResult greedy_search(int n, int m, EvaluationCache& cache, const GreedyOptions& options,
                           const Progress& progress) {
  validate_problem(n, m);
  const auto t0 = Clock::now();
  const long lookups0 = cache.lookups(), evals0 = cache.evaluations();
  SearchResult r;
  r.method = "greedy";
  ThreadPool pool(options.threads);
  Placement current;
  for (int k = 1; k <= m; ++k) {
    std::vector<Placement> trials;
    for (int c = 0; c < n; ++c) {
      if (std::binary_search(current.begin(), current.end(), c)) continue;
      Placement t = current;
      t.insert(std::upper_bound(t.begin(), t.end(), c), c);
      trials.push_back(std::move(t));
    }
    std::vector<double> values(trials.size());
    cache.prefetch(trials);
    pool.parallel_for(static_cast<long>(trials.size()),
                      [&](long i) { values[i] = cache(trials[i]); });
    size_t best = 0;
    for (size_t i = 1; i < trials.size(); ++i)
      if (better(values[i], trials[i], values[best], trials[best])) best = i;
    current = trials[best];
    r.history.push_back({k, cache.evaluations() - evals0, values[best], current,
                         seconds_since(t0)});
    if (progress) progress(k, m, values[best]);
    if (k == m) {
      r.best = current;
      r.best_objective = values[best];
    }
  }
  finish_result(r, cache, lookups0, evals0, seconds_since(t0));
  return r;
}

long greedy_cost(int n, int m) {
  long c = 0;
  for (int k = 0; k < m; ++k) c += n - k;
  return c;
}

namespace {

// Every one-in-one-out swap of `current` among n slots, in a seeded order.
std::vector<Placement> shuffled_swaps(const Placement& current, int n, Rng& rng) {
  std::vector<Placement> swaps;
  for (size_t out = 0; out < current.size(); ++out)
    for (int in = 0; in < n; ++in) {
      if (std::binary_search(current.begin(), current.end(), in)) continue;
      Placement t = current;
      t.erase(t.begin() + static_cast<long>(out));
      t.insert(std::upper_bound(t.begin(), t.end(), in), in);
      swaps.push_back(std::move(t));
    }
  for (long i = static_cast<long>(swaps.size()) - 1; i > 0; --i)
    std::swap(swaps[i], swaps[uniform_int(rng, static_cast<int>(i + 1))]);
  return swaps;
}

}  // namespace

SearchResult greedy_swap_search(int n, int m, EvaluationCache& cache,
                                const GreedySwapOptions& options, const Progress& progress) {
  validate_problem(n, m);
  const long own_cost = greedy_cost(n, m) + (options.lazy ? 1 : 0);  // lazy: at most greedy's, plus the empty set
  if (options.evaluations < 0 || (options.evaluations > 0 && options.evaluations < own_cost))
    throw std::invalid_argument("greedy-swap: a budget of " + std::to_string(options.evaluations) +
                                " evaluations is below greedy's own " + std::to_string(own_cost));
  if (options.block < 1)
    throw std::invalid_argument("greedy-swap: the block must be at least 1, got " +
                                std::to_string(options.block));
  const auto t0 = Clock::now();
  const long lookups0 = cache.lookups(), evals0 = cache.evaluations();
  SearchResult r;
  if (!options.start.empty()) {
    if (static_cast<int>(options.start.size()) != m)
      throw std::invalid_argument("greedy-swap: the start set has " + std::to_string(options.start.size()) +
                                  " actuators, not " + std::to_string(m));
    for (size_t i = 0; i < options.start.size(); ++i)
      if (options.start[i] < 0 || options.start[i] >= n || (i && options.start[i] <= options.start[i - 1]))
        throw std::invalid_argument("greedy-swap: the start set {" + to_string(options.start) +
                                    "} is not sorted distinct slots");
    r.best = options.start;
    r.best_objective = cache(r.best);
    r.history.push_back({0, cache.evaluations() - evals0, r.best_objective, r.best, seconds_since(t0)});
  } else if (options.lazy) {
    LazyGreedyOptions lo;
    lo.block = options.lazy_block;
    lo.threads = options.threads;
    r = lazy_greedy_search(n, m, cache, lo);
  } else {
    GreedyOptions go;
    go.threads = options.threads;
    r = greedy_search(n, m, cache, go);
  }
  const std::vector<std::pair<std::string, long>> greedy_counters = r.counters;
  r.counters.clear();
  r.method = "greedy-swap";
  for (auto& h : r.history) h.step = h.evaluations;
  ThreadPool pool(options.threads);
  const auto spent = [&] { return cache.evaluations() - evals0; };
  const long budget = options.evaluations > 0 ? options.evaluations : std::numeric_limits<long>::max();
  long improvements = 0, hints = 0;
  r.stop_reason = "local_optimum";
  while (true) {
    Rng rng = make_rng(options.seed, kStreamGreedySwap, static_cast<std::uint64_t>(improvements));
    std::vector<Placement> swaps = shuffled_swaps(r.best, n, rng);
    if (options.order_hint) {
      std::vector<double> hint(swaps.size());
      pool.parallel_for(static_cast<long>(swaps.size()), [&](long k) { hint[k] = options.order_hint(swaps[k]); });
      hints += static_cast<long>(swaps.size());
      std::vector<size_t> order(swaps.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return hint[a] < hint[b]; });
      std::vector<Placement> sorted;
      sorted.reserve(swaps.size());
      for (size_t k : order) sorted.push_back(std::move(swaps[k]));
      swaps = std::move(sorted);
    }
    bool improved = false;
    for (size_t pos = 0; pos < swaps.size() && !improved;) {
      const long left = budget - spent();
      if (left <= 0) break;
      const size_t len = std::min({swaps.size() - pos, static_cast<size_t>(options.block),
                                   static_cast<size_t>(left)});
      std::vector<double> values(len);
      cache.prefetch(std::vector<Placement>(swaps.begin() + static_cast<long>(pos), swaps.begin() + static_cast<long>(pos + len)));
      pool.parallel_for(static_cast<long>(len), [&](long k) { values[k] = cache(swaps[pos + k]); });
      for (size_t k = 0; k < len && !improved; ++k)
        if (values[k] < r.best_objective) {  // strictly: a pass always ends
          r.best_objective = values[k];
          r.best = swaps[pos + k];
          improved = true;
        }
      pos += len;
      r.history.push_back({spent(), spent(), r.best_objective, r.best, seconds_since(t0)});
      if (progress) progress(spent(), options.evaluations > 0 ? options.evaluations : spent(), r.best_objective);
    }
    if (improved) {
      ++improvements;
      continue;
    }
    if (spent() >= budget) r.stop_reason = "budget";
    break;
  }
  finish_result(r, cache, lookups0, evals0, seconds_since(t0));
  r.counters.emplace_back("improving_swaps", improvements);
  if (options.order_hint) r.counters.emplace_back("hint_evaluations", hints);
  for (const auto& c : greedy_counters) r.counters.push_back(c);
  return r;
}

}  // namespace tensegrity::placement
