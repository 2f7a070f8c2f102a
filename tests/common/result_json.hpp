// Comparing result files and summaries as the CLI writes them: JSON without
// the fields that are timings, and the --json summary of a CLI run.
#pragma once

#include "tests/common/cli_run.hpp"

#include <nlohmann/json.hpp>

namespace tensegrity::testing {

inline nlohmann::json without_timings(nlohmann::json j) {
  if (j.is_object())
    for (const char* k : {"wall_time_s", "setup_time_s", "plant_setup_s", "elapsed_s", "seconds", "build_s"}) j.erase(k);
  for (auto& v : j)
    if (v.is_object() || v.is_array()) v = without_timings(v);
  return j;
}

// The JSON summary a `--json` run printed (after any progress lines); null if none.
inline nlohmann::json summary_of(const CliRun& r) {
  const auto brace = r.out.find('{');
  return brace == std::string::npos ? nlohmann::json() : nlohmann::json::parse(r.out.substr(brace));
}

}  // namespace tensegrity::testing
