// What the gaps come from: the single-mode inversion against the forward
// formula, and the table's numbers for the bundled tower against a direct
// solve of its linear model.
#include "reports/html.hpp"
#include "reports/reconstruction_gap.hpp"
#include "solver/mechanics/mechanics.hpp"
#include "test_support.hpp"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <tuple>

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
  EXPECT_DOUBLE_EQ(g.amplification() * g.start_up() * g.static_m, g.peak_m);
}

// A structure k times as stiff with the same mass, one undamped mode: static
// response / k, first mode sqrt(k) f1, amplification 1 / |1 - (load / f1')^2|,
// the same start-up over the one-mode steady state as ours.
double same_mass_peak(const ReconstructionGap& g, double k) {
  auto one_mode = [&](double f1) { return 1.0 / std::abs(1.0 - std::pow(g.load_hz / f1, 2)); };
  const double start_up = g.peak_m / (g.static_m * one_mode(g.first_mode_hz));
  return g.static_m / k * one_mode(std::sqrt(k) * g.first_mode_hz) * start_up;
}

TEST(ReconstructionGap, SameMassStiffnessMovesTheFirstModeWithIt) {
  // (load, f1, the paper's structure's k): a tower-like load above our first
  // mode that only a much stiffer structure (past resonance) matches; a
  // beam-like load below it; one where both roots are positive.
  for (auto [load, f1, k] : {std::tuple{0.318, 0.173, 11.0}, {0.318, 1.08, 0.84}, {0.3, 0.3 / std::sqrt(3.0), 2.0}}) {
    ReconstructionGap g;
    g.load_hz = load;
    g.first_mode_hz = f1;
    g.static_m = 1.0;
    g.harmonic_m = 1.2;
    g.peak_m = 2.5;
    g.paper_peak_m = same_mass_peak(g, k);  // the paper's peak is that structure's
    EXPECT_NEAR(g.same_mass_stiffness_ratio(), k, 1e-9 * k) << load << " " << f1;
    EXPECT_NEAR(same_mass_peak(g, g.same_mass_stiffness_ratio()), g.paper_peak_m, 1e-9 * g.paper_peak_m);
    EXPECT_NEAR(g.same_mass_first_mode_hz(), std::sqrt(k) * f1, 1e-9 * f1);
    const std::string s = gap_sentence(g);
    EXPECT_NE(s.find(significant(k, 3) + " times as stiff as ours"), std::string::npos) << s;
    EXPECT_NE(s.find(std::string(std::sqrt(k) * f1 > load ? "above" : "below") + " the load's"), std::string::npos) << s;
  }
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
