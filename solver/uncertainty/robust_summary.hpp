// A robust search and a certificate turned into their records
// (solver/records/search_record.hpp: RobustRecord, CertificateRecord), as
// search_summary.hpp does for the search itself: slots become labels here.
#pragma once

#include "solver/placement/gramian_certificate.hpp"
#include "solver/placement/placement_problem.hpp"
#include "solver/records/search_record.hpp"
#include "solver/uncertainty/robust.hpp"
#include "solver/uncertainty/scenarios.hpp"

namespace tensegrity {

ScenarioSetSummary scenario_summary(const uncertainty::ScenarioBank& bank);
ObjectiveDistribution objective_distribution(const uncertainty::ValueSummary& s);
// A set rated on a bank (values kept); `nominal`: its eq. 40 on the nominal model.
RatedPlacement rated_placement(const PlacementProblem& problem, const uncertainty::RatedSet& r, double nominal);
RatedPlacement rated_placement(const PlacementProblem& problem, const uncertainty::TestRating& t);
// Nominal vs robust and the statement; the caller adds the uncertainty
// model, the nominal search, the best sets and the model's own set.
RobustRecord robust_record(const uncertainty::ScenarioBank& training, const uncertainty::ScenarioBank& test,
                           const PlacementProblem& problem, const uncertainty::NominalVsRobust& v);

CertificateRecord certificate_record(const PlacementProblem& problem, const placement::Certificate& c,
                                     double wall_time_s);
// The certificate of `chosen` (a set of `count`) against the bound of the
// surrogate's relaxation, timed; with `enumerated` (a store an exhaustive
// search filled with every set), its ranking against eq. 40 over its sets
// of `count` (a greedy search leaves smaller ones in a shared store).
// std::invalid_argument when the model's damping allows no Gramian.
CertificateRecord certificate_of(const PlacementProblem& problem, placement::SurrogateKind kind,
                                 const placement::Placement& chosen, int count,
                                 placement::EvaluationCache* enumerated = nullptr);

}  // namespace tensegrity
