// The verdict's sentences are computed from the runs: each test changes a run
// of the synthetic study and sees its sentence (and outcome) change, with the
// numbers recomputed here from the changed run.
#include "reports/collect.hpp"
#include "reports/headline.hpp"
#include "reports/html.hpp"
#include "reports/paper_comparison.hpp"
#include "reports/paper_verdict.hpp"
#include "synthetic_study.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

using namespace tensegrity;
using namespace tensegrity::reports;
using namespace tensegrity::testing;

namespace {

struct VerdictSentences : ::testing::Test {
  ScratchDir dir;
  ReportInput in;
  PaperTables paper;
  void SetUp() override {
    write_synthetic_study(dir.path(), false);
    in = collect_report({dir.path().string()});
    paper = load_paper_tables(source_dir() + "/assets/paper-tables");
  }
  StructureReport& role(const char* r) { return const_cast<StructureReport&>(*in.by_role(r)); }
  PaperVerdict verdict() const { return paper_verdict(in, paper, {}); }
  static const StructureVerdict& of(const PaperVerdict& v, const std::string& r) {
    for (const auto& s : v.structures)
      if (s.role == r) return s;
    throw std::runtime_error("no verdict for " + r);
  }
  static const VerdictLine& topic(const std::vector<VerdictLine>& ls, const std::string& t) {
    for (const auto& l : ls)
      if (l.topic == t) return l;
    throw std::runtime_error("no line " + t);
  }
  // The paper's Table 4 number of node 32 in `column`.
  double table4(const std::string& column) const {
    for (size_t r = 0; r < paper.table4.rows.size(); ++r)
      if (paper.table4.number(r, "node") == 32) return paper.table4.number(r, column);
    return kNaN;
  }
  // A comparison whose runs are copies of the beam's own uncontrolled and
  // 28 31 32 33 runs, on both plants, the nonlinear controlled run keeping
  // `fraction` of every node's uncontrolled peak.
  static void add_comparison(StructureReport& s, double fraction) {
    PlantComparison pc;
    const CaseResult& u = s.cases[s.uncontrolled_case()];
    const CaseResult& c = s.cases[s.fmpc_case(table4_actuators())];
    for (PlantKind plant : {PlantKind::Linear, PlantKind::Nonlinear})
      for (const CaseResult* run : {&u, &c}) {
        PlantRun r;
        r.plant = plant;
        r.role = run == &u ? "uncontrolled" : "paper";
        r.folder = std::string(plant_kind_name(plant)) + "_" + r.role;
        pc.file.runs.push_back(r);
        CaseResult copy = *run;
        copy.result.plant = plant;
        if (plant == PlantKind::Nonlinear && run == &c)
          for (auto& [id, n] : copy.result.nodes) n.max_abs_m = fraction * u.max_abs(id);
        pc.cases.push_back(copy);
      }
    s.plant_comparison = pc;
  }
};

}  // namespace

TEST(Significant, KeepsTheDigitsAskedForWithoutExponents) {
  EXPECT_EQ(significant(0.314159, 3), "0.314");
  EXPECT_EQ(significant(228.4, 3), "228");
  EXPECT_EQ(significant(19487.0, 3), "19487");
  EXPECT_EQ(significant(-41.4213, 4), "-41.42");
  EXPECT_EQ(significant(0.0, 3), "0");
  EXPECT_EQ(significant(kNaN, 3), "-");
  EXPECT_EQ(significant(9.9996, 3), "10.0");  // rounding up to the next decade keeps 3 digits
  EXPECT_EQ(significant(0.099996, 2), "0.10");
}

TEST(Rayleigh, RatioIsTheClosedFormOfBothTerms) {
  // C = a0 M: zeta = a0 / (2 w); C = a1 K: zeta = a1 w / 2.
  EXPECT_NEAR(rayleigh_ratio(0.2, 0.0, 1.0), 0.2 / (4.0 * M_PI), 1e-15);
  EXPECT_NEAR(rayleigh_ratio(0.0, 0.01, 1.0), 0.01 * M_PI, 1e-15);
}

TEST_F(VerdictSentences, CitesThePaperFromItsData) {
  const PaperVerdict v = verdict();
  EXPECT_FALSE(paper.citation.title.empty());
  EXPECT_NE(v.citation.find(paper.citation.title), std::string::npos) << v.citation;
  ASSERT_EQ(v.structures.size(), 3u);
}

TEST_F(VerdictSentences, ControlRateSentenceFollowsTheRun) {
  StructureReport& s = role(kRoleStandardBeam);
  const double paper_rate = table4("standard_control_rate_pct");
  // The synthetic FMPC run scales every displacement by 0.4: a 60 % rate, within 10 points of 66.5 %.
  VerdictLine l = topic(of(verdict(), kRoleStandardBeam).linear, "control rate");
  EXPECT_EQ(l.outcome, Outcome::Reproduces) << l.sentence;
  EXPECT_NE(l.sentence.find("by " + significant(100.0 * (1.0 - synthetic_fmpc_scale()), 3) + " %"), std::string::npos)
      << l.sentence;
  // A weaker controller: node 32 keeps 90 % of its uncontrolled peak.
  const double u = s.cases[s.uncontrolled_case()].max_abs(32);
  s.cases[s.fmpc_case(table4_actuators())].result.nodes[32].max_abs_m = 0.9 * u;
  l = topic(of(verdict(), kRoleStandardBeam).linear, "control rate");
  EXPECT_EQ(l.outcome, Outcome::DoesNotReproduce) << l.sentence;
  const double rate = 100.0 * (1.0 - 0.9);
  EXPECT_NE(l.sentence.find("by " + significant(rate, 3) + " %"), std::string::npos) << l.sentence;
  EXPECT_NE(l.sentence.find(significant(paper_rate - rate, 3) + " points lower"), std::string::npos) << l.sentence;
  // The open choices as the run made them: the synthetic run's 20 kN limit.
  const double limit = s.cases[s.fmpc_case(table4_actuators())].saturation_N();
  EXPECT_NE(l.sentence.find("input limit " + significant(limit / 1e3, 3) + " kN"), std::string::npos) << l.sentence;
}

TEST_F(VerdictSentences, UncontrolledPeakSentenceFollowsTheRun) {
  StructureReport& s = role(kRoleClusteredBeam);
  const double paper_peak = table4("clustered_uncontrolled_m");
  auto& node = s.cases[s.uncontrolled_case()].result.nodes[32];
  node.max_abs_m = 1.1 * paper_peak;
  VerdictLine l = topic(of(verdict(), kRoleClusteredBeam).linear, "uncontrolled peak");
  EXPECT_EQ(l.outcome, Outcome::Reproduces) << l.sentence;
  EXPECT_NE(l.sentence.find("(1.10 times)"), std::string::npos) << l.sentence;
  node.max_abs_m = 3.0 * paper_peak;
  l = topic(of(verdict(), kRoleClusteredBeam).linear, "uncontrolled peak");
  EXPECT_EQ(l.outcome, Outcome::DoesNotReproduce) << l.sentence;
  EXPECT_NE(l.sentence.find("(3.00 times)"), std::string::npos) << l.sentence;
}

TEST_F(VerdictSentences, PlacementSentenceRatesThePapersSetAgainstTheCertifiedOptimum) {
  StructureReport& t = role(kRoleTower);
  // The synthetic tower has no run of the paper's set: no rating.
  EXPECT_EQ(topic(of(verdict(), kRoleTower).linear, "placement").outcome, Outcome::NotRun);
  CaseResult c = t.cases[t.fmpc_case(synthetic_tower_best(4))];
  for (auto& a : c.result.actuators) a.label = "n0";
  const std::vector<int> set = paper_actuators(kRoleTower, paper);
  for (size_t k = 0; k < set.size(); ++k) c.result.actuators[k].label = "n" + std::to_string(set[k]);
  const double optimum = certified_optimum(t, 4);
  ASSERT_TRUE(std::isfinite(optimum));
  c.result.objective = 2.5 * optimum;
  t.cases.push_back(c);
  VerdictLine l = topic(of(verdict(), kRoleTower).linear, "placement");
  EXPECT_EQ(l.outcome, Outcome::DoesNotReproduce) << l.sentence;
  EXPECT_NE(l.sentence.find("2.50 times the certified optimum of " + significant(optimum, 3) + " m"), std::string::npos)
      << l.sentence;
  t.cases.back().result.objective = 1.01 * optimum;
  l = topic(of(verdict(), kRoleTower).linear, "placement");
  EXPECT_EQ(l.outcome, Outcome::Reproduces) << l.sentence;
}

TEST_F(VerdictSentences, FindingOneOnTheStructureFollowsTheNonlinearRuns) {
  StructureReport &sb = role(kRoleStandardBeam), &cb = role(kRoleClusteredBeam);
  EXPECT_NE(topic(verdict().overall, "finding 1").sentence.find("not run on the structure"), std::string::npos);
  add_comparison(sb, 0.5);  // standard 50 %
  add_comparison(cb, 0.7);  // clustered 30 %
  VerdictLine l = topic(verdict().overall, "finding 1");
  EXPECT_NE(l.sentence.find("on the structure it reverses (0 of 8 Table 4 nodes): standard 50.0 %, clustered 30.0 %"), std::string::npos)
      << l.sentence;
  EXPECT_EQ(l.outcome, Outcome::DoesNotReproduce);
  add_comparison(cb, 0.2);  // clustered 80 %
  l = topic(verdict().overall, "finding 1");
  EXPECT_NE(l.sentence.find("on the structure it holds (8 of 8 Table 4 nodes): standard 50.0 %, clustered 80.0 %"),
            std::string::npos)
      << l.sentence;
  // The structure's own line: the nonlinear rate against the paper's.
  const VerdictLine& r = topic(of(verdict(), kRoleClusteredBeam).structure, "control rate");
  EXPECT_NE(r.sentence.find("by 80.0 %"), std::string::npos) << r.sentence;
  EXPECT_EQ(r.outcome, std::abs(80.0 - table4("clustered_control_rate_pct")) <= kRateAgreementPoints
                           ? Outcome::Reproduces
                           : Outcome::DoesNotReproduce);
}

TEST_F(VerdictSentences, LinearRunOutsideItsRangeIsNotARating) {
  StructureReport& sb = role(kRoleStandardBeam);
  add_comparison(sb, 0.5);
  Validity v;
  v.peak_displacement_m = 60.0;
  v.structure_size_m = 6.0;
  v.displacement_ratio = 10.0;
  v.displacement_verdict = tensegrity::Verdict::Warn;
  sb.plant_comparison->cases[0].result.validity = v;  // the linear uncontrolled run
  VerdictLine l = topic(of(verdict(), kRoleStandardBeam).structure, "linear model from that state");
  EXPECT_NE(l.sentence.find("peak of 60.0 m (1000 % of the structure's 6.00 m, valid below 1.00 %): outside the "
                            "model's range"),
            std::string::npos)
      << l.sentence;
  v.displacement_ratio = 0.005;
  v.displacement_verdict = tensegrity::Verdict::Pass;
  sb.plant_comparison->cases[0].result.validity = v;
  l = topic(of(verdict(), kRoleStandardBeam).structure, "linear model from that state");
  EXPECT_NE(l.sentence.find("within its range"), std::string::npos) << l.sentence;
}

TEST_F(VerdictSentences, PrestressSentenceCountsTheStructuresOutOfEquilibrium) {
  EXPECT_EQ(topic(verdict().overall, "validity").outcome, Outcome::NotRun);
  for (const char* r : {kRoleStandardBeam, kRoleClusteredBeam, kRoleTower}) {
    CheckReport c;
    c.tolerance = 1e-6;
    c.equilibrium.residual_relative = r == kRoleTower ? 0.7512 : 0.7213;
    role(r).check = c;
  }
  VerdictLine l = topic(verdict().overall, "validity");
  EXPECT_NE(l.sentence.find("out of equilibrium on 3 of our 3 structures (residual 72.1-75.1 %"), std::string::npos)
      << l.sentence;
  role(kRoleTower).check->equilibrium.residual_relative = 1e-9;
  l = topic(verdict().overall, "validity");
  EXPECT_NE(l.sentence.find("on 2 of our 3 structures (residual 72.1 %"), std::string::npos) << l.sentence;
}
