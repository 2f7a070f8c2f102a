// The sensitivity part: points read from the runs' records, sentences and
// chart computed from them, and changing when a run changes.
#include "reports/sensitivity.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

using namespace tensegrity;
using namespace tensegrity::reports;
using namespace tensegrity::testing;

namespace {

constexpr int kNode = 32;  // the standard beam's headline node (Table 4's largest uncontrolled)

CaseResult fmpc_run(const std::string& dir, int np, InputTiming timing, double rate, double peak_N,
                    std::optional<double> limit_N = std::nullopt) {
  CaseResult c;
  c.dir = dir;
  c.result.controller = Controller::Fmpc;
  c.result.fmpc = FmpcRecord{};
  c.result.fmpc->prediction_horizon = np;
  c.result.fmpc->timing = timing;
  c.result.nodes[kNode].control_rate = rate;
  ActuatorRecord a;
  a.label = "n28";
  a.peak = limit_N ? *limit_N : peak_N;
  a.limit = limit_N;
  c.result.actuators.push_back(a);
  return c;
}

struct Sensitivity : ::testing::Test {
  PaperTables paper = load_paper_tables(source_dir() + "/assets/paper-tables");
  ReportInput in;
  void SetUp() override {
    StructureReport s;
    s.title = "standard tensegrity cantilever beam";
    s.paper_role = kRoleStandardBeam;
    s.cases.push_back(fmpc_run("study/fmpc_n28", 10, InputTiming::NextSample, 0.65, 2000.0));
    using R = StructureReport::SensitivityRun;
    for (auto [np, rate] : {std::pair{5, 0.48}, {10, 0.65}, {20, 0.70}, {50, 0.72}})
      s.sensitivity.push_back(R{"prediction_horizon", fmpc_run("h/" + std::to_string(np), np, InputTiming::NextSample, rate, 2000.0)});
    s.sensitivity.push_back(R{"damping_ratio", fmpc_run("d/0.005", 10, InputTiming::NextSample, 0.67, 2000.0)});
    s.sensitivity.push_back(R{"damping_ratio", fmpc_run("d/0.05", 10, InputTiming::NextSample, 0.63, 2000.0)});
    s.sensitivity.push_back(R{"input_timing", fmpc_run("t/next-sample", 10, InputTiming::NextSample, 0.65, 2000.0)});
    s.sensitivity.push_back(R{"input_timing", fmpc_run("t/hold", 10, InputTiming::Hold, 0.54, 2000.0)});
    s.sensitivity.push_back(R{"saturation", fmpc_run("s/0.5", 10, InputTiming::NextSample, 0.41, 2000.0, 1000.0)});
    in.structures.push_back(std::move(s));
  }
};

}  // namespace

TEST_F(Sensitivity, PointsComeFromTheRecordsInIncreasingValue) {
  const StructureReport& s = in.structures[0];
  const auto h = sensitivity_points(s, "prediction_horizon", kNode);
  ASSERT_EQ(h.size(), 4u);
  EXPECT_EQ(h.front().label, "Np = 5");
  EXPECT_DOUBLE_EQ(h.back().value, 50.0);
  EXPECT_DOUBLE_EQ(h[1].rate_pct, 65.0);
  const auto t = sensitivity_points(s, "input_timing", kNode);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].label, "hold");  // hold first (0), next-sample (1)
  const auto d = sensitivity_points(s, "damping_ratio", kNode);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].label, "0.50 %");
  const auto l = sensitivity_points(s, "saturation", kNode);
  ASSERT_EQ(l.size(), 1u);
  EXPECT_EQ(l[0].label, "1.00 kN (0.50 of the peak)");  // 1000 N of the 2000 N unsaturated peak
}

TEST_F(Sensitivity, SentenceStatesTheRangesAndFollowsTheRuns) {
  ASSERT_TRUE(has_sensitivity(in));
  auto lines = sensitivity_sentences(in, paper);
  ASSERT_EQ(lines.size(), 1u);
  const std::string& s = lines[0];
  EXPECT_EQ(s.rfind("Standard tensegrity cantilever beam (node 32):", 0), 0u) << s;
  EXPECT_NE(s.find("the rate runs from 48.0 % (Np = 5) to 72.0 % (Np = 50); the study's Np = 10 gives 65.0 %"),
            std::string::npos) << s;
  EXPECT_NE(s.find("From 0.50 % to 5.0 % damping it moves from 67.0 % to 63.0 %"), std::string::npos) << s;
  EXPECT_NE(s.find("Held inputs give 54.0 %, next-sample inputs 65.0 %"), std::string::npos) << s;
  EXPECT_NE(s.find("Clipped at 1.00 kN (0.50 of the peak) the rate is 41.0 %"), std::string::npos) << s;
  // A run changes: the best horizon is now 20.
  in.structures[0].sensitivity[2].run.result.nodes[kNode].control_rate = 0.90;
  lines = sensitivity_sentences(in, paper);
  EXPECT_NE(lines[0].find("to 90.0 % (Np = 20)"), std::string::npos) << lines[0];
}

TEST_F(Sensitivity, ChartHasAColumnPerValueAndASeriesPerStructure) {
  const ChartSpec c = sensitivity_chart("c", in, paper, "prediction_horizon");
  EXPECT_EQ(c.x, (std::vector<double>{5, 10, 20, 50}));
  ASSERT_EQ(c.series.size(), 1u);
  EXPECT_EQ(c.series[0].values, (std::vector<double>{48.0, 65.0, 70.0, 72.0}));
  const ChartSpec d = sensitivity_chart("d", in, paper, "damping_ratio");
  ASSERT_EQ(d.x.size(), 2u);  // in percent
  EXPECT_NEAR(d.x[0], 0.5, 1e-12);
  EXPECT_NEAR(d.x[1], 5.0, 1e-12);
  const HtmlTable t = sensitivity_table(in, paper, "t");
  ASSERT_EQ(t.body.size(), 1u);
  EXPECT_EQ(t.body[0][1].text, "65.0 %");
  EXPECT_EQ(t.body[0][2].text, "hold: 54.0 %; next-sample: 65.0 %");
}
