// Placement search beyond exhaustive reach, and the evidence behind AFSA's
// stop rule (docs/afsa.md "Stop rule", docs/performance.md "Placement search
// at scale"). Every figure is a counter computed here.
//
// BM_StallEvidence/MODEL: the paper's setting (N = 180, MaxGen = 150, 4
//   actuators) for 20 seeds with the stop rule off; from each run's
//   per-generation bulletin: the generation of its last change, the longest
//   wait that still ended in a change, and for several N what stopping after
//   N unchanged generations would have kept (same best in how many seeds) and
//   cost (generations, share of the evaluations). A stopped run is a prefix
//   of the fixed-budget one (afsa.hpp), so one run per seed answers every N.
//   The seeds share one store of computed objectives (the objective is pure),
//   so the 20 runs cost little more than the C(24, 4) placements once.
// BM_ScaleTower/LAYERS/SEEDS/FISH/MAXGEN/UNITS/CONTRAST: 8 actuators among
//   the free nodes of a generated tower (`generate tower --layers LAYERS`;
//   above 600 free DOFs on the truncated modal path), eq. 40 on the FMPC
//   loop. Per seed: AFSA (FISH fish, MAXGEN generations, stop rule on, moves
//   in UNITS: 0 the paper's slots, Visual 1 and Step 2; 1 range units,
//   kRangeVisual and kRangeStep) sets the budget, its distinct evaluations;
//   random search spends the same budget and greedy-then-swap-descent the
//   larger of it and greedy's own cost; plain greedy its own. With CONTRAST =
//   1 the same seed also runs AFSA in the other units (its objective and
//   evaluations only). Median, min and max of the objective over the seeds,
//   and in how many seeds AFSA won.
#include "solver/generate/families.hpp"
#include "solver/placement/afsa.hpp"
#include "solver/placement/placement_problem.hpp"
#include "solver/placement/placement_search.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

using namespace tensegrity;
using namespace tensegrity::placement;

namespace {

const char* kModels[] = {TENSEGRITY_SOURCE_DIR "/models/clustered_tower.json",
                         TENSEGRITY_SOURCE_DIR "/models/clustered_beam.json"};
constexpr int kEvidenceSeeds = 20;
const int kStallCandidates[] = {5, 10, 20, 30, 50, 75, 100};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

bool same_bulletin(const HistoryPoint& a, const HistoryPoint& b) {
  return a.best_objective == b.best_objective && a.best == b.best;
}

// Where the rule with N stops the fixed-budget run `full`: the first
// generation whose bulletin is that of N generations before, else the last.
long stop_generation(const SearchResult& full, int N) {
  const long last = full.history.back().step;
  for (long g = N; g < last; ++g)
    if (same_bulletin(full.history[g], full.history[g - N])) return g;
  return last;
}

// The longest run of unchanged generations that ended in a change.
long longest_productive_wait(const SearchResult& full) {
  long longest = 0, since = 0;
  for (size_t g = 1; g < full.history.size(); ++g) {
    if (same_bulletin(full.history[g], full.history[g - 1])) {
      ++since;
    } else {
      longest = std::max(longest, since);
      since = 0;
    }
  }
  return longest;
}

void BM_StallEvidence(benchmark::State& state) {
  const char* path = kModels[state.range(0)];
  if (!std::filesystem::exists(path)) return state.SkipWithError("bundled model missing");
  const Model model = load_model(path);
  const PlacementProblem problem(model, PlacementObjectiveSpec{});
  const int n = problem.candidate_count();
  std::vector<SearchResult> runs;
  EvaluationCache store([&](const Placement& p) { return problem(p); });
  for (auto _ : state) {
    runs.clear();
    for (int seed = 1; seed <= kEvidenceSeeds; ++seed) {
      EvaluationCache cache([&](const Placement& p) { return store(p); });
      AfsaOptions o;  // the paper's setting, stop rule off
      o.seed = static_cast<std::uint64_t>(seed);
      runs.push_back(afsa_search(n, 4, cache, o));
    }
  }
  std::vector<double> last, wait;
  for (const auto& r : runs) {
    last.push_back(static_cast<double>(r.convergence_step));
    wait.push_back(static_cast<double>(longest_productive_wait(r)));
  }
  // The best of everything the 20 runs evaluated: the certified optimum when
  // together they covered all C(n, 4) placements (store_covers_space = 1).
  const double optimum = store.best(1).front().second;
  const auto hits = [&](const std::vector<HistoryPoint>& at) {
    int h = 0;
    for (const auto& p : at) h += p.best_objective == optimum;
    return h;
  };
  std::vector<HistoryPoint> finals;
  for (const auto& r : runs) finals.push_back(r.history.back());
  state.counters["candidates"] = n;
  state.counters["store_covers_space"] =
      static_cast<std::uint64_t>(store.evaluations()) == binomial(n, 4);
  state.counters["best_known"] = optimum;
  state.counters["fixed_budget_hits"] = hits(finals);
  state.counters["last_change_median"] = median(last);
  state.counters["last_change_max"] = *std::max_element(last.begin(), last.end());
  state.counters["productive_wait_median"] = median(wait);
  state.counters["productive_wait_max"] = *std::max_element(wait.begin(), wait.end());
  for (int N : kStallCandidates) {
    int same = 0;
    double generations = 0.0, share = 0.0, gap = 0.0;
    std::vector<HistoryPoint> stops;
    for (const auto& r : runs) {
      const long g = stop_generation(r, N);
      stops.push_back(r.history[g]);
      gap = std::max(gap, r.history[g].best_objective / optimum - 1.0);
      if (same_bulletin(r.history[g], r.history.back())) ++same;
      generations += static_cast<double>(g) / kEvidenceSeeds;
      share += static_cast<double>(r.history[g].evaluations) / r.evaluations / kEvidenceSeeds;
    }
    const std::string k = "N" + std::to_string(N);
    state.counters[k + "_same_best"] = same;
    state.counters[k + "_generations"] = generations;
    state.counters[k + "_eval_share"] = share;
    state.counters[k + "_hits"] = hits(stops);
    state.counters[k + "_gap_max"] = gap;
  }
  std::printf("%s: %d seeds, %d candidates; per seed (last change, longest productive wait, "
              "evaluations, final gap to the best known):", path, kEvidenceSeeds, n);
  for (const auto& r : runs)
    std::printf(" (%ld, %ld, %ld, %+.3g)", r.convergence_step, longest_productive_wait(r), r.evaluations,
                r.best_objective / optimum - 1.0);
  std::printf("\n");
}

struct Scale {
  Model model;
  std::unique_ptr<PlacementProblem> problem;
};

Scale& tower(int layers) {
  static std::unique_ptr<Scale> s;
  static int built = -1;
  if (built != layers) {
    generate::TowerParams p;
    p.layers = layers;
    const generate::GeneratedModel g =
        generate::finish_model("tower", generate::tower_family(p), {}, "tower.json");
    s = std::make_unique<Scale>();
    s->model = parse_model(g.text, "tower.json");
    s->problem = std::make_unique<PlacementProblem>(s->model, PlacementObjectiveSpec{});
    built = layers;
  }
  return *s;
}

struct Spread {
  std::vector<double> v;
  void report(benchmark::State& state, const std::string& name) const {
    state.counters[name + "_median"] = median(v);
    state.counters[name + "_min"] = *std::min_element(v.begin(), v.end());
    state.counters[name + "_max"] = *std::max_element(v.begin(), v.end());
  }
};

AfsaOptions scale_afsa(int fish, int max_gen, bool range_units, int seed) {
  AfsaOptions o;
  o.fish = fish;
  o.generations = max_gen;
  o.stall_generations = kDefaultStallGenerations;
  o.seed = static_cast<std::uint64_t>(seed);
  if (range_units) {
    o.move_units = MoveUnits::Range;
    o.visual = kRangeVisual;
    o.step = kRangeStep;
  }
  return o;
}

// Args: layers, seeds, fish, generations, units (0 slots, 1 range), contrast.
void BM_ScaleTower(benchmark::State& state) {
  const int layers = static_cast<int>(state.range(0)), seeds = static_cast<int>(state.range(1));
  const int fish = static_cast<int>(state.range(2)), max_gen = static_cast<int>(state.range(3));
  const bool range_units = state.range(4) != 0, contrast = state.range(5) != 0;
  constexpr int m = 8;
  Scale& t = tower(layers);
  const int n = t.problem->candidate_count();
  Spread afsa, random, swap, budget, generations, other;
  double greedy = 0.0;
  int beats_random = 0, beats_swap = 0;
  for (auto _ : state) {
    EvaluationCache store([&](const Placement& p) { return (*t.problem)(p); });
    auto counted = [&] { return EvaluationCache([&](const Placement& p) { return store(p); }); };
    afsa = random = swap = budget = generations = other = {};
    beats_random = beats_swap = 0;
    {
      EvaluationCache c = counted();
      greedy = greedy_search(n, m, c, {}).best_objective;
    }
    for (int seed = 1; seed <= seeds; ++seed) {
      const AfsaOptions o = scale_afsa(fish, max_gen, range_units, seed);
      EvaluationCache ca = counted(), cr = counted(), cs = counted();
      const SearchResult a = afsa_search(n, m, ca, o);
      RandomOptions ro;
      ro.evaluations = a.evaluations;
      ro.seed = o.seed;
      const SearchResult r = random_search(n, m, cr, ro);
      GreedySwapOptions so;
      so.evaluations = std::max(a.evaluations, greedy_cost(n, m));
      so.seed = o.seed;
      const SearchResult s = greedy_swap_search(n, m, cs, so);
      afsa.v.push_back(a.best_objective);
      random.v.push_back(r.best_objective);
      swap.v.push_back(s.best_objective);
      budget.v.push_back(static_cast<double>(a.evaluations));
      generations.v.push_back(static_cast<double>(a.history.back().step));
      beats_random += a.best_objective < r.best_objective;
      beats_swap += a.best_objective < s.best_objective;
      std::printf("tower %d layers, %d candidates, seed %d: afsa (%s units) %.6g (%ld evaluations, %ld "
                  "generations, %s), random %.6g (%ld), greedy-swap %.6g (%ld, %s)",
                  layers, n, seed, afsa_move_units_name(o.move_units), a.best_objective, a.evaluations,
                  a.history.back().step, a.stop_reason.c_str(), r.best_objective, r.evaluations,
                  s.best_objective, s.evaluations, s.stop_reason.c_str());
      if (contrast) {
        EvaluationCache cc = counted();
        const SearchResult c = afsa_search(n, m, cc, scale_afsa(fish, max_gen, !range_units, seed));
        other.v.push_back(c.best_objective);
        std::printf(", afsa in %s units %.6g (%ld)", range_units ? "slot" : "range", c.best_objective,
                    c.evaluations);
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  }
  state.counters["candidates"] = n;
  state.counters["greedy"] = greedy;
  state.counters["greedy_evaluations"] = static_cast<double>(greedy_cost(n, m));
  afsa.report(state, "afsa");
  random.report(state, "random");
  swap.report(state, "greedy_swap");
  budget.report(state, "budget");
  generations.report(state, "afsa_generations");
  if (contrast) other.report(state, range_units ? "afsa_slots" : "afsa_range");
  state.counters["afsa_beats_random"] = beats_random;
  state.counters["afsa_beats_greedy_swap"] = beats_swap;
}

}  // namespace

BENCHMARK(BM_StallEvidence)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1)
    ->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_ScaleTower)
    ->Args({10, 5, 8, 30, 1, 1})
    ->Args({24, 5, 8, 30, 1, 1})
    ->Args({96, 3, 16, 50, 1, 0})
    ->Unit(benchmark::kSecond)->Iterations(1)
    ->MeasureProcessCPUTime()->UseRealTime();

BENCHMARK_MAIN();
