// A placement search turned into its record (solver/records/search_record.hpp,
// optimize.json): the one conversion `optimize` and the paper study both use,
// so that the same search gives the same file whoever ran it. Slots become
// the candidates' labels here.
#pragma once

#include "solver/placement/afsa.hpp"
#include "solver/placement/nonlinear_verification.hpp"
#include "solver/placement/placement_problem.hpp"
#include "solver/placement/placement_search.hpp"
#include "solver/records/search_record.hpp"

#include <string>
#include <vector>

namespace tensegrity {

// What the record says of a search before it runs: the model, the problem's
// slots (and the nodes left out), the actuator count, the search space and
// the objective.
SearchRecord search_description(const PlacementProblem& problem, const std::string& model_path,
                                const std::string& model_name, int actuator_count);

// The method's options as run; `afsa` for method afsa, `seed` for afsa and random.
AfsaSettings afsa_settings(const placement::AfsaOptions& options);

// One method's outcome in the record's labels.
MethodRun method_run(const placement::SearchResult& r, const std::vector<std::string>& candidate_labels);
// The search itself: its outcome, its counters and its convergence history.
void record_search(SearchRecord& record, const placement::SearchResult& r);
// The search and `others` on the same objective, with the gap of each to an
// exhaustive optimum among them (which then certifies the global optimum).
void record_comparison(SearchRecord& record, const placement::SearchResult& search,
                       const std::vector<placement::SearchResult>& others);

// The closed loop of a placement (labels empty: the uncontrolled run).
RunSummary run_summary(const PlacementProblem& problem, const RunResult& r, const std::vector<std::string>& labels);
// The best placement's and the uncontrolled closed loops.
void record_runs(SearchRecord& record, const PlacementProblem& problem, const placement::Placement& best);

VerificationRecord verification_record(const PlacementVerification& v, PrestressMode prestress);

}  // namespace tensegrity
