#include "reports/plant_comparison.hpp"

#include "solver/model/model.hpp"

#include <filesystem>

namespace fs = std::filesystem;

namespace tensegrity::reports {

PlantComparison read_plant_comparison_runs(const std::string& dir) {
  PlantComparison c;
  c.dir = dir;
  c.file = read_plant_comparison(dir);
  for (const auto& run : c.file.runs) {
    const fs::path d = fs::path(dir) / run.folder;
    if (run.ok && fs::exists(d / kResultFile)) c.cases.push_back(read_case(d.string(), true));
    else c.cases.emplace_back();
  }
  return c;
}

const CaseResult* PlantComparison::find(PlantKind plant, const std::string& role) const {
  for (size_t k = 0; k < file.runs.size(); ++k)
    if (file.runs[k].plant == plant && file.runs[k].role == role && file.runs[k].ok && !cases[k].dir.empty())
      return &cases[k];
  return nullptr;
}

}  // namespace tensegrity::reports
