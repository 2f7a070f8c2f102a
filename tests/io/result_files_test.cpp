// result.json / history.csv (format version 2): round trip, exact numbers,
// validation with located messages.
#include "solver/io/result_files.hpp"
#include "solver/model/model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

#include <unistd.h>

namespace tensegrity {
namespace {
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("fmpc_result_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  return d;
}

ActuatorRecord actuator(const std::string& label, ActuatorKind kind, const Eigen::Vector3d& direction, double peak,
                        double rms) {
  ActuatorRecord a;
  a.label = label, a.kind = kind, a.direction = direction, a.peak = peak, a.rms = rms;
  return a;
}

// Every block of the record set, with values that need every digit.
SimulationResult sample() {
  SimulationResult r;
  r.model = "models/x.json";
  r.model_name = "x";
  r.case_label = "fmpc n2,m5";
  r.controller = Controller::Fmpc;
  r.plant = PlantKind::Nonlinear;
  r.saturation_mode = SaturationMode::Clip;
  r.saturation_N = 1234.5;
  ActuatorRecord force = actuator("n2", ActuatorKind::NodalForce, Eigen::Vector3d(1, 0, 0), 1234.5, 99.0);
  ActuatorRecord length = actuator("m5", ActuatorKind::MemberLength, Eigen::Vector3d::Zero(), 3e-3, 1e-3);
  length.limit = 3e-3, length.samples_at_limit = 2, length.rest_length_m = 0.03 + 1e-17;
  force.limit = 1234.5, force.samples_at_limit = 1;
  r.actuators = {force, length};
  r.rest_length_stroke = 0.1;
  r.observed_direction = Eigen::Vector3d(0, 0, 1);
  r.time_step_s = 0.02;
  r.steps = 2;
  NodeResult n;
  n.max_abs_m = 0.1 + 1e-17, n.mean_abs_m = 1.0 / 3.0, n.control_rate = 0.25, n.uncontrolled_max_abs_m = 0.4;
  n.max_abs_xyz_m = Eigen::Vector3d(0.01, 0.02, 0.1);
  r.nodes[2] = n;
  n.control_rate = 0.5;
  r.nodes[5] = n;
  r.observed_nodes = {2, 5};
  r.objective = std::acos(-1.0);
  r.wall_time_s = 0.001;
  r.settings = RunSettings{0.25, 30.0, 0.3025, 0.6, true, 0.1 / 3.0, 1e-3 / 7.0, 0.5, 1.0, 3};
  r.uncontrolled_objective = std::exp(1.0);
  Validity v;
  v.sign_changes = {{"m3", SignChangeKind::CableSlack, 4, 0.06}, {"m7", SignChangeKind::StrutInTension, 1, 0.02}};
  v.sign_verdict = Verdict::Warn;
  v.peak_displacement_m = 0.7, v.structure_size_m = 6.0, v.displacement_ratio = 0.7 / 6.0;
  v.peak_displacement_node = 5;
  v.displacement_verdict = Verdict::Warn;
  v.peak_strain = 1.5e-3, v.peak_strain_member = "m3";
  v.has_linear_difference = true, v.linear_difference = 0.125, v.linear_difference_verdict = Verdict::Warn;
  v.thresholds = {0.02, 3e-3, 0.1};
  r.validity = v;
  SettledState settled{0.003, 5, {"m3"}, {}, 12, {{2, Eigen::Vector3d(1.0 / 3.0, 0, 2)}, {5, Eigen::Vector3d(0, 1, 0)}}};
  r.prestress = PrestressRecord{PrestressMode::Settled, "settled in 12 iterations", 4.5e3, settled};
  r.nonlinear = NonlinearRecord{2.25, 4, 1, 1.0 / 7.0};
  FmpcRecord f;
  f.prediction_horizon = 10, f.control_horizon = 8, f.Q = 1e7, f.R = 1e-2, f.timing = InputTiming::Hold;
  f.saturated_steps = 17, f.qp_iterations = 123;
  f.closed_loop_spectral_radius = 1.0 + 1.0 / 3.0;
  f.saturation_variants[SaturationMode::Clip] = {2.5, 1234.5, 99.0, 17, {{2, 0.1}, {5, 0.2}}};
  f.saturation_variants[SaturationMode::Qp] = {2.25, 1234.5, 98.0, 16, {{2, 0.09}, {5, 0.19}}};
  r.fmpc = f;
  return r;
}

TimeHistory sample_history() {
  TimeHistory h;
  h.t = Eigen::Vector3d(0.0, 0.02, 0.04);
  h.node_ids = {2, 5};
  h.free_axes = {{true, true, true}, {true, false, true}};  // node 5 is held in y
  h.displacement.resize(3, 6);
  for (Eigen::Index i = 0; i < h.displacement.size(); ++i)
    h.displacement.data()[i] = std::sin(1.0 + i) * std::pow(10.0, i % 7 - 3);
  h.displacement.col(4).setZero();
  h.actuator_labels = {"n2", "m5"};
  h.inputs = Eigen::MatrixXd::Random(3, 2);
  h.element_labels = {"m1", "c1"};
  h.element_forces = Eigen::MatrixXd::Random(3, 2) * 1e5;
  return h;
}

TEST(ResultFiles, RoundTripIsExact) {
  const fs::path d = scratch("rt");
  const SimulationResult r = sample();
  const TimeHistory h = sample_history();
  const std::vector<std::string> columns = history_columns(h);
  // t, ux uy uz of node 2, ux uz of node 5 (uy is held), inputs, element forces.
  EXPECT_EQ(columns, (std::vector<std::string>{"t_s", "ux_2", "uy_2", "uz_2", "ux_5", "uz_5", "u_n2", "u_m5",
                                               "N_m1", "N_c1"}));
  write_simulation(d.string(), {r, h});
  const SimulationRecord back = read_simulation(d.string());
  // Every field of every block comes back exactly (the record's ==).
  EXPECT_TRUE(back.result == r);
  EXPECT_EQ(back.result.nodes.at(2).max_abs_m, r.nodes.at(2).max_abs_m);
  EXPECT_EQ(back.result.objective, std::acos(-1.0));
  EXPECT_FALSE(back.result.saturation_m.has_value());
  EXPECT_STREQ(back.result.actuator("m5")->unit(), "m");
  EXPECT_EQ(back.result.reference_xyz().at(2), Eigen::Vector3d(1.0 / 3.0, 0, 2));
  // Each block changed alone is seen: the comparison is not vacuous.
  for (const auto& change : std::vector<std::function<void(SimulationResult&)>>{
           [](SimulationResult& x) { x.settings->history_rows = 4; },
           [](SimulationResult& x) { x.validity->sign_changes[1].kind = SignChangeKind::CableSlack; },
           [](SimulationResult& x) { x.prestress->settled->reference_xyz[5].z() = 1e-9; },
           [](SimulationResult& x) { x.nonlinear->newton_iterations_max = 5; },
           [](SimulationResult& x) { x.fmpc->saturation_variants[SaturationMode::Qp].max_abs_m[5] = 0.3; },
           [](SimulationResult& x) { x.uncontrolled_objective.reset(); },
           [](SimulationResult& x) { x.fmpc->closed_loop_spectral_radius.reset(); },
           [](SimulationResult& x) { x.rest_length_stroke = 0.05; },
           [](SimulationResult& x) { x.actuators[1].samples_at_limit = 3; },
           [](SimulationResult& x) { x.actuators[1].rest_length_m.reset(); },
           [](SimulationResult& x) { x.actuators[0].limit.reset(), x.actuators[0].samples_at_limit = 0; }}) {
    SimulationResult changed = r;
    change(changed);
    write_simulation(d.string(), {changed, h});
    EXPECT_TRUE(read_simulation(d.string()).result == changed);
    EXPECT_FALSE(read_simulation(d.string()).result == r);
  }
  // A node that never moved has no control rate: NaN is written as null.
  SimulationResult still = r;
  still.nodes[5].control_rate = std::numeric_limits<double>::quiet_NaN();
  write_simulation(d.string(), {still, h});
  EXPECT_TRUE(std::isnan(*read_simulation(d.string()).result.nodes.at(5).control_rate));
  // Times in the shortest round-trip form: bit exact; the values at 10
  // significant digits: within half a unit of the 10th digit, and not exact
  // (the sample's values need all 17).
  EXPECT_TRUE(back.history.t == h.t);
  auto within_10_digits = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    for (Eigen::Index i = 0; i < a.size(); ++i)
      if (!(std::abs(a.data()[i] - b.data()[i]) <= 5e-10 * std::abs(b.data()[i]))) return false;
    return a.rows() == b.rows() && a.cols() == b.cols();
  };
  EXPECT_TRUE(within_10_digits(back.history.displacement, h.displacement));
  EXPECT_TRUE(within_10_digits(back.history.inputs, h.inputs));
  EXPECT_TRUE(within_10_digits(back.history.element_forces, h.element_forces));
  EXPECT_FALSE(back.history.displacement == h.displacement);
  EXPECT_EQ(back.history.displacement.col(4), h.displacement.col(4));  // zeros stay zeros
  EXPECT_EQ(back.history.free_axes, h.free_axes);
  EXPECT_EQ(back.history.element_labels, h.element_labels);
  EXPECT_EQ(back.history.along(1, Eigen::Vector3d(0, 0, 1)), back.history.displacement.col(5));
}

template <class F>
std::string place_of(F&& f) {
  try {
    f();
  } catch (const ModelError& e) {
    return e.place();
  }
  return "(accepted)";
}

TEST(ResultFiles, ReaderRejectsBadDocumentsNamingThePlace) {
  const fs::path d = scratch("bad");
  fs::create_directories(d);
  auto write = [&](const std::string& text) { std::ofstream(d / "result.json") << text; };
  auto read = [&] { read_simulation_result(d.string()); };
  write("{not json");
  EXPECT_EQ(place_of(read), "line 1 column 3");  // "no": not the literal null
  nlohmann::json j = to_json(sample());
  j["format"] = "something-else";
  write(j.dump());
  EXPECT_EQ(place_of(read), "format");
  j = to_json(sample());
  j["version"] = 1;  // the earlier format: named, refused
  write(j.dump());
  EXPECT_EQ(place_of(read), "version");
  j = to_json(sample());
  j["nodes"]["2"].erase("max_abs_m");
  write(j.dump());
  EXPECT_EQ(place_of(read), "nodes.2");
  j = to_json(sample());
  j["actuators"][1]["kind"] = "hydraulic";
  write(j.dump());
  EXPECT_EQ(place_of(read), "actuators[1].kind");
  j = to_json(sample());
  j["fmpc"]["closed_loop_spectral_radius"] = -1.0;
  write(j.dump());
  EXPECT_EQ(place_of(read), "fmpc.closed_loop_spectral_radius");
  j = to_json(sample());
  j["actuators"][1]["samples_at_limit"] = -2;
  write(j.dump());
  EXPECT_EQ(place_of(read), "actuators[1].samples_at_limit");
  j = to_json(sample());
  j["actuators"][0]["rest_length_m"] = 1.0;  // a nodal force has none
  write(j.dump());
  EXPECT_EQ(place_of(read), "actuators[0].rest_length_m");
  j = to_json(sample());
  j["rest_length_stroke"] = 1.5;
  write(j.dump());
  EXPECT_EQ(place_of(read), "rest_length_stroke");
  j = to_json(sample());
  j["history"] = "../elsewhere.csv";
  write(j.dump());
  EXPECT_EQ(place_of(read), "history");

  std::ofstream(d / "h.csv") << "t_s,ux_1\n0,1\n0.02\n";
  EXPECT_EQ(place_of([&] { read_history((d / "h.csv").string()); }), "line 3");
  std::ofstream(d / "h.csv") << "t_s,ux_1,speed\n0,1,2\n";
  EXPECT_EQ(place_of([&] { read_history((d / "h.csv").string()); }), "line 1, column 3");
  std::ofstream(d / "h.csv") << "t_s,ux_1\n0,1\n0,2\n";
  EXPECT_EQ(place_of([&] { read_history((d / "h.csv").string()); }), "line 3");  // t does not increase
  std::ofstream(d / "h.csv") << "t_s,ux_1\n0,nan\n";
  EXPECT_EQ(place_of([&] { read_history((d / "h.csv").string()); }), "line 2, column 2");
}

// A result.json as the first version 2 writer wrote it (docs/result-format.md
// of that release: no validity, prestress or nonlinear blocks) still loads,
// with those blocks absent.
TEST(ResultFiles, AnEarlyVersion2FileStillLoads) {
  const fs::path d = scratch("early");
  fs::create_directories(d);
  std::ofstream(d / "result.json") << R"({
  "format": "tensegrity-result", "version": 2, "model": "models/prism3.json", "model_name": "prism3",
  "case": "fmpc n2", "controller": "fmpc", "plant": "linear", "saturation_mode": "none",
  "saturation_N": null, "saturation_m": null,
  "actuators": [{"label": "n2", "kind": "nodal-force", "unit": "N", "direction": [0, 0, 1], "peak": 12.5, "rms": 3.0}],
  "observed_direction": [0, 0, 1], "time_step_s": 0.02, "steps": 2,
  "nodes": {"2": {"max_abs_m": 0.01, "mean_abs_m": 0.005, "control_rate": 0.5, "uncontrolled_max_abs_m": 0.02}},
  "observed_nodes": [2], "objective": 0.015, "wall_time_s": 0.1, "history": "history.csv",
  "setup_time_s": 0.2, "end_time_s": 0.04, "newmark": {"alpha": 0.25, "delta": 0.5}, "gravity": false,
  "damping": {"rayleigh_a0": 0.1, "rayleigh_a1": 0.001}, "objective_weights": {"alpha": 1, "beta": 1},
  "history_rows": 3, "uncontrolled": {"objective": 0.03},
  "fmpc": {"prediction_horizon": 10, "control_horizon": 10, "Q": 1e7, "R": 0.01, "input_timing": "hold"},
  "saturated_steps": 0})";
  const SimulationResult r = read_simulation_result(d.string());
  EXPECT_EQ(r.controller, Controller::Fmpc);
  EXPECT_FALSE(r.validity.has_value());
  EXPECT_FALSE(r.prestress.has_value());
  EXPECT_FALSE(r.nonlinear.has_value());
  ASSERT_TRUE(r.settings.has_value());
  EXPECT_EQ(r.settings->history_rows, 3);
  EXPECT_EQ(*r.uncontrolled_objective, 0.03);
  ASSERT_TRUE(r.fmpc.has_value());
  EXPECT_EQ(r.fmpc->timing, InputTiming::Hold);
  EXPECT_TRUE(r.reference_xyz().empty());
  // Written before the closed-loop and stroke fields: they are absent, not guessed.
  EXPECT_FALSE(r.fmpc->closed_loop_spectral_radius.has_value());
  EXPECT_FALSE(r.rest_length_stroke.has_value());
  EXPECT_FALSE(r.actuators[0].limit.has_value());
  EXPECT_EQ(r.actuators[0].samples_at_limit, 0);
  // A unit that does not belong to the kind is refused, naming the place.
  std::string text;
  {
    std::ifstream in(d / "result.json");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  text.replace(text.find("\"unit\": \"N\""), 11, "\"unit\": \"m\"");
  std::ofstream(d / "result.json") << text;
  EXPECT_EQ(place_of([&] { read_simulation_result(d.string()); }), "actuators[0].unit");
}

TEST(ResultFiles, AHistoryThatDoesNotBelongIsRefused) {
  const fs::path d = scratch("mismatch");
  SimulationResult r = sample();
  r.steps = 3;  // the history has 3 rows: steps + 1 would be 4
  write_simulation(d.string(), {r, sample_history()});
  EXPECT_EQ(place_of([&] { read_simulation(d.string()); }), "");
}

TEST(ResultFiles, NonFiniteHistoryIsRefusedAndNothingIsWritten) {
  const fs::path d = scratch("nan");
  TimeHistory h = sample_history();
  h.displacement(1, 1) = std::nan("");
  EXPECT_THROW(write_simulation(d.string(), {sample(), h}), std::logic_error);
  EXPECT_FALSE(fs::exists(d / "result.json"));
  EXPECT_FALSE(fs::exists(d / "history.csv"));
}

}  // namespace
}  // namespace tensegrity
