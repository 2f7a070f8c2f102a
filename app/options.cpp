#include "app/options.hpp"

#include "solver/dynamics/modal_truncation.hpp"

#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

namespace tensegrity::app {

namespace {
bool given(const CLI::Option* o) { return o && o->count() > 0; }
[[noreturn]] void bad(const char* flag, const std::string& problem) { throw ModelError(kCommandLine, flag, problem); }
template <class T>
std::optional<T> if_given(const CLI::Option* o, T v) {
  return given(o) ? std::optional<T>(v) : std::nullopt;
}
std::string shortest(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

void AnalysisFlags::add(CLI::App& sub, bool objective_weights, const std::string& mechanism_help) {
  o_np = sub.add_option("--prediction-horizon", prediction_horizon, "Prediction horizon Np, steps");
  o_nc = sub.add_option("--control-horizon", control_horizon,
                        "Control horizon Nc, steps (<= Np + 1 held input, <= Np next-sample)");
  o_Q = sub.add_option("--Q", Q, "Output weight, Q = Q I");
  o_R = sub.add_option("--R", R, "Input weight, R = R I");
  o_dt = sub.add_option("--time-step", time_step, "Time step, s");
  o_end = sub.add_option("--end-time", end_time, "End time, s");
  o_na = sub.add_option("--newmark-alpha", newmark_alpha, "Newmark alpha (the paper's; beta elsewhere)");
  o_nd = sub.add_option("--newmark-delta", newmark_delta, "Newmark delta (the paper's; gamma elsewhere), >= 0.5");
  sub.add_option("--modes", modes,
                 "Modes of the linear model: all (dense reference), auto (all up to " +
                     std::to_string(kAutoTruncationDofs) +
                     " free DOFs, else the cut-off rule with a static correction), rule (the cut-off rule at any size) or a count "
                     "(docs/modal-truncation.md)")
      ->capture_default_str();
  if (objective_weights) {
    o_oa = sub.add_option("--objective-alpha", objective_alpha, "Eq. 40 weight of the mean amplitude, (0, 1]");
    o_ob = sub.add_option("--objective-beta", objective_beta, "Eq. 40 weight of the max amplitude, (0, 1]");
  }
  o_timing = sub.add_option("--input-timing", input_timing,
                            "hold | next-sample (docs/fmpc.md, default: the model's control.input_timing)");
  o_prestress = sub.add_option("--prestress", prestress,
                               "as-given | self-equilibrated | settled (default: the model's analysis.prestress)");
  o_stroke = sub.add_option("--stroke", stroke,
                            "Stroke of rest-length actuators: the largest change of an element's rest length, as a "
                            "fraction of it in (0, 1), or none (default: the model's control.rest_length_stroke, " +
                                shortest(kDefaultRestLengthStroke) + " unless it says otherwise)");
  sub.add_flag("--allow-mechanism", allow_mechanism, mechanism_help);
}

AnalysisSpec AnalysisFlags::spec() const {
  AnalysisSpec a;
  a.prediction_horizon = if_given(o_np, prediction_horizon);
  a.control_horizon = if_given(o_nc, control_horizon);
  a.Q = if_given(o_Q, Q);
  a.R = if_given(o_R, R);
  a.time_step = if_given(o_dt, time_step);
  a.end_time = if_given(o_end, end_time);
  a.newmark_alpha = if_given(o_na, newmark_alpha);
  a.newmark_delta = if_given(o_nd, newmark_delta);
  if (given(o_timing)) a.input_timing = parse_timing_flag(input_timing);
  if (given(o_prestress)) a.prestress = parse_prestress_flag(prestress);
  if (given(o_stroke)) a.rest_length_stroke = parse_stroke_flag(stroke);
  a.modes = modes;
  a.allow_mechanism = allow_mechanism;
  return a;
}

std::optional<double> AnalysisFlags::alpha() const { return if_given(o_oa, objective_alpha); }
std::optional<double> AnalysisFlags::beta() const { return if_given(o_ob, objective_beta); }

Model load_model_warning(const std::string& path) {
  Model model = load_model(path);
  for (const std::string& w : model.warnings) std::cerr << "warning: " << w << "\n";
  return model;
}

std::vector<std::string> split_actuator_flag(const std::string& text, const char* flag) {
  std::vector<std::string> items;
  std::stringstream s(text);
  for (std::string part; std::getline(s, part, ',');) {
    std::stringstream w(part);
    for (std::string tok; w >> tok;) items.push_back(tok);
  }
  if (items.empty()) bad(flag, "no actuators given");
  return items;
}

double parse_number_flag(const char* flag, const std::string& text) {
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  bad(flag, "'" + text + "' is not a finite number");
}

double parse_stroke_flag(const std::string& text) {
  const double v = parse_limit_flag("--stroke", text);
  if (v != std::numeric_limits<double>::infinity() && !(v < 1.0))
    bad("--stroke", "must be a fraction of the rest length in (0, 1), or none");
  return v;
}

double parse_limit_flag(const char* flag, const std::string& text) {
  if (text == "none") return std::numeric_limits<double>::infinity();
  const double v = parse_number_flag(flag, text);
  if (!(v > 0)) bad(flag, "must be a limit > 0, or none");
  return v;
}

InputTiming parse_timing_flag(const std::string& text) {
  InputTiming t;
  if (!parse_input_timing(text, t)) bad("--input-timing", "'" + text + "' is not hold or next-sample");
  return t;
}

PlantKind parse_plant_flag(const std::string& text) {
  PlantKind k;
  if (!parse_plant_kind(text, k)) bad("--plant", "'" + text + "' is not linear or nonlinear");
  return k;
}

PrestressMode parse_prestress_flag(const std::string& text) {
  PrestressMode m;
  if (!parse_prestress_mode(text, m)) bad("--prestress", "'" + text + "' is not as-given, self-equilibrated or settled");
  return m;
}

void add_store_flags(CLI::App& sub, std::string& store, bool& no_store, bool& reuse_store) {
  auto* path = sub.add_option("--store", store,
                              "The evaluation store (SQLite): values computed once and read back by a resumed or a "
                              "later run (default: store.sqlite in the output folder; docs/store-format.md)");
  sub.add_flag("--no-store", no_store, "Keep computed values in memory only (no store file)")->excludes(path);
  sub.add_flag("--reuse-store", reuse_store,
               "Use a store written by another program version or for another model (refused otherwise)");
}

}  // namespace tensegrity::app
