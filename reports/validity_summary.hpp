// The validity checks of a run (the Validity record, result.json's
// `validity` block, docs/nonlinear.md) as the report shows them: one verdict
// per check and run, counts of pass / warn over runs, and each check's
// figure in words.
#pragma once

#include "reports/result_reader.hpp"

#include <optional>
#include <string>
#include <vector>

namespace tensegrity::reports {

enum class ValidityCheck { SignChanges, PeakDisplacement, PeakStrain, LinearVsNonlinear };

// The checks in the order the report lists them.
const std::vector<ValidityCheck>& validity_checks();
std::string validity_check_title(ValidityCheck check);  // "cable slack / strut tension", ...

// The run's verdict, or none when the run has no such check.
std::optional<Verdict> validity_verdict(const CaseResult& c, ValidityCheck check);
// The run's figure for the check: "4 members, first at 0.32 s", "2.1 % of the size (warn above 1 %)".
std::string validity_figure(const CaseResult& c, ValidityCheck check);

struct VerdictCount {
  int pass = 0, warn = 0;
  std::string text() const;  // "3 pass, 2 warn", "-" for none
};
VerdictCount count_verdicts(const std::vector<const CaseResult*>& runs, ValidityCheck check);

}  // namespace tensegrity::reports
