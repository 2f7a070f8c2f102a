// `tensegrity simulate` end to end: the files it writes follow
// docs/result-format.md and agree with each other; bad input exits 2 and
// leaves nothing behind.
#include "solver/io/result_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace tensegrity {
namespace {
namespace fs = std::filesystem;

struct Cli {
  int status;
  std::string output;
};

Cli cli(const std::string& args) {
  const fs::path log = fs::temp_directory_path() / ("fmpc_cli_" + std::to_string(::getpid()) + ".log");
  const std::string cmd = std::string(TENSEGRITY_CLI) + " " + args + " > " + log.string() + " 2>&1";
  const int raw = std::system(cmd.c_str());
  std::ifstream f(log);
  std::stringstream s;
  s << f.rdbuf();
  fs::remove(log);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, s.str()};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("fmpc_cli_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  return d;
}

const std::string kTower = std::string(TENSEGRITY_SOURCE_DIR) + "/models/clustered_tower.json";
const std::string kShort = " --end-time 2 --prediction-horizon 20 --control-horizon 5";

TEST(SimulateCli, WritesConsistentResultAndHistory) {
  const fs::path out = fresh_dir("fmpc");
  const Cli r = cli("simulate " + kTower + " --controller fmpc --actuators 4,11,12,18" + kShort +
                    " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const SimulationRecord f = read_simulation(out.string());
  const SimulationResult& res = f.result;
  const TimeHistory& h = f.history;
  EXPECT_EQ(res.controller, Controller::Fmpc);
  EXPECT_EQ(res.actuator_labels(), (std::vector<std::string>{"n4", "n11", "n12", "n18"}));
  EXPECT_EQ(res.steps, 100);
  EXPECT_EQ(res.nodes.size(), 24u);  // every free node
  ASSERT_EQ(h.rows(), res.steps + 1);
  EXPECT_EQ(h.node_ids.size(), 24u);
  EXPECT_EQ(h.actuator_labels, res.actuator_labels());
  EXPECT_EQ(h.element_labels.front(), "m1");
  EXPECT_EQ(h.element_labels.back(), "c4");  // the tower's four corner chains
  EXPECT_NEAR(h.t[res.steps], 2.0, 1e-12);
  // result.json's numbers are those of the history (independent recomputation),
  // to the history's precision: 10 significant digits, a relative rounding of
  // at most 5e-10 per value (docs/result-format.md).
  const double digits = 5e-10;
  double objective = 0.0;
  for (const auto& [id, n] : res.nodes) {
    const int c = h.node_column(id);
    ASSERT_GE(c, 0);
    const Eigen::VectorXd u = h.along(c, res.observed_direction).cwiseAbs();
    EXPECT_NEAR(n.max_abs_m, u.maxCoeff(), digits * n.max_abs_m);
    EXPECT_NEAR(n.mean_abs_m, u.mean(), digits * u.mean());
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_NEAR(n.max_abs_xyz_m[axis], h.displacement.col(3 * c + axis).cwiseAbs().maxCoeff(),
                  digits * n.max_abs_xyz_m[axis]);
    ASSERT_TRUE(n.control_rate.has_value());
    EXPECT_NEAR(*n.control_rate, (*n.uncontrolled_max_abs_m - n.max_abs_m) / *n.uncontrolled_max_abs_m, 1e-12);
    objective += u.mean() + u.maxCoeff();
  }
  EXPECT_NEAR(res.objective, objective, digits * objective);
  for (size_t a = 0; a < res.actuators.size(); ++a) {
    const Eigen::VectorXd u = h.inputs.col(static_cast<Eigen::Index>(a));
    EXPECT_NEAR(res.actuators[a].peak, u.cwiseAbs().maxCoeff(), digits * res.actuators[a].peak);
    EXPECT_NEAR(res.actuators[a].rms, std::sqrt(u.squaredNorm() / u.size()), digits * res.actuators[a].rms);
    EXPECT_STREQ(res.actuators[a].unit(), "N");
  }
  ASSERT_TRUE(res.fmpc.has_value());
  EXPECT_EQ(res.fmpc->prediction_horizon, 20);
  for (auto& p : fs::directory_iterator(out)) EXPECT_EQ(p.path().string().find(".tmp"), std::string::npos);
}

TEST(SimulateCli, UncontrolledAndBothSaturationVariants) {
  const fs::path none = fresh_dir("none");
  Cli r = cli("simulate " + kTower + " --controller none" + kShort + " --out " + none.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const SimulationResult base = read_simulation_result(none.string());
  EXPECT_EQ(base.controller, Controller::None);
  EXPECT_TRUE(base.actuators.empty());
  EXPECT_FALSE(base.nodes.begin()->second.control_rate.has_value());

  const fs::path sat = fresh_dir("sat");
  r = cli("simulate " + kTower + " --actuators 4,11,12,18 --saturation 20000 --saturation-mode qp" + kShort +
          " --out " + sat.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const SimulationResult s = read_simulation_result(sat.string());
  EXPECT_EQ(s.saturation_mode, SaturationMode::Qp);
  ASSERT_TRUE(s.saturation_N.has_value());
  EXPECT_EQ(*s.saturation_N, 20000.0);
  for (const auto& a : s.actuators) EXPECT_LE(a.peak, 20000.0 * (1 + 1e-12));
  ASSERT_TRUE(s.fmpc.has_value());
  ASSERT_TRUE(s.fmpc->saturation_variants.count(SaturationMode::Qp));
  EXPECT_DOUBLE_EQ(s.fmpc->saturation_variants.at(SaturationMode::Qp).objective, s.objective);
  EXPECT_TRUE(s.fmpc->saturation_variants.count(SaturationMode::Clip));
  // The baseline a controlled run reports is the uncontrolled run itself.
  for (const auto& [id, n] : s.nodes) EXPECT_DOUBLE_EQ(*n.uncontrolled_max_abs_m, base.nodes.at(id).max_abs_m);
}

// Both input timings run from the command line and say which they used.
TEST(SimulateCli, InputTimingIsAnExplicitChoice) {
  std::vector<double> objectives;
  for (const char* timing : {"hold", "next-sample"}) {
    const fs::path out = fresh_dir(std::string("timing_") + timing);
    const Cli r = cli("simulate " + kTower + " --actuators n4,n11,n12,n18 --input-timing " + timing + kShort +
                      " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    const SimulationRecord f = read_simulation(out.string());
    EXPECT_STREQ(input_timing_name(f.result.fmpc->timing), timing);
    EXPECT_EQ(f.history.inputs.row(0).cwiseAbs().maxCoeff(), 0.0);  // at rest at t = 0: nothing to correct
    EXPECT_GT(f.history.inputs.row(1).cwiseAbs().maxCoeff(), 0.0);
    objectives.push_back(f.result.objective);
  }
  EXPECT_NE(objectives[0], objectives[1]);  // two different controllers
}

// Member and clustered-cable actuators from the command line.
TEST(SimulateCli, RestLengthActuatorsByLabel) {
  const fs::path out = fresh_dir("members");
  const Cli r = cli("simulate " + kTower + " --actuators n4,m30,c2" + kShort + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const SimulationResult s = read_simulation_result(out.string());
  ASSERT_EQ(s.actuators.size(), 3u);
  EXPECT_EQ(s.actuators[1].kind, ActuatorKind::MemberLength);
  EXPECT_STREQ(s.actuators[1].unit(), "m");
  EXPECT_EQ(s.actuators[2].kind, ActuatorKind::ClusterLength);
  EXPECT_GT(s.actuators[2].peak, 0.0);
}

void expect_bad_input(const std::string& args, const std::string& message) {
  const fs::path out = fresh_dir("bad");
  const Cli r = cli("simulate " + args + " --out " + out.string());
  EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << "expected '" << message << "' in: " << r.output;
  EXPECT_FALSE(fs::exists(out)) << "output left behind for: " << args;
}

TEST(SimulateCli, BadInputExitsTwoWithAClearMessageAndNoOutput) {
  expect_bad_input(kTower + " --actuators 4,99" + kShort, "node 99 is not a node of");
  expect_bad_input(kTower + " --actuators 4,3" + kShort, "node 3 is fixed");
  expect_bad_input(kTower + " --actuators 4,4" + kShort, "listed twice");
  expect_bad_input(kTower + " --actuators 4,x" + kShort, "'x' is not an actuator label");
  expect_bad_input(kTower + " --actuators m999" + kShort, "the model has 52 members");
  expect_bad_input(kTower + " --actuators 4 --prediction-horizon 0", "--prediction-horizon: must be a positive");
  expect_bad_input(kTower + " --actuators 4 --prediction-horizon=-3", "--prediction-horizon: must be a positive");
  expect_bad_input(kTower + " --actuators 4 --control-horizon 0", "--control-horizon: must be a positive");
  expect_bad_input(kTower + " --actuators 4 --prediction-horizon 5 --control-horizon 6 --input-timing next-sample",
                   "--control-horizon: the control horizon 6 exceeds the prediction horizon (5)");
  expect_bad_input(kTower + " --actuators 4 --saturation=-5", "--saturation: must be a limit > 0");
  expect_bad_input(kTower + " --actuators 4 --saturation-mode qp", "--saturation-mode: needs an input limit");
  expect_bad_input(kTower + " --actuators 4 --input-timing late", "--input-timing: 'late' is not hold or next-sample");
  expect_bad_input(kTower + " --actuators 4 --newmark-delta 0.3", "--newmark-delta: must be at least 0.5");
  expect_bad_input(kTower + " --controller lqr", "--controller: 'lqr' is not none or fmpc");
  expect_bad_input(std::string(TENSEGRITY_SOURCE_DIR) + "/models/does_not_exist.json --actuators 4", "does_not_exist");
  expect_bad_input(kTower + " --actuators c1 --stroke 1", "--stroke: must be a fraction of the rest length in (0, 1)");
  expect_bad_input(kTower + " --actuators c1 --stroke 0", "--stroke: must be a limit > 0");
  expect_bad_input(kTower + " --actuators c1 --stroke abc", "--stroke:");
  // A stroke is a limit only for rest-length inputs: QP saturation needs one.
  expect_bad_input(kTower + " --actuators 4 --stroke 0.2 --saturation-mode qp", "--saturation-mode: needs an input limit");
}

// A run that fails is not bad input: exit 1 (docs/cli.md), a message naming
// the model, "(run)" and the step, nothing written.
TEST(SimulateCli, AFailedRunExitsOneWithTheStepAndNoOutput) {
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           // A conditionally stable Newmark rule far beyond its limit diverges to inf/NaN.
           {kTower + " --actuators 4 --newmark-alpha 0.02 --newmark-delta 0.5", "the uncontrolled run diverged"},
           // The unstable loop: rest-length actuators under the held input, no stroke.
           {kTower + " --actuators c1,c3 --input-timing hold --stroke none", "the FMPC run diverged"},
           // The same refused before it runs.
           {kTower + " --actuators c1,c3 --input-timing hold --require-stable",
            "the FMPC closed loop is unstable: its spectral radius is "},
       }) {
    const fs::path out = fresh_dir("failed");
    const Cli r = cli("simulate " + c.args + " --out " + out.string());
    EXPECT_EQ(r.status, 1) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find("error: " + kTower + ": (run): " + c.message), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

}  // namespace
}  // namespace tensegrity
