// The verdict the paper study's report opens with: the paper cited, then for
// each structure with a paper role what reproduces and what does not, one
// line each, on the linear model (the model's own prestress, as the paper's
// tables) and on the structure (the geometrically nonlinear plant from the
// settled prestress, "linear model vs the structure"), and what follows from
// the runs' validity. Every sentence is computed from the runs; the criteria
// are the constants below. Each structure is shown with one headline node and
// one headline case (headline.hpp), the ones the summary, the runs table and
// the linear-vs-structure table use.
#pragma once

#include "reports/paper_tables.hpp"
#include "reports/reconstruction_gap.hpp"
#include "reports/report_input.hpp"

#include <string>
#include <vector>

namespace tensegrity::reports {

// An uncontrolled peak reproduces when within this fraction of the paper's.
inline constexpr double kPeakAgreementRelative = 0.25;
// A control rate reproduces when within this many percentage points.
inline constexpr double kRateAgreementPoints = 10.0;
// The paper's placement is optimal on our model when its eq. 40 objective is
// within this fraction of our best (certified when enumerated).
inline constexpr double kPlacementAgreementRelative = 0.05;

enum class Outcome { Reproduces, DoesNotReproduce, Note, NotRun };
const char* outcome_text(Outcome o);  // "reproduces", "does not reproduce", "note", "not run"

struct VerdictLine {
  std::string topic;  // "uncontrolled peak", "control rate", "placement", "validity"
  Outcome outcome = Outcome::NotRun;
  std::string sentence;
};

struct StructureVerdict {
  std::string role, title;
  int node = 0;                 // the headline node
  std::string headline_case;    // "FMPC, actuators at nodes 28, 31, 32, 33"
  std::vector<VerdictLine> linear;     // on the linear model, the model's prestress
  std::vector<VerdictLine> structure;  // on the nonlinear structure, the settled prestress
};

struct PaperVerdict {
  std::string citation;  // "The paper: “...” (...)."
  std::vector<StructureVerdict> structures;
  std::vector<VerdictLine> overall;  // across structures: findings on both plants, validity
};

// `gaps` as reconstruction_gaps(in, paper) (the why of the uncontrolled peaks).
PaperVerdict paper_verdict(const ReportInput& in, const PaperTables& paper,
                           const std::vector<ReconstructionGap>& gaps);

// Rayleigh damping ratio at frequency f (Hz) for C = a0 M + a1 K:
// zeta = a0 / (2 w) + a1 w / 2, w = 2 pi f.
double rayleigh_ratio(double a0, double a1, double f_hz);

}  // namespace tensegrity::reports
