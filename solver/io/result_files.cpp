#include "solver/io/result_files.hpp"

#include "solver/io/atomic_file.hpp"
#include "solver/io/file_format.hpp"
#include "solver/io/file_names.hpp"
#include "solver/io/json_fields.hpp"
#include "solver/io/json_file.hpp"
#include "solver/model/input_file.hpp"
#include "solver/model/json_reader.hpp"
#include "solver/model/limits.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>


namespace tensegrity {
namespace fs = std::filesystem;

namespace {

nlohmann::json vec3(const Eigen::Vector3d& v) { return nlohmann::json::array({v[0], v[1], v[2]}); }

const char* const kAxes[3] = {"ux_", "uy_", "uz_"};

int parse_id(const JsonReader& r, const std::string& key, const std::string& place) {
  int id = 0;
  const auto* end = key.data() + key.size();
  auto [p, ec] = std::from_chars(key.data(), end, id);
  if (ec != std::errc() || p != end) r.fail(place, "key '" + key + "' is not a node id");
  return id;
}

std::vector<int> id_list(const JsonReader& r, const nlohmann::json& j, const std::string& place) {
  std::vector<int> ids;
  r.array(j, place);
  for (size_t i = 0; i < j.size(); ++i) ids.push_back(r.integer(j[i], JsonReader::item(place, i)));
  return ids;
}

void append_number(std::string& out, double v) {
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest exact form
  out.append(buf, ec == std::errc() ? p : buf);
}

// A history value at kHistorySignificantDigits (docs/result-format.md).
void append_history_value(std::string& out, double v) {
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, kHistorySignificantDigits);
  out.append(buf, ec == std::errc() ? p : buf);
}

}  // namespace

std::vector<std::string> history_columns(const TimeHistory& h) {
  std::vector<std::string> c{"t_s"};
  for (size_t i = 0; i < h.node_ids.size(); ++i)
    for (int a = 0; a < 3; ++a)
      if (h.free_axes[i][a]) c.push_back(kAxes[a] + std::to_string(h.node_ids[i]));
  for (const auto& l : h.actuator_labels) c.push_back("u_" + l);
  for (const auto& l : h.element_labels) c.push_back("N_" + l);
  return c;
}

namespace {

// ---- writing the typed blocks (docs/result-format.md lists each key)

nlohmann::json node_map(const std::map<int, double>& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [id, v] : m) j[std::to_string(id)] = v;
  return j;
}

void settings_json(nlohmann::json& j, const RunSettings& s) {
  j["setup_time_s"] = s.setup_time_s;
  j["end_time_s"] = s.end_time_s;
  j["newmark"] = {{"alpha", s.newmark_alpha}, {"delta", s.newmark_delta}};
  j["gravity"] = s.gravity;
  j["damping"] = {{"rayleigh_a0", s.rayleigh_a0}, {"rayleigh_a1", s.rayleigh_a1}};
  j["objective_weights"] = {{"alpha", s.objective_alpha}, {"beta", s.objective_beta}};
  j["history_rows"] = s.history_rows;
}

nlohmann::json validity_json(const Validity& v) {
  nlohmann::json changes = nlohmann::json::array();
  for (const auto& s : v.sign_changes)
    changes.push_back({{"member", s.label},
                       {"kind", sign_change_kind_name(s.kind)},
                       {"steps", s.steps},
                       {"first_time_s", s.first_time_s}});
  nlohmann::json j;
  j["verdict"] = verdict_name(v.overall());
  j["sign_changes"] = {{"verdict", verdict_name(v.sign_verdict)}, {"members", changes}};
  j["peak_displacement"] = {{"verdict", verdict_name(v.displacement_verdict)},
                            {"peak_m", v.peak_displacement_m},
                            {"node", v.peak_displacement_node},
                            {"structure_size_m", v.structure_size_m},
                            {"ratio", v.displacement_ratio},
                            {"warn_above", v.thresholds.displacement_ratio}};
  j["peak_strain"] = {{"verdict", verdict_name(v.strain_verdict)},
                      {"strain", v.peak_strain},
                      {"member", v.peak_strain_member},
                      {"warn_above", v.thresholds.strain}};
  if (v.has_linear_difference)
    j["linear_vs_nonlinear"] = {{"verdict", verdict_name(v.linear_difference_verdict)},
                                {"relative_difference", v.linear_difference},
                                {"warn_above", v.thresholds.linear_difference}};
  return j;
}

nlohmann::json fmpc_json(const FmpcRecord& f) {
  return {{"prediction_horizon", f.prediction_horizon},
          {"control_horizon", f.control_horizon},
          {"Q", f.Q},
          {"R", f.R},
          {"input_timing", input_timing_name(f.timing)}};
}

// The fmpc block with what the design says of its closed loop.
nlohmann::json fmpc_block(const FmpcRecord& f) {
  nlohmann::json j = fmpc_json(f);
  if (f.closed_loop_spectral_radius) j["closed_loop_spectral_radius"] = *f.closed_loop_spectral_radius;
  return j;
}

nlohmann::json variant_json(const SaturationVariant& v) {
  return {{"objective", v.objective},
          {"peak_input", v.peak_input},
          {"rms_input", v.rms_input},
          {"saturated_steps", v.saturated_steps},
          {"max_abs_m", node_map(v.max_abs_m)}};
}

// ---- reading them back

RunSettings settings_from(const JsonFields& b) {
  RunSettings s;
  s.setup_time_s = b.num("setup_time_s");
  s.end_time_s = b.num("end_time_s");
  const JsonFields nm = b.sub("newmark"), damping = b.sub("damping"), weights = b.sub("objective_weights");
  s.newmark_alpha = nm.num("alpha");
  s.newmark_delta = nm.num("delta");
  s.gravity = b.r.boolean(b.at("gravity"), "gravity");
  s.rayleigh_a0 = damping.num("rayleigh_a0");
  s.rayleigh_a1 = damping.num("rayleigh_a1");
  s.objective_alpha = weights.num("alpha");
  s.objective_beta = weights.num("beta");
  s.history_rows = b.integer("history_rows");
  return s;
}

Validity validity_from(const JsonFields& b) {
  Validity v;
  const JsonFields signs = b.sub("sign_changes"), disp = b.sub("peak_displacement"), strain = b.sub("peak_strain");
  v.sign_verdict = signs.word("verdict", parse_verdict, "pass or warn");
  for (size_t i = 0; i < signs.size("members"); ++i) {
    const JsonFields m = signs.item("members", i);
    SignChange c;
    c.label = m.str("member");
    c.kind = m.word("kind", parse_sign_change_kind, "cable slack or strut in tension");
    c.steps = m.integer("steps");
    c.first_time_s = m.num("first_time_s");
    v.sign_changes.push_back(c);
  }
  v.displacement_verdict = disp.word("verdict", parse_verdict, "pass or warn");
  v.peak_displacement_m = disp.num("peak_m");
  v.peak_displacement_node = disp.integer("node");
  v.structure_size_m = disp.num("structure_size_m");
  v.displacement_ratio = disp.num("ratio");
  v.thresholds.displacement_ratio = disp.num("warn_above");
  v.strain_verdict = strain.word("verdict", parse_verdict, "pass or warn");
  v.peak_strain = strain.num("strain");
  v.peak_strain_member = strain.str("member");
  v.thresholds.strain = strain.num("warn_above");
  if (b.o.contains("linear_vs_nonlinear")) {
    const JsonFields lin = b.sub("linear_vs_nonlinear");
    v.has_linear_difference = true;
    v.linear_difference_verdict = lin.word("verdict", parse_verdict, "pass or warn");
    v.linear_difference = lin.num("relative_difference");
    v.thresholds.linear_difference = lin.num("warn_above");
  }
  return v;
}

PrestressRecord prestress_from(const JsonFields& b) {
  PrestressRecord p;
  p.mode = b.word("mode", parse_prestress_mode, "as-given, self-equilibrated or settled");
  p.summary = b.r.text(b.at("summary"), b.where("summary"));
  p.max_force_change_N = b.num("max_force_change_N");
  if (p.mode != PrestressMode::Settled) return p;
  SettledState s;
  s.max_node_movement_m = b.num("max_node_movement_m");
  s.max_movement_node = b.integer("max_movement_node");
  s.slack_cables = b.strings("slack_cables");
  s.struts_in_tension = b.strings("struts_in_tension");
  s.iterations = b.integer("iterations");
  const JsonFields xyz = b.sub("reference_xyz");
  for (const auto& item : xyz.o.items()) s.reference_xyz[xyz.id_key(item.key())] = b.r.vec3(item.value(), xyz.where(item.key()));
  p.settled = std::move(s);
  return p;
}

nlohmann::json prestress_block(const PrestressRecord& p) {
  nlohmann::json j{{"mode", prestress_mode_name(p.mode)}, {"summary", p.summary}, {"max_force_change_N", p.max_force_change_N}};
  if (!p.settled) return j;
  const SettledState& s = *p.settled;
  j["max_node_movement_m"] = s.max_node_movement_m;
  j["max_movement_node"] = s.max_movement_node;
  j["slack_cables"] = s.slack_cables;
  j["struts_in_tension"] = s.struts_in_tension;
  j["iterations"] = s.iterations;
  nlohmann::json xyz = nlohmann::json::object();
  for (const auto& [id, x] : s.reference_xyz) xyz[std::to_string(id)] = vec3(x);
  j["reference_xyz"] = xyz;
  return j;
}

FmpcRecord fmpc_from(const JsonFields& top) {
  const JsonFields b = top.sub("fmpc");
  FmpcRecord f;
  f.prediction_horizon = b.integer("prediction_horizon");
  f.control_horizon = b.integer("control_horizon");
  f.Q = b.num("Q");
  f.R = b.num("R");
  f.timing = b.word("input_timing", parse_input_timing, "hold or next-sample");
  if (b.o.contains("closed_loop_spectral_radius")) {
    f.closed_loop_spectral_radius = b.num("closed_loop_spectral_radius");
    if (!(*f.closed_loop_spectral_radius >= 0))
      b.r.fail(b.where("closed_loop_spectral_radius"), "must be a spectral radius >= 0");
  }
  if (top.o.contains("saturated_steps")) f.saturated_steps = top.integer("saturated_steps");
  if (top.o.contains("qp_iterations")) f.qp_iterations = top.count("qp_iterations");
  if (top.o.contains("saturation_variants")) {
    const JsonFields vs = top.sub("saturation_variants");
    for (const auto& [key, v] : vs.o.items()) {
      SaturationMode mode;
      const std::string place = JsonReader::child(vs.place, key);
      if (!parse_saturation_mode(key, mode) || mode == SaturationMode::None) top.r.fail(place, "not \"clip\" or \"qp\"");
      const JsonFields e(top.r, v, place);
      SaturationVariant sv;
      sv.objective = e.num("objective");
      sv.peak_input = e.num("peak_input");
      sv.rms_input = e.num("rms_input");
      sv.saturated_steps = e.integer("saturated_steps");
      const JsonFields max = e.sub("max_abs_m");
      for (const auto& item : max.o.items()) sv.max_abs_m[max.id_key(item.key())] = max.num(item.key());
      f.saturation_variants[mode] = sv;
    }
  }
  return f;
}

}  // namespace

nlohmann::json prestress_json(const PrestressRecord& p) { return prestress_block(p); }

PrestressRecord prestress_from_json(const nlohmann::json& j, const JsonReader& reader, const std::string& place) {
  return prestress_from(JsonFields(reader, j, place));
}

nlohmann::json to_json(const SimulationResult& r) {
  nlohmann::json j = nlohmann::json::object();
  write_format(j, kResultFormat, kResultVersion);
  j["model"] = r.model;
  j["model_name"] = r.model_name;
  j["case"] = r.case_label;
  j["controller"] = controller_name(r.controller);
  j["plant"] = plant_kind_name(r.plant);
  j["saturation_mode"] = saturation_mode_name(r.saturation_mode);
  j["saturation_N"] = r.saturation_N ? nlohmann::json(*r.saturation_N) : nlohmann::json(nullptr);
  j["saturation_m"] = r.saturation_m ? nlohmann::json(*r.saturation_m) : nlohmann::json(nullptr);
  if (r.rest_length_stroke) j["rest_length_stroke"] = *r.rest_length_stroke;
  nlohmann::json acts = nlohmann::json::array();
  for (const auto& a : r.actuators) {
    nlohmann::json e{{"label", a.label}, {"kind", actuator_kind_name(a.kind)}, {"unit", a.unit()},
                     {"peak", a.peak},   {"rms", a.rms}};
    if (a.force()) e["direction"] = vec3(a.direction);
    if (a.limit) {
      e["limit"] = *a.limit;
      e["samples_at_limit"] = a.samples_at_limit;
    }
    if (a.rest_length_m) e["rest_length_m"] = *a.rest_length_m;
    acts.push_back(e);
  }
  j["actuators"] = acts;
  j["observed_direction"] = vec3(r.observed_direction);
  j["time_step_s"] = r.time_step_s;
  j["steps"] = r.steps;
  nlohmann::json nodes = nlohmann::json::object();
  for (const auto& [id, n] : r.nodes) {
    nlohmann::json e{{"max_abs_m", n.max_abs_m}, {"mean_abs_m", n.mean_abs_m}, {"max_abs_xyz_m", vec3(n.max_abs_xyz_m)}};
    if (n.control_rate) e["control_rate"] = json_number(*n.control_rate);
    if (n.uncontrolled_max_abs_m) e["uncontrolled_max_abs_m"] = *n.uncontrolled_max_abs_m;
    nodes[std::to_string(id)] = e;
  }
  j["nodes"] = nodes;
  j["observed_nodes"] = r.observed_nodes;
  j["objective"] = r.objective;
  j["wall_time_s"] = r.wall_time_s;
  j["history"] = r.history;
  if (r.settings) settings_json(j, *r.settings);
  if (r.uncontrolled_objective) j["uncontrolled"] = {{"objective", *r.uncontrolled_objective}};
  if (r.validity) j["validity"] = validity_json(*r.validity);
  if (r.prestress) j["prestress"] = prestress_block(*r.prestress);
  if (r.nonlinear) {
    j["nonlinear"] = {{"newton_iterations_per_step", r.nonlinear->newton_iterations_per_step},
                      {"newton_iterations_max", r.nonlinear->newton_iterations_max},
                      {"substepped_steps", r.nonlinear->substepped_steps}};
    j["linear_model"] = {{"objective", r.nonlinear->linear_model_objective}};
  }
  if (r.fmpc) {
    j["fmpc"] = fmpc_block(*r.fmpc);
    j["saturated_steps"] = r.fmpc->saturated_steps;
    if (r.fmpc->qp_iterations) j["qp_iterations"] = *r.fmpc->qp_iterations;
    if (!r.fmpc->saturation_variants.empty()) {
      nlohmann::json v = nlohmann::json::object();
      for (const auto& [mode, variant] : r.fmpc->saturation_variants) v[saturation_mode_name(mode)] = variant_json(variant);
      j["saturation_variants"] = v;
    }
  }
  return j;
}

SimulationResult simulation_result_from_json(const nlohmann::json& j, const std::string& file) {
  const JsonReader rd(file);
  using J = JsonReader;
  read_format(rd, j, kResultFormat, {kResultVersion}, "rerun the simulation to rewrite it");
  SimulationResult r;
  const JsonFields top(rd, j);
  auto num = [&](const nlohmann::json& o, const char* key, const std::string& place) {
    return rd.number(rd.require(o, key, place), J::child(place, key));
  };
  r.model = top.str("model");
  r.model_name = top.str("model_name");
  r.case_label = top.str("case");
  if (!parse_controller(top.str("controller"), r.controller)) rd.fail("controller", "not \"none\" or \"fmpc\"");
  if (!parse_plant_kind(top.str("plant"), r.plant)) rd.fail("plant", "not \"linear\" or \"nonlinear\"");
  if (!parse_saturation_mode(top.str("saturation_mode"), r.saturation_mode))
    rd.fail("saturation_mode", "not \"none\", \"clip\" or \"qp\"");
  auto limit = [&](const char* key, std::optional<double>& out) {
    const auto& s = rd.require(j, key, "");
    if (!s.is_null()) out = rd.positive(s, key);
  };
  limit("saturation_N", r.saturation_N);
  limit("saturation_m", r.saturation_m);
  if (j.contains("rest_length_stroke")) {
    r.rest_length_stroke = rd.positive(j["rest_length_stroke"], "rest_length_stroke");
    if (*r.rest_length_stroke >= 1.0) rd.fail("rest_length_stroke", "must be a fraction of the rest length below 1");
  }
  const auto& acts = rd.array(rd.require(j, "actuators", ""), "actuators");
  for (size_t i = 0; i < acts.size(); ++i) {
    const std::string place = J::item("actuators", i);
    const auto& a = rd.object(acts[i], place);
    ActuatorRecord rec;
    rec.label = rd.string(rd.require(a, "label", place), J::child(place, "label"));
    const std::string kind = rd.string(rd.require(a, "kind", place), J::child(place, "kind"));
    if (!parse_actuator_kind(kind, rec.kind)) rd.fail(J::child(place, "kind"), "unknown actuator kind \"" + kind + "\"");
    const std::string unit = rd.string(rd.require(a, "unit", place), J::child(place, "unit"));
    if (unit != rec.unit())
      rd.fail(J::child(place, "unit"), "\"" + unit + "\" is not the unit of a " + kind + " input (" + rec.unit() + ")");
    rec.peak = num(a, "peak", place);
    rec.rms = num(a, "rms", place);
    if (rec.force()) rec.direction = rd.vec3(rd.require(a, "direction", place), J::child(place, "direction"));
    if (a.contains("limit")) {
      rec.limit = rd.positive(a["limit"], J::child(place, "limit"));
      rec.samples_at_limit = rd.integer(rd.require(a, "samples_at_limit", place), J::child(place, "samples_at_limit"));
      if (rec.samples_at_limit < 0) rd.fail(J::child(place, "samples_at_limit"), "must not be negative");
    }
    if (a.contains("rest_length_m")) {
      if (rec.force()) rd.fail(J::child(place, "rest_length_m"), "a nodal force has no rest length");
      rec.rest_length_m = rd.positive(a["rest_length_m"], J::child(place, "rest_length_m"));
    }
    r.actuators.push_back(rec);
  }
  r.observed_direction = rd.vec3(rd.require(j, "observed_direction", ""), "observed_direction");
  r.time_step_s = rd.positive(rd.require(j, "time_step_s", ""), "time_step_s");
  r.steps = rd.integer(rd.require(j, "steps", ""), "steps");
  if (r.steps < 1) rd.fail("steps", "must be at least 1");
  const auto& nodes = rd.object(rd.require(j, "nodes", ""), "nodes");
  for (const auto& [key, v] : nodes.items()) {
    const std::string place = "nodes." + key;
    rd.object(v, place);
    NodeResult n;
    n.max_abs_m = num(v, "max_abs_m", place);
    n.mean_abs_m = num(v, "mean_abs_m", place);
    if (v.contains("control_rate")) {
      n.control_rate = v["control_rate"].is_null() ? std::nan("") : rd.number(v["control_rate"], place + ".control_rate");
    }
    if (v.contains("uncontrolled_max_abs_m")) n.uncontrolled_max_abs_m = num(v, "uncontrolled_max_abs_m", place);
    if (v.contains("max_abs_xyz_m")) n.max_abs_xyz_m = rd.vec3(v["max_abs_xyz_m"], place + ".max_abs_xyz_m");
    r.nodes[parse_id(rd, key, place)] = n;
  }
  r.observed_nodes = id_list(rd, rd.require(j, "observed_nodes", ""), "observed_nodes");
  r.objective = rd.number(rd.require(j, "objective", ""), "objective");
  r.wall_time_s = rd.number(rd.require(j, "wall_time_s", ""), "wall_time_s");
  r.history = top.str("history");
  if (r.history.empty() || r.history.find('/') != std::string::npos || r.history.find('\\') != std::string::npos ||
      r.history == "." || r.history == "..")
    rd.fail("history", "must name a file in the result's folder");
  // The blocks a run writes beside the summary; hand-made files may lack them.
  if (j.contains("newmark")) r.settings = settings_from(top);
  if (j.contains("uncontrolled")) r.uncontrolled_objective = top.sub("uncontrolled").num("objective");
  if (j.contains("validity")) r.validity = validity_from(top.sub("validity"));
  if (j.contains("prestress")) r.prestress = prestress_from(top.sub("prestress"));
  if (j.contains("nonlinear")) {
    const JsonFields n = top.sub("nonlinear");
    NonlinearRecord nl;
    nl.newton_iterations_per_step = n.num("newton_iterations_per_step");
    nl.newton_iterations_max = n.integer("newton_iterations_max");
    nl.substepped_steps = n.integer("substepped_steps");
    nl.linear_model_objective = top.sub("linear_model").num("objective");
    r.nonlinear = nl;
  }
  if (j.contains("fmpc")) r.fmpc = fmpc_from(top);
  return r;
}

void write_simulation(const std::string& dir, const SimulationRecord& record) {
  const SimulationResult& result = record.result;
  const TimeHistory& h = record.history;
  const auto rows = h.t.size();
  const auto nn = static_cast<Eigen::Index>(h.node_ids.size());
  if (h.free_axes.size() != h.node_ids.size() || h.displacement.rows() != rows || h.displacement.cols() != 3 * nn ||
      h.inputs.rows() != rows || h.inputs.cols() != static_cast<Eigen::Index>(h.actuator_labels.size()) ||
      h.element_forces.rows() != rows ||
      h.element_forces.cols() != static_cast<Eigen::Index>(h.element_labels.size()))
    throw std::logic_error("write_simulation: history columns and values differ in count");
  if (!h.t.allFinite() || !h.displacement.allFinite() || !h.inputs.allFinite() || !h.element_forces.allFinite())
    throw std::logic_error("write_simulation: non-finite history values");
  const fs::path d(dir);
  std::error_code ec;
  if (fs::exists(d, ec) && !fs::is_directory(d, ec)) throw ModelError(dir, "--out", "exists and is not a folder");
  fs::create_directories(d, ec);
  if (ec || !fs::is_directory(d)) throw std::runtime_error(dir + ": cannot create output directory");
  // Both names are checked before anything changes: neither may be a device,
  // a folder or an input of this run.
  const std::string res = output_target((d / kResultFile).string());
  const std::string history_path = output_target((d / result.history).string());

  // A result.json always describes the history.csv beside it: the old
  // result.json goes first, the new one last; killed in between, the folder
  // has no result.json (and one complete history.csv, old or new).
  const std::string json = to_json(result).dump(2) + "\n";
  fs::remove(res, ec);
  if (ec) throw std::runtime_error(res + ": cannot replace: " + ec.message());

  // history.csv streamed in blocks of rows: a long run's text (tens of MB)
  // is never held whole.
  const std::vector<std::string> columns = history_columns(h);
  AtomicFileWriter out(history_path);
  constexpr size_t kBlockBytes = size_t{1} << 20;
  std::string csv;
  csv.reserve(kBlockBytes + columns.size() * 26 + 64);
  for (size_t c = 0; c < columns.size(); ++c) {
    if (c) csv += ',';
    csv += columns[c];
  }
  csv += '\n';
  for (Eigen::Index k = 0; k < rows; ++k) {
    append_number(csv, h.t[k]);
    for (Eigen::Index i = 0; i < nn; ++i)
      for (int a = 0; a < 3; ++a)
        if (h.free_axes[static_cast<size_t>(i)][a]) {
          csv += ',';
          append_history_value(csv, h.displacement(k, 3 * i + a));
        }
    for (Eigen::Index c = 0; c < h.inputs.cols(); ++c) {
      csv += ',';
      append_history_value(csv, h.inputs(k, c));
    }
    for (Eigen::Index c = 0; c < h.element_forces.cols(); ++c) {
      csv += ',';
      append_history_value(csv, h.element_forces(k, c));
    }
    csv += '\n';
    if (csv.size() >= kBlockBytes) {
      out.write(csv);
      csv.clear();
    }
  }
  out.write(csv);
  out.commit();
  write_file_atomically(res, json);
}

SimulationResult read_simulation_result(const std::string& dir) {
  const std::string file = (fs::path(dir) / kResultFile).string();
  return simulation_result_from_json(read_json_file(file), file);
}

namespace {

// Splits the header into the documented groups; throws on anything else.
void read_header(const std::string& path, const std::string& line, TimeHistory& h,
                 std::vector<std::pair<int, int>>& displacement_columns) {
  std::vector<std::string> names;
  std::stringstream s(line);
  for (std::string name; std::getline(s, name, ',');) names.push_back(name);
  if (names.empty() || names[0] != "t_s") throw ModelError(path, "line 1", "first column must be t_s");
  int stage = 0;  // 0: displacements, 1: inputs, 2: element forces
  for (size_t c = 1; c < names.size(); ++c) {
    const std::string& n = names[c];
    const std::string where = "line 1, column " + std::to_string(c + 1);
    int axis = -1;
    for (int a = 0; a < 3; ++a)
      if (n.rfind(kAxes[a], 0) == 0) axis = a;
    if (axis >= 0 && stage == 0) {
      int id = 0;
      const char* first = n.data() + 3;
      auto [p, ec] = std::from_chars(first, n.data() + n.size(), id);
      if (ec != std::errc() || p != n.data() + n.size()) throw ModelError(path, where, "'" + n + "' is not ux_/uy_/uz_<node id>");
      if (h.node_ids.empty() || h.node_ids.back() != id) {
        if (h.node_column(id) >= 0) throw ModelError(path, where, "node " + std::to_string(id) + " appears twice");
        h.node_ids.push_back(id);
        h.free_axes.push_back({false, false, false});
      }
      if (h.free_axes.back()[axis]) throw ModelError(path, where, "'" + n + "' appears twice");
      h.free_axes.back()[axis] = true;
      displacement_columns.push_back({static_cast<int>(h.node_ids.size()) - 1, axis});
      continue;
    }
    if (n.rfind("u_", 0) == 0 && n.size() > 2 && stage <= 1) {
      stage = 1;
      h.actuator_labels.push_back(n.substr(2));
      continue;
    }
    if (n.rfind("N_", 0) == 0 && n.size() > 2) {
      stage = 2;
      h.element_labels.push_back(n.substr(2));
      continue;
    }
    throw ModelError(path, where, "unexpected column '" + n + "' (docs/result-format.md gives the order)");
  }
}

}  // namespace

TimeHistory read_history(const std::string& path, double expected_rows) {
  // A FIFO would block, /dev/zero never end; the header alone is bounded by
  // the JSON documents' limit before its columns are known.
  require_regular_file(path);
  std::ifstream f(path);
  if (!f) throw ModelError(path, "", "cannot open the history");
  TimeHistory h;
  std::string line;
  constexpr size_t kMaxHeaderBytes = size_t{16} << 20;
  for (char c; f.get(c) && c != '\n';) {
    line += c;
    if (line.size() > kMaxHeaderBytes)
      throw ModelError(path, "line 1", "the header is longer than " + limits::format_bytes(kMaxHeaderBytes));
  }
  if (line.empty()) throw ModelError(path, "line 1", "missing header");
  std::vector<std::pair<int, int>> dcols;
  read_header(path, line, h, dcols);
  const size_t ncols = 1 + dcols.size() + h.actuator_labels.size() + h.element_labels.size();
  const double rows_bound = expected_rows > 0 ? expected_rows : limits::kMaxTimeSteps + 1;
  const double max_bytes = static_cast<double>(line.size() + 1) + kMaxHistoryBytesPerField * rows_bound * ncols;
  std::error_code ec;
  const double size = static_cast<double>(fs::file_size(path, ec));
  if (!ec && size > max_bytes) {
    std::ostringstream why;
    why << "the file has " << limits::format_bytes(size) << ", more than the limit of "
        << limits::format_bytes(max_bytes) << " (" << kMaxHistoryBytesPerField << " bytes for each of "
        << rows_bound << " rows x " << ncols << " columns" << (expected_rows > 0 ? ", as result.json's steps give" : "")
        << ")";
    throw ModelError(path, "", why.str());
  }
  std::vector<double> data;
  int rows = 0;
  while (std::getline(f, line)) {
    if (line.empty()) continue;
    ++rows;
    size_t count = 0;
    const char* p = line.data();
    const char* end = p + line.size();
    while (p <= end) {
      const char* comma = std::find(p, end, ',');
      double v = 0.0;
      auto [q, e] = std::from_chars(p, comma, v);
      if (e != std::errc() || q != comma || !std::isfinite(v))
        throw ModelError(path, "line " + std::to_string(rows + 1) + ", column " + std::to_string(count + 1),
                         "not a finite number");
      data.push_back(v);
      ++count;
      p = comma + 1;
      if (comma == end) break;
    }
    if (count != ncols)
      throw ModelError(path, "line " + std::to_string(rows + 1),
                       std::to_string(count) + " values for " + std::to_string(ncols) + " columns");
  }
  if (rows < 1) throw ModelError(path, "line 2", "no rows after the header");
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> M(
      data.data(), rows, static_cast<Eigen::Index>(ncols));
  h.t = M.col(0);
  h.displacement = Eigen::MatrixXd::Zero(rows, 3 * static_cast<Eigen::Index>(h.node_ids.size()));
  for (size_t c = 0; c < dcols.size(); ++c)
    h.displacement.col(3 * dcols[c].first + dcols[c].second) = M.col(static_cast<Eigen::Index>(1 + c));
  const auto na = static_cast<Eigen::Index>(h.actuator_labels.size());
  h.inputs = M.middleCols(static_cast<Eigen::Index>(1 + dcols.size()), na);
  h.element_forces = M.rightCols(static_cast<Eigen::Index>(h.element_labels.size()));
  for (int k = 1; k < rows; ++k)
    if (!(h.t[k] > h.t[k - 1])) throw ModelError(path, "line " + std::to_string(k + 2), "t_s does not increase");
  return h;
}

SimulationRecord read_simulation(const std::string& dir) {
  SimulationRecord f;
  f.result = read_simulation_result(dir);
  const std::string path = (fs::path(dir) / f.result.history).string();
  f.history = read_history(path, static_cast<double>(f.result.steps) + 1);
  if (f.history.rows() != f.result.steps + 1)
    throw ModelError(path, "", std::to_string(f.history.rows()) + " rows, but result.json says " +
                                   std::to_string(f.result.steps) + " steps (" + std::to_string(f.result.steps + 1) +
                                   " rows): the history does not belong to this result or was cut short");
  if (f.history.actuator_labels != f.result.actuator_labels())
    throw ModelError(path, "line 1", "the u_ columns do not match result.json's actuators");
  return f;
}

}  // namespace tensegrity
