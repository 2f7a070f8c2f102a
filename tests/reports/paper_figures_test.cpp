// Counterparts of the paper's Figures 8 and 9 from a synthetic tower whose
// histories are closed forms: the stages are read off the search's history,
// each curve is the run of its placement, and the displacement-force clouds
// pair the samples of one instant.
#include "reports/collect.hpp"
#include "reports/html.hpp"
#include "reports/paper_figures.hpp"
#include "synthetic_study.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace tensegrity::reports;
using namespace tensegrity::testing;

namespace {

const std::vector<int> kEarly = {6, 11, 12, 18}, kMiddle = {4, 5, 18, 19}, kLate = {4, 11, 12, 18};
constexpr double kEarlyScale = 0.7, kLateScale = 0.5;

std::vector<std::string> labels(const std::vector<int>& nodes) {
  std::vector<std::string> l;
  for (int n : nodes) l.push_back("n" + std::to_string(n));
  return l;
}

// The synthetic study plus the Figure 7 search: 12 generations whose
// bulletin is kEarly up to generation 4, kMiddle for 5 to 8, kLate from 9;
// runs of kEarly and kLate only.
struct Figures : ::testing::Test {
  ScratchDir dir;
  ReportInput in;
  PaperTables paper;
  const StructureReport* tower = nullptr;
  void SetUp() override {
    write_synthetic_study(dir.path(), false);
    const fs::path t = dir.path() / "tower";
    const SyntheticStructure s = synthetic_tower();
    const std::string model = (t / "model.json").string();
    write_optimize(t / "afsa_4_figure7", model, s.name, 4, 20, 12, kLate, 5.0);
    nlohmann::json o = nlohmann::json::parse(read_text_file((t / "afsa_4_figure7" / "optimize.json").string()));
    for (auto& p : o["history"]) {
      const int g = p["step"].get<int>();
      p["best_actuators"] = labels(g <= 4 ? kEarly : (g <= 8 ? kMiddle : kLate));
    }
    write_text(t / "afsa_4_figure7" / "optimize.json", o.dump(2));
    write_case(t / nodes_folder(kEarly), model, s, {nodes_folder(kEarly), "fmpc early", kEarly, kEarlyScale});
    write_case(t / nodes_folder(kLate), model, s, {nodes_folder(kLate), "fmpc late", kLate, kLateScale});
    in = collect_report({dir.path().string()});
    paper = load_paper_tables(source_dir() + "/assets/paper-tables");
    tower = in.by_role(kRoleTower);
    ASSERT_NE(tower, nullptr);
  }
  int case_of(const std::vector<int>& nodes) const { return tower->fmpc_case(nodes); }
};

}  // namespace

TEST_F(Figures, TheFigure7SearchIsFoundAndItsBulletinReadAtEachGeneration) {
  const OptimizeResult* search = figure7_search(*tower);
  ASSERT_NE(search, nullptr);
  EXPECT_EQ(fs::path(search->dir).filename(), "afsa_4_figure7");
  EXPECT_EQ(bulletin_at(*search, 0), labels(kEarly));
  EXPECT_EQ(bulletin_at(*search, 4), labels(kEarly));
  EXPECT_EQ(bulletin_at(*search, 5), labels(kMiddle));
  EXPECT_EQ(bulletin_at(*search, 40), labels(kLate));  // past the last generation run: its bulletin
}

TEST_F(Figures, StagesMergeGenerationsOfOnePlacementAndFindTheirRuns) {
  const Figure8Stages f = figure8_stages(*tower, paper);
  EXPECT_EQ(f.node, 25);
  ASSERT_EQ(f.ours.size(), 2u);  // generation 3: early; 10, 20, 30, 40: late
  EXPECT_EQ(f.ours[0].generations, (std::vector<long>{3}));
  EXPECT_EQ(f.ours[0].actuators, labels(kEarly));
  EXPECT_EQ(f.ours[0].case_index, case_of(kEarly));
  EXPECT_EQ(f.ours[1].generations, (std::vector<long>{10, 20, 30, 40}));
  EXPECT_EQ(f.ours[1].case_index, case_of(kLate));
  ASSERT_GE(case_of(kEarly), 0);
  ASSERT_GE(case_of(kLate), 0);
  // The paper's five stages: the first and the last are run here, the others not.
  ASSERT_EQ(f.paper.size(), 5u);
  EXPECT_EQ(f.paper[0].case_index, case_of(kEarly));
  EXPECT_EQ(f.paper[1].actuators, labels(kMiddle));
  EXPECT_EQ(f.paper[1].case_index, -1);
  EXPECT_EQ(f.paper[4].case_index, case_of(kLate));
}

TEST_F(Figures, Figure8CurvesAreTheRunsOfTheStagesWithTheUncontrolledDashed) {
  const Figure8Stages f = figure8_stages(*tower, paper);
  const ChartSpec c = figure8_chart("c", *tower, f.ours, f.node, "t");
  ASSERT_EQ(c.series.size(), 3u);
  EXPECT_EQ(c.series[0].label, "generation 3: nodes 6, 11, 12, 18");
  EXPECT_EQ(c.series[1].label, "generations 10, 20, 30 and 40: nodes 4, 11, 12, 18");
  EXPECT_EQ(c.series[2].style, "dashed");
  EXPECT_EQ(c.y_label, "displacement of node 25 in Z (m)");
  const double a = synthetic_tower().amplitude.at(25);
  ASSERT_EQ(c.x.size(), static_cast<size_t>(synthetic_steps() + 1));
  for (size_t k = 0; k < c.x.size(); k += 37) {
    EXPECT_NEAR(c.series[0].values[k], synthetic_u(a, kEarlyScale, c.x[k]), 1e-12);
    EXPECT_NEAR(c.series[1].values[k], synthetic_u(a, kLateScale, c.x[k]), 1e-12);
    EXPECT_NEAR(c.series[2].values[k], synthetic_u(a, 1.0, c.x[k]), 1e-12);
  }
  const std::string note = figure8_note(*tower, f.ours, f.node, "Ours");
  EXPECT_NE(note.find(fixed(synthetic_stats(a, kEarlyScale).first, 3) + " m (generation 3, nodes 6, 11, 12, 18)"), std::string::npos) << note;
  // peaks scale with the case: 0.7 / 0.5 - 1 = 40 %
  EXPECT_NE(note.find("by at most 40.0 %"), std::string::npos) << note;
  // The paper's stages: only the two that were run are drawn.
  EXPECT_EQ(figure8_chart("p", *tower, f.paper, f.node, "t").series.size(), 3u);
}

TEST_F(Figures, Figure9PairsEachInstantsDisplacementWithEachActuatorsForce) {
  EXPECT_EQ(figure9_nodes(paper), (std::vector<int>{15, 13, 18}));
  const CaseResult& run = tower->cases[case_of(kLate)];
  const ChartSpec c = displacement_force_chart("f", run, 13);
  ASSERT_EQ(c.series.size(), kLate.size());  // no saturation limit in this case
  EXPECT_TRUE(std::is_sorted(c.x.begin(), c.x.end()));
  const double a = synthetic_tower().amplitude.at(13);
  for (size_t j = 0; j < kLate.size(); ++j) {
    EXPECT_EQ(c.series[j].style, "scatter");
    // The same (u, F) pairs as the closed forms at every step, in any order.
    std::vector<std::pair<double, double>> expected, drawn;
    for (int k = 0; k <= synthetic_steps(); ++k) {
      const double t = k * synthetic_dt();
      expected.push_back({synthetic_u(a, kLateScale, t), 5000.0 * std::sin(2.0 * t + double(j))});
      drawn.push_back({c.x[k], c.series[j].values[k]});
    }
    std::sort(expected.begin(), expected.end());
    std::sort(drawn.begin(), drawn.end());
    for (size_t k = 0; k < expected.size(); ++k) {
      EXPECT_NEAR(drawn[k].first, expected[k].first, 1e-12);
      EXPECT_NEAR(drawn[k].second, expected[k].second, 1e-9);
    }
  }
  const std::string caption = figure9_caption(run, 13);
  EXPECT_NE(caption.find("Peak actuator forces 5000 to 5000 N (largest / smallest 1.00); no saturation limit set"),
            std::string::npos) << caption;
}

TEST(FigureNames, DirectionNamesAreAxesOrTheObservedDirection) {
  EXPECT_EQ(direction_name(Eigen::Vector3d::UnitX()), "X");
  EXPECT_EQ(direction_name(-Eigen::Vector3d::UnitZ()), "Z");
  EXPECT_EQ(direction_name(Eigen::Vector3d(1, 1, 0).normalized()), "the observed direction");
}
