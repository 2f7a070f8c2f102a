#include "solver/io/robust_json.hpp"

#include "solver/io/json_file.hpp"
#include "solver/model/uncertainty.hpp"

#include <cmath>
#include <limits>

namespace tensegrity {

namespace {

constexpr double kRobustInf = std::numeric_limits<double>::infinity();

// null (a value that was +infinity) reads back as +infinity.
double robust_num_or_inf(const JsonFields& b, const std::string& key) {
  return b.at(key).is_null() ? kRobustInf : b.r.number(b.at(key), b.where(key));
}

// ---- writing

nlohmann::json objective_distribution_json(const ObjectiveDistribution& d) {
  nlohmann::json q = nlohmann::json::array();
  for (const auto& [level, value] : d.quantiles) q.push_back({{"p", level}, {"value", json_number(value)}});
  return {{"count", d.count}, {"diverged", d.diverged},        {"mean", json_number(d.mean)},
          {"sd", json_number(d.sd)}, {"min", json_number(d.min)}, {"worst", json_number(d.worst)},
          {"quantiles", q}};
}

nlohmann::json robust_rated_json(const RatedPlacement& r) {
  nlohmann::json j{{"actuators", r.actuators},
                   {"criterion", json_number(r.criterion)},
                   {"nominal", json_number(r.nominal)},
                   {"distribution", objective_distribution_json(r.distribution)}};
  if (!r.values.empty()) {
    nlohmann::json v = nlohmann::json::array();
    for (double x : r.values) v.push_back(json_number(x));
    j["values"] = std::move(v);
  }
  return j;
}

nlohmann::json robust_scenarios_json(const ScenarioSetSummary& set) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& s : set.scenarios) {
    nlohmann::json j{{"index", s.index},
                     {"seed", s.seed},
                     {"valid", s.valid()},
                     {"equilibrium_residual_relative", json_number(s.equilibrium_residual_relative)},
                     {"prestress_factor", s.prestress_factor},
                     {"load_amplitude_factor", s.load_amplitude_factor},
                     {"load_frequency_factor", s.load_frequency_factor}};
    if (s.damping_ratio) j["damping_ratio"] = *s.damping_ratio;
    if (!s.slack_cables.empty()) j["slack_cables"] = s.slack_cables;
    if (!s.valid()) j["failure"] = s.failure;
    list.push_back(std::move(j));
  }
  return {{"count", set.scenarios.size()}, {"valid", set.valid_count()}, {"build_s", set.build_s}, {"list", list}};
}

// ---- reading

ObjectiveDistribution robust_distribution_from(const JsonFields& b) {
  ObjectiveDistribution d;
  d.count = static_cast<int>(b.count("count"));
  d.diverged = static_cast<int>(b.count("diverged"));
  d.mean = robust_num_or_inf(b, "mean");
  d.sd = robust_num_or_inf(b, "sd");
  d.min = robust_num_or_inf(b, "min");
  d.worst = robust_num_or_inf(b, "worst");
  for (size_t i = 0; i < b.size("quantiles"); ++i) {
    const JsonFields q = b.item("quantiles", i);
    d.quantiles.emplace_back(q.r.number(q.at("p"), q.where("p")), robust_num_or_inf(q, "value"));
  }
  if (d.diverged > d.count) b.r.fail(b.where("diverged"), "more diverged runs than scenarios");
  return d;
}

RatedPlacement robust_rated_from(const JsonFields& b) {
  RatedPlacement r;
  r.actuators = b.strings("actuators");
  r.criterion = robust_num_or_inf(b, "criterion");
  r.nominal = robust_num_or_inf(b, "nominal");
  r.distribution = robust_distribution_from(b.sub("distribution"));
  if (b.has("values"))
    for (size_t i = 0; i < b.size("values"); ++i) {
      const auto& v = b.r.array(b.at("values"), b.where("values"))[i];
      r.values.push_back(v.is_null() ? kRobustInf : b.r.number(v, JsonReader::item(b.where("values"), i)));
    }
  return r;
}

ScenarioSetSummary robust_scenarios_from(const JsonFields& b) {
  ScenarioSetSummary set;
  set.build_s = b.num_or_nan("build_s");
  for (size_t i = 0; i < b.size("list"); ++i) {
    const JsonFields e = b.item("list", i);
    ScenarioSummary s;
    s.index = e.integer("index");
    s.seed = e.unsigned_integer("seed");
    const bool valid = e.flag("valid");
    if (!valid) {
      s.failure = e.text("failure");
      if (s.failure.empty()) e.r.fail(e.where("failure"), "an invalid scenario names why");
    }
    s.equilibrium_residual_relative = e.num_or_nan("equilibrium_residual_relative");
    if (e.has("slack_cables")) s.slack_cables = e.strings("slack_cables");
    s.prestress_factor = e.num("prestress_factor");
    s.load_amplitude_factor = e.num("load_amplitude_factor");
    s.load_frequency_factor = e.num("load_frequency_factor");
    if (e.has("damping_ratio")) s.damping_ratio = e.num("damping_ratio");
    set.scenarios.push_back(std::move(s));
  }
  if (static_cast<long>(set.scenarios.size()) != b.count("count"))
    b.r.fail(b.where("count"), "is not the list's length");
  return set;
}

}  // namespace

nlohmann::json robust_json(const RobustRecord& r, const nlohmann::json& nominal_search) {
  nlohmann::json uncertainty = uncertainty_json(r.uncertainty);
  uncertainty["source"] = r.uncertainty.source;
  nlohmann::json best = nlohmann::json::array();
  for (const auto& b : r.best_sets) best.push_back(robust_rated_json(b));
  const ExceedanceRecord& st = r.statement;
  nlohmann::json versus{{"nominal_set", robust_rated_json(r.nominal_set)},
                        {"robust_set", robust_rated_json(r.robust_set)},
                        {"robust_loss_under_nominal", json_number(r.robust_loss_under_nominal)},
                        {"robust_loss_under_nominal_relative", json_number(r.robust_loss_under_nominal_relative)},
                        {"nominal_loss_under_robust", json_number(r.nominal_loss_under_robust)},
                        {"nominal_loss_under_robust_relative", json_number(r.nominal_loss_under_robust_relative)},
                        {"statement",
                         {{"tau", json_number(st.tau)},
                          {"tau_source", st.tau_source},
                          {"scenarios", st.scenarios},
                          {"invalid", st.invalid},
                          {"exceedances", st.exceedances},
                          {"confidence", st.confidence},
                          {"upper", json_number(st.upper)},
                          {"observed", json_number(st.observed)},
                          {"method", "clopper-pearson (one-sided)"},
                          {"text", st.text}}}};
  if (r.model_set) versus["model_set"] = robust_rated_json(*r.model_set);
  return {{"criterion", r.criterion},
          {"uncertainty", uncertainty},
          {"scenarios", {{"training", robust_scenarios_json(r.training)}, {"test", robust_scenarios_json(r.test)}}},
          {"best_sets", best},
          {"nominal_search", nominal_search},
          {"nominal_vs_robust", versus}};
}

RobustRecord robust_from(const JsonFields& b, MethodRun (*method_from)(const JsonFields&)) {
  RobustRecord o;
  o.criterion = b.str("criterion");
  const JsonFields u = b.sub("uncertainty");
  nlohmann::json block = u.o;
  block.erase("source");
  o.uncertainty = parse_uncertainty_block(block, b.r, u.place);
  o.uncertainty.source = u.has("source") ? u.str("source") : "";
  const JsonFields sc = b.sub("scenarios");
  o.training = robust_scenarios_from(sc.sub("training"));
  o.test = robust_scenarios_from(sc.sub("test"));
  for (size_t i = 0; i < b.size("best_sets"); ++i) o.best_sets.push_back(robust_rated_from(b.item("best_sets", i)));
  o.nominal_search = method_from(b.sub("nominal_search"));
  const JsonFields v = b.sub("nominal_vs_robust");
  o.nominal_set = robust_rated_from(v.sub("nominal_set"));
  o.robust_set = robust_rated_from(v.sub("robust_set"));
  if (v.has("model_set")) o.model_set = robust_rated_from(v.sub("model_set"));
  o.robust_loss_under_nominal = robust_num_or_inf(v, "robust_loss_under_nominal");
  o.robust_loss_under_nominal_relative = robust_num_or_inf(v, "robust_loss_under_nominal_relative");
  o.nominal_loss_under_robust = robust_num_or_inf(v, "nominal_loss_under_robust");
  o.nominal_loss_under_robust_relative = robust_num_or_inf(v, "nominal_loss_under_robust_relative");
  const JsonFields st = v.sub("statement");
  ExceedanceRecord& s = o.statement;
  s.tau = robust_num_or_inf(st, "tau");
  s.tau_source = st.text("tau_source");
  s.scenarios = static_cast<int>(st.count("scenarios"));
  s.invalid = static_cast<int>(st.count("invalid"));
  s.exceedances = static_cast<int>(st.count("exceedances"));
  s.confidence = st.num("confidence");
  s.upper = st.num("upper");
  s.observed = st.num("observed");
  s.text = st.text("text");
  if (s.exceedances + s.invalid > s.scenarios) st.r.fail(st.place, "more exceedances than scenarios");
  return o;
}

nlohmann::json certificate_json(const CertificateRecord& c) {
  nlohmann::json j = {{"surrogate", c.surrogate},
          {"bound_is_on", "the surrogate, not eq. 40"},
          {"modes", c.modes},
          {"regularization", c.regularization},
          {"chosen", c.chosen},
          {"chosen_value", json_number(c.chosen_value)},
          {"bound", json_number(c.bound)},
          {"gap", json_number(c.gap)},
          {"surrogate_greedy", c.surrogate_greedy},
          {"surrogate_greedy_value", json_number(c.surrogate_greedy_value)},
          {"surrogate_greedy_gap", json_number(c.surrogate_greedy_gap)},
          {"relaxation_iterations", c.relaxation_iterations},
          {"relaxation_converged", c.relaxation_converged},
          {"wall_time_s", c.wall_time_s}};
  if (c.ranking) j["ranking"] = {{"sets", c.ranking->sets}, {"spearman", json_number(c.ranking->spearman)}};
  return j;
}

CertificateRecord certificate_from(const JsonFields& b) {
  CertificateRecord c;
  c.surrogate = b.str("surrogate");
  if (c.surrogate != "logdet" && c.surrogate != "trace") b.r.fail(b.where("surrogate"), "expected logdet or trace");
  c.modes = static_cast<int>(b.count("modes"));
  c.regularization = b.num("regularization");
  c.chosen = b.strings("chosen");
  c.chosen_value = b.num("chosen_value");
  c.bound = b.num("bound");
  c.gap = b.num("gap");
  c.surrogate_greedy = b.strings("surrogate_greedy");
  c.surrogate_greedy_value = b.num("surrogate_greedy_value");
  c.surrogate_greedy_gap = b.num("surrogate_greedy_gap");
  c.relaxation_iterations = static_cast<int>(b.count("relaxation_iterations"));
  c.relaxation_converged = b.flag("relaxation_converged");
  c.wall_time_s = b.num("wall_time_s");
  if (b.has("ranking")) {
    const JsonFields k = b.sub("ranking");
    c.ranking = CertificateRecord::Ranking{k.count("sets"), k.num("spearman")};
    if (c.ranking->sets < 2) k.r.fail(k.where("sets"), "must be at least 2");
    if (!(std::abs(c.ranking->spearman) <= 1.0)) k.r.fail(k.where("spearman"), "must lie in [-1, 1]");
  }
  return c;
}

}  // namespace tensegrity
