// Robust placement, the method that scales and the certificate
// (docs/performance.md "Robust placement and the method that scales").
// Every figure is a counter computed here.
//
// BM_ScalableGreedySwap/LAYERS/SEEDS: 8 actuators among the free nodes of a
//   generated tower (`generate tower --layers LAYERS`), eq. 40 on the FMPC
//   loop. Lazy greedy plus swap passes to a swap local optimum (what
//   `optimize --method greedy-swap` runs), timed alone on its own store of
//   objectives (wall_s, cpu_s); then, sharing one store so that
//   nothing is computed twice, what the other methods find: plain greedy,
//   plain greedy-swap and AFSA (range units, 16 fish, MaxGen 50, stop rule
//   30) for seeds 1 to SEEDS, random search on AFSA's budget. gap = lazy's
//   objective over the best any of them found, minus 1. The Gramian
//   certificate of lazy's set: surrogate, relaxation bound, gap.
// BM_RobustGreedySwap/M/CRITERION/WARM: the bundled tower with its
//   uncertainty block, M training scenarios (built in parallel: build_s), one
//   placement at a time with its scenarios in parallel: lazy greedy on the
//   criterion (0 mean, 1 cvar:0.9, 2 worst), or with WARM = 1 the nominal
//   model's lazy greedy set, then swap passes on the criterion, each pass in
//   ascending order of the nominal eq. 40; wall_s is the whole run, scenarios
//   included. The nominal greedy-swap set for contrast.
// BM_SurrogateRanking: the bundled tower, every C(24, 4) placement: eq. 40
//   (exhaustive) and both surrogates; Spearman's rank correlation of
//   -surrogate against eq. 40 (1: the surrogate orders placements as eq. 40
//   does), where eq. 40's optimum ranks under each surrogate, and the
//   certificate of eq. 40's optimum.
#include "solver/generate/families.hpp"
#include "solver/mechanics/prestress_state.hpp"
#include "solver/placement/afsa.hpp"
#include "solver/placement/gramian_certificate.hpp"
#include "solver/placement/lazy_greedy.hpp"
#include "solver/placement/placement_problem.hpp"
#include "solver/placement/placement_search.hpp"
#include "solver/uncertainty/robust.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

using namespace tensegrity;
using namespace tensegrity::placement;

namespace {

const char* kTower = TENSEGRITY_SOURCE_DIR "/models/clustered_tower.json";

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string ids(const PlacementProblem& p, const Placement& s) {
  std::string out;
  for (const auto& l : p.labels(s)) out += (out.empty() ? "" : " ") + l;
  return out;
}

void report_certificate(benchmark::State& state, const Certificate& c, const std::string& prefix) {
  state.counters[prefix + "_surrogate"] = c.chosen_value;
  state.counters[prefix + "_bound"] = c.bound;
  state.counters[prefix + "_gap"] = c.gap;
  state.counters[prefix + "_greedy_surrogate"] = c.surrogate_greedy_value;
  state.counters[prefix + "_modes"] = c.modes;
  state.counters[prefix + "_fw_iterations"] = c.relaxation_iterations;
}

void BM_ScalableGreedySwap(benchmark::State& state) {
  const int layers = static_cast<int>(state.range(0)), seeds = static_cast<int>(state.range(1));
  constexpr int m = 8;
  generate::TowerParams tp;
  tp.layers = layers;
  const generate::GeneratedModel g = generate::finish_model("tower", generate::tower_family(tp), {}, "tower.json");
  const Model model = parse_model(g.text, "tower.json");
  const PlacementProblem problem(model, PlacementObjectiveSpec{});
  const int n = problem.candidate_count();
  SearchResult lazy;
  double lazy_s = 0.0, lazy_cpu_s = 0.0, best_any = 0.0;
  std::string best_by;
  for (auto _ : state) {
    {
      EvaluationCache own([&](const Placement& p) { return problem(p); });
      GreedySwapOptions o;
      o.lazy = true;
      o.evaluations = 0;  // to a swap local optimum
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      lazy = greedy_swap_search(n, m, own, o);
      lazy_s = seconds_since(t0);
      lazy_cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    }
    std::printf("tower %d layers, %d candidates: lazy greedy-swap %.6g (%s) after %ld evaluations, "
                "%.1f s wall, %.1f s CPU, %s\n",
                layers, n, lazy.best_objective, ids(problem, lazy.best).c_str(),
                lazy.evaluations, lazy_s, lazy_cpu_s, lazy.stop_reason.c_str());
    for (const auto& [name, value] : lazy.counters) std::printf("  %s %ld\n", name.c_str(), value);
    std::fflush(stdout);
    EvaluationCache store([&](const Placement& p) { return problem(p); });
    best_any = lazy.best_objective;
    best_by = "lazy greedy-swap";
    auto consider = [&](const SearchResult& r, const std::string& name) {
      std::printf("  %s: %.6g (%s), %ld evaluations\n", name.c_str(), r.best_objective, ids(problem, r.best).c_str(),
                  r.evaluations);
      std::fflush(stdout);
      if (r.best_objective < best_any) best_any = r.best_objective, best_by = name;
    };
    {
      EvaluationCache c([&](const Placement& p) { return store(p); });
      consider(greedy_search(n, m, c, {}), "greedy");
    }
    for (int seed = 1; seed <= seeds; ++seed) {
      AfsaOptions a;
      a.fish = 16;
      a.generations = 50;
      a.stall_generations = kDefaultStallGenerations;
      a.move_units = MoveUnits::Range;
      a.visual = kRangeVisual;
      a.step = kRangeStep;
      a.seed = static_cast<std::uint64_t>(seed);
      EvaluationCache ca([&](const Placement& p) { return store(p); });
      const SearchResult ra = afsa_search(n, m, ca, a);
      consider(ra, "afsa seed " + std::to_string(seed));
      RandomOptions ro;
      ro.evaluations = ra.evaluations;
      ro.seed = a.seed;
      EvaluationCache cr([&](const Placement& p) { return store(p); });
      consider(random_search(n, m, cr, ro), "random seed " + std::to_string(seed));
      GreedySwapOptions so;
      so.evaluations = std::max(ra.evaluations, greedy_cost(n, m));
      so.seed = a.seed;
      EvaluationCache cs([&](const Placement& p) { return store(p); });
      consider(greedy_swap_search(n, m, cs, so), "plain greedy-swap seed " + std::to_string(seed));
    }
  }
  const GramianSurrogate surrogate(problem.problem(), SurrogateKind::LogDet, m);
  const auto t0 = std::chrono::steady_clock::now();
  const Certificate c = certify(surrogate, lazy.best, m);
  state.counters["certificate_s"] = seconds_since(t0);
  report_certificate(state, c, "logdet");
  state.counters["candidates"] = n;
  state.counters["lazy_objective"] = lazy.best_objective;
  state.counters["lazy_evaluations"] = static_cast<double>(lazy.evaluations);
  state.counters["lazy_wall_s"] = lazy_s;
  state.counters["lazy_cpu_s"] = lazy_cpu_s;
  state.counters["best_any"] = best_any;
  state.counters["gap_to_best_any"] = lazy.best_objective / best_any - 1.0;
  std::printf("best any method: %.6g (%s); lazy greedy-swap is %+.3f %% from it\n", best_any, best_by.c_str(),
              100.0 * (lazy.best_objective / best_any - 1.0));
}

void BM_RobustGreedySwap(benchmark::State& state) {
  const int M = static_cast<int>(state.range(0));
  const char* names[] = {"mean", "cvar:0.9", "worst"};
  const uncertainty::Criterion criterion = uncertainty::parse_criterion(names[state.range(1)]);
  const bool warm = state.range(2) != 0;
  if (!std::filesystem::exists(kTower)) return state.SkipWithError("bundled model missing");
  const Model model = load_model(kTower);
  uncertainty::ScenarioOptions so;
  so.problem = problem_options(model);
  so.prestress = model.analysis.prestress;
  const PlacementProblem problem(prestress_state(model, model.analysis.prestress).model, PlacementObjectiveSpec{});
  const Objective nominal_f = [&](const Placement& p) { return problem(p); };
  std::unique_ptr<uncertainty::ScenarioBank> bank;
  SearchResult robust;
  double wall = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    bank = std::make_unique<uncertainty::ScenarioBank>(model, *model.uncertainty, uncertainty::ScenarioSet::Training,
                                                       M, so);
    // One placement at a time, its scenarios in parallel: no evaluation wasted.
    ThreadPool pool(0);
    EvaluationCache cache(uncertainty::robust_objective(*bank, criterion, &pool));
    GreedySwapOptions o;
    o.lazy = true;
    o.evaluations = 0;
    o.threads = 1;
    o.block = 1;
    o.lazy_block = 1;
    o.order_hint = nominal_f;  // the nominal model's eq. 40
    if (warm) {
      // Warm start: the nominal model's lazy greedy set (M times cheaper per placement).
      EvaluationCache nominal_cache(nominal_f);
      o.start = lazy_greedy_search(problem.candidate_count(), 4, nominal_cache, {}).best;
    }
    robust = greedy_swap_search(problem.candidate_count(), 4, cache, o);
    wall = seconds_since(t0);
  }
  EvaluationCache nc(nominal_f);
  GreedySwapOptions o;
  o.lazy = true;
  o.evaluations = 0;
  const SearchResult nominal = greedy_swap_search(problem.candidate_count(), 4, nc, o);
  const double nominal_rated = uncertainty::criterion_value(criterion, bank->values(nominal.best));
  std::printf("tower, %d scenarios (%d valid), %s%s: robust set %s, %.6g (%ld evaluations, %.1f s, scenarios %.1f s); "
              "nominal greedy-swap set %s: eq. 40 %.6g, %s %.6g\n",
              M, bank->valid_count(), names[state.range(1)], warm ? ", warm start" : "", ids(problem, robust.best).c_str(),
              robust.best_objective, robust.evaluations, wall, bank->build_s(), ids(problem, nominal.best).c_str(),
              nominal.best_objective, names[state.range(1)], nominal_rated);
  state.counters["scenarios_valid"] = bank->valid_count();
  state.counters["build_s"] = bank->build_s();
  state.counters["wall_s"] = wall;
  state.counters["evaluations"] = static_cast<double>(robust.evaluations);
  for (const auto& [name, value] : robust.counters) state.counters[name] = static_cast<double>(value);
  state.counters["robust_objective"] = robust.best_objective;
  state.counters["nominal_set_robust_objective"] = nominal_rated;
  state.counters["same_set_as_nominal"] = robust.best == nominal.best;
}

void BM_SurrogateRanking(benchmark::State& state) {
  if (!std::filesystem::exists(kTower)) return state.SkipWithError("bundled model missing");
  const Model model = load_model(kTower);
  const PlacementProblem problem(model, PlacementObjectiveSpec{});
  const int n = problem.candidate_count(), m = 4;
  std::vector<Placement> sets;
  std::vector<double> eq40, logdet, trace;
  SearchResult exhaustive;
  for (auto _ : state) {
    EvaluationCache cache([&](const Placement& p) { return problem(p); });
    exhaustive = exhaustive_search(n, m, cache, {});
    sets.clear();
    eq40.clear();
    for (const auto& [p, v] : cache.best(static_cast<int>(binomial(n, m)))) {
      sets.push_back(p);
      eq40.push_back(v);
    }
  }
  for (SurrogateKind kind : {SurrogateKind::LogDet, SurrogateKind::Trace}) {
    const GramianSurrogate g(problem.problem(), kind, m);
    std::vector<double> minus;
    for (const Placement& p : sets) minus.push_back(-g.value(p));
    const std::string k = to_string(kind);
    state.counters[k + "_spearman"] = spearman_rank_correlation(minus, eq40);
    // Rank of eq. 40's optimum (sets[0]) under the surrogate (1 = the surrogate's best).
    int rank = 1;
    for (double v : minus) rank += v < minus[0];
    state.counters[k + "_rank_of_eq40_optimum"] = rank;
    const Certificate c = certify(g, exhaustive.best, m);
    report_certificate(state, c, k);
    std::printf("%s: Spearman %.4f over %zu placements; eq. 40's optimum %s ranks %d; surrogate %.6g, bound %.6g, "
                "gap %.4g; the surrogate's greedy set %s gives eq. 40 %.6g\n",
                k.c_str(), spearman_rank_correlation(minus, eq40), sets.size(), ids(problem, exhaustive.best).c_str(),
                rank, c.chosen_value, c.bound, c.gap, ids(problem, c.surrogate_greedy).c_str(),
                problem(c.surrogate_greedy));
  }
  state.counters["eq40_optimum"] = exhaustive.best_objective;
}

}  // namespace

BENCHMARK(BM_ScalableGreedySwap)->Args({96, 0})->Args({96, 2})->Args({24, 0})->Args({24, 3})->Unit(benchmark::kSecond)->Iterations(1)
    ->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_RobustGreedySwap)
    ->Args({200, 1, 0})->Args({200, 1, 1})->Args({200, 0, 0})->Args({200, 0, 1})->Args({200, 2, 0})->Args({200, 2, 1})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_SurrogateRanking)->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();

BENCHMARK_MAIN();
