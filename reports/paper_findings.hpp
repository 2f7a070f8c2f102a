// The paper's findings (section 5), each checked on our runs: the verdict
// and the rates it rests on, computed from the result files (the paper's
// actuator sets come from its tables and text; nothing here is typed in).
//   1 clustered beats standard for the same actuators (Tables 4, 5);
//   2 more actuators control better (Table 5 pairs named in the text, Table 11);
//   3 actuators nearer the observed node control better (pairs of the text's point 2);
//   4 the gain per added actuator diminishes (Table 11);
//   5 upper and lower nodes at the same distance control alike (the text's point 3);
//   6 one policy gives similar rates at every tower layer (Table 11).
// Rates are the paper's (peak-based, paper_comparison.hpp).
#pragma once

#include "reports/paper_tables.hpp"
#include "reports/report_input.hpp"

#include <string>
#include <vector>

namespace tensegrity::reports {

enum class FindingVerdict { Holds, HoldsInPart, DoesNotHold, NotComputed };
const char* finding_verdict_text(FindingVerdict v);  // "holds", "holds only in part", ...

struct Finding {
  int number = 0;
  std::string claim;     // the paper's statement, short
  std::string criterion; // what "holds" means here
  FindingVerdict verdict = FindingVerdict::NotComputed;
  int supporting = 0, compared = 0;  // comparisons that agree with the paper / made
  std::string evidence;  // the rates, in words
};

// "Alike" in finding 5: rates within this many percentage points.
inline constexpr double kAlikePoints = 1.0;
// "Similar" in finding 6: the spread of one policy's rates over the layers.
inline constexpr double kSimilarSpreadPoints = 5.0;

// On the linear model: the runs on the model's prestress.
std::vector<Finding> paper_findings(const ReportInput& in, const PaperTables& paper);
// The same findings on the structure (the nonlinear plant from the settled
// prestress, "linear model vs the structure"), in the same order: those its
// runs can test (finding 1: both beams under Table 4's actuators at Table
// 4's nodes), the others NotComputed saying why.
std::vector<Finding> paper_findings_on_structure(const ReportInput& in, const PaperTables& paper);

}  // namespace tensegrity::reports
