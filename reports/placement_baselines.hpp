// A placement search against the size of its search space and against
// baselines given the same budget (uniform random placements, greedy-swap),
// from the comparison the search's optimize.json records: how much of the
// space the search looked at, and whether it beat what a simpler method finds
// for the same number of closed-loop runs.
#pragma once

#include "reports/html_table.hpp"
#include "reports/optimize_reader.hpp"

#include <string>

namespace tensegrity::reports {

// Whether `o` records a comparison with at least one other method.
bool has_baselines(const OptimizeResult& o);

// One paragraph in words, computed from the comparison: the search space
// (C(n, m) = N), the share the search evaluated, its result against the
// certified optimum when enumerated, and each baseline against it.
std::string baselines_sentence(const OptimizeResult& o);

// Method, distinct evaluations, share of the space, best set and objective,
// gap to the certified optimum (when enumerated), why it stopped.
HtmlTable baselines_table(const OptimizeResult& o, const std::string& id);

}  // namespace tensegrity::reports
