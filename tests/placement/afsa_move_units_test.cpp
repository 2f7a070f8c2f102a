// AFSA's move units (AfsaOptions::move_units, docs/afsa.md "Move units"):
// range units are the slot units scaled by the candidate range, nothing else.
#include "solver/placement/afsa.hpp"
#include "synthetic_objectives.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

using namespace tensegrity::placement;

namespace {

SearchResult run(const Objective& f, int n, int m, const AfsaOptions& o) {
  EvaluationCache cache(f);
  return afsa_search(n, m, cache, o);
}

}  // namespace

TEST(AfsaMoveUnits, RangeUnitsAreFractionsOfTheCandidateRange) {
  AfsaOptions o;
  o.move_units = MoveUnits::Range;
  o.visual = 0.25;
  o.step = 0.5;
  const AfsaOptions s = in_slot_units(o, 33);  // range 32
  EXPECT_EQ(s.move_units, MoveUnits::Slots);
  EXPECT_EQ(s.visual, 8.0);
  EXPECT_EQ(s.step, 16.0);
  EXPECT_EQ(s.fish, o.fish);
  EXPECT_EQ(in_slot_units(o, 1).visual, 0.25);  // one candidate: no range to scale by
  AfsaOptions slots;
  slots.visual = 3.0;
  EXPECT_EQ(in_slot_units(slots, 33).visual, 3.0);
  EXPECT_STREQ(afsa_move_units_name(MoveUnits::Range), "range");
  EXPECT_STREQ(afsa_move_units_name(MoveUnits::Slots), "slots");
}

// The paper's Visual 1 and Step 2 on 33 candidates are 1/32 and 2/32 of the
// range (exact in binary): the two runs must be the same run, generation by
// generation. A search that ignored the units would move 32 times as far.
TEST(AfsaMoveUnits, RangeRunMatchesTheSlotRunItScalesTo) {
  const synthetic::ChainCoverage f{33, 0.6, 2.0, 0.3};
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    AfsaOptions slots;
    slots.fish = 10;
    slots.generations = 25;
    slots.seed = seed;
    AfsaOptions range = slots;
    range.move_units = MoveUnits::Range;
    range.visual = 1.0 / 32.0;
    range.step = 2.0 / 32.0;
    const SearchResult a = run(f, 33, 4, slots), b = run(f, 33, 4, range);
    ASSERT_EQ(a.history.size(), b.history.size());
    for (size_t g = 0; g < a.history.size(); ++g) {
      EXPECT_EQ(a.history[g].best, b.history[g].best) << g;
      EXPECT_EQ(a.history[g].best_objective, b.history[g].best_objective) << g;
      EXPECT_EQ(a.history[g].evaluations, b.history[g].evaluations) << g;
    }
    EXPECT_EQ(a.counters, b.counters);
    range.visual = 1.0;  // the whole range: a different search
    EXPECT_NE(run(f, 33, 4, range).counters, a.counters) << seed;
  }
}

TEST(AfsaMoveUnits, FractionsAboveOneAreRefused) {
  AfsaOptions o;
  o.move_units = MoveUnits::Range;
  o.visual = 0.05;
  o.step = 2.0;  // the slot default, forgotten
  EXPECT_THROW(validate(o), std::invalid_argument);
  try {
    validate(o);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fractions of the candidate range, at most 1"), std::string::npos)
        << e.what();
  }
  o.step = 1.0;
  EXPECT_NO_THROW(validate(o));
  o.move_units = MoveUnits::Slots;
  o.step = 2.0;
  EXPECT_NO_THROW(validate(o));
}

// On a chain of 400 candidates whose landscape varies over tens of slots (a
// tall tower's nodes), the paper's one-slot moves leave each fish near its
// random start, while range units reach across the chain. At the same budget
// of distinct evaluations, range-unit AFSA beats its slot-unit self in every
// seed, and random search in the median of five seeds and in at least four
// (random search's luck can win one: it did in seed 1 when this was written,
// by 0.06 %). A search that dropped the units would lose to both.
TEST(AfsaMoveUnits, RangeUnitsBeatSlotUnitsAndRandomSearchOnALongChain) {
  const int n = 400, m = 8;
  const synthetic::ChainCoverage f{n, 0.6, 25.0, 0.0};
  std::vector<double> afsa, random;
  int wins = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    AfsaOptions range;
    range.fish = 12;
    range.generations = 40;
    range.seed = seed;
    range.move_units = MoveUnits::Range;
    range.visual = kRangeVisual;
    range.step = kRangeStep;
    AfsaOptions slots = range;
    slots.move_units = MoveUnits::Slots;
    slots.visual = 1.0;
    slots.step = 2.0;
    const SearchResult a = run(f, n, m, range), s = run(f, n, m, slots);
    EvaluationCache cache(f);
    RandomOptions ro;
    ro.evaluations = std::max(a.evaluations, s.evaluations);
    ro.seed = seed;
    const SearchResult r = random_search(n, m, cache, ro);
    EXPECT_LT(a.best_objective, s.best_objective) << "seed " << seed << ", budget " << a.evaluations;
    afsa.push_back(a.best_objective);
    random.push_back(r.best_objective);
    wins += a.best_objective < r.best_objective;
  }
  std::sort(afsa.begin(), afsa.end());
  std::sort(random.begin(), random.end());
  EXPECT_LT(afsa[2], random[2]);
  EXPECT_GE(wins, 4);
}
