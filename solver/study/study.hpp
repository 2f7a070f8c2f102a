// The study layer: a spec (spec.hpp) -> a record (solver/records/). The one
// place where a model is loaded, the spec's overrides applied, the prestress
// state formed, mechanisms and runs that cannot fit in memory refused, and
// the control problem built; the CLI commands, `run SPEC.json` and the paper
// study all go through here.
//
//   SimulationRecord r = simulate(spec).record;       // one case
//   CaseStudy study(spec);                            // a model prepared once,
//   study.run(spec_a); study.run(spec_b);             // several actuator sets on it
//   SearchRecord s = optimize(search_spec);           // a placement search
//
// Bad input throws ModelError naming the file (the model, the spec file or
// "command line") and the place; a run that diverges throws as run_case says.
#pragma once

#include "solver/control/case_run.hpp"
#include "solver/mechanics/check_report.hpp"
#include "solver/mechanics/prestress_state.hpp"
#include "solver/placement/placement_problem.hpp"
#include "solver/placement/placement_search.hpp"
#include "solver/records/run_record.hpp"
#include "solver/records/search_record.hpp"
#include "solver/study/spec.hpp"

#include <functional>
#include <memory>
#include <string>

namespace tensegrity {

namespace store {
class EvaluationStore;
}
namespace distributed {
class Farm;
}

// Progress of long work, for displays only; every member may be empty.
struct StudyProgress {
  std::function<void(long, long)> steps;  // (steps done, steps) of a run
  // A search: (method, done, total, best so far); "done" counts in the
  // method's unit (history_step_name).
  std::function<void(SearchMethod, long, long, double)> search;
  std::function<void(const std::string&)> note;  // a line for the user (a warning, a skipped comparison)
  // What the loader read differently from the letter of a model file (an
  // old version's meaning): shown whatever the verbosity.
  std::function<void(const std::string&)> warning;
};

// A study's model: loaded, the loader's warnings passed on ("warning: FILE:
// PLACE: WHAT"), the spec's input timing and prestress applied, and the
// reading of a version 1 control horizon under next-sample input said unless
// the spec sets the horizons itself.
Model load_study_model(const std::string& path, const AnalysisSpec& spec, const StudyProgress& progress);

CheckReport check(const CheckSpec& spec, const StudyProgress& progress = {});

// What a text summary says of a case beside its record.
struct CaseOutcome {
  SimulationRecord record;
  PrestressMode prestress = PrestressMode::AsGiven;
  bool truncated = false;     // the linear model keeps some modes only
  int retained_modes = 0, dofs = 0;
  double cutoff_hz = 0.0;
  std::string modes;          // the spec's mode selection, as a name
};

// A model prepared as a case spec's analysis says, to run any number of
// actuator sets on (the paper study's cases share one).
class CaseStudy {
 public:
  explicit CaseStudy(const CaseSpec& spec, const StudyProgress& progress = {});
  ~CaseStudy();
  // One case; `spec` names the same model and analysis as the one this study
  // was built from (std::logic_error otherwise).
  CaseOutcome run(const CaseSpec& spec, const StudyProgress& progress = {}) const;

  const Model& model() const;             // as loaded, with the spec's overrides
  const PrestressState& state() const;    // the state the runs start from
  const ControlProblem& problem() const;  // on state().model
  double setup_s() const { return setup_s_; }

 private:
  CaseSpec base_;
  std::unique_ptr<Model> model_;
  std::unique_ptr<PrestressState> state_;
  std::unique_ptr<ControlProblem> problem_;
  double setup_s_ = 0.0;
};

CaseOutcome simulate(const CaseSpec& spec, const StudyProgress& progress = {});

// A model prepared for placement searches as a search spec's analysis and
// objective say; its searches may share one store of computed objectives.
class SearchStudy {
 public:
  explicit SearchStudy(const SearchSpec& spec, const StudyProgress& progress = {});
  ~SearchStudy();
  // One search (with its comparisons and verification) as `spec` says; with
  // `store`, placements already in it are not computed again and the record
  // says how many there were (settings.store_placements_before).
  SearchRecord run(const SearchSpec& spec, placement::EvaluationCache* store = nullptr,
                   const StudyProgress& progress = {}) const;

  const PlacementProblem& problem() const { return *problem_; }
  const PrestressState& state() const { return *state_; }
  // A store of objectives computed on this study's problem.
  std::unique_ptr<placement::EvaluationCache> new_store() const;
  // From now on every value this study's searches need (nominal objectives,
  // robust criteria) is read from `store` when there, else computed once and
  // written to it (solver/store/); nullptr: in memory only. The store
  // outlives the study's searches.
  void persist_in(store::EvaluationStore* store);
  // From now on the nominal objectives the searches ask for in blocks
  // (exhaustive, greedy, random, ...) are computed through `farm`
  // (solver/distributed/: the ranks of an MPI run), each once, those in the
  // store read; nullptr: on this process's threads.
  void distribute(distributed::Farm* farm) { farm_ = farm; }
  // An item of that farm computed (on any rank): a placement's nominal objective.
  std::string evaluate_item(const std::string& item) const;

 private:
  SearchSpec base_;
  store::EvaluationStore* persistent_ = nullptr;
  distributed::Farm* farm_ = nullptr;
  std::int64_t nominal_context_ = 0;
  std::string model_sha256_;
  std::unique_ptr<placement::EvaluationCache> stored_objectives() const;
  std::unique_ptr<Model> model_;  // as loaded, with the spec's overrides (the scenarios' base)
  ProblemOptions options_;
  std::unique_ptr<PrestressState> state_;
  std::unique_ptr<PlacementProblem> problem_;
  double setup_s_ = 0.0;
};

SearchRecord optimize(const SearchSpec& spec, const StudyProgress& progress = {});

}  // namespace tensegrity
