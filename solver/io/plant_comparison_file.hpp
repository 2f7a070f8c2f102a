// comparison.json of the paper study's "linear model vs the structure" part
// (the same runs on the linear model and on the nonlinear plant). The runs live
// in <structure>/linear_vs_structure/<plant>_<case>/ (simulate's files) beside
// comparison.json, which records what was run and, for a settle or a run
// that failed, why:
//   {"format": "tensegrity-plant-comparison", "version": 1,
//    "prestress": "settled", "status": "ok" | "failed", "reason": "...",
//    "settle": {prestress block of result.json} | null,
//    "runs": [{"folder": "nonlinear_paper", "plant": "nonlinear",
//              "case": "uncontrolled" | "paper" | "afsa", "actuators": ["n4", ...],
//              "status": "ok" | "failed", "reason": "..."}]}
#pragma once

#include "solver/io/file_names.hpp"
#include "solver/records/run_record.hpp"

#include <optional>
#include <string>
#include <vector>

namespace tensegrity {

inline constexpr const char* kPlantComparisonFormat = "tensegrity-plant-comparison";
inline constexpr int kPlantComparisonVersion = 1;

struct PlantRun {
  std::string folder;
  PlantKind plant = PlantKind::Linear;
  std::string role;  // "uncontrolled", "paper", "afsa"
  std::vector<std::string> actuators;
  bool ok = true;
  std::string reason;  // why it failed
};

struct PlantComparisonFile {
  PrestressMode prestress = PrestressMode::Settled;
  bool ok = true;
  std::string reason;       // why the comparison could not run (e.g. the settle failed)
  std::optional<PrestressRecord> settle;  // the settled prestress state (null: none)
  std::vector<PlantRun> runs;
};

// DIR/comparison.json, atomically; the reader throws ModelError naming the file.
void write_plant_comparison(const std::string& dir, const PlantComparisonFile& file);
PlantComparisonFile read_plant_comparison(const std::string& dir);

}  // namespace tensegrity
