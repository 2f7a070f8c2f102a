#include "solver/io/sweep_file.hpp"

#include "solver/io/atomic_file.hpp"
#include "solver/io/file_format.hpp"
#include "solver/io/json_fields.hpp"
#include "solver/io/json_file.hpp"
#include "solver/model/json_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

namespace tensegrity {

namespace fs = std::filesystem;

namespace {

using J = JsonReader;

void check_axis_field(const J& r, const std::string& kind, const std::string& field, const std::string& place) {
  static const std::set<std::string> fixed{"format", "version", "kind"};
  const auto& fields = spec_fields(kind);
  if (fixed.count(field))
    r.fail(place, "'" + field + "' cannot be an axis (a point is a spec of the base's kind and version)");
  if (std::find(fields.begin(), fields.end(), field) == fields.end())
    r.fail(place, "'" + field + "' is not a field of a " + kind + " spec (docs/spec-format.md lists them)");
}

nlohmann::json values_object(const SweepSpec& s, const std::vector<nlohmann::json>& values) {
  nlohmann::json j = nlohmann::json::object();
  for (size_t a = 0; a < s.axes.size() && a < values.size(); ++a) j[s.axes[a].field] = values[a];
  return j;
}

nlohmann::json figures_json(const PointFigures& f, const std::string& kind) {
  nlohmann::json j;
  j["objective"] = json_number(f.objective);
  j["uncontrolled_objective"] = json_number(f.uncontrolled_objective);
  j["control_rate"] = json_number(f.control_rate);
  j["control_rate_node"] = f.control_rate_node ? nlohmann::json(f.control_rate_node) : nlohmann::json();
  if (kind == "optimize") {
    j["best"] = f.best;
    j["evaluations"] = f.evaluations ? nlohmann::json(*f.evaluations) : nlohmann::json();
  } else {
    j["validity"] = f.validity ? nlohmann::json(verdict_name(*f.validity)) : nlohmann::json();
    j["peak_force_N"] = json_number(f.peak_force_N);
  }
  return j;
}

PointFigures figures_from(const JsonFields& f) {
  PointFigures out;
  out.objective = f.num_or_nan("objective");
  out.uncontrolled_objective = f.num_or_nan("uncontrolled_objective");
  out.control_rate = f.num_or_nan("control_rate");
  if (f.has("control_rate_node") && !f.at("control_rate_node").is_null())
    out.control_rate_node = f.integer("control_rate_node");
  if (f.has("validity") && !f.at("validity").is_null())
    out.validity = f.word("validity", parse_verdict, "pass or warn");
  out.peak_force_N = f.num_or_nan("peak_force_N");
  if (f.has("best")) out.best = f.strings("best");
  if (f.has("evaluations") && !f.at("evaluations").is_null()) out.evaluations = f.count("evaluations");
  return out;
}

// RFC 4180: a field with a comma, a quote or a line break is quoted.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_number(double v) { return std::isfinite(v) ? nlohmann::json(v).dump() : std::string(); }

}  // namespace

nlohmann::json to_json(const SweepSpec& s) {
  nlohmann::json j;
  write_format(j, kSweepFormat, kSweepVersion);
  if (!s.name.empty()) j["name"] = s.name;
  j["base"] = s.base;
  nlohmann::json axes = nlohmann::json::array();
  for (const auto& a : s.axes) {
    nlohmann::json ax{{"field", a.field}};
    if (s.combine == SweepSpec::Combine::Product) ax["values"] = a.values;
    axes.push_back(ax);
  }
  j["axes"] = axes;
  if (s.combine == SweepSpec::Combine::List) {
    nlohmann::json points = nlohmann::json::array();
    for (const auto& p : s.points) points.push_back(values_object(s, p));
    j["points"] = points;
  }
  return j;
}

SweepSpec sweep_from_json(const nlohmann::json& j, const std::string& file) {
  const J r(file);
  read_format(r, j, kSweepFormat, {kSweepVersion});
  r.only_keys(j, {"format", "version", "name", "base", "axes", "points"}, "");
  SweepSpec s;
  s.file = file;
  if (j.contains("name")) s.name = r.string(j["name"], "name");
  s.base = r.object(r.require(j, "base", ""), "base");
  if (!s.base.contains("kind") || !s.base["kind"].is_string())
    r.fail("base.kind", "is required: \"simulate\" or \"optimize\"");
  s.kind = s.base["kind"].get<std::string>();
  if (s.kind != "simulate" && s.kind != "optimize")
    r.fail("base.kind", "'" + s.kind + "' is not simulate or optimize (a sweep runs cases or searches)");
  s.combine = j.contains("points") ? SweepSpec::Combine::List : SweepSpec::Combine::Product;
  const auto& axes = r.array(r.require(j, "axes", ""), "axes");
  if (axes.empty()) r.fail("axes", "is empty: a sweep needs at least one axis");
  std::set<std::string> seen;
  for (size_t a = 0; a < axes.size(); ++a) {
    const std::string place = J::item("axes", a);
    const auto& ax = r.object(axes[a], place);
    SweepAxis axis;
    axis.field = r.string(r.require(ax, "field", place), J::child(place, "field"));
    check_axis_field(r, s.kind, axis.field, J::child(place, "field"));
    if (!seen.insert(axis.field).second) r.fail(J::child(place, "field"), "'" + axis.field + "' is an axis twice");
    if (s.combine == SweepSpec::Combine::List) {
      r.only_keys(ax, {"field"}, place);
    } else {
      r.only_keys(ax, {"field", "values"}, place);
      const auto& values = r.array(r.require(ax, "values", place), J::child(place, "values"));
      if (values.empty()) r.fail(J::child(place, "values"), "is empty: an axis needs at least one value");
      axis.values.assign(values.begin(), values.end());
    }
    s.axes.push_back(std::move(axis));
  }
  if (s.combine == SweepSpec::Combine::List) {
    const auto& points = r.array(j["points"], "points");
    if (points.empty()) r.fail("points", "is empty: a list of points needs at least one");
    const std::vector<std::string> fields = s.fields();
    for (size_t k = 0; k < points.size() && k <= kSweepPointCap; ++k) {
      const std::string place = J::item("points", k);
      const auto& p = r.object(points[k], place);
      r.only_keys(p, fields, place);
      std::vector<nlohmann::json> values;
      for (const auto& f : fields) values.push_back(r.require(p, f, place));
      s.points.push_back(std::move(values));
    }
  }
  return s;
}

SweepSpec read_sweep_file(const std::string& path) { return sweep_from_json(read_json_file(path), path); }

nlohmann::json to_json(const PointFigures& figures, const std::string& kind) { return figures_json(figures, kind); }

nlohmann::json to_json(const SweepRecord& rec) {
  nlohmann::json j;
  write_format(j, kSweepResultsFormat, kSweepResultsVersion);
  j["sweep"] = to_json(rec.sweep);
  j["id"] = rec.id;
  j["point_count"] = rec.point_count;
  if (rec.shard) j["shard"] = {{"index", rec.shard->index}, {"count", rec.shard->count}};
  j["axes"] = rec.sweep.fields();
  j["figures"] = rec.figure_names();
  j["counts"] = {{"done", rec.count(PointStatus::Done)},
                 {"failed", rec.count(PointStatus::Failed)},
                 {"pending", rec.count(PointStatus::Pending)}};
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : rec.points) {
    nlohmann::json pj;
    pj["index"] = p.index;
    pj["folder"] = p.folder;
    pj["values"] = values_object(rec.sweep, p.values);
    pj["status"] = point_status_name(p.status);
    if (!p.message.empty()) pj["message"] = p.message;
    if (p.status == PointStatus::Done) pj["figures"] = figures_json(p.figures, rec.sweep.kind);
    pj["seconds"] = json_number(p.seconds);
    points.push_back(pj);
  }
  j["points"] = points;
  j["seconds"] = rec.seconds;
  return j;
}

SweepRecord sweep_record_from_json(const nlohmann::json& j, const std::string& file) {
  const J r(file);
  read_format(r, j, kSweepResultsFormat, {kSweepResultsVersion}, "run the sweep again");
  const JsonFields f(r, j);
  SweepRecord rec;
  rec.sweep = sweep_from_json(f.at("sweep"), file);
  rec.id = f.str("id");
  rec.point_count = static_cast<std::size_t>(f.count("point_count"));
  if (f.has("shard")) {
    const JsonFields s = f.sub("shard");
    rec.shard = Shard{static_cast<std::size_t>(s.count("index")), static_cast<std::size_t>(s.count("count"))};
    if (rec.shard->count < 1 || rec.shard->index >= rec.shard->count) r.fail("shard", "index out of range");
  }
  const std::vector<std::string> fields = rec.sweep.fields();
  for (size_t k = 0; k < f.size("points"); ++k) {
    const JsonFields p = f.item("points", k);
    PointRecord pr;
    pr.index = static_cast<std::size_t>(p.count("index"));
    if (pr.index >= rec.point_count) r.fail(p.where("index"), "is not below point_count");
    pr.folder = p.str("folder");
    const JsonFields v = p.sub("values");
    for (const auto& field : fields) pr.values.push_back(v.at(field));
    pr.status = p.word("status", parse_point_status, "pending, done or failed");
    if (p.has("message")) pr.message = p.text("message");
    if (pr.status == PointStatus::Done) pr.figures = figures_from(p.sub("figures"));
    pr.seconds = p.num_or_nan("seconds");
    rec.points.push_back(std::move(pr));
  }
  rec.seconds = f.num("seconds");
  return rec;
}

void write_sweep_results(const std::string& dir, const SweepRecord& rec) {
  write_file_atomically((fs::path(dir) / kSweepTableFile).string(), sweep_table(rec));
  write_file_atomically((fs::path(dir) / kSweepFile).string(), to_json(rec).dump(2) + "\n");
}

SweepRecord read_sweep_results(const std::string& dir) {
  const std::string path = (fs::path(dir) / kSweepFile).string();
  return sweep_record_from_json(read_json_file(path), path);
}

bool holds_sweep_results(const std::string& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(dir) / kSweepFile, ec);
}

std::string sweep_table(const SweepRecord& rec) {
  const std::vector<std::string> fields = rec.sweep.fields(), figures = rec.figure_names();
  std::string out = "index,folder,status";
  for (const auto& a : fields) out += "," + csv_field(a);
  for (const auto& f : figures) out += "," + f;
  out += ",seconds,message\n";
  for (const auto& p : rec.points) {
    out += std::to_string(p.index) + "," + csv_field(p.folder) + "," + point_status_name(p.status);
    for (const auto& v : p.values) out += "," + csv_field(value_text(v));
    for (const auto& f : figures) {
      out += ",";
      if (p.status != PointStatus::Done) continue;
      if (f == "best") out += csv_field(value_text(nlohmann::json(p.figures.best)));
      else if (f == "validity") out += p.figures.validity ? verdict_name(*p.figures.validity) : "";
      else if (f == "control_rate_node") out += p.figures.control_rate_node ? std::to_string(p.figures.control_rate_node) : "";
      else if (f == "evaluations") out += p.figures.evaluations ? std::to_string(*p.figures.evaluations) : "";
      else out += csv_number(figure_value(p.figures, f));
    }
    out += "," + csv_number(p.seconds) + "," + csv_field(p.message) + "\n";
  }
  return out;
}

}  // namespace tensegrity
