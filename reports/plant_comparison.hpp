// "Linear model vs the structure": per structure of the paper study, the
// paper's FMPC case and the AFSA-best case (with the uncontrolled baseline)
// on the linear model and on the geometrically nonlinear plant, both from the
// equilibrium prestress (`settled`, docs/nonlinear.md), read for the report:
// comparison.json (solver/io/plant_comparison_file.hpp) and the runs it names.
#pragma once

#include "reports/result_reader.hpp"
#include "solver/io/plant_comparison_file.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace tensegrity::reports {

struct PlantComparison {
  std::string dir;
  PlantComparisonFile file;
  std::vector<CaseResult> cases;  // one per file.runs (with history); empty dir when the run failed

  // The run of `role` on `plant`, null when absent or failed.
  const CaseResult* find(PlantKind plant, const std::string& role) const;
};

// Reads DIR/comparison.json and the runs it names.
PlantComparison read_plant_comparison_runs(const std::string& dir);

}  // namespace tensegrity::reports
