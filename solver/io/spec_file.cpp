#include "solver/io/spec_file.hpp"

#include "solver/io/atomic_file.hpp"
#include "solver/io/file_format.hpp"
#include "solver/io/json_file.hpp"
#include "solver/model/json_reader.hpp"

#include <cmath>

namespace tensegrity {

namespace {

using J = JsonReader;

constexpr const char* kMethodWords = "auto, afsa, exhaustive, random, greedy or greedy-swap";

// ---- writing: every field a spec holds, optional ones when set

template <class T>
void put(nlohmann::json& j, const char* key, const std::optional<T>& v) {
  if (v) j[key] = *v;
}

// A limit: a number, or "none" for no limit (JSON has no infinity).
nlohmann::json limit_json(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json("none"); }

void analysis_json(nlohmann::json& j, const AnalysisSpec& a) {
  put(j, "prediction_horizon", a.prediction_horizon);
  put(j, "control_horizon", a.control_horizon);
  put(j, "Q", a.Q);
  put(j, "R", a.R);
  put(j, "time_step", a.time_step);
  put(j, "end_time", a.end_time);
  put(j, "newmark_alpha", a.newmark_alpha);
  put(j, "newmark_delta", a.newmark_delta);
  if (a.input_timing) j["input_timing"] = input_timing_name(*a.input_timing);
  if (a.prestress) j["prestress"] = prestress_mode_name(*a.prestress);
  if (a.rest_length_stroke) j["rest_length_stroke"] = limit_json(*a.rest_length_stroke);
  j["modes"] = a.modes;
  j["allow_mechanism"] = a.allow_mechanism;
}

nlohmann::json header(const char* kind, const std::string& model) {
  nlohmann::json j;
  write_format(j, kSpecFormat, kSpecVersion);
  j["kind"] = kind;
  j["model"] = model;
  return j;
}

// ---- reading

std::vector<std::string> with(std::vector<std::string> keys, const std::vector<std::string>& more) {
  keys.insert(keys.end(), more.begin(), more.end());
  return keys;
}

const std::vector<std::string>& analysis_keys() {
  static const std::vector<std::string> k{"prediction_horizon", "control_horizon", "Q", "R", "time_step", "end_time",
                                          "newmark_alpha", "newmark_delta", "input_timing", "prestress",
                                          "rest_length_stroke", "modes", "allow_mechanism"};
  return k;
}

}  // namespace

const std::vector<std::string>& spec_fields(const std::string& kind) {
  static const std::vector<std::string> check{"format", "version", "kind", "model", "frequencies", "tolerance",
                                              "form_finding", "form_finding_limit"};
  static const std::vector<std::string> simulate =
      with(analysis_keys(), {"format", "version", "kind", "model", "controller", "actuators", "saturation_N",
                             "saturation_m", "saturation_mode", "plant", "objective_alpha", "objective_beta", "case",
                             "require_stable"});
  static const std::vector<std::string> optimize =
      with(analysis_keys(), {"format", "version", "kind", "model", "count", "method", "objective", "node", "alpha",
                             "beta", "fish", "generations", "try_number", "step", "visual", "delta", "move_units",
                             "congestion", "stall_generations", "seed", "threads", "evaluations", "max_evaluations",
                             "compare", "verify", "verify_count", "require_stable", "enumeration_limit", "robust",
                             "scenarios", "test_scenarios", "uncertainty", "uncertainty_seed", "tau", "confidence",
                             "surrogate", "store", "reuse_store"});
  static const std::vector<std::string> none;
  return kind == "check" ? check : kind == "simulate" ? simulate : kind == "optimize" ? optimize : none;
}

namespace {

struct Fields {
  const JsonReader& r;
  const nlohmann::json& j;
  bool has(const char* k) const { return j.contains(k); }
  std::optional<int> integer(const char* k) const {
    return has(k) ? std::optional<int>(r.integer(j[k], k)) : std::nullopt;
  }
  std::optional<double> number(const char* k) const {
    return has(k) ? std::optional<double>(r.number(j[k], k)) : std::nullopt;
  }
  std::optional<double> limit(const char* k) const {
    if (!has(k)) return std::nullopt;
    if (j[k].is_string() && j[k] == "none") return kNoLimit;
    if (!j[k].is_number()) r.fail(k, "must be a limit > 0 or \"none\"");
    return r.number(j[k], k);
  }
  std::optional<std::string> word(const char* k) const {
    return has(k) ? std::optional<std::string>(r.string(j[k], k)) : std::nullopt;
  }
  std::optional<bool> flag(const char* k) const {
    return has(k) ? std::optional<bool>(r.boolean(j[k], k)) : std::nullopt;
  }
  std::optional<std::uint64_t> unsigned_integer(const char* k) const {
    if (!has(k)) return std::nullopt;
    if (!j[k].is_number_unsigned()) r.fail(k, "must be a whole number >= 0");
    return j[k].get<std::uint64_t>();
  }
  template <class E>
  std::optional<E> choice(const char* k, bool (*parse)(const std::string&, E&), const std::string& words) const {
    const auto w = word(k);
    if (!w) return std::nullopt;
    E e;
    if (!parse(*w, e)) r.fail(k, "'" + *w + "' is not " + words);
    return e;
  }
};

AnalysisSpec analysis_from(const Fields& f) {
  AnalysisSpec a;
  a.prediction_horizon = f.integer("prediction_horizon");
  a.control_horizon = f.integer("control_horizon");
  a.Q = f.number("Q");
  a.R = f.number("R");
  a.time_step = f.number("time_step");
  a.end_time = f.number("end_time");
  a.newmark_alpha = f.number("newmark_alpha");
  a.newmark_delta = f.number("newmark_delta");
  a.input_timing = f.choice("input_timing", parse_input_timing, "hold or next-sample");
  a.prestress = f.choice("prestress", parse_prestress_mode, "as-given, self-equilibrated or settled");
  a.rest_length_stroke = f.limit("rest_length_stroke");
  if (auto m = f.word("modes")) a.modes = *m;
  a.allow_mechanism = f.flag("allow_mechanism").value_or(false);
  return a;
}


CheckSpec check_from(const Fields& f) {
  f.r.only_keys(f.j, spec_fields("check"), "");
  CheckSpec s;
  s.model = *f.word("model");
  s.frequencies = f.integer("frequencies").value_or(s.frequencies);
  s.tolerance = f.number("tolerance").value_or(s.tolerance);
  s.form_finding = f.flag("form_finding").value_or(s.form_finding);
  s.form_finding_limit = f.integer("form_finding_limit").value_or(s.form_finding_limit);
  return s;
}

CaseSpec case_from(const Fields& f, const std::string& file) {
  f.r.only_keys(f.j, spec_fields("simulate"), "");
  CaseSpec s;
  s.origin = SpecOrigin::spec_file(file);
  s.model = *f.word("model");
  s.analysis = analysis_from(f);
  s.controller = f.choice("controller", parse_controller, "none or fmpc").value_or(s.controller);
  if (f.has("actuators")) {
    const auto& a = f.r.array(f.j["actuators"], "actuators");
    std::vector<std::string> labels;
    for (size_t i = 0; i < a.size(); ++i) labels.push_back(f.r.string(a[i], J::item("actuators", i)));
    s.actuators = labels;
  }
  s.saturation_N = f.limit("saturation_N");
  s.saturation_m = f.limit("saturation_m");
  s.saturation_mode = f.choice("saturation_mode", parse_saturation_mode, "clip or qp");
  s.plant = f.choice("plant", parse_plant_kind, "linear or nonlinear").value_or(s.plant);
  s.objective_alpha = f.number("objective_alpha");
  s.objective_beta = f.number("objective_beta");
  if (auto c = f.word("case")) s.case_label = *c;
  s.require_stable = f.flag("require_stable").value_or(s.require_stable);
  return s;
}

SearchSpec search_from(const Fields& f, const std::string& file) {
  f.r.only_keys(f.j, spec_fields("optimize"), "");
  SearchSpec s;
  s.origin = SpecOrigin::spec_file(file);
  s.model = *f.word("model");
  s.analysis = analysis_from(f);
  s.count = f.integer("count").value_or(s.count);
  s.method = f.choice("method", parse_search_method, kMethodWords).value_or(s.method);
  if (auto o = f.word("objective")) {
    if (*o != "eq40" && *o != "node-max") f.r.fail("objective", "'" + *o + "' is not eq40 or node-max");
    s.node_max = *o == "node-max";
  }
  s.node = f.integer("node");
  s.alpha = f.number("alpha");
  s.beta = f.number("beta");
  s.fish = f.integer("fish").value_or(s.fish);
  s.generations = f.integer("generations").value_or(s.generations);
  s.try_number = f.integer("try_number").value_or(s.try_number);
  s.step = f.number("step");
  s.visual = f.number("visual");
  s.delta = f.number("delta").value_or(s.delta);
  s.move_units = f.choice("move_units", parse_afsa_move_units, "slots or range").value_or(s.move_units);
  s.congestion = f.choice("congestion", parse_afsa_congestion, "food-share or as-printed").value_or(s.congestion);
  s.stall_generations = f.integer("stall_generations").value_or(s.stall_generations);
  s.seed = f.unsigned_integer("seed").value_or(s.seed);
  s.threads = f.integer("threads").value_or(s.threads);
  if (f.has("evaluations")) s.evaluations = f.r.integer(f.j["evaluations"], "evaluations");
  s.max_evaluations = f.unsigned_integer("max_evaluations").value_or(s.max_evaluations);
  if (f.has("compare")) {
    const auto& a = f.r.array(f.j["compare"], "compare");
    for (size_t i = 0; i < a.size(); ++i) {
      const std::string w = f.r.string(a[i], J::item("compare", i));
      SearchMethod m;
      if (!parse_search_method(w, m) || m == SearchMethod::Auto)
        f.r.fail(J::item("compare", i), "'" + w + "' is not afsa, exhaustive, random, greedy or greedy-swap");
      s.compare.push_back(m);
    }
  }
  if (auto v = f.word("verify")) {
    if (*v != "nonlinear") f.r.fail("verify", "'" + *v + "' is not nonlinear (the only plant to verify on)");
    s.verify_nonlinear = true;
  }
  s.verify_count = f.integer("verify_count").value_or(s.verify_count);
  s.require_stable = f.flag("require_stable").value_or(s.require_stable);
  s.enumeration_limit = f.unsigned_integer("enumeration_limit").value_or(s.enumeration_limit);
  s.robust = f.word("robust");
  s.scenarios = f.integer("scenarios");
  s.test_scenarios = f.integer("test_scenarios");
  s.uncertainty = f.word("uncertainty");
  s.uncertainty_seed = f.unsigned_integer("uncertainty_seed");
  s.tau = f.number("tau");
  s.confidence = f.number("confidence").value_or(s.confidence);
  s.surrogate = f.word("surrogate").value_or(s.surrogate);
  if (f.has("store")) {
    const nlohmann::json& v = f.j["store"];
    if (v.is_boolean() && !v.get<bool>()) s.store = "";
    else if (!v.is_string() || v.get<std::string>().empty())
      f.r.fail("store", "must be a file path or false (no store)");
    else s.store = v.get<std::string>();
  }
  s.reuse_store = f.flag("reuse_store").value_or(s.reuse_store);
  return s;
}

}  // namespace

nlohmann::json to_json(const CheckSpec& s) {
  nlohmann::json j = header("check", s.model);
  j["frequencies"] = s.frequencies;
  j["tolerance"] = s.tolerance;
  j["form_finding"] = s.form_finding;
  j["form_finding_limit"] = s.form_finding_limit;
  return j;
}

nlohmann::json to_json(const CaseSpec& s) {
  nlohmann::json j = header("simulate", s.model);
  analysis_json(j, s.analysis);
  j["controller"] = controller_name(s.controller);
  if (s.actuators) j["actuators"] = *s.actuators;
  if (s.saturation_N) j["saturation_N"] = limit_json(*s.saturation_N);
  if (s.saturation_m) j["saturation_m"] = limit_json(*s.saturation_m);
  if (s.saturation_mode) j["saturation_mode"] = saturation_mode_name(*s.saturation_mode);
  j["plant"] = plant_kind_name(s.plant);
  put(j, "objective_alpha", s.objective_alpha);
  put(j, "objective_beta", s.objective_beta);
  if (!s.case_label.empty()) j["case"] = s.case_label;
  j["require_stable"] = s.require_stable;
  return j;
}

nlohmann::json to_json(const SearchSpec& s) {
  nlohmann::json j = header("optimize", s.model);
  analysis_json(j, s.analysis);
  j["count"] = s.count;
  j["method"] = search_method_name(s.method);
  j["objective"] = s.node_max ? "node-max" : "eq40";
  put(j, "node", s.node);
  put(j, "alpha", s.alpha);
  put(j, "beta", s.beta);
  j["fish"] = s.fish;
  j["generations"] = s.generations;
  j["try_number"] = s.try_number;
  put(j, "step", s.step);
  put(j, "visual", s.visual);
  j["delta"] = s.delta;
  j["move_units"] = afsa_move_units_name(s.move_units);
  j["congestion"] = afsa_congestion_name(s.congestion);
  j["stall_generations"] = s.stall_generations;
  j["seed"] = s.seed;
  j["threads"] = s.threads;
  put(j, "evaluations", s.evaluations);
  j["max_evaluations"] = s.max_evaluations;
  nlohmann::json compare = nlohmann::json::array();
  for (SearchMethod m : s.compare) compare.push_back(search_method_name(m));
  j["compare"] = compare;
  if (s.verify_nonlinear) j["verify"] = "nonlinear";
  j["verify_count"] = s.verify_count;
  j["require_stable"] = s.require_stable;
  j["enumeration_limit"] = s.enumeration_limit;
  put(j, "robust", s.robust);
  put(j, "scenarios", s.scenarios);
  put(j, "test_scenarios", s.test_scenarios);
  put(j, "uncertainty", s.uncertainty);
  put(j, "uncertainty_seed", s.uncertainty_seed);
  put(j, "tau", s.tau);
  j["confidence"] = s.confidence;
  j["surrogate"] = s.surrogate;
  if (s.store) j["store"] = s.store->empty() ? nlohmann::json(false) : nlohmann::json(*s.store);
  if (s.reuse_store) j["reuse_store"] = true;
  return j;
}

nlohmann::json to_json(const AnySpec& spec) {
  return std::visit([](const auto& s) { return to_json(s); }, spec);
}

const char* spec_kind(const AnySpec& spec) {
  if (std::holds_alternative<CheckSpec>(spec)) return "check";
  if (std::holds_alternative<CaseSpec>(spec)) return "simulate";
  return "optimize";
}

AnySpec spec_from_json(const nlohmann::json& j, const std::string& file) {
  const JsonReader r(file);
  read_format(r, j, kSpecFormat, {kSpecVersion});
  const Fields f{r, j};
  r.string(r.require(j, "model", ""), "model");
  const std::string kind = r.string(r.require(j, "kind", ""), "kind");
  if (kind == "check") return check_from(f);
  if (kind == "simulate") return case_from(f, file);
  if (kind == "optimize") return search_from(f, file);
  r.fail("kind", "'" + kind + "' is not check, simulate or optimize");
}

AnySpec read_spec_file(const std::string& path) { return spec_from_json(read_json_file(path), path); }

void write_spec_file(const std::string& path, const AnySpec& spec) {
  write_file_atomically(path, to_json(spec).dump(2) + "\n");
}

}  // namespace tensegrity
