#include "solver/uncertainty/robust_summary.hpp"

#include <chrono>
#include <limits>

namespace tensegrity {

ScenarioSetSummary scenario_summary(const uncertainty::ScenarioBank& bank) {
  ScenarioSetSummary out;
  out.build_s = bank.build_s();
  for (const auto& s : bank.scenarios()) {
    ScenarioSummary r;
    r.index = s.draw.index;
    r.seed = s.draw.seed;
    r.failure = s.failure;
    r.equilibrium_residual_relative = s.equilibrium_residual_relative;
    r.slack_cables = s.slack_cables;
    r.prestress_factor = s.draw.prestress_factor;
    r.load_amplitude_factor = s.draw.load_amplitude_factor;
    r.load_frequency_factor = s.draw.load_frequency_factor;
    r.damping_ratio = s.draw.damping_ratio;
    out.scenarios.push_back(std::move(r));
  }
  return out;
}

ObjectiveDistribution objective_distribution(const uncertainty::ValueSummary& s) {
  return {s.count, s.diverged, s.mean, s.sd, s.min, s.worst, s.quantiles};
}

RatedPlacement rated_placement(const PlacementProblem& problem, const uncertainty::RatedSet& r, double nominal) {
  return {problem.labels(r.slots), r.criterion, nominal, objective_distribution(r.distribution), {}};
}

RatedPlacement rated_placement(const PlacementProblem& problem, const uncertainty::TestRating& t) {
  return {problem.labels(t.slots), t.criterion, t.nominal, objective_distribution(t.distribution), t.values};
}

RobustRecord robust_record(const uncertainty::ScenarioBank& training, const uncertainty::ScenarioBank& test,
                           const PlacementProblem& problem, const uncertainty::NominalVsRobust& v) {
  RobustRecord r;
  r.criterion = uncertainty::to_string(v.criterion);
  r.training = scenario_summary(training);
  r.test = scenario_summary(test);
  r.nominal_set = rated_placement(problem, v.nominal_set);
  r.robust_set = rated_placement(problem, v.robust_set);
  r.robust_loss_under_nominal = v.robust_loss_under_nominal;
  r.robust_loss_under_nominal_relative = v.robust_loss_under_nominal_relative;
  r.nominal_loss_under_robust = v.nominal_loss_under_robust;
  r.nominal_loss_under_robust_relative = v.nominal_loss_under_robust_relative;
  const uncertainty::ExceedanceStatement& s = v.statement;
  r.statement = {s.tau, s.tau_source, s.scenarios, s.invalid, s.exceedances, s.confidence, s.upper, s.observed,
                 uncertainty::to_string(s)};
  return r;
}

CertificateRecord certificate_record(const PlacementProblem& problem, const placement::Certificate& c,
                                     double wall_time_s) {
  CertificateRecord r;
  r.surrogate = placement::to_string(c.kind);
  r.modes = c.modes;
  r.regularization = c.regularization;
  r.chosen = problem.labels(c.chosen);
  r.surrogate_greedy = problem.labels(c.surrogate_greedy);
  r.chosen_value = c.chosen_value;
  r.bound = c.bound;
  r.gap = c.gap;
  r.surrogate_greedy_value = c.surrogate_greedy_value;
  r.surrogate_greedy_gap = c.surrogate_greedy_gap;
  r.relaxation_iterations = c.relaxation_iterations;
  r.relaxation_converged = c.relaxation_converged;
  r.wall_time_s = wall_time_s;
  return r;
}

CertificateRecord certificate_of(const PlacementProblem& problem, placement::SurrogateKind kind,
                                 const placement::Placement& chosen, int count, placement::EvaluationCache* enumerated) {
  const auto t0 = std::chrono::steady_clock::now();
  const placement::GramianSurrogate g(problem.problem(), kind, count);
  CertificateRecord r = certificate_record(
      problem, placement::certify(g, chosen, count),
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  if (enumerated) {
    // Only the sets of `count`: a greedy search leaves smaller ones in the store.
    std::vector<std::pair<placement::Placement, double>> sets;
    for (auto& e : enumerated->best(std::numeric_limits<int>::max()))
      if (static_cast<int>(e.first.size()) == count) sets.push_back(std::move(e));
    const placement::SurrogateRanking k = placement::surrogate_ranking(g, sets);
    r.ranking = CertificateRecord::Ranking{k.sets, k.spearman};
  }
  return r;
}

}  // namespace tensegrity
