// Reading optimize.json (docs/optimize-format.md, format "tensegrity-optimize") for the report: the AFSA
// (or baseline) search, its convergence history and the best placement.
#pragma once

#include "reports/result_reader.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace tensegrity::reports {

struct ConvergencePoint {
  long step = 0;            // generation (0 = initial swarm)
  long evaluations = 0;
  // Placements already computed in a store this run shared with earlier
  // searches (settings.store_placements_before; 0: it ran alone), so its
  // wall time covers only what was new.
  long store_before = 0;     // distinct placements evaluated so far
  double best_objective = kNaN;
  std::vector<int> best;    // node ids
  double elapsed_s = kNaN;
};

struct OptimizeResult {
  std::string dir;
  std::string model;
  std::string model_name;
  std::string method;             // "afsa", "exhaustive", ...
  int actuator_count = 0;
  int fish = 0;                   // AFSA N (0 for other methods)
  int generations = 0;            // AFSA MaxGen
  nlohmann::json parameters;      // "settings": the method's options as run, verbatim
  nlohmann::json seed;            // settings.seed (null for methods without one)
  std::vector<int> best;          // node ids
  double best_objective = kNaN;
  long convergence_step = 0;      // first generation holding the final best
  double convergence_time_s = kNaN;  // history elapsed_s at convergence_step
  double wall_time_s = kNaN;
  long evaluations = 0;
  // Placements already computed in a store this run shared with earlier
  // searches (settings.store_placements_before; 0: it ran alone), so its
  // wall time covers only what was new.
  long store_before = 0;
  double exhaustive_optimum = kNaN;  // global_optimum.objective, when enumerated
  std::vector<int> exhaustive_best;  // global_optimum.actuators
  std::vector<ConvergencePoint> history;
  nlohmann::json raw;
};

OptimizeResult read_optimize(const std::string& dir);

}  // namespace tensegrity::reports
