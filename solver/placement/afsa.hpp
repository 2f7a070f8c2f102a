// The artificial fish swarm algorithm of the paper's section 4 (eqs. 35-37)
// for choosing which m of n candidate actuators to install (eq. 40's x; the
// candidates are slots of any kind, solver/placement/placement_problem.hpp).
//
// Reading of the paper (docs/afsa.md gives the reasoning in full):
// - A fish's position T_i is a point of R^m in candidate-slot units (slot k =
//   the k-th candidate: nodes in node-number order first), kept sorted, so
//   that the Euclidean distance between two sorted positions is the distance between
//   the slot SETS (sorting is the optimal matching of two point sets on a
//   line). Visual = 1.0 and Step = 2 are in these slot units.
// - The food concentration O_i is the objective of the actuator set the
//   position decodes to: each coordinate rounds to the nearest slot, a slot
//   already taken goes to the nearest free one (see decode()).
// - Positions stay continuous between generations (the classic AFSA); only
//   the evaluation sees integers, and the cache makes re-visits free.
// - Every fish computes all four behaviours from the same snapshot of the
//   swarm (synchronous update) and moves to the best result; the bulletin
//   keeps the best placement ever evaluated.
// - Congestion (eqs. 36-37): the printed test O_c / N_F < delta O_i, for a
//   minimization, makes a crowded centre MORE attractive. The default test
//   is the original maximization test Y_c / n_f > delta Y_i applied to the
//   food concentration Y = 1 / O, i.e. delta n_f O_c < O_i; the printed one
//   is available as Congestion::AsPrinted.
// - Stop rule (not in the paper, which always runs MaxGen generations): with
//   stall_generations = N > 0 the run ends after the first generation g whose
//   bulletin is the one of generation g - N, i.e. exactly N generations after
//   the bulletin last changed. Generations are independent random streams, so
//   a stopped run is the first g generations of the fixed-budget run, bit for
//   bit. docs/afsa.md gives the evidence behind kDefaultStallGenerations.
// - Move units (not in the paper, whose Visual = 1 and Step = 2 slots were
//   set on 24 candidates): with MoveUnits::Range, Visual and Step are
//   fractions of the candidate range n - 1, so the moves keep their reach on
//   a space of hundreds of candidates where one slot is a tiny step. The
//   search itself always works in slots (in_slot_units); docs/afsa.md "Move
//   units" gives the evidence behind kRangeVisual and kRangeStep.
#pragma once

#include "solver/placement/placement_search.hpp"
#include "solver/records/vocabulary.hpp"

#include <cstdint>
#include <vector>

namespace tensegrity::placement {

// FoodShare: delta * n_f * O_c < O_i (default, see above); AsPrinted:
// O_c / n_f < delta * O_i (the paper's text, literally).
using Congestion = AfsaCongestion;
// Slots: Visual and Step in candidate slots (the paper); Range: as fractions
// of the candidate range n - 1.
using MoveUnits = AfsaMoveUnits;

struct AfsaOptions {
  int fish = 180;          // N
  int generations = 150;   // MaxGen
  int try_number = 5;      // Try_number, foraging attempts
  double step = 2.0;       // Step, in slot units
  double delta = 0.423;    // congestion factor
  double visual = 1.0;     // Visual, in slot units
  std::uint64_t seed = 1;
  int threads = 0;         // 0: hardware concurrency
  Congestion congestion = Congestion::FoodShare;
  int stall_generations = 0;  // 0: off, all MaxGen generations (the paper's budget)
  MoveUnits move_units = MoveUnits::Slots;
};

// Visual and Step with MoveUnits::Range unless given (docs/afsa.md, "Move units").
inline constexpr double kRangeVisual = 0.05;
inline constexpr double kRangeStep = 0.1;

// `options` with Visual and Step in slots for n candidates: unchanged in
// MoveUnits::Slots, times max(n - 1, 1) in MoveUnits::Range.
AfsaOptions in_slot_units(const AfsaOptions& options, int n);


// What `optimize` uses unless told otherwise (docs/afsa.md, "Stop rule").
inline constexpr int kDefaultStallGenerations = 30;

// SearchResult::stop_reason of an AFSA run.
inline constexpr const char* kStopMaxGenerations = "max_generations";
inline constexpr const char* kStopStalled = "stalled";

// std::invalid_argument naming the bad option.
void validate(const AfsaOptions& options);

using Position = std::vector<double>;  // sorted, in slot units

enum class Behaviour { Random, Foraging, Swarming, Following };
const char* to_string(Behaviour b);

// A fish's proposed move and what it would eat there.
struct Move {
  Position position;
  Placement placement;
  double objective = 0.0;
  Behaviour behaviour = Behaviour::Random;
};

// Position -> node set: clamp to [0, n-1], round each coordinate (ascending)
// to the nearest free slot, ties to the higher slot; result sorted.
Placement decode(const Position& x, int n);

// Euclidean distance d_ij between two positions.
double distance(const Position& a, const Position& b);

// Clamps every coordinate to [0, n-1] and sorts.
void normalize(Position& x, int n);

// The congestion test of eqs. 36-37 for a target with food O_target seen by a
// fish with food O_i among n_f neighbours. Objectives are non-negative.
bool congestion_allows(double target_objective, int neighbours,
                       double own_objective, double delta, Congestion mode);

// T_i + (T_target - T_i) / d * Step * rand (eqs. 35-37); T_i itself when the
// target coincides with it.
Position step_towards(const Position& from, const Position& target, double step,
                      double rand01, int n);

// The fish swarm as one behaviour step sees it: everybody's positions and
// food at the start of the generation.
struct Swarm {
  std::vector<Position> positions;
  std::vector<double> objectives;
};

// Indices j != i with d_ij < Visual.
std::vector<int> neighbours(const Swarm& swarm, int i, double visual);

// Random behaviour (4.1): a random point within Visual of T_i (each
// coordinate moved by Visual * U(-1, 1)).
Move random_behaviour(const Position& x, int n, const AfsaOptions& o,
                      EvaluationCache& f, Rng& rng);

// Foraging (4.2, eq. 35): up to Try_number random points T_j within Visual;
// the first with O_j < O_i gives the move; if none does, `fallback` (the
// random behaviour) is the result. Trial points are reported to `seen`.
Move foraging_behaviour(const Position& x, double own, int n, const AfsaOptions& o,
                        EvaluationCache& f, Rng& rng, const Move& fallback,
                        std::vector<Move>* seen = nullptr);

// Swarming (4.3, eq. 36): towards the centre of the neighbours if the
// congestion test passes, else `fallback` (the foraging result). The centre
// itself is evaluated and reported to `seen`.
Move swarming_behaviour(const Swarm& swarm, int i, int n, const AfsaOptions& o,
                        EvaluationCache& f, Rng& rng, const Move& fallback,
                        std::vector<Move>* seen = nullptr);

// Following (4.4, eq. 37): towards the best neighbour if the congestion test
// passes, else `fallback` (the foraging result).
Move following_behaviour(const Swarm& swarm, int i, int n, const AfsaOptions& o,
                         EvaluationCache& f, Rng& rng, const Move& fallback);

// One fish, one generation: random, foraging, swarming, following in that
// order from the fish's own RNG stream, then the best (ties in the order
// following, swarming, foraging, random). `seen` collects every placement
// evaluated, for the bulletin.
Move fish_step(const Swarm& swarm, int i, int n, const AfsaOptions& o,
               EvaluationCache& f, Rng& rng, std::vector<Move>* seen);

// The whole run. History: one point per generation run, 0 = the initial
// swarm. Progress counts generations (a stalled run ends with done = total =
// the generations run). stop_reason: kStopMaxGenerations or kStopStalled.
SearchResult afsa_search(int n, int m, EvaluationCache& cache, const AfsaOptions& options,
                         const Progress& progress = {});

}  // namespace tensegrity::placement
