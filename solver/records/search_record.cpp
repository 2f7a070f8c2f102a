#include "solver/records/search_record.hpp"

namespace tensegrity {

double SearchRecord::convergence_time_s() const {
  for (const auto& p : history)
    if (p.step == result.convergence_step) return p.elapsed_s;
  return kNoValue;
}

const char* history_step_name(SearchMethod method) {
  if (method == SearchMethod::Afsa) return "generation";
  if (method == SearchMethod::Greedy) return "actuators";
  return "placements";  // exhaustive, random: placements tried so far
}

}  // namespace tensegrity
