// The placement search against its space and its baselines: the sentence and
// the table are computed from the comparison, and change when it does.
#include "reports/placement_baselines.hpp"
#include "reports/html.hpp"

#include <gtest/gtest.h>

using namespace tensegrity;
using namespace tensegrity::reports;

namespace {

MethodRun run(SearchMethod m, std::vector<std::string> best, double objective, long evaluations,
              std::string stop = "complete") {
  MethodRun r;
  r.method = m;
  r.best = std::move(best);
  r.best_objective = objective;
  r.evaluations = evaluations;
  r.stop_reason = std::move(stop);
  return r;
}

// A tower-like search: 24 candidates, 4 actuators, AFSA on 9,351 of 10,626.
OptimizeResult search(double afsa, double random, double swap, bool enumerated) {
  OptimizeResult o;
  o.actuator_count = 4;
  for (int i = 1; i <= 24; ++i) o.candidates.push_back("n" + std::to_string(i));
  o.search_space = 10626;
  o.settings.afsa = AfsaSettings{};
  o.settings.afsa->fish = 180;
  o.settings.afsa->generations = 150;
  o.comparison.push_back(run(SearchMethod::Afsa, {"n4", "n11", "n12", "n18"}, afsa, 9351, "max_generations"));
  if (enumerated) o.comparison.push_back(run(SearchMethod::Exhaustive, {"n5", "n12", "n21", "n22"}, 19.0157, 10626));
  o.comparison.push_back(run(SearchMethod::Random, {"n1", "n2", "n3", "n4"}, random, 9351));
  o.comparison.push_back(run(SearchMethod::GreedySwap, {"n5", "n12", "n21", "n22"}, swap, 812, "local_optimum"));
  return o;
}

}  // namespace

TEST(PlacementBaselines, SentenceStatesTheSpaceTheShareAndEachBaseline) {
  const OptimizeResult o = search(19.0157, 19.5, 19.0157, true);
  ASSERT_TRUE(has_baselines(o));
  const std::string s = baselines_sentence(o);
  EXPECT_NE(s.find("C(24, 4) = 10,626 placements"), std::string::npos) << s;
  EXPECT_NE(s.find("evaluated 9,351 of them (88.0 %)"), std::string::npos) << s;  // 9351 / 10626
  EXPECT_NE(s.find("found the certified optimum, 19.02 m"), std::string::npos) << s;
  // random: (19.5 - 19.0157) / 19.0157 = 2.5 % above AFSA's
  EXPECT_NE(s.find("random placements with 9,351 evaluations found 19.50 m, 2.5 % above AFSA's"), std::string::npos) << s;
  EXPECT_NE(s.find("greedy-swap with 812 evaluations found 19.02 m, AFSA's value (the optimum)"), std::string::npos) << s;
}

TEST(PlacementBaselines, SentenceFollowsTheRuns) {
  // AFSA short of the optimum, random better than AFSA.
  const std::string s = baselines_sentence(search(20.0, 19.8, 21.0, true));
  EXPECT_NE(s.find("stopped at 20.00 m, 5.2 % above the certified optimum of 19.02 m"), std::string::npos) << s;
  EXPECT_NE(s.find("found 19.80 m, 1.0 % below AFSA's"), std::string::npos) << s;
  EXPECT_NE(s.find("found 21.00 m, 5.0 % above AFSA's"), std::string::npos) << s;
  EXPECT_EQ(s.find("(the optimum)"), std::string::npos) << s;
  // No enumeration: no certified optimum is claimed.
  const std::string u = baselines_sentence(search(20.0, 19.8, 21.0, false));
  EXPECT_NE(u.find("no optimum is certified"), std::string::npos) << u;
  EXPECT_EQ(u.find("certified optimum"), std::string::npos) << u;
}

TEST(PlacementBaselines, TableHasOneRowPerMethodWithShareAndGap) {
  const HtmlTable t = baselines_table(search(20.0, 19.8, 21.0, true), "b");
  ASSERT_EQ(t.body.size(), 4u);
  EXPECT_EQ(t.body[0][0].text, "AFSA");
  EXPECT_EQ(t.body[0][2].text, "88.0 %");
  EXPECT_EQ(t.body[0][5].text, significant(100.0 * (20.0 - 19.0157) / 19.0157, 3));
  EXPECT_EQ(t.body[1][5].text, "0");  // the enumeration is the optimum
  EXPECT_EQ(t.body[3][6].text, "local_optimum");
  // Without a search to compare with, nothing is shown.
  OptimizeResult alone;
  EXPECT_FALSE(has_baselines(alone));
  EXPECT_EQ(baselines_sentence(alone), "");
}
