#include "solver/placement/afsa.hpp"
#include "solver/model/limits.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tensegrity::placement {

void validate(const AfsaOptions& o) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("AFSA: " + what); };
  if (o.fish < 1 || o.fish > limits::kMaxFish)
    bad("the number of fish must be 1 to " + std::to_string(limits::kMaxFish) + ", got " + std::to_string(o.fish));
  if (o.generations < 0 || o.generations > limits::kMaxGenerations)
    bad("the number of generations must be 0 to " + std::to_string(limits::kMaxGenerations) + ", got " +
        std::to_string(o.generations));
  if (o.try_number < 1 || o.try_number > limits::kMaxTryNumber)
    bad("Try_number must be 1 to " + std::to_string(limits::kMaxTryNumber) + ", got " + std::to_string(o.try_number));
  if (!(o.step > 0.0) || !std::isfinite(o.step))
    bad("Step must be a positive number, got " + std::to_string(o.step));
  if (!(o.visual > 0.0) || !std::isfinite(o.visual))
    bad("Visual must be a positive number, got " + std::to_string(o.visual));
  if (!(o.delta > 0.0) || !std::isfinite(o.delta))
    bad("Delta must be a positive number, got " + std::to_string(o.delta));
  if (o.move_units == MoveUnits::Range && (o.step > 1.0 || o.visual > 1.0))
    bad("in range units Visual and Step are fractions of the candidate range, at most 1, got Visual " +
        std::to_string(o.visual) + " and Step " + std::to_string(o.step));
  if (o.stall_generations < 0)
    bad("the stall generations must not be negative (0 is off), got " +
        std::to_string(o.stall_generations));
}

AfsaOptions in_slot_units(const AfsaOptions& o, int n) {
  AfsaOptions s = o;
  if (o.move_units == MoveUnits::Range) {
    const double range = std::max(n - 1, 1);
    s.visual = o.visual * range;
    s.step = o.step * range;
    s.move_units = MoveUnits::Slots;
  }
  return s;
}


const char* to_string(Behaviour b) {
  switch (b) {
    case Behaviour::Random: return "random";
    case Behaviour::Foraging: return "foraging";
    case Behaviour::Swarming: return "swarming";
    case Behaviour::Following: return "following";
  }
  return "?";
}

Placement decode(const Position& x, int n) {
  Position v = x;
  std::sort(v.begin(), v.end());
  std::vector<char> used(n, 0);
  Placement out;
  out.reserve(v.size());
  for (double c : v) {
    c = std::clamp(c, 0.0, static_cast<double>(n - 1));
    int r = std::clamp(static_cast<int>(std::floor(c + 0.5)), 0, n - 1);
    if (used[r]) {
      // Repair a duplicate: the free slot nearest the coordinate, ties up.
      int best = -1;
      for (int s = 0; s < n; ++s) {
        if (used[s]) continue;
        if (best < 0 || std::abs(s - c) <= std::abs(best - c)) best = s;
      }
      r = best;
    }
    used[r] = 1;
    out.push_back(r);
  }
  std::sort(out.begin(), out.end());
  return out;
}

double distance(const Position& a, const Position& b) {
  double s = 0.0;
  for (size_t k = 0; k < a.size(); ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s);
}

void normalize(Position& x, int n) {
  for (double& c : x) c = std::clamp(c, 0.0, static_cast<double>(n - 1));
  std::sort(x.begin(), x.end());
}

bool congestion_allows(double target, int neighbours, double own, double delta,
                       Congestion mode) {
  if (target < 0.0 || own < 0.0)
    throw std::invalid_argument(
        "AFSA's congestion test compares food concentrations and needs a non-negative "
        "objective, got " + std::to_string(std::min(target, own)));
  if (neighbours < 1) return false;
  if (mode == Congestion::AsPrinted) return target / neighbours < delta * own;
  // Y_c / n_f > delta Y_i with Y = 1 / O: the food at the centre, shared by
  // the n_f fish there, still beats delta times the fish's own.
  return delta * neighbours * target < own;
}

Position step_towards(const Position& from, const Position& target, double step,
                      double rand01, int n) {
  const double d = distance(from, target);
  Position x = from;
  if (d == 0.0) return x;
  for (size_t k = 0; k < x.size(); ++k) x[k] += (target[k] - from[k]) / d * step * rand01;
  normalize(x, n);
  return x;
}

std::vector<int> neighbours(const Swarm& swarm, int i, double visual) {
  std::vector<int> out;
  const int count = static_cast<int>(swarm.positions.size());
  for (int j = 0; j < count; ++j)
    if (j != i && distance(swarm.positions[i], swarm.positions[j]) < visual) out.push_back(j);
  return out;
}

namespace {

Position point_within_visual(const Position& x, int n, double visual, Rng& rng) {
  Position y = x;
  for (double& c : y) c += visual * uniform(rng, -1.0, 1.0);
  normalize(y, n);
  return y;
}

Move evaluate(Position x, int n, EvaluationCache& f, Behaviour b, std::vector<Move>* seen) {
  Move m;
  m.placement = decode(x, n);
  m.objective = f(m.placement);
  m.position = std::move(x);
  m.behaviour = b;
  if (seen) seen->push_back(m);
  return m;
}

}  // namespace

Move random_behaviour(const Position& x, int n, const AfsaOptions& o, EvaluationCache& f,
                      Rng& rng) {
  return evaluate(point_within_visual(x, n, o.visual, rng), n, f, Behaviour::Random, nullptr);
}

// eq. 35
Move foraging_behaviour(const Position& x, double own, int n, const AfsaOptions& o,
                        EvaluationCache& f, Rng& rng, const Move& fallback,
                        std::vector<Move>* seen) {
  for (int t = 0; t < o.try_number; ++t) {
    Move trial = evaluate(point_within_visual(x, n, o.visual, rng), n, f, Behaviour::Foraging, seen);
    if (trial.objective < own)
      return evaluate(step_towards(x, trial.position, o.step, uniform01(rng), n), n, f,
                      Behaviour::Foraging, seen);
  }
  return fallback;
}

// eq. 36
Move swarming_behaviour(const Swarm& swarm, int i, int n, const AfsaOptions& o,
                        EvaluationCache& f, Rng& rng, const Move& fallback,
                        std::vector<Move>* seen) {
  const std::vector<int> nb = neighbours(swarm, i, o.visual);
  if (nb.empty()) return fallback;
  const Position& x = swarm.positions[i];
  Position centre(x.size(), 0.0);
  for (int j : nb)
    for (size_t k = 0; k < x.size(); ++k) centre[k] += swarm.positions[j][k];
  for (double& c : centre) c /= static_cast<double>(nb.size());
  const Move c = evaluate(centre, n, f, Behaviour::Swarming, seen);
  if (!congestion_allows(c.objective, static_cast<int>(nb.size()), swarm.objectives[i], o.delta,
                         o.congestion))
    return fallback;
  return evaluate(step_towards(x, centre, o.step, uniform01(rng), n), n, f, Behaviour::Swarming,
                  seen);
}

// eq. 37
Move following_behaviour(const Swarm& swarm, int i, int n, const AfsaOptions& o,
                         EvaluationCache& f, Rng& rng, const Move& fallback) {
  const std::vector<int> nb = neighbours(swarm, i, o.visual);
  if (nb.empty()) return fallback;
  int best = nb.front();
  for (int j : nb)
    if (swarm.objectives[j] < swarm.objectives[best]) best = j;
  if (!congestion_allows(swarm.objectives[best], static_cast<int>(nb.size()),
                         swarm.objectives[i], o.delta, o.congestion))
    return fallback;
  return evaluate(step_towards(swarm.positions[i], swarm.positions[best], o.step, uniform01(rng),
                               n),
                  n, f, Behaviour::Following, nullptr);
}

Move fish_step(const Swarm& swarm, int i, int n, const AfsaOptions& o, EvaluationCache& f,
               Rng& rng, std::vector<Move>* seen) {
  const Position& x = swarm.positions[i];
  const double own = swarm.objectives[i];
  const Move r = random_behaviour(x, n, o, f, rng);
  const Move p = foraging_behaviour(x, own, n, o, f, rng, r, seen);
  const Move s = swarming_behaviour(swarm, i, n, o, f, rng, p, seen);
  const Move fo = following_behaviour(swarm, i, n, o, f, rng, p);
  if (seen) {
    seen->push_back(r);
    seen->push_back(fo);
  }
  // "Only the best behaviour is chosen to renew the current position."
  const Move* best = &fo;
  for (const Move* m : {&s, &p, &r})
    if (m->objective < best->objective) best = m;
  return *best;
}

SearchResult afsa_search(int n, int m, EvaluationCache& cache, const AfsaOptions& options,
                         const Progress& progress) {
  validate_problem(n, m);
  validate(options);
  const AfsaOptions o = in_slot_units(options, n);
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const long lookups0 = cache.lookups(), evals0 = cache.evaluations();
  ThreadPool pool(o.threads);
  const int N = o.fish;

  SearchResult r;
  r.method = "afsa";
  Swarm swarm;
  swarm.positions.resize(N);
  swarm.objectives.resize(N);
  std::vector<Placement> placements(N);
  for (int i = 0; i < N; ++i) {
    Rng rng = make_rng(o.seed, kStreamAfsaInit, static_cast<std::uint64_t>(i));
    placements[i] = random_placement(rng, n, m);
    swarm.positions[i].assign(placements[i].begin(), placements[i].end());
  }
  cache.prefetch(placements);
  pool.parallel_for(N, [&](long i) { swarm.objectives[i] = cache(placements[i]); });
  // The bulletin (section 4): the best state ever, updated in fish order.
  auto post = [&](double value, const Placement& p) {
    if (better(value, p, r.best_objective, r.best)) {
      r.best_objective = value;
      r.best = p;
    }
  };
  for (int i = 0; i < N; ++i) post(swarm.objectives[i], placements[i]);
  r.history.push_back({0, cache.evaluations() - evals0, r.best_objective, r.best, elapsed()});
  if (progress) progress(0, o.generations, r.best_objective);

  std::vector<Move> moves(N);
  std::vector<std::vector<Move>> seen(N);
  long chosen[4] = {0, 0, 0, 0};  // Random, Foraging, Swarming, Following
  r.stop_reason = kStopMaxGenerations;
  int last_change = 0;  // generation whose bulletin is the current one
  for (int g = 1; g <= o.generations; ++g) {
    const double before = r.best_objective;
    const Placement before_best = r.best;
    pool.parallel_for(N, [&](long i) {
      Rng rng = make_rng(o.seed, kStreamAfsaGeneration,
                         static_cast<std::uint64_t>(g) * static_cast<std::uint64_t>(N) +
                             static_cast<std::uint64_t>(i));
      seen[i].clear();
      moves[i] = fish_step(swarm, static_cast<int>(i), n, o, cache, rng, &seen[i]);
    });
    for (int i = 0; i < N; ++i) {
      swarm.positions[i] = moves[i].position;
      swarm.objectives[i] = moves[i].objective;
      ++chosen[static_cast<int>(moves[i].behaviour)];
      for (const Move& s : seen[i]) post(s.objective, s.placement);
    }
    r.history.push_back({g, cache.evaluations() - evals0, r.best_objective, r.best, elapsed()});
    if (r.best_objective != before || r.best != before_best) last_change = g;
    if (o.stall_generations > 0 && g - last_change >= o.stall_generations && g < o.generations) {
      r.stop_reason = kStopStalled;
      if (progress) progress(g, g, r.best_objective);
      break;
    }
    if (progress) progress(g, o.generations, r.best_objective);
  }
  finish_result(r, cache, lookups0, evals0, elapsed());
  for (Behaviour b : {Behaviour::Random, Behaviour::Foraging, Behaviour::Swarming,
                      Behaviour::Following})
    r.counters.emplace_back(std::string("moves_") + to_string(b), chosen[static_cast<int>(b)]);
  return r;
}

}  // namespace tensegrity::placement
