// Rest-length actuators: the stroke limit (control.rest_length_stroke,
// --stroke), the saturation modes that enforce it, the result fields that
// show when it binds, and which input a history row's element forces use
// under each input timing (docs/result-format.md).
#include "common/cli_run.hpp"
#include "solver/io/result_files.hpp"
#include "solver/model/model.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

using namespace tensegrity;
namespace fs = std::filesystem;

namespace {

const std::string kSource = TENSEGRITY_SOURCE_DIR;
const std::string kTower = kSource + "/models/clustered_tower.json";
const std::string kShort = " --end-time 6";

fs::path fresh(const std::string& name) {
  const fs::path p = tensegrity::testing::scratch_path("stroke", name);
  fs::remove_all(p);
  return p;
}

SimulationRecord simulate(const std::string& args, const fs::path& out) {
  const auto r = tensegrity::testing::run_cli("simulate " + args + " --quiet --out " + out.string());
  EXPECT_EQ(r.status, 0) << args << "\n" << r.out;
  return read_simulation(out.string());
}

nlohmann::json tower_json() {
  std::ifstream in(kTower);
  return nlohmann::json::parse(in);
}

// A clustered cable's rest length from the model file itself: its path's
// length over 1 + t / (E A) (Table 1, step 3).
double cluster_rest_length(const nlohmann::json& m, int k) {
  const auto& c = m["clustered_cables"][k];
  std::map<int, Eigen::Vector3d> xyz;
  for (const auto& n : m["nodes"]) xyz[n["id"]] = Eigen::Vector3d(n["xyz"][0], n["xyz"][1], n["xyz"][2]);
  double length = 0.0;
  for (size_t i = 0; i + 1 < c["path"].size(); ++i)
    length += (xyz[c["path"][i + 1].get<int>()] - xyz[c["path"][i].get<int>()]).norm();
  double E = 0.0;
  for (const auto& mat : m["materials"])
    if (mat["name"] == c["material"]) E = mat["E"];
  return length / (1.0 + c["prestress"].get<double>() / (E * c["area"].get<double>()));
}

}  // namespace

TEST(RestLengthStroke, TheDefaultStrokeBoundsEveryInputAndTheResultSaysWhereItBinds) {
  const nlohmann::json m = tower_json();
  const double l0[2] = {cluster_rest_length(m, 0), cluster_rest_length(m, 2)};
  // Without a stroke the tower's c1 input asks for metres (the issue: 16 m on a 30 m cable).
  const SimulationRecord free = simulate(kTower + " --actuators c1,c3 --stroke none" + kShort, fresh("none"));
  EXPECT_GT(free.result.actuators[0].peak, kDefaultRestLengthStroke * l0[0]);
  EXPECT_FALSE(free.result.actuators[0].limit);
  EXPECT_FALSE(free.result.rest_length_stroke);
  EXPECT_EQ(free.result.saturation_mode, SaturationMode::None);
  // With the default stroke (a tenth of the rest length): bounded, clipped, said.
  const SimulationRecord bounded = simulate(kTower + " --actuators c1,c3" + kShort, fresh("default"));
  EXPECT_EQ(bounded.result.saturation_mode, SaturationMode::Clip);
  ASSERT_TRUE(bounded.result.rest_length_stroke);
  EXPECT_DOUBLE_EQ(*bounded.result.rest_length_stroke, kDefaultRestLengthStroke);
  for (int a = 0; a < 2; ++a) {
    const ActuatorRecord& r = bounded.result.actuators[a];
    ASSERT_TRUE(r.limit && r.rest_length_m) << r.label;
    EXPECT_NEAR(*r.rest_length_m, l0[a], 1e-9 * l0[a]) << r.label;
    EXPECT_NEAR(*r.limit, kDefaultRestLengthStroke * l0[a], 1e-9 * l0[a]) << r.label;
    // history.csv holds the inputs to kHistorySignificantDigits: a sample at
    // the limit reads back within kHistoryRelativeRounding of it.
    const double rounding = kHistoryRelativeRounding;
    const double peak = bounded.history.inputs.col(a).cwiseAbs().maxCoeff();
    EXPECT_LE(peak, *r.limit * (1 + rounding)) << r.label;
    // The samples counted at the limit are the history's.
    int at = 0;
    for (Eigen::Index k = 0; k < bounded.history.inputs.rows(); ++k)
      at += std::abs(bounded.history.inputs(k, a)) >= *r.limit * (1 - rounding);
    EXPECT_EQ(r.samples_at_limit, at) << r.label;
  }
  EXPECT_GT(bounded.result.actuators[0].samples_at_limit, 0);  // the stroke binds
  // The exact QP respects the same stroke.
  const SimulationRecord qp = simulate(kTower + " --actuators c1,c3 --saturation-mode qp" + kShort, fresh("qp"));
  EXPECT_EQ(qp.result.saturation_mode, SaturationMode::Qp);
  for (int a = 0; a < 2; ++a)
    EXPECT_LE(qp.history.inputs.col(a).cwiseAbs().maxCoeff(), *qp.result.actuators[a].limit * (1 + 1e-9));
  // A smaller absolute limit wins over the stroke; a larger one leaves it.
  const SimulationRecord tighter =
      simulate(kTower + " --actuators c1,c3 --saturation-length 0.5" + kShort, fresh("abs"));
  EXPECT_DOUBLE_EQ(*tighter.result.actuators[0].limit, 0.5);
  const SimulationRecord looser =
      simulate(kTower + " --actuators c1,c3 --saturation-length 1e3" + kShort, fresh("abs_loose"));
  EXPECT_NEAR(*looser.result.actuators[0].limit, kDefaultRestLengthStroke * l0[0], 1e-9 * l0[0]);
  // --stroke overrides the model; the result file reads back what was written.
  const SimulationRecord half = simulate(kTower + " --actuators c1,c3 --stroke 0.05" + kShort, fresh("half"));
  EXPECT_NEAR(*half.result.actuators[0].limit, 0.05 * l0[0], 1e-9 * l0[0]);
}

TEST(RestLengthStroke, NodalForcesHaveNoStroke) {
  const SimulationRecord nodal = simulate(kTower + " --actuators 4,11" + kShort, fresh("nodal"));
  EXPECT_EQ(nodal.result.saturation_mode, SaturationMode::None);
  EXPECT_FALSE(nodal.result.rest_length_stroke);
  EXPECT_FALSE(nodal.result.actuators[0].limit);
  EXPECT_FALSE(nodal.result.actuators[0].rest_length_m);
}

TEST(RestLengthStroke, TheModelsControlBlockSetsItVersionTwoOnly) {
  nlohmann::json m = tower_json();
  m["version"] = 2;
  m["control"].erase("candidate_nodes");
  m["control"]["rest_length_stroke"] = 0.05;
  EXPECT_DOUBLE_EQ(parse_model(m.dump(), "t.json").control.rest_length_stroke, 0.05);
  m["control"]["rest_length_stroke"] = nullptr;
  EXPECT_TRUE(std::isinf(parse_model(m.dump(), "t.json").control.rest_length_stroke));
  for (double bad : {0.0, 1.0, 1.5, -0.1}) {
    m["control"]["rest_length_stroke"] = bad;
    try {
      parse_model(m.dump(), "t.json");
      ADD_FAILURE() << bad << " loaded";
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find("control.rest_length_stroke"), std::string::npos) << e.what();
    }
  }
  m["control"].erase("rest_length_stroke");
  EXPECT_DOUBLE_EQ(parse_model(m.dump(), "t.json").control.rest_length_stroke, kDefaultRestLengthStroke);
  // Version 1 has no such key (its files get the default stroke).
  nlohmann::json v1 = tower_json();
  EXPECT_DOUBLE_EQ(parse_model(v1.dump(), "t.json").control.rest_length_stroke, kDefaultRestLengthStroke);
  v1["control"]["rest_length_stroke"] = 0.05;
  try {
    parse_model(v1.dump(), "t.json");
    ADD_FAILURE() << "a version 1 file with rest_length_stroke loaded";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("rest_length_stroke"), std::string::npos) << e.what();
  }
}

// N_m<k> of a history row against the member's own numbers, from the model
// file: t0 + (E A / l0) e . (u_b - u_a) from the displacements, and the
// direct effect of a rest-length change u, dt/du = -E A l / l0^2 (t = E A
// (l - l0 - u) / (l0 + u) linearized), with the input of the row
// (next-sample) or of the row before (hold).
TEST(History, ElementForcesUseTheInputOfTheirTiming) {
  const nlohmann::json m = tower_json();
  const int k = 5;  // m5
  const auto& member = m["members"][k - 1];
  std::map<int, Eigen::Vector3d> xyz;
  for (const auto& n : m["nodes"]) xyz[n["id"]] = Eigen::Vector3d(n["xyz"][0], n["xyz"][1], n["xyz"][2]);
  const int a = member["nodes"][0], b = member["nodes"][1];
  const double l = (xyz[b] - xyz[a]).norm();
  const Eigen::Vector3d e = (xyz[b] - xyz[a]) / l;
  double E = 0.0;
  for (const auto& mat : m["materials"])
    if (mat["name"] == member["material"]) E = mat["E"];
  const double EA = E * member["area"].get<double>(), t0 = member["prestress"].get<double>();
  const double l0 = l / (1.0 + t0 / EA), rate = -EA * l / (l0 * l0);
  for (const char* timing : {"hold", "next-sample"}) {
    const SimulationRecord f = simulate(kTower + " --actuators m" + std::to_string(k) + " --input-timing " + timing +
                                            " --stroke none --end-time 1",
                                        fresh(std::string("timing_") + timing));
    const TimeHistory& h = f.history;
    ASSERT_EQ(h.element_labels[k - 1], "m" + std::to_string(k));
    auto displacement = [&](int row, int id) {
      const int c = h.node_column(id);
      return c < 0 ? Eigen::Vector3d::Zero().eval() : Eigen::Vector3d(h.displacement.row(row).segment(3 * c, 3));
    };
    const bool hold = std::string(timing) == "hold";
    double worst = 0.0, worst_other = 0.0, scale = 0.0;
    for (int row = 0; row < h.rows(); ++row) {
      const double previous = row > 0 ? h.inputs(row - 1, 0) : 0.0;
      const double u = hold ? previous : h.inputs(row, 0), u_other = hold ? h.inputs(row, 0) : previous;
      const double from_q = t0 + EA / l0 * e.dot(displacement(row, b) - displacement(row, a));
      worst = std::max(worst, std::abs(h.element_forces(row, k - 1) - (from_q + rate * u)));
      worst_other = std::max(worst_other, std::abs(h.element_forces(row, k - 1) - (from_q + rate * u_other)));
      scale = std::max(scale, std::abs(rate * u));
    }
    ASSERT_GT(scale, 1.0) << timing;  // the input really acts on the force
    EXPECT_LT(worst, 1e-6 * scale) << timing;
    EXPECT_GT(worst_other, 1e-3 * scale) << timing;  // the other reading does not fit
  }
}
