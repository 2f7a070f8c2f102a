// The paper's tables beside ours: every "ours" cell is recomputed here from
// the synthetic formula, every "paper" cell is the paper's printed number.
#include "reports/collect.hpp"
#include "reports/html.hpp"
#include "reports/paper_comparison.hpp"
#include "synthetic_study.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

using namespace tensegrity::reports;
using namespace tensegrity::testing;

namespace {

struct Study : ::testing::Test {
  ScratchDir dir;
  ReportInput in;
  PaperTables paper;
  void SetUp() override {
    write_synthetic_study(dir.path(), false);
    in = collect_report({dir.path().string()});
    paper = load_paper_tables(source_dir() + "/assets/paper-tables");
  }
};

// Row whose first cell is `key`.
const std::vector<Cell>& row(const HtmlTable& t, const std::string& key) {
  for (const auto& r : t.body)
    if (!r.empty() && r[0].text == key) return r;
  throw std::runtime_error("no row " + key);
}

}  // namespace

TEST(PaperComparison, ControlRateIsTheRelativeDropOfTheMaximum) {
  EXPECT_DOUBLE_EQ(control_rate_pct(2.0, 0.5), 75.0);
  EXPECT_DOUBLE_EQ(control_rate_pct(1.0, 1.5), -50.0);
  EXPECT_TRUE(std::isnan(control_rate_pct(0.0, 0.0)));
  EXPECT_TRUE(std::isnan(control_rate_pct(kNaN, 1.0)));
}

TEST_F(Study, Table4SetsOursBesideThePapersNumbers) {
  HtmlTable t = table4(in, paper);
  ASSERT_EQ(t.body.size(), 8u);  // the paper's eight nodes
  const auto& r = row(t, "10");
  ASSERT_EQ(r.size(), 19u);
  double u = synthetic_stats(0.05 * 10, 1.0).first, c = synthetic_stats(0.05 * 10, synthetic_fmpc_scale()).first;
  EXPECT_EQ(r[1].text, "0.83");  // paper: standard, uncontrolled, node 10
  EXPECT_EQ(r[2].text, fixed(u, 2));
  EXPECT_EQ(r[3].text, (u - 0.83 >= 0 ? "+" : "") + fixed(u - 0.83, 2));
  EXPECT_EQ(r[4].text, "0.35");
  EXPECT_EQ(r[5].text, fixed(c, 2));
  EXPECT_EQ(r[7].text, "57.54");
  EXPECT_EQ(r[8].text, fixed(100.0 * (1.0 - synthetic_fmpc_scale()), 2));
  EXPECT_EQ(r[10].text, "0.32");  // clustered, uncontrolled
}

TEST_F(Study, Table4ShowsDashesWithoutRuns) {
  ReportInput empty;
  HtmlTable t = table4(empty, paper);
  const auto& r = row(t, "32");
  EXPECT_EQ(r[1].text, "2.13");
  EXPECT_EQ(r[2].text, "-");
  EXPECT_EQ(r[3].text, "-");
  EXPECT_FALSE(t.notes.empty());
}

TEST_F(Study, Table5HasOneRowPerPolicyWithBothBeams) {
  HtmlTable t = table5(in, paper);
  EXPECT_EQ(t.body.size(), 13u);  // uncontrolled + 12 policies
  const auto& unc = row(t, "uncontrolled");
  EXPECT_EQ(unc[1].text, "2.13");
  EXPECT_EQ(unc[2].text, fixed(synthetic_stats(0.05 * 33, 1.0).first, 2));
  EXPECT_EQ(unc[7].text, "1.59");
  EXPECT_EQ(unc[8].text, fixed(synthetic_stats(0.9, 1.0).first, 2));  // clustered beam's node 33
  const auto& p = row(t, "17 22 27 32");
  EXPECT_EQ(p[1].text, "1.23");
  EXPECT_EQ(p[5].text, fixed(50.0, 2));  // policies scale by 0.5
  EXPECT_EQ(p[10].text, "70.82");
}

TEST_F(Study, Table8UsesOurBestFourActuatorPlacement) {
  bool ours = false;
  EXPECT_EQ(table8_actuators(*in.by_role(kRoleTower), &ours), node_labels(synthetic_tower_best(4)));
  EXPECT_TRUE(ours);
  HtmlTable t = table8(in, paper);
  ASSERT_EQ(t.body.size(), 6u);
  const auto& r = t.body.back();  // 30 m, node 18
  EXPECT_EQ(r[1].text, "18");
  double u = synthetic_stats(0.07 * 18, 1.0).first, c = synthetic_stats(0.07 * 18, 1.0 - 0.08 * 4).first;
  EXPECT_EQ(r[3].text, fixed(u, 2));
  EXPECT_EQ(r[6].text, fixed(c, 2));
  EXPECT_EQ(r[9].text, fixed(100.0 * 0.08 * 4, 2));
  EXPECT_NE(t.caption.find("4 11 12 19"), std::string::npos);
}

TEST_F(Study, Table10MatchesRunsByFishAndIterations) {
  HtmlTable t = table10(in, paper);
  ASSERT_EQ(t.body.size(), 12u);
  const auto& first = t.body[0];  // 30 fish, 30 iterations: one run exists
  ASSERT_EQ(first.size(), 13u);
  EXPECT_EQ(first[2].text, "16");
  EXPECT_EQ(first[3].text, "10");   // convergence_step of the run
  EXPECT_EQ(first[4].text, "100");  // history evaluations at generation 10 (10 per generation)
  EXPECT_EQ(first[5].text, "70");
  EXPECT_EQ(first[6].text, "1.50");  // ran alone: its own wall time
  EXPECT_EQ(first[7].text, "23.5489");
  EXPECT_EQ(first[8].text, "6.5000");   // the median of one seed
  EXPECT_EQ(first[10].text, "6.5000");  // the best of one seed
  EXPECT_EQ(first[11].text, "0 of 1 (0 %)");  // 6.5 > the certified optimum 6.0 of afsa_4
  EXPECT_EQ(first[12].text, "4 11 12 18");
  EXPECT_EQ(t.body[1][8].text, "-");  // 30 fish, 60 iterations: not run
  for (const auto& n : t.notes) EXPECT_EQ(n.find("speed-up 1"), std::string::npos);
}

TEST_F(Study, Table10GivesTheMedianAndSuccessRateOverSeedsAndHidesTimesFromAStore) {
  // A second seed of the 30 x 30 case that reached the optimum, on a store.
  fs::path from = dir / "tower" / "afsa_4_fish30_gen30", to = dir / "tower" / "afsa_4_fish30_gen30_seed2";
  fs::create_directories(to);
  auto j = nlohmann::json::parse(read_text_file((from / "optimize.json").string()));
  j["settings"]["store_placements_before"] = 100;
  j["settings"]["seed"] = 2;
  j["convergence_step"] = 20;
  j["best_objective"] = 6.0 * (1 + 1e-12);
  write_text(to / "optimize.json", j.dump());
  in = collect_report({dir.path().string()});
  HtmlTable t = table10(in, paper);
  EXPECT_EQ(t.body[0][3].text, "15 (10-20)");   // median (range) of the convergence steps
  EXPECT_EQ(t.body[0][4].text, "150 (100-200)");
  EXPECT_EQ(t.body[0][6].text, "from a store");
  EXPECT_EQ(t.body[0][8].text, "6.2500");       // the median of 6.5 and 6.0
  EXPECT_EQ(t.body[0][10].text, "6.0000");      // the best over the seeds
  EXPECT_EQ(t.body[0][11].text, "1 of 2 (50 %)");

  // Every seed on a store: our time column carries no information and goes.
  auto first = nlohmann::json::parse(read_text_file((from / "optimize.json").string()));
  first["settings"]["store_placements_before"] = 50;
  write_text(from / "optimize.json", first.dump());
  in = collect_report({dir.path().string()});
  t = table10(in, paper);
  ASSERT_EQ(t.body[0].size(), 12u);
  EXPECT_EQ(t.body[0][5].text, "70");        // the paper's minutes
  EXPECT_EQ(t.body[0][6].text, "23.5489");   // then the paper's objective
  bool said = false;
  for (const auto& n : t.notes) said = said || n.find("are not shown") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST_F(Study, TiedOptimaAreReadFromTheStudyMetadata) {
  in.metadata["tied_optima"] = {{"tower", {{"4", {{{"actuators", {"n5", "n12", "n21"}}, {"objective", 38.9558}},
                                                  {{"actuators", {"n5", "n12", "n28"}}, {"objective", 38.9558}}}}}}};
  const auto ties = tied_optima(in.metadata, "tower", 4);
  ASSERT_EQ(ties.size(), 2u);
  EXPECT_EQ(ties[1].actuators, "5 12 28");
  HtmlTable t = table10(in, paper);
  bool named = false;
  for (const auto& n : t.notes) named = named || n.find("5 12 21 (38.955800), 5 12 28 (38.955800)") != std::string::npos;
  EXPECT_TRUE(named);
  EXPECT_TRUE(tied_optima(in.metadata, "tower", 3).empty());
}

TEST_F(Study, Table11AndItsChartFollowTheActuatorCount) {
  HtmlTable t = table11(in, paper);
  ASSERT_EQ(t.body.size(), 18u);
  const auto& r = t.body[3];  // 3 actuators, node 15
  EXPECT_EQ(r[0].text, "3");
  EXPECT_EQ(r[1].text, "4 11 18");
  EXPECT_EQ(r[2].text, "4 11 18");
  EXPECT_EQ(r[7].text, "35.52");
  EXPECT_EQ(r[8].text, fixed(100.0 * 0.08 * 3, 2));
  ChartSpec c = control_rate_chart("c", in, paper);
  EXPECT_EQ(c.x, (std::vector<double>{3, 4, 5, 6, 7}));
  ASSERT_EQ(c.series.size(), 6u);  // ours + paper for nodes 15, 13, 18
  // ours and the paper's of one node in one colour, nodes apart
  EXPECT_EQ(c.series[0].group, c.series[1].group);
  EXPECT_NE(c.series[0].group, c.series[2].group);
  EXPECT_FALSE(c.series[0].group.empty());
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(c.series[0].values[k], 100.0 * 0.08 * (k + 3), 1e-9);
  EXPECT_DOUBLE_EQ(c.series[1].values[0], 35.52);
}
