// Actuator placement as a search over node sets: the shared pieces every
// method uses (placements, a portable seeded RNG, a thread pool, a
// thread-safe evaluation cache) and the baselines AFSA is judged against
// (exhaustive enumeration, random search, greedy one-at-a-time placement).
//
// The search works on candidate SLOTS 0..n-1 (positions in the caller's
// candidate list), never on model node numbers; the caller maps slots to
// nodes. An objective is any pure function of a placement, minimized.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <future>
#include <limits>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

namespace tensegrity::placement {

// Sorted, distinct candidate slots.
using Placement = std::vector<int>;

// Pure: the same placement always gives the same value. Called from several
// threads at once.
using Objective = std::function<double(const Placement&)>;

// done out of total units of work (generations, placements) and the best
// objective so far; called from the searching thread only.
using Progress = std::function<void(long done, long total, double best)>;

// "2 3 17" style text for messages.
std::string to_string(const Placement& p);

// Checks 1 <= count <= candidates; std::invalid_argument naming both.
void validate_problem(int candidate_count, int actuator_count);

// C(n, k), saturating at UINT64_MAX instead of overflowing.
std::uint64_t binomial(int n, int k);

// ---------------------------------------------------------------------------
// Random numbers. std::mt19937_64 is specified bit for bit by the standard;
// the std:: distributions are not (each library maps engine output
// differently), so the few distributions needed are written out here.
// Streams are derived from (seed, stream, index) with splitmix64, so that
// e.g. fish i in generation g always draws the same numbers whichever thread
// runs it.
using Rng = std::mt19937_64;

std::uint64_t splitmix64(std::uint64_t x);
Rng make_rng(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);
// Stream numbers (make_rng's `stream`), fixed so results are reproducible.
inline constexpr std::uint64_t kStreamAfsaInit = 1;
inline constexpr std::uint64_t kStreamAfsaGeneration = 2;  // index = g * N + i
inline constexpr std::uint64_t kStreamRandomSearch = 3;
inline constexpr std::uint64_t kStreamGreedySwap = 4;  // index = improvements so far

double uniform01(Rng& rng);                      // [0, 1), 53 bits
double uniform(Rng& rng, double lo, double hi);  // [lo, hi)
int uniform_int(Rng& rng, int n);                // 0..n-1, exactly uniform
// A uniformly random k-subset of 0..n-1, sorted (Floyd's algorithm).
Placement random_placement(Rng& rng, int n, int k);

// ---------------------------------------------------------------------------
// A fixed set of worker threads running index loops. The calling thread
// works too, so threads = 1 means no extra thread at all.
class ThreadPool {
 public:
  // threads 0: every hardware thread; above limits::max_threads() or below 0:
  // std::invalid_argument. A thread that cannot start (a process limit):
  // std::runtime_error saying so, after the started ones are joined.
  explicit ThreadPool(int threads);
  // Starts each worker through `start` (tests use it to make a start fail).
  using ThreadStarter = std::function<std::thread(std::function<void()>)>;
  ThreadPool(int threads, const ThreadStarter& start);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  // Runs body(i) for i in [0, n), indices handed out one at a time; returns
  // when all are done. If bodies throw, rethrows the exception of the lowest
  // index (so the error seen does not depend on scheduling).
  void parallel_for(long n, const std::function<void(long)>& body);

 private:
  void worker_loop();
  void run_items();
  void stop_workers();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(long)>* body_ = nullptr;
  long count_ = 0;
  std::atomic<long> next_{0};
  int busy_ = 0;
  std::uint64_t round_ = 0;
  bool stop_ = false;
  long error_index_ = -1;
  std::exception_ptr error_;
};

// ---------------------------------------------------------------------------
// Memoized objective. Each distinct placement is computed exactly once even
// when several threads ask for it at the same moment (later askers wait for
// the first), so `evaluations()` is the number of distinct placements asked
// for and does not depend on the thread count or on timing.
class EvaluationCache {
 public:
  explicit EvaluationCache(Objective objective);
  // Looks up or computes; the placement must be sorted and distinct.
  // +infinity is a legal value (an infeasible placement, e.g. a closed loop
  // that diverged) and simply loses every comparison; NaN or -infinity
  // throws std::runtime_error naming the placement.
  double operator()(const Placement& p);
  // Optional: computes many placements at once (e.g. spread over the ranks
  // of an MPI run, solver/distributed/), the values in the order given. The
  // searches hand each parallel block to prefetch() first.
  using Batch = std::function<std::vector<double>(const std::vector<Placement>&)>;
  void set_batch(Batch batch) { batch_ = std::move(batch); }
  bool has_batch() const { return static_cast<bool>(batch_); }
  // Computes through the batch those of `list` not asked for yet, each
  // counted as an evaluation exactly as if it had been asked for (lookups
  // are not counted: the block's own requests come after); a no-op without
  // a batch. Call from one thread, outside the block's parallel loop.
  void prefetch(const std::vector<Placement>& list);
  long lookups() const { return lookups_.load(); }
  long evaluations() const { return evaluations_.load(); }
  long cache_hits() const { return lookups() - evaluations(); }
  // The k lowest-objective placements computed so far (ties: the
  // lexicographically smaller first), finite objectives only. Call when no
  // search is running.
  std::vector<std::pair<Placement, double>> best(int k);

 private:
  struct Hash {
    std::size_t operator()(const Placement& p) const;
  };
  static constexpr int kShards = 16;
  struct Shard {
    std::mutex mutex;
    std::unordered_map<Placement, std::shared_future<double>, Hash> map;
  };
  Objective objective_;
  Batch batch_;
  Shard shards_[kShards];
  std::atomic<long> lookups_{0}, evaluations_{0};
};

// ---------------------------------------------------------------------------
// What every method reports.
struct HistoryPoint {
  long step = 0;          // AFSA generation (0 = initial swarm), greedy
                          // actuator count, or block of evaluations
  long evaluations = 0;   // distinct placements evaluated so far
  double best_objective = std::numeric_limits<double>::infinity();
  Placement best;         // slots of the best placement so far
  double elapsed_s = 0.0; // since the search started
};

struct SearchResult {
  std::string method;
  Placement best;
  double best_objective = std::numeric_limits<double>::infinity();
  std::vector<HistoryPoint> history;
  long evaluations = 0;   // distinct placements this search asked for
  long lookups = 0;       // objective requests, including repeats
  long cache_hits = 0;    // lookups - evaluations
  long convergence_step = 0;  // first history step holding the final best
  double wall_time_s = 0.0;
  // Why the search ended: "complete" (exhaustive: every placement; random:
  // its evaluations; greedy: all actuators placed), AFSA's "max_generations"
  // or "stalled" (afsa.hpp), greedy-swap's "budget" or "local_optimum".
  std::string stop_reason = "complete";
  // Method-specific tallies, e.g. how often each AFSA behaviour moved a fish.
  std::vector<std::pair<std::string, long>> counters;
};

// Best-so-far bookkeeping shared by the methods: lower objective wins, ties
// go to the lexicographically smaller placement, so the answer never depends
// on the order results arrive in. Anything beats the empty placement (no
// result yet), so a search where every run diverged still names one.
bool better(double a, const Placement& pa, double b, const Placement& pb);

// Fills evaluations, lookups, cache_hits (counted from the cache's counters
// at the start, lookups0 and evaluations0), wall time and convergence step.
void finish_result(SearchResult& r, const EvaluationCache& cache, long lookups0,
                   long evaluations0, double wall_time_s);

// Every C(n, m) placement in lexicographic order: the certified optimum.
// Refuses (std::invalid_argument) when C(n, m) > max_evaluations.
// History: best so far after each block of `block` placements in rank order.
struct ExhaustiveOptions {
  std::uint64_t max_evaluations = 5'000'000;
  long block = 0;  // 0: about 150 history points
  int threads = 0;
};
SearchResult exhaustive_search(int n, int m, EvaluationCache& cache,
                               const ExhaustiveOptions& options,
                               const Progress& progress = {});

// Distinct uniformly random placements until `evaluations` distinct ones
// (or all C(n, m)) have been evaluated. Placements are drawn in one seeded
// sequence first and evaluated in parallel afterwards.
struct RandomOptions {
  long evaluations = 1000;
  std::uint64_t seed = 1;
  long block = 0;  // 0: about 150 history points
  int threads = 0;
};
SearchResult random_search(int n, int m, EvaluationCache& cache,
                           const RandomOptions& options,
                           const Progress& progress = {});

// One actuator at a time: each step adds the candidate that makes the
// current set best. n + (n-1) + ... + (n-m+1) evaluations. The objective
// must accept placements of every size 1..m.
struct GreedyOptions {
  int threads = 0;
};
SearchResult greedy_search(int n, int m, EvaluationCache& cache,
                           const GreedyOptions& options,
                           const Progress& progress = {});

// Greedy, then a swap descent on what is left of a budget of distinct
// evaluations: the greedy baseline at the cost of another search. From the
// greedy set, the m (n - m) one-in-one-out swaps are tried in a seeded random
// order, `block` at a time (evaluated in parallel, never past the budget);
// the first improving swap of a block, in that order, becomes the current set
// and a new pass over its swaps starts. Ends when the budget is spent
// (stop_reason "budget") or a whole pass improves nothing ("local_optimum").
// History: one point per greedy step and per block, step = distinct
// evaluations so far. A budget below greedy's own cost: std::invalid_argument.
// With `lazy`, the greedy start is lazy_greedy_search (lazy_greedy.hpp: the
// same set on objectives with shrinking gains, at a fraction of the cost;
// the objective must then accept the empty placement); budget 0 means none:
// swap passes until a swap local optimum (the method that scales, docs/afsa.md).
struct GreedySwapOptions {
  long evaluations = 1000;  // greedy's own included; 0: no budget
  std::uint64_t seed = 1;
  long block = 32;
  int threads = 0;
  bool lazy = false;
  long lazy_block = 4;  // LazyGreedyOptions::block
  // Optional: a pass tries its swaps in ascending order of this cheap
  // stand-in for the objective (ties in the seeded order), so that an
  // improving swap comes early; e.g. the nominal model's objective for a
  // robust search. Not counted in the evaluations ("hint_evaluations").
  Objective order_hint;
  // Optional: start the swap passes from this set instead of a greedy one
  // (e.g. the nominal model's greedy set for a robust search); the history
  // then begins with it.
  Placement start;
};
SearchResult greedy_swap_search(int n, int m, EvaluationCache& cache,
                                const GreedySwapOptions& options,
                                const Progress& progress = {});

// Distinct placements greedy_search evaluates: n + (n-1) + ... + (n-m+1).
long greedy_cost(int n, int m);

// Lexicographic rank -> combination (0-based) and the lexicographic successor.
Placement unrank_combination(int n, int m, std::uint64_t rank);
bool next_combination(Placement& p, int n);  // false after the last

}  // namespace tensegrity::placement
