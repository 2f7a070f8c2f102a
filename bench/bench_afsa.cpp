// Actuator placement speed (docs/performance.md, AFSA section):
// - the paper's AFSA setting on the clustered tower (180 fish, 150
//   generations, 4 actuators) and the exhaustive C(24, 4) = 10626 placements,
//   each with a cold cache, on the real FMPC closed loop;
// - one placement evaluation (one closed-loop run);
// - the search's own overhead on a trivial objective.
#include "solver/placement/afsa.hpp"
#include "solver/placement/placement_problem.hpp"
#include "solver/placement/placement_search.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <memory>

using namespace tensegrity;
using namespace tensegrity::placement;

namespace {

const char* kTower = TENSEGRITY_SOURCE_DIR "/models/clustered_tower.json";

// Built once: loading the model and the plant is not what is measured.
struct Tower {
  Model model;
  std::unique_ptr<PlacementProblem> problem;
};

Tower* tower() {
  static std::unique_ptr<Tower> t = [] {
    std::unique_ptr<Tower> p;
    if (!std::filesystem::exists(kTower)) return p;
    p = std::make_unique<Tower>();
    p->model = load_model(kTower);
    p->problem = std::make_unique<PlacementProblem>(p->model, PlacementObjectiveSpec{});
    return p;
  }();
  return t.get();
}

void BM_TowerPlantSetup(benchmark::State& state) {
  if (!std::filesystem::exists(kTower)) return state.SkipWithError("no models/clustered_tower.json");
  Model model = load_model(kTower);
  for (auto _ : state) {
    PlacementProblem problem(model, PlacementObjectiveSpec{});
    benchmark::DoNotOptimize(problem.candidate_count());
  }
}

void BM_TowerOneEvaluation(benchmark::State& state) {
  Tower* t = tower();
  if (!t) return state.SkipWithError("no models/clustered_tower.json");
  Rng rng = make_rng(1, 99, 0);
  for (auto _ : state) {
    const Placement p = random_placement(rng, t->problem->candidate_count(), 4);
    benchmark::DoNotOptimize((*t->problem)(p));
  }
}

// Arg: threads.
void BM_TowerAfsaPaperSetting(benchmark::State& state) {
  Tower* t = tower();
  if (!t) return state.SkipWithError("no models/clustered_tower.json");
  AfsaOptions o;  // N = 180, MaxGen = 150, the paper's parameters
  o.threads = static_cast<int>(state.range(0));
  long evaluations = 0;
  double best = 0;
  for (auto _ : state) {
    EvaluationCache cache([&](const Placement& p) { return (*t->problem)(p); });
    const SearchResult r = afsa_search(t->problem->candidate_count(), 4, cache, o);
    evaluations = r.evaluations;
    best = r.best_objective;
  }
  state.counters["evaluations"] = static_cast<double>(evaluations);
  state.counters["best_objective"] = best;
}

void BM_TowerExhaustive(benchmark::State& state) {
  Tower* t = tower();
  if (!t) return state.SkipWithError("no models/clustered_tower.json");
  ExhaustiveOptions o;
  o.threads = static_cast<int>(state.range(0));
  long evaluations = 0;
  for (auto _ : state) {
    EvaluationCache cache([&](const Placement& p) { return (*t->problem)(p); });
    evaluations = exhaustive_search(t->problem->candidate_count(), 4, cache, o).evaluations;
  }
  state.counters["evaluations"] = static_cast<double>(evaluations);
}

// The algorithm's own cost: behaviours, neighbour search, cache lookups.
void BM_AfsaOverheadTrivialObjective(benchmark::State& state) {
  AfsaOptions o;
  o.threads = static_cast<int>(state.range(0));
  long lookups = 0;
  for (auto _ : state) {
    EvaluationCache cache([](const Placement& p) {
      double s = 1.0;
      for (int c : p) s += std::abs(c - 11.3);
      return s;
    });
    lookups = afsa_search(24, 4, cache, o).lookups;
  }
  state.counters["lookups"] = static_cast<double>(lookups);
}

}  // namespace

BENCHMARK(BM_TowerPlantSetup)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_TowerOneEvaluation)->Unit(benchmark::kMillisecond);
// CPU = all threads of the process, so that CPU / real time shows the
// parallel speed-up even on a machine shared with other work.
BENCHMARK(BM_TowerAfsaPaperSetting)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)
    ->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_TowerExhaustive)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)
    ->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_AfsaOverheadTrivialObjective)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()->UseRealTime();

BENCHMARK_MAIN();
