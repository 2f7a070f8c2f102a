#include "study_checks.hpp"

#include "reports/control_rates.hpp"
#include "reports/headline.hpp"
#include "reports/paper_findings.hpp"
#include "reports/paper_tables.hpp"
#include "solver/io/json_file.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace fs = std::filesystem;
using namespace tensegrity::reports;

namespace tensegrity::testing {

namespace {

PaperTables paper() { return load_paper_tables(source_dir() + "/assets/paper-tables"); }

// result.json's own control rate (%) of `node` for the FMPC case with these nodes.
double written_rate(const StructureReport& s, const std::vector<int>& nodes, int node) {
  const int k = s.fmpc_case(nodes);
  if (k < 0) return kNaN;
  const auto it = s.cases[k].result.nodes.find(node);
  if (it == s.cases[k].result.nodes.end() || !it->second.control_rate) return kNaN;
  return 100.0 * *it->second.control_rate;
}

// A peak control rate (%) from history.csv against result.json's, computed at
// full precision by the closed loop: the history's values are rounded to 10
// significant digits (relative 5e-10), which moves 100 (1 - c / u) by at most
// 100 * 5e-10 * 2 c / u <= 1e-7 points (c <= u); ten times that bound.
constexpr double kHistoryRatePoints = 1e-6;

}  // namespace

void expect_headlines_match_result_files(const ReportInput& in) {
  const PaperTables p = paper();
  for (const auto& s : in.structures) {
    const Headline h = headline(s, p);
    ASSERT_GE(h.controlled_case, 0) << s.title;
    const auto& n = s.cases[h.controlled_case].result.nodes.at(h.node);
    ASSERT_GE(h.rows.size(), 5u);
    EXPECT_DOUBLE_EQ(h.rows[0].ours, *n.uncontrolled_max_abs_m) << s.title;
    EXPECT_DOUBLE_EQ(h.rows[1].ours, n.max_abs_m) << s.title;
    // The peak rate from the histories equals the closed loop's own.
    EXPECT_NEAR(h.rates.peak_pct, 100.0 * *n.control_rate, kHistoryRatePoints) << s.title;
    EXPECT_NEAR(h.rows[2].ours, 100.0 * *n.control_rate, 1e-9) << s.title;
    EXPECT_TRUE(std::isfinite(h.rates.steady_pct) && std::isfinite(h.rates.rms_pct)) << s.title;
    // The paper's numbers are the tables' (Table 4 node 32 for the beams, Table 8 node 18 for the tower).
    if (s.paper_role == kRoleTower) {
      EXPECT_EQ(h.node, 18);
      EXPECT_DOUBLE_EQ(h.rows[0].paper, 1.94);
      EXPECT_EQ(h.paper_actuators, (std::vector<int>{4, 11, 12, 18}));
      EXPECT_DOUBLE_EQ(h.rows.back().paper, 22.3675);
    } else {
      EXPECT_EQ(h.node, 32);
      EXPECT_DOUBLE_EQ(h.rows[0].paper, s.paper_role == kRoleStandardBeam ? 2.13 : 1.60);
    }
  }
}

void expect_findings_match_result_files(const ReportInput& in) {
  const PaperTables p = paper();
  const std::vector<Finding> f = paper_findings(in, p);
  ASSERT_EQ(f.size(), 6u);
  const StructureReport* std_beam = in.by_role(kRoleStandardBeam);
  const StructureReport* clu_beam = in.by_role(kRoleClusteredBeam);
  const StructureReport* tower = in.by_role(kRoleTower);
  ASSERT_TRUE(std_beam && clu_beam && tower);
  // Finding 1 recounted from result.json's rates: Table 5 at node 33, Table 4 per node.
  int wins = 0, total = 0;
  for (size_t r = 0; r < p.table5.rows.size(); ++r) {
    if (p.table5.text(r, "structure") != "standard") continue;
    const std::vector<int> set = parse_node_list(p.table5.text(r, "actuator_nodes"));
    if (set.empty()) continue;
    ++total;
    if (written_rate(*clu_beam, set, 33) > written_rate(*std_beam, set, 33)) ++wins;
  }
  for (size_t r = 0; r < p.table4.rows.size(); ++r) {
    const int node = static_cast<int>(p.table4.number(r, "node"));
    ++total;
    if (written_rate(*clu_beam, {28, 31, 32, 33}, node) > written_rate(*std_beam, {28, 31, 32, 33}, node)) ++wins;
  }
  EXPECT_EQ(f[0].compared, total);
  EXPECT_EQ(f[0].supporting, wins);
  // Finding 6 from result.json: the spread of each Table 11 placement over nodes 15, 13, 18.
  int similar = 0, placements = 0;
  for (const std::vector<int>& set : {std::vector<int>{4, 11, 18}, {4, 11, 12, 18}, {4, 5, 11, 12, 18},
                                      {4, 11, 12, 13, 18, 19}, {4, 5, 6, 11, 12, 18, 19}}) {
    std::vector<double> r{written_rate(*tower, set, 15), written_rate(*tower, set, 13), written_rate(*tower, set, 18)};
    ASSERT_TRUE(std::all_of(r.begin(), r.end(), [](double v) { return std::isfinite(v); })) << format_node_list(set);
    ++placements;
    if (*std::max_element(r.begin(), r.end()) - *std::min_element(r.begin(), r.end()) < kSimilarSpreadPoints) ++similar;
  }
  EXPECT_EQ(f[5].compared, placements);
  EXPECT_EQ(f[5].supporting, similar);
  for (const auto& x : f) EXPECT_NE(x.verdict, FindingVerdict::NotComputed) << x.number;
}

void expect_plant_comparison_consistent(const ReportInput& in, const fs::path& study) {
  for (const auto& s : in.structures) {
    ASSERT_TRUE(s.plant_comparison.has_value()) << s.title;
    const PlantComparison& pc = *s.plant_comparison;
    const nlohmann::json file = read_json_file((fs::path(s.dir) / kPlantComparisonDir / kPlantComparisonFile).string());
    EXPECT_EQ(file["prestress"], "settled");
    if (!pc.file.ok) {  // a failed settle must say why
      EXPECT_FALSE(pc.file.reason.empty()) << s.title;
      continue;
    }
    EXPECT_EQ(pc.file.runs.size(), 6u) << s.title;
    // None of them is taken for one of the model's own runs.
    for (const auto& c : s.cases) EXPECT_EQ(c.dir.find(kPlantComparisonDir), std::string::npos) << c.dir;
    for (const std::string role : {"uncontrolled", "paper", "afsa"}) {
      const CaseResult* lin = pc.find(PlantKind::Linear, role);
      const CaseResult* nl = pc.find(PlantKind::Nonlinear, role);
      if (!lin || !nl) {
        ADD_FAILURE() << s.title << " " << role << ": a run failed";
        continue;
      }
      EXPECT_EQ(lin->result.plant, PlantKind::Linear);
      EXPECT_EQ(nl->result.plant, PlantKind::Nonlinear);
      ASSERT_TRUE(nl->result.prestress.has_value());
      EXPECT_EQ(nl->result.prestress->mode, PrestressMode::Settled);
      // The nonlinear run's own linear reference is the linear run (two code paths).
      ASSERT_TRUE(nl->result.nonlinear.has_value());
      const double lin_objective = nl->result.nonlinear->linear_model_objective;
      EXPECT_NEAR(lin_objective, lin->objective(), 1e-9 * lin->objective()) << s.title << " " << role;
      EXPECT_TRUE(nl->result.validity && nl->result.validity->has_linear_difference);
      if (role == "uncontrolled") continue;
      // Rates from the histories against the closed loop's own (same-plant baseline).
      const int node = headline_node(s, paper());
      for (const CaseResult* c : {lin, nl}) {
        const CaseResult* unc = pc.find(c->result.plant, "uncontrolled");
        ASSERT_NE(unc, nullptr);
        const ControlRates r = case_rates(*unc, *c, node, s.model.load_hz);
        EXPECT_NEAR(r.peak_pct, 100.0 * *c->result.nodes.at(node).control_rate, kHistoryRatePoints)
            << s.title << " " << c->dir;
        EXPECT_DOUBLE_EQ(*c->result.uncontrolled_objective, unc->objective());
      }
    }
  }
  (void)study;
}

}  // namespace tensegrity::testing
