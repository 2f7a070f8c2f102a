#include "reports/validity_summary.hpp"

#include "reports/html.hpp"

#include <algorithm>

namespace tensegrity::reports {

const std::vector<ValidityCheck>& validity_checks() {
  static const std::vector<ValidityCheck> k{ValidityCheck::SignChanges, ValidityCheck::PeakDisplacement,
                                            ValidityCheck::PeakStrain, ValidityCheck::LinearVsNonlinear};
  return k;
}

std::string validity_check_title(ValidityCheck check) {
  switch (check) {
    case ValidityCheck::SignChanges: return "cable slack / strut tension";
    case ValidityCheck::PeakDisplacement: return "peak displacement / size";
    case ValidityCheck::PeakStrain: return "peak member strain";
    case ValidityCheck::LinearVsNonlinear: return "nonlinear vs linear response";
  }
  return "";
}

std::optional<Verdict> validity_verdict(const CaseResult& c, ValidityCheck check) {
  if (!c.result.validity) return std::nullopt;
  const Validity& v = *c.result.validity;
  switch (check) {
    case ValidityCheck::SignChanges: return v.sign_verdict;
    case ValidityCheck::PeakDisplacement: return v.displacement_verdict;
    case ValidityCheck::PeakStrain: return v.strain_verdict;
    case ValidityCheck::LinearVsNonlinear:
      return v.has_linear_difference ? std::optional<Verdict>(v.linear_difference_verdict) : std::nullopt;
  }
  return std::nullopt;
}

std::string validity_figure(const CaseResult& c, ValidityCheck check) {
  if (!validity_verdict(c, check)) return "-";
  const Validity& v = *c.result.validity;
  switch (check) {
    case ValidityCheck::SignChanges: {
      if (v.sign_changes.empty()) return "none";
      double first = v.sign_changes.front().first_time_s;
      for (const auto& s : v.sign_changes) first = std::min(first, s.first_time_s);
      const size_t n = v.sign_changes.size();
      return std::to_string(n) + " member" + (n == 1 ? "" : "s") + ", first at " + fixed(first, 2) + " s";
    }
    case ValidityCheck::PeakDisplacement:
      return fixed(100.0 * v.displacement_ratio, 1) + " % of the size (warn above " +
             fixed(100.0 * v.thresholds.displacement_ratio, 1) + " %)";
    case ValidityCheck::PeakStrain:
      return fixed(1e3 * v.peak_strain, 3) + " \u2030 (warn above " + fixed(1e3 * v.thresholds.strain, 1) + " \u2030)";
    case ValidityCheck::LinearVsNonlinear:
      return fixed(100.0 * v.linear_difference, 1) + " % of the linear peak (warn above " +
             fixed(100.0 * v.thresholds.linear_difference, 0) + " %)";
  }
  return "-";
}

std::string VerdictCount::text() const {
  if (pass + warn == 0) return "-";
  return std::to_string(pass) + " pass, " + std::to_string(warn) + " warn";
}

VerdictCount count_verdicts(const std::vector<const CaseResult*>& runs, ValidityCheck check) {
  VerdictCount n;
  for (const CaseResult* c : runs) {
    if (!c) continue;
    const auto v = validity_verdict(*c, check);
    if (v == Verdict::Pass) ++n.pass;
    else if (v == Verdict::Warn) ++n.warn;
  }
  return n;
}

}  // namespace tensegrity::reports
