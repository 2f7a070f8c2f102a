// Every family at a few sizes: the model loads, counts follow the closed
// forms in the parameters, and the prestress passes the independent dense
// checks of solver/mechanics (equilibrium residual ~ 0 relative to the level,
// signs, positive definite tangent stiffness).
#include "solver/generate/families.hpp"
#include "solver/mechanics/mechanics.hpp"
#include "solver/mechanics/prestress.hpp"
#include "solver/mechanics/sparse_mechanics.hpp"

#include <gtest/gtest.h>

#include <string>

namespace tensegrity::generate {
namespace {

struct Counts {
  long nodes, struts, cables, clustered, clustered_segments;
};

Model load(const GeneratedModel& g) { return parse_model(g.text, "generated.json"); }

Counts count(const Model& m) {
  Counts c{static_cast<long>(m.nodes.size()), 0, 0, 0, 0};
  for (const Element& el : m.elements) {
    if (el.clustered) {
      ++c.clustered;
      c.clustered_segments += el.segment_count();
    } else {
      ++(el.kind == MemberKind::Strut ? c.struts : c.cables);
    }
  }
  return c;
}

// check_prestress is dense and independent of the generator's own sparse
// residual: its equilibrium matrix is solver/mechanics' eq. 3 assembly.
void expect_passes_check(const GeneratedModel& g, double level) {
  Model m = load(g);
  CheckOptions options;
  options.compute_closest = false;
  PrestressReport r = check_prestress(m, options);
  EXPECT_NEAR(r.equilibrium.max_member_force_N, level, 1e-9 * level);
  EXPECT_LT(r.equilibrium.residual_relative, 1e-12) << "residual " << r.equilibrium.residual_max_N << " N";
  EXPECT_TRUE(r.signs_ok);
  EXPECT_TRUE(r.stiffness.positive_definite) << r.stiffness.min_eigenvalue_N_per_m;
  EXPECT_GE(r.subspaces.self_stress_count, 1);
  // Damping resolves (two distinct frequencies) and M, K, C are finite.
  Mechanics mech(m);
  EXPECT_TRUE(mech.C.allFinite());
}

TEST(GeneratePrism, CountsAndChecksForSeveralN) {
  for (int n : {3, 4, 5, 8}) {
    PrismParams p;
    p.struts = n;
    GeneratedModel g = finish_model("prism", prism_family(p), {}, "prism.json");
    Counts c = count(load(g));
    EXPECT_EQ(c.nodes, 2 * n);
    EXPECT_EQ(c.struts, n);
    EXPECT_EQ(c.cables, 3 * n);
    expect_passes_check(g, 385000.0);
  }
}

TEST(GenerateTower, CountsAndChecksStandardAndClustered) {
  for (int n : {3, 4, 5})
    for (int L : {1, 2, 6})
      for (bool clustered : {false, true}) {
        TowerParams p;
        p.struts = n;
        p.layers = L;
        p.clustered = clustered;
        SCOPED_TRACE("n " + std::to_string(n) + " L " + std::to_string(L) + (clustered ? " clustered" : ""));
        GeneratedModel g = finish_model("tower", tower_family(p), {}, "tower.json");
        Counts c = count(load(g));
        EXPECT_EQ(c.nodes, n * (L + 1));
        EXPECT_EQ(c.struts, n * L);
        // n (L + 1) level-polygon cables; n L corner-chain segments.
        EXPECT_EQ(c.cables, n * (L + 1) + (clustered ? 0 : n * L));
        EXPECT_EQ(c.clustered, clustered ? n : 0);
        EXPECT_EQ(c.clustered_segments, clustered ? n * L : 0);
        expect_passes_check(g, 439134.83);
      }
}

// Cells m x n: lower nodes (n+1)(m+1), upper (n+1)m + n(m+1); 4 struts, 4
// bracing and 4 upper cables per cell, n(m+1) + m(n+1) lower edges.
void expect_lattice_counts(const Counts& c, int m, int n, bool clustered) {
  const long cells = static_cast<long>(m) * n;
  EXPECT_EQ(c.nodes, (n + 1L) * (m + 1) + (n + 1L) * m + n * (m + 1L));
  EXPECT_EQ(c.struts, 4 * cells);
  const long lower = n * (m + 1L) + m * (n + 1L);
  const long x_lines = n >= 2 ? m + 1 : 0, y_lines = m >= 2 ? n + 1 : 0, zigzags = n >= 2 ? 2L * m : 0;
  const long clustered_segments = (n >= 2 ? n * (m + 1L) : 0) + (m >= 2 ? m * (n + 1L) : 0) + zigzags * 2 * (n - 1);
  EXPECT_EQ(c.clustered, clustered ? x_lines + y_lines + zigzags : 0);
  EXPECT_EQ(c.clustered_segments, clustered ? clustered_segments : 0);
  EXPECT_EQ(c.cables + c.clustered_segments, 8 * cells + lower);
}

TEST(GenerateBeam, CountsAndChecksStandardAndClustered) {
  for (int N : {1, 2, 3, 6})
    for (bool clustered : {false, true}) {
      BeamParams p;
      p.units = N;
      p.clustered = clustered;
      SCOPED_TRACE("N " + std::to_string(N) + (clustered ? " clustered" : ""));
      GeneratedModel g = finish_model("beam", beam_family(p), {}, "beam.json");
      Model m = load(g);
      expect_lattice_counts(count(m), 1, N, clustered);
      EXPECT_EQ(static_cast<long>(m.nodes.size()), 5 * N + 3);  // the paper's 33 for six units
      expect_passes_check(g, 385000.0);
    }
}

TEST(GenerateGrid, CountsAndChecksStandardAndClustered) {
  for (auto [m, n] : {std::pair{1, 1}, {2, 3}, {3, 2}, {4, 4}})
    for (bool clustered : {false, true}) {
      GridParams p;
      p.rows = m;
      p.cols = n;
      p.clustered = clustered;
      SCOPED_TRACE(std::to_string(m) + " x " + std::to_string(n) + (clustered ? " clustered" : ""));
      GeneratedModel g = finish_model("grid", grid_family(p), {}, "grid.json");
      expect_lattice_counts(count(load(g)), m, n, clustered);
      expect_passes_check(g, 385000.0);
    }
}

TEST(GenerateGrid, NonSquareCellsAndOtherDepthStillSelfEquilibrated) {
  // Force densities of a self-stress survive an affine map of the geometry,
  // so rectangular cells keep the quadruplex's self-stress.
  GridParams p;
  p.rows = 2;
  p.cols = 3;
  p.cell_length_m = 2.0;
  p.cell_width_m = 1.25;
  p.height_m = 1.1;
  expect_passes_check(finish_model("grid", grid_family(p), {}, "grid.json"), 385000.0);
}

TEST(GenerateSettings, OptionsReachTheModel) {
  CommonOptions o;
  o.prestress_N = 1000.0;
  o.materials.cable_area_m2 = 2e-4;
  o.load_direction = Eigen::Vector3d(0, 2, 0);
  o.load_amplitude_N = 55.0;
  o.load_omega_rad_s = 3.0;
  o.actuators = std::vector<int>{25, 26};
  o.prediction_horizon = 20;
  o.control_horizon = 5;
  o.damping_modes = std::array<int, 2>{2, 4};
  GeneratedModel g = finish_model("tower", tower_family({}), o, "tower.json");
  Model m = load(g);
  EXPECT_NEAR(check_prestress(m, CheckOptions{.compute_closest = false}).equilibrium.max_member_force_N, 1000.0, 1e-9);
  for (const Element& el : m.elements) {
    if (el.kind == MemberKind::Cable) {
      EXPECT_EQ(el.area, 2e-4);
    }
  }
  ASSERT_EQ(m.loads.size(), 1u);
  EXPECT_EQ(m.loads[0].direction, Eigen::Vector3d::UnitY());
  EXPECT_EQ(m.loads[0].function.amplitude, 55.0);
  EXPECT_EQ(m.loads[0].function.omega, 3.0);
  EXPECT_EQ(m.loads[0].nodes.size(), m.free_nodes().size());
  ASSERT_EQ(m.control.default_actuators.size(), 2u);
  EXPECT_EQ(m.control.default_actuators[0].target, m.node_index(25));
  EXPECT_EQ(m.control.default_actuators[1].target, m.node_index(26));
  EXPECT_EQ(m.control.observed_direction, Eigen::Vector3d::UnitY());
  EXPECT_EQ(m.control.prediction_horizon, 20);
  EXPECT_EQ(m.control.control_horizon, 5);
  EXPECT_EQ(m.damping.modes[0], 2);
  EXPECT_EQ(m.damping.modes[1], 4);
  EXPECT_EQ(g.document["provenance"]["generator"]["settings"]["prestress_N"], 1000.0);
}

TEST(GenerateScale, LargeTowerAndTenThousandDofGridAreSelfEquilibrated) {
  TowerParams t;
  t.layers = 96;
  t.clustered = true;
  GeneratedModel tower = finish_model("tower", tower_family(t), {}, "tower96.json");
  EXPECT_EQ(tower.report.free_dof_count, 4 * 96 * 3);
  EXPECT_LT(tower.report.residual_relative, 1e-12);
  GridParams p;
  p.rows = p.cols = 33;
  GeneratedModel grid = finish_model("grid", grid_family(p), {}, "grid33.json");
  EXPECT_EQ(grid.report.free_dof_count, 3 * (lattice_node_count(33, 33) - 4 * 33));
  EXPECT_GT(grid.report.free_dof_count, 9500);
  EXPECT_LT(grid.report.residual_relative, 1e-12);
  EXPECT_EQ(grid.report.sign_offender_count, 0);
  EXPECT_FALSE(grid.report.stability_checked);  // left to check: dense eigenvalues at this size
}

// The smallest elastic eigenvalue of a slender structure falls as the fourth
// power of its length (min / max eigenvalue 7e-10 for the 48-layer tower,
// 1e-11 clustered, 2e-11 for the 48-unit beam), so stability is judged
// against the round-off of the eigenvalues (n eps max |eigenvalue|), not a
// fixed fraction of the largest. The independent truth is Sylvester's law of
// inertia: K's LDL^T factors have no negative pivot. The same tolerance still
// finds the exact zero modes: held at one node, the structure keeps its three
// rigid rotations.
void expect_stable_and_rotations_found(const Model& model, const std::string& what) {
  SCOPED_TRACE(what);
  const Eigen::VectorXd t = given_prestress(model);
  const StiffnessCheck s = stiffness_check(model, t);
  ASSERT_TRUE(s.evaluated) << s.message;
  const DofMap dofs(model);
  EXPECT_EQ(eigenvalues_below(sparse_stiffness(model, dofs, t), 0.0), 0);
  EXPECT_GT(s.min_eigenvalue_N_per_m, s.tolerance_N_per_m);
  EXPECT_TRUE(s.positive_definite) << "min eigenvalue " << s.min_eigenvalue_N_per_m << " N/m, tolerance "
                                   << s.tolerance_N_per_m;
  Model held = model;
  const int anchor = [&] {
    for (size_t n = 0; n < held.nodes.size(); ++n)
      if (held.fixed[n][0] && held.fixed[n][1] && held.fixed[n][2]) return static_cast<int>(n);
    return -1;
  }();
  ASSERT_GE(anchor, 0);
  for (size_t n = 0; n < held.nodes.size(); ++n)
    if (static_cast<int>(n) != anchor) held.fixed[n] = {false, false, false};
  const StiffnessCheck h = stiffness_check(held, t);
  ASSERT_TRUE(h.evaluated) << h.message;
  EXPECT_EQ(h.nonpositive_eigenvalue_count, 3);
  EXPECT_FALSE(h.positive_definite);
}

TEST(GenerateScale, SlenderTowersAndBeamsAreStableUnderTheirPrestress) {
  for (bool clustered : {false, true}) {
    TowerParams t;
    t.layers = 48;
    t.clustered = clustered;
    expect_stable_and_rotations_found(load(finish_model("tower", tower_family(t), {}, "tower48.json")),
                                      clustered ? "48-layer clustered tower" : "48-layer tower");
  }
  BeamParams b;
  b.units = 48;  // 720 free DOFs: the sparse stiffness check
  expect_stable_and_rotations_found(load(finish_model("beam", beam_family(b), {}, "beam48.json")), "48-unit beam");
  PrismParams p;
  p.struts = 60;
  expect_stable_and_rotations_found(load(finish_model("prism", prism_family(p), {}, "prism60.json")), "60-strut prism");
}

}  // namespace
}  // namespace tensegrity::generate
