// What the gaps come from: the single-mode inversion against the forward
// formula, and the table's numbers for the bundled tower against a direct
// solve of its linear model.
#include "reports/html.hpp"
#include "reports/reconstruction_gap.hpp"
#include "solver/mechanics/mechanics.hpp"
#include "test_support.hpp"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

using namespace tensegrity;
using namespace tensegrity::reports;
using namespace tensegrity::testing;

namespace {

// A gap whose paper peak is what one undamped mode at `paper_f1` gives with
// our static response and start-up.
ReconstructionGap forward(double load_hz, double f1, double paper_f1) {
  ReconstructionGap g;
  g.load_hz = load_hz;
  g.first_mode_hz = f1;
  g.static_m = 0.8;
  g.harmonic_m = 1.0;
  g.peak_m = 1.25;
  const double r = load_hz / paper_f1;
  g.paper_peak_m = g.static_m * g.start_up() / std::abs(1.0 - r * r);
  return g;
}

}  // namespace

TEST(ReconstructionGap, ImpliedFirstModeInvertsTheSingleModeAmplification) {
  EXPECT_NEAR(forward(0.3, 1.0, 0.6).implied_first_mode_hz(), 0.6, 1e-12);    // below resonance
  EXPECT_NEAR(forward(0.3, 0.15, 0.1).implied_first_mode_hz(), 0.1, 1e-12);   // above, like the tower
  ReconstructionGap g = forward(0.3, 1.0, 0.6);
  g.paper_peak_m = 0.5 * g.static_m * g.start_up();  // attenuation: no mode below the load gives it
  EXPECT_TRUE(std::isnan(g.implied_first_mode_hz()));
  EXPECT_DOUBLE_EQ(g.implied_stiffness_ratio(), g.peak_m / g.paper_peak_m);
  EXPECT_DOUBLE_EQ(g.amplification() * g.start_up() * g.static_m, g.peak_m);
}

TEST(ReconstructionGap, TheTowersRowIsItsLinearModelAtTheTopNode) {
  ReportInput in;
  StructureReport st;
  st.title = "tower";
  st.paper_role = kRoleTower;
  st.model.file = source_dir() + "/models/clustered_tower.json";
  in.structures.push_back(st);
  const PaperTables paper = load_paper_tables(source_dir() + "/assets/paper-tables");
  const std::vector<ReconstructionGap> gaps = reconstruction_gaps(in, paper);
  ASSERT_EQ(gaps.size(), 1u);
  const ReconstructionGap& g = gaps[0];
  ASSERT_TRUE(g.error.empty()) << g.error;
  EXPECT_EQ(g.node, 18);  // the top row of Table 8
  const Model m = load_model(st.model.file);
  const Mechanics mech(m);
  EXPECT_NEAR(g.first_mode_hz, natural_modes(mech.mass, mech.K).frequencies_hz[0], 1e-12);
  EXPECT_NEAR(g.load_hz, 2.0 / (2.0 * M_PI), 1e-15);  // the paper's sin(2 t + 40)
  Eigen::VectorXd p = Eigen::VectorXd::Zero(mech.dofs.count);
  for (const Load& l : m.loads) p += l.function.amplitude * mech.dofs.nodal_directions(l.nodes, l.direction).rowwise().sum();
  const Eigen::VectorXd q = mech.K.llt().solve(p);
  EXPECT_NEAR(g.static_m, std::abs(q[mech.dofs(m.node_index(18), 0)]), 1e-9 * g.static_m);  // X, the observed direction
  EXPECT_TRUE(std::isnan(g.peak_m));  // no runs given
  const HtmlTable t = reconstruction_gap_table(gaps, "t");
  ASSERT_EQ(t.body.size(), 1u);
  EXPECT_EQ(t.body[0][5].text, fixed(g.static_m, 3));
}

TEST(ReconstructionGap, AModelThatCannotBeReadIsARowSayingWhy) {
  ReportInput in;
  StructureReport st;
  st.title = "tower";
  st.paper_role = kRoleTower;
  st.model.file = "/nonexistent/tower.json";
  in.structures.push_back(st);
  const auto gaps = reconstruction_gaps(in, load_paper_tables(source_dir() + "/assets/paper-tables"));
  ASSERT_EQ(gaps.size(), 1u);
  EXPECT_NE(gaps[0].error.find("/nonexistent/tower.json"), std::string::npos) << gaps[0].error;
  EXPECT_NE(gap_sentence(gaps[0]).find("not analysed"), std::string::npos);
}

TEST(ReconstructionGap, BeamsSentenceComparesTheClusteredWithTheStandard) {
  ReconstructionGap s, c;
  s.role = kRoleStandardBeam;
  c.role = kRoleClusteredBeam;
  s.node = c.node = 32;
  s.static_m = 1.0, c.static_m = 1.5;
  s.harmonic_m = 1.0, c.harmonic_m = 2.0;
  s.peak_m = 2.0, c.peak_m = 5.0;
  s.paper_peak_m = 2.0, c.paper_peak_m = 1.5;
  s.first_mode_hz = 1.0, c.first_mode_hz = 0.8;
  const std::string text = beams_sentence({s, c});
  EXPECT_NE(text.find("(node 32): statically ours moves 1.50 times as far, in steady state 2.00 times, at its peak "
                      "2.50 times"), std::string::npos) << text;
  EXPECT_NE(text.find("the paper's peaks give 0.75"), std::string::npos) << text;
  EXPECT_TRUE(beams_sentence({s}).empty());
}
