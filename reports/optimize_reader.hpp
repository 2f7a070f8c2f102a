// optimize.json for the report, read by solver/io/optimize_files.hpp (the one
// reader): the AFSA (or baseline) search, its convergence history and the
// best placement.
#pragma once

#include "reports/result_reader.hpp"
#include "solver/io/optimize_files.hpp"

#include <string>

namespace tensegrity::reports {

// A search as the report uses it: its record and the folder it lies in.
struct OptimizeResult : SearchRecord {
  std::string dir;
  SearchMethod method() const { return result.method; }
  bool afsa() const { return result.method == SearchMethod::Afsa; }
  int fish() const { return settings.afsa ? settings.afsa->fish : 0; }
  int generations() const { return settings.afsa ? settings.afsa->generations : 0; }
  const std::vector<std::string>& best() const { return result.best; }
  double best_objective() const { return result.best_objective; }
  long evaluations() const { return result.evaluations; }
  long store_before() const { return settings.store_placements_before.value_or(0); }
};
inline OptimizeResult read_optimize(const std::string& dir) {
  OptimizeResult o;
  static_cast<SearchRecord&>(o) = read_optimize_file(dir);
  o.dir = dir;
  return o;
}

}  // namespace tensegrity::reports
