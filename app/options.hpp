// Command-line pieces several commands share: the flags that override a
// model's analysis and control settings, turned into a spec's AnalysisSpec
// (solver/study/spec.hpp), and the parsers of words and limits, all refused
// with a located message (ModelError on the command line, exit status 2)
// before any work starts.
#pragma once

#include "solver/model/model.hpp"
#include "solver/study/spec.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace tensegrity::app {

// The "file" of a message about a flag.
inline constexpr const char* kCommandLine = "command line";

// --prediction-horizon, --control-horizon, --Q, --R, --time-step, --end-time,
// --newmark-alpha, --newmark-delta, --input-timing, --prestress, --modes,
// --stroke, --allow-mechanism (and, for simulate, --objective-alpha, --objective-beta).
struct AnalysisFlags {
  int prediction_horizon = 0, control_horizon = 0;
  double Q = 0, R = 0, time_step = 0, end_time = 0, newmark_alpha = 0, newmark_delta = 0;
  double objective_alpha = 0, objective_beta = 0;
  std::string input_timing, prestress, stroke, modes = "auto";
  bool allow_mechanism = false;
  CLI::Option *o_np = nullptr, *o_nc = nullptr, *o_Q = nullptr, *o_R = nullptr, *o_dt = nullptr, *o_end = nullptr,
              *o_na = nullptr, *o_nd = nullptr, *o_oa = nullptr, *o_ob = nullptr, *o_timing = nullptr,
              *o_prestress = nullptr, *o_stroke = nullptr;
  void add(CLI::App& sub, bool objective_weights, const std::string& mechanism_help);
  AnalysisSpec spec() const;  // the flags given
  std::optional<double> alpha() const;  // --objective-alpha, when given
  std::optional<double> beta() const;
};

// Loads MODEL and prints the loader's warnings on stderr ("warning: FILE:
// PLACE: WHAT"), --quiet or not (the commands that do not go through the
// study layer: modes, paper).
Model load_model_warning(const std::string& path);

// "n28,n31 m5,c2" (commas and/or spaces; bare numbers are node ids).
std::vector<std::string> split_actuator_flag(const std::string& text, const char* flag = "--actuators");
// A limit > 0 or "none" (infinity).
double parse_limit_flag(const char* flag, const std::string& text);
// --stroke: a fraction of the rest length in (0, 1), or "none" (infinity).
double parse_stroke_flag(const std::string& text);
InputTiming parse_timing_flag(const std::string& text);
PlantKind parse_plant_flag(const std::string& text);
PrestressMode parse_prestress_flag(const std::string& text);
// A finite number.
double parse_number_flag(const char* flag, const std::string& text);

// --store PATH, --no-store and --reuse-store (optimize, sweep: the
// evaluation store, docs/store-format.md).
void add_store_flags(CLI::App& sub, std::string& store, bool& no_store, bool& reuse_store);

}  // namespace tensegrity::app
