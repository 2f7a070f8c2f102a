#include "solver/study/spec.hpp"

#include <map>

namespace tensegrity {

std::string SpecOrigin::place(const std::string& field) const {
  if (!flags) return field;
  // The flags whose names are not the field's with '-' for '_'.
  static const std::map<std::string, std::string> renamed{{"saturation_N", "--saturation"},
                                                          {"saturation_m", "--saturation-length"},
                                                          {"case_label", "--case"},
                                                          {"verify_nonlinear", "--verify"},
                                                          {"node_max", "--objective"},
                                                          {"rest_length_stroke", "--stroke"}};
  auto it = renamed.find(field);
  if (it != renamed.end()) return it->second;
  std::string flag = "--" + field;
  for (char& c : flag)
    if (c == '_') c = '-';
  return flag;
}

bool CaseSpec::operator==(const CaseSpec& o) const {
  return model == o.model && analysis == o.analysis && controller == o.controller && actuators == o.actuators &&
         saturation_N == o.saturation_N && saturation_m == o.saturation_m && saturation_mode == o.saturation_mode &&
         plant == o.plant && objective_alpha == o.objective_alpha && objective_beta == o.objective_beta &&
         case_label == o.case_label && require_stable == o.require_stable;
}

bool SearchSpec::operator==(const SearchSpec& o) const {
  SearchSpec a = *this, b = o;
  a.origin = b.origin = SpecOrigin{};
  return a.model == b.model && a.analysis == b.analysis && a.count == b.count && a.method == b.method &&
         a.node_max == b.node_max && a.node == b.node && a.alpha == b.alpha && a.beta == b.beta && a.fish == b.fish &&
         a.generations == b.generations && a.try_number == b.try_number && a.step == b.step && a.visual == b.visual &&
         a.delta == b.delta && a.move_units == b.move_units && a.congestion == b.congestion &&
         a.stall_generations == b.stall_generations && a.seed == b.seed && a.threads == b.threads &&
         a.evaluations == b.evaluations && a.max_evaluations == b.max_evaluations && a.compare == b.compare &&
         a.verify_nonlinear == b.verify_nonlinear && a.verify_count == b.verify_count &&
         a.require_stable == b.require_stable &&
         a.enumeration_limit == b.enumeration_limit && a.robust == b.robust && a.scenarios == b.scenarios &&
         a.test_scenarios == b.test_scenarios && a.uncertainty == b.uncertainty &&
         a.uncertainty_seed == b.uncertainty_seed && a.tau == b.tau && a.confidence == b.confidence &&
         a.surrogate == b.surrogate && a.store == b.store && a.reuse_store == b.reuse_store;
}

}  // namespace tensegrity
