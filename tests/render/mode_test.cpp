// `render MODEL --mode N`: the motion is the natural mode itself (an
// eigenvector of K phi = w^2 M phi, checked by its residual, not by the
// solver that found it), the positions the animation draws are the
// structure's plus scale * amplitude * sin(2 pi f t) * phi, the frames differ,
// and the command's JSON summary reports the same mode `modes` lists.
#include "render/mode_motion.hpp"
#include "render/render_job.hpp"
#include "render/result_reader.hpp"
#include "solver/io/result_files.hpp"
#include "solver/mechanics/mechanics.hpp"
#include "tests/render/render_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace tensegrity::render {
namespace {
using namespace testing;
namespace fs = std::filesystem;

// The shape over the free DOFs, in the mechanics' numbering.
Eigen::VectorXd shape_vector(const Model& model, const Mechanics& mech, const ModeMotion& m) {
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(mech.dofs.count);
  for (size_t n = 0; n < model.nodes.size(); ++n)
    for (int a = 0; a < 3; ++a)
      if (mech.dofs.dof[n][a] >= 0) phi[mech.dofs.dof[n][a]] = m.shape[n][a];
  return phi;
}

TEST(ModeMotion, IsTheNaturalModeAtTheStatedAmplitude) {
  const Model model = bundled_model("prism3");
  const Mechanics mech(model);
  for (int mode : {1, 2, 4}) {
    ModeMotionOptions o;
    o.mode = mode;
    o.frames_per_cycle = 8;
    o.cycles = 2;
    const ModeMotion m = mode_motion(model, o);
    // An eigenvector of the generalized problem with the reported eigenvalue.
    const Eigen::VectorXd phi = shape_vector(model, mech, m);
    const Eigen::VectorXd Kphi = mech.K * phi;
    const Eigen::VectorXd residual = Kphi - m.omega2 * mech.mass.cwiseProduct(phi);
    EXPECT_LT(residual.norm(), 1e-9 * Kphi.norm()) << "mode " << mode;
    EXPECT_NEAR(m.frequency_hz, std::sqrt(m.omega2) / (2 * M_PI), 1e-12 * m.frequency_hz);
    // Largest nodal displacement 1; amplitude a tenth of the diagonal.
    double largest = 0.0;
    for (const auto& v : m.shape) largest = std::max(largest, v.norm());
    EXPECT_NEAR(largest, 1.0, 1e-12);
    Eigen::Vector3d lo = model.nodes[0].xyz, hi = lo;
    for (const auto& n : model.nodes) lo = lo.cwiseMin(n.xyz), hi = hi.cwiseMax(n.xyz);
    EXPECT_NEAR(m.amplitude_m, 0.1 * (hi - lo).norm(), 1e-15);
    EXPECT_EQ(m.series.rows(), 2 * 8 + 1);
    EXPECT_NEAR(m.series.end_time(), 2.0 / m.frequency_hz, 1e-12 / m.frequency_hz);
  }
}

// The mode's motion is an ordinary run record: written by the solver's
// writer, it reads back through the renderer's reader (which checks its
// columns against the model) as the same record and the same derived series.
TEST(ModeMotion, IsARunRecordTheReadersAccept) {
  const Model model = bundled_model("prism3");
  ModeMotionOptions o;
  o.mode = 3;
  o.frames_per_cycle = 6;
  const ModeMotion m = mode_motion(model, o);
  const fs::path dir = fs::path(::testing::TempDir()) / "mode_record";
  fs::remove_all(dir);
  write_simulation(dir.string(), m.series.record);
  const ResultSeries back = read_result(dir.string(), model);
  // history.csv keeps times exact and values to kHistorySignificantDigits.
  auto within_rounding = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
    for (Eigen::Index i = 0; i < a.size(); ++i)
      if (!(std::abs(a.data()[i] - b.data()[i]) <= kHistoryRelativeRounding * std::abs(b.data()[i])))
        return false;
    return true;
  };
  const TimeHistory& h = back.record.history;
  const TimeHistory& g = m.series.record.history;
  EXPECT_EQ(h.t, g.t);
  EXPECT_TRUE(within_rounding(h.displacement, g.displacement));
  EXPECT_TRUE(within_rounding(h.inputs, g.inputs));
  EXPECT_TRUE(within_rounding(h.element_forces, g.element_forces));
  EXPECT_EQ(h.free_axes, g.free_axes);
  EXPECT_EQ(h.element_labels, g.element_labels);
  EXPECT_EQ(back.result().case_label, m.series.result().case_label);
  // u is a projection of the displacements: a sum of up to three rounded terms.
  EXPECT_TRUE((back.u - m.series.u).cwiseAbs().maxCoeff() <= 3 * kHistoryRelativeRounding * g.displacement.cwiseAbs().maxCoeff());
  EXPECT_EQ(back.reference_offset, m.series.reference_offset);
  fs::remove_all(dir);
}

TEST(ModeMotion, TheAnimationDrawsTheModeShapeScaled) {
  const Model model = bundled_model("prism3");
  ModeMotionOptions o;
  o.mode = 2;
  o.frames_per_cycle = 12;
  const ModeMotion m = mode_motion(model, o);
  AnimationOptions a;
  a.width = 160, a.height = 120;
  a.schedule.stride = 1;
  const Animation animation(model, {m.series}, a);
  ASSERT_EQ(animation.frame_count(), 13);
  const double scale = animation.displacement_scale();
  EXPECT_EQ(scale, 1.0);  // the amplitude is already visible: drawn at true size
  double moved = 0.0;
  for (int k = 0; k < animation.frame_count(); ++k) {
    const double t = animation.frame_time(k);
    const double wave = std::sin(2 * M_PI * m.frequency_hz * t);
    const std::vector<Eigen::Vector3d> p = animation.positions(k, 0);
    for (size_t n = 0; n < model.nodes.size(); ++n) {
      const Eigen::Vector3d expected = model.nodes[n].xyz + scale * m.amplitude_m * wave * m.shape[n];
      EXPECT_LT((p[n] - expected).norm(), 1e-9 * m.amplitude_m) << "frame " << k << " node " << n;
      moved = std::max(moved, (p[n] - model.nodes[n].xyz).norm());
    }
  }
  EXPECT_NEAR(moved, m.amplitude_m, 1e-9 * m.amplitude_m);  // at the quarter period
}

TEST(ModeMotion, BadModeOptionsNameTheFlag) {
  const Model model = bundled_model("prism3");
  ModeMotionOptions o;
  o.mode = 1000;
  try {
    mode_motion(model, o);
    ADD_FAILURE();
  } catch (const ModelError& e) {
    EXPECT_EQ(e.place(), "--mode");
  }
  o = {};
  o.frames_per_cycle = 1;
  EXPECT_THROW(mode_motion(model, o), ModelError);
}

struct CliOut {
  int status;
  std::string out, err;
};

CliOut cli(const std::string& args, const TempDir& dir) {
  const std::string out = dir / "stdout.txt", err = dir / "stderr.txt";
  const int s = std::system((std::string(TENSEGRITY_CLI) + " " + args + " >" + out + " 2>" + err).c_str());
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  return {WIFEXITED(s) ? WEXITSTATUS(s) : -1, slurp(out), slurp(err)};
}

std::string bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(ModeCli, AnimatesTheModeThatModesLists) {
  TempDir dir("mode_cli");
  const std::string model = source_path("models/prism3.json");
  CliOut r = cli("modes " + model + " -n 3 --json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json modes = nlohmann::json::parse(r.out);
  r = cli("render " + model + " --mode 3 --mode-frames 8 --width 160 --height 120 --no-hud --out " + (dir / "f") +
              " --json",
          dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "tensegrity-render-summary");
  ASSERT_EQ(j["frames"].get<int>(), 9);
  const nlohmann::json& mode = j["mode"];
  EXPECT_EQ(mode["mode"], 3);
  const double f = modes["modes"][2]["frequency_hz"].get<double>();
  EXPECT_NEAR(mode["frequency_hz"].get<double>(), f, 1e-12 * f);
  for (int k = 0; k < 9; ++k)
    EXPECT_NEAR(j["frame_times_s"][k].get<double>(), k / (8 * f), 1e-9 / f) << k;
  // The JSON shape is the `modes` shape up to its scaling: the same direction.
  double dot = 0, aa = 0, bb = 0;
  for (const auto& [id, v] : modes["modes"][2]["shape"].items())
    for (int a = 0; a < 3; ++a) {
      const double x = v[a].get<double>(), y = mode["shape"][id][a].get<double>();
      dot += x * y, aa += x * x, bb += y * y;
    }
  EXPECT_NEAR(std::abs(dot) / std::sqrt(aa * bb), 1.0, 1e-12);
  // Frames at rest (t = 0, T/2) and at the peaks (T/4, 3T/4) differ; the two rests agree.
  const auto frame = [&](int k) { return bytes(j["files"]["frames"][k].get<std::string>()); };
  EXPECT_NE(frame(0), frame(2));
  EXPECT_NE(frame(2), frame(6));
  EXPECT_EQ(frame(0), frame(8));
}

TEST(ModeCli, BadRenderFlagsExitTwoNamingTheFlag) {
  TempDir dir("mode_cli_bad");
  const std::string model = source_path("models/prism3.json");
  const std::pair<std::string, std::string> cases[] = {
      {"--mode 999", "command line: --mode:"},
      {"--mode 1 --mode-frames 1", "command line: --mode-frames:"},
      {"--width 0", "command line: --width"},
      {"--view sideways", "command line: --view:"},
      {"--gl bogus", "command line: --gl:"},
      {"--force-range 5,1", "command line: --force-range:"},
      {"--ortho --perspective", "command line: --ortho:"},
  };
  for (const auto& [flags, message] : cases) {
    const CliOut r = cli("render " + model + " " + flags + " --out " + (dir / "f"), dir);
    EXPECT_EQ(r.status, 2) << flags << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << flags << "\n" << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << flags << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "f"));
}

}  // namespace
}  // namespace tensegrity::render
