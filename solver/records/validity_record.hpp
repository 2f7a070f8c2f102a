// Would the numbers of a run hold on the real structure? The checks every
// run carries (docs/nonlinear.md, "Validity checks"), each with a documented
// pass / warn threshold; computed by assess_validity (control/validity.hpp),
// written in result.json's `validity` block.
#pragma once

#include "solver/records/vocabulary.hpp"

#include <string>
#include <vector>

namespace tensegrity {

struct ValidityThresholds {
  double displacement_ratio = 0.01;   // peak |u| / size: L/100, the usual small-displacement limit
  double strain = 2e-3;               // peak |t| / (E A): about the yield strain of structural steel
  double linear_difference = 0.05;    // nonlinear vs linear response of the observed nodes
  bool operator==(const ValidityThresholds&) const = default;
};

struct SignChange {
  std::string label;         // "m12", "c3"
  SignChangeKind kind = SignChangeKind::CableSlack;
  int steps = 0;             // samples at which it holds
  double first_time_s = 0.0;
  bool operator==(const SignChange&) const = default;
};

struct Validity {
  std::vector<SignChange> sign_changes;
  Verdict sign_verdict = Verdict::Pass;
  double peak_displacement_m = 0.0, structure_size_m = 0.0, displacement_ratio = 0.0;
  int peak_displacement_node = 0;  // id
  Verdict displacement_verdict = Verdict::Pass;
  double peak_strain = 0.0;
  std::string peak_strain_member;
  Verdict strain_verdict = Verdict::Pass;
  bool has_linear_difference = false;  // a nonlinear run compared with the linear one
  double linear_difference = 0.0;      // max |y_nl - y_lin| / max |y_lin| over the observed rows
  Verdict linear_difference_verdict = Verdict::Pass;
  ValidityThresholds thresholds;

  Verdict overall() const {
    const bool warn = sign_verdict == Verdict::Warn || displacement_verdict == Verdict::Warn ||
                      strain_verdict == Verdict::Warn ||
                      (has_linear_difference && linear_difference_verdict == Verdict::Warn);
    return warn ? Verdict::Warn : Verdict::Pass;
  }
  bool operator==(const Validity&) const = default;
};

}  // namespace tensegrity
