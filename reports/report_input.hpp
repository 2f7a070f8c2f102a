// Everything one report shows, gathered from result directories before any
// HTML is written (collect.cpp), so the HTML builder only formats.
#pragma once

#include "reports/model_summary.hpp"
#include "reports/optimize_reader.hpp"
#include "reports/plant_comparison.hpp"
#include "reports/result_reader.hpp"
#include "solver/mechanics/check_report.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace tensegrity::reports {

// Which structure of the paper a model stands for, so that the paper's
// tables can find our numbers for it.
inline constexpr const char* kRoleStandardBeam = "standard_beam";
inline constexpr const char* kRoleClusteredBeam = "clustered_beam";
inline constexpr const char* kRoleTower = "tower";

// A rendered PNG sequence: a case's own frames (<case>/frames) or an
// animation folder (animation.json + frames/, e.g. cases side by side).
struct FrameSet {
  std::string title;
  std::vector<std::string> files;  // in order
  std::vector<double> times;       // s, one per file; empty: spread over `span_s`
  double span_s = 0.0;             // simulated time the sequence covers
  std::vector<std::string> case_dirs;  // folder names of the cases drawn, left to right
  double fps = 0.0;                // frames per simulated second (0: from the times)
  double time_of(size_t i) const;
};

struct StructureReport {
  std::string key;          // unique, safe for HTML ids
  std::string title;        // the model's name
  std::string paper_role;   // one of kRole*, or empty
  std::string dir;          // folder holding this structure's runs (may be empty)
  ModelSummary model;
  std::optional<CheckReport> check;  // check results (absent: not available)
  std::string check_error;  // why they could not be computed (when absent)
  std::string picture;      // PNG of the model (may be empty)
  std::vector<CaseResult> cases;
  std::vector<OptimizeResult> optimizations;
  std::vector<FrameSet> animations;
  int primary_case = -1;    // index into cases of the FMPC case the plots show
  std::string primary_folder;  // the study's name for it (resolved by collect)
  std::vector<int> plot_nodes;  // nodes whose histories are plotted
  // A study's "linear model vs the structure" runs (plant_comparison.hpp);
  // kept out of `cases`, which are all on the model's own prestress.
  std::optional<PlantComparison> plant_comparison;
  // A study's sensitivity runs of the paper's FMPC case, one parameter
  // changed at a time (sensitivity/<parameter>/<value>/); kept out of `cases`.
  struct SensitivityRun {
    std::string parameter;  // prediction_horizon, damping_ratio, input_timing, saturation
    CaseResult run;         // read without its history
  };
  std::vector<SensitivityRun> sensitivity;

  int uncontrolled_case() const;  // index of the first controller "none" case, -1 if none
  // First FMPC case with exactly these actuators (labels, any order), -1 if none.
  int fmpc_case(std::vector<std::string> actuators) const;
  int fmpc_case(const std::vector<int>& nodes) const;  // nodal forces at these node ids
  // Lowest-objective optimize run with `count` actuators (AFSA first), -1 if none.
  int best_optimization(int count) const;
};

struct ReportInput {
  std::string title = "Tensegrity vibration control report";
  std::vector<StructureReport> structures;
  nlohmann::json metadata = nlohmann::json::object();  // version, parameters, seeds, timings_s

  const StructureReport* by_role(const std::string& role) const;
};

}  // namespace tensegrity::reports
