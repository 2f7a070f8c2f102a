// Reads result.json + history.csv (docs/result-format.md) and checks them
// against the model, so a history written for another model, or cut short,
// is refused with a message instead of being drawn wrongly.
#include "render/result_reader.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tensegrity::render {
namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path, "", "cannot open " + what);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const nlohmann::json& require(const nlohmann::json& obj, const char* key,
                              const std::string& file) {
  auto it = obj.find(key);
  if (it == obj.end()) throw ModelError(file, key, "missing");
  return *it;
}

double number(const nlohmann::json& j, const char* key, const std::string& file) {
  if (!j.is_number()) throw ModelError(file, key, "must be a number");
  double v = j.get<double>();
  if (!std::isfinite(v)) throw ModelError(file, key, "must be finite");
  return v;
}

std::vector<int> node_ids(const nlohmann::json& j, const char* key, const std::string& file,
                          const Model& model) {
  if (!j.is_array()) throw ModelError(file, key, "must be an array of node ids");
  std::vector<int> ids;
  for (size_t i = 0; i < j.size(); ++i) {
    std::string place = std::string(key) + "[" + std::to_string(i) + "]";
    if (!j[i].is_number_integer()) throw ModelError(file, place, "must be an integer node id");
    int id = j[i].get<int>();
    if (!model.index_of_id.count(id))
      throw ModelError(file, place, "node " + std::to_string(id) + " is not in model '" +
                                        model.name + "'");
    ids.push_back(id);
  }
  return ids;
}

Eigen::Vector3d unit_vector(const nlohmann::json& obj, const char* key, const std::string& file,
                            const Eigen::Vector3d& fallback) {
  auto it = obj.find(key);
  if (it == obj.end()) return fallback;
  if (!it->is_array() || it->size() != 3) throw ModelError(file, key, "must be [x, y, z]");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = number((*it)[i], key, file);
  if (v.norm() == 0.0) throw ModelError(file, key, "must not be zero");
  return v.normalized();
}

// The header docs/result-format.md prescribes for this model and actuator set.
std::vector<std::string> expected_header(const Model& model, const std::vector<int>& free_ids,
                                         const std::vector<int>& actuator_ids) {
  std::vector<std::string> h{"t_s"};
  for (int id : free_ids) h.push_back("u_" + std::to_string(id));
  for (int id : actuator_ids) h.push_back("f_" + std::to_string(id));
  for (int id : free_ids)
    for (const char* axis : {"ux_", "uy_", "uz_"}) h.push_back(axis + std::to_string(id));
  for (size_t k = 0; k < model.elements.size(); ++k) h.push_back("N_" + std::to_string(k));
  return h;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  size_t start = 0;
  for (;;) {
    size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

void read_history(ResultSeries& r, const Model& model) {
  const std::string& file = r.history_file;
  std::string text = read_text(file, "history (named by " + r.result_file + ")");
  std::string_view rest(text);
  int line_no = 0;
  auto next_line = [&](std::string_view& line) {
    while (!rest.empty()) {
      size_t nl = rest.find('\n');
      line = rest.substr(0, nl);
      rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
      ++line_no;
      line = trim(line);
      if (!line.empty()) return true;
    }
    return false;
  };

  const auto header = expected_header(model, r.free_node_ids, r.actuator_ids);
  std::string_view line;
  if (!next_line(line)) throw ModelError(file, "line 1", "empty file, expected the header row");
  auto fields = split_fields(line);
  for (size_t c = 0; c < std::max(fields.size(), header.size()); ++c) {
    std::string got = c < fields.size() ? std::string(trim(fields[c])) : std::string("(none)");
    std::string want = c < header.size() ? header[c] : std::string("(none)");
    if (got != want)
      throw ModelError(file, "line " + std::to_string(line_no) + ", column " + std::to_string(c + 1),
                       "header is '" + got + "', expected '" + want + "' for model '" + model.name +
                           "' (" + std::to_string(header.size()) + " columns: t_s, u_, f_, ux/uy/uz_, N_)");
  }

  const int nf = static_cast<int>(r.free_node_ids.size());
  const int na = static_cast<int>(r.actuator_ids.size());
  const int ne = static_cast<int>(model.elements.size());
  const int rows = r.steps + 1;
  r.t.resize(rows);
  r.u.resize(rows, nf);
  r.f.resize(rows, na);
  r.displacement.resize(rows, 3 * nf);
  r.N.resize(rows, ne);
  std::vector<double> values(header.size());
  for (int row = 0; row < rows; ++row) {
    if (!next_line(line))
      throw ModelError(file, "line " + std::to_string(line_no + 1),
                       "history ends after " + std::to_string(row) + " time steps, result.json says " +
                           std::to_string(rows) + " rows (steps + 1)");
    fields = split_fields(line);
    std::string place = "line " + std::to_string(line_no);
    if (fields.size() != header.size())
      throw ModelError(file, place, std::to_string(fields.size()) + " fields, the header has " +
                                        std::to_string(header.size()));
    for (size_t c = 0; c < fields.size(); ++c) {
      std::string_view f = trim(fields[c]);
      double v = 0.0;
      auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (ec != std::errc() || end != f.data() + f.size() || !std::isfinite(v))
        throw ModelError(file, place + ", column " + std::to_string(c + 1) + " (" + header[c] + ")",
                         "'" + std::string(f) + "' is not a finite number");
      values[c] = v;
    }
    int c = 0;
    r.t[row] = values[c++];
    for (int i = 0; i < nf; ++i) r.u(row, i) = values[c++];
    for (int i = 0; i < na; ++i) r.f(row, i) = values[c++];
    for (int i = 0; i < 3 * nf; ++i) r.displacement(row, i) = values[c++];
    for (int i = 0; i < ne; ++i) r.N(row, i) = values[c++];
    // One row per integration step from t = 0: the renderer interpolates in t.
    double expected_t = row * r.time_step;
    if (std::abs(r.t[row] - expected_t) > 1e-6 * r.time_step)
      throw ModelError(file, place + ", column 1 (t_s)",
                       "t = " + std::to_string(r.t[row]) + " s, expected step " + std::to_string(row) +
                           " x " + std::to_string(r.time_step) + " s");
  }
  if (next_line(line))
    throw ModelError(file, "line " + std::to_string(line_no),
                     "more rows than result.json's steps + 1 = " + std::to_string(rows));
}

}  // namespace

ResultSeries read_result(const std::string& dir, const Model& model) {
  ResultSeries r;
  r.dir = dir;
  fs::path base(dir);
  if (!fs::is_directory(base)) throw ModelError(dir, "", "result directory does not exist");
  r.result_file = (base / "result.json").string();
  const std::string& file = r.result_file;
  std::string text = read_text(file, "result summary");
  try {
    r.summary = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw ModelError(file, "byte " + std::to_string(e.byte), "not valid JSON");
  }
  const auto& s = r.summary;
  if (!s.is_object()) throw ModelError(file, "", "must be a JSON object");
  if (require(s, "format", file) != "tensegrity-result")
    throw ModelError(file, "format", "must be \"tensegrity-result\"");
  if (require(s, "version", file) != 1) throw ModelError(file, "version", "only version 1 is known");

  const auto& name = require(s, "model_name", file);
  if (!name.is_string()) throw ModelError(file, "model_name", "must be a string");
  r.model_name = name.get<std::string>();
  if (r.model_name != model.name)
    throw ModelError(file, "model_name", "result is for model '" + r.model_name +
                                             "', not for '" + model.name + "' (" + model.file + ")");
  r.case_label = s.value("case", base.filename().string());
  r.controller = s.value("controller", std::string("none"));
  r.actuator_ids = node_ids(require(s, "actuators", file), "actuators", file, model);
  if (s.contains("observed_nodes"))
    r.observed_ids = node_ids(s["observed_nodes"], "observed_nodes", file, model);
  r.actuator_direction = unit_vector(s, "actuator_direction", file, model.control.actuator_direction);
  r.observed_direction = unit_vector(s, "observed_direction", file, model.control.observed_direction);
  r.time_step = number(require(s, "time_step_s", file), "time_step_s", file);
  if (r.time_step <= 0.0) throw ModelError(file, "time_step_s", "must be positive");
  const auto& steps = require(s, "steps", file);
  if (!steps.is_number_integer() || steps.get<long long>() < 0 || steps.get<long long>() > 10'000'000)
    throw ModelError(file, "steps", "must be a non-negative integer");
  r.steps = steps.get<int>();

  for (int i : model.free_nodes()) r.free_node_ids.push_back(model.node_id(i));
  std::string history = s.value("history", std::string("history.csv"));
  r.history_file = (base / history).string();
  read_history(r, model);
  return r;
}

}  // namespace tensegrity::render
