// One convergence chart per search: seeds of one search grouped, the median
// and the spread over them recomputed here by hand.
#include "reports/charts.hpp"

#include <gtest/gtest.h>

using namespace tensegrity;
using namespace tensegrity::reports;

namespace {

OptimizeResult afsa_run(std::uint64_t seed, std::vector<std::pair<long, double>> points, int count = 4) {
  OptimizeResult o;
  o.actuator_count = count;
  o.result.method = SearchMethod::Afsa;
  o.settings.afsa = AfsaSettings{};
  o.settings.afsa->fish = 30;
  o.settings.afsa->generations = 30;
  o.settings.seed = seed;
  o.settings.threads = static_cast<int>(seed);  // threads never split a group
  for (auto [step, best] : points) {
    ConvergencePoint p;
    p.step = step;
    p.best_objective = best;
    o.history.push_back(p);
  }
  return o;
}

}  // namespace

TEST(ConvergenceChart, SeedsOfOneSearchFormOneGroup) {
  std::vector<OptimizeResult> runs{afsa_run(1, {{0, 9}}), afsa_run(2, {{0, 8}}), afsa_run(3, {{0, 7}}, 5),
                                   afsa_run(3, {{0, 7}})};
  runs[2].settings.seed = 1;
  const auto groups = seed_groups(runs);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].size(), 3u);  // seeds 1, 2, 3 of the 4-actuator search
  EXPECT_EQ(groups[1].size(), 1u);  // the 5-actuator one
  EXPECT_EQ(groups[1][0], &runs[2]);
  runs[1].settings.afsa->fish = 31;  // another setting: another search
  EXPECT_EQ(seed_groups(runs).size(), 3u);
}

TEST(ConvergenceChart, MedianAndSpreadOverSeedsByGeneration) {
  // Seed 2 records no point at generation 1: its best so far is that of generation 0.
  std::vector<OptimizeResult> runs{afsa_run(1, {{0, 10}, {1, 8}, {2, 5}}), afsa_run(2, {{0, 12}, {2, 6}}),
                                   afsa_run(3, {{0, 9}, {1, 9}, {2, 4}})};
  const auto groups = seed_groups(runs);
  ASSERT_EQ(groups.size(), 1u);
  const ChartSpec c = convergence_chart("c", groups[0], 3.5);
  ASSERT_EQ(c.x, (std::vector<double>{0, 1, 2}));
  ASSERT_EQ(c.series.size(), 4u);
  EXPECT_EQ(c.series[0].values, (std::vector<double>{10, 9, 5}));   // median of {10,12,9}, {8,12,9}, {5,6,4}
  EXPECT_EQ(c.series[1].values, (std::vector<double>{9, 8, 4}));    // lowest
  EXPECT_EQ(c.series[2].values, (std::vector<double>{12, 12, 6}));  // highest
  EXPECT_EQ(c.series[3].values, (std::vector<double>{3.5, 3.5, 3.5}));
  EXPECT_NE(c.title.find("3 seeds"), std::string::npos) << c.title;
  EXPECT_EQ(c.title.find("seed 1"), std::string::npos) << c.title;
}

TEST(ConvergenceChart, OneSeedIsItsBestSoFar) {
  std::vector<OptimizeResult> runs{afsa_run(7, {{0, 10}, {3, 8}})};
  const ChartSpec c = convergence_chart("c", seed_groups(runs)[0], kNaN);
  ASSERT_EQ(c.series.size(), 1u);
  EXPECT_EQ(c.series[0].values, (std::vector<double>{10, 8}));
  EXPECT_NE(c.title.find("seed 7"), std::string::npos) << c.title;
}
