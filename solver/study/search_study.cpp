// optimize(SearchSpec): the set-up, guards and searches `tensegrity optimize`
// had, once; the paper study's searches go through here too.
#include "solver/control/run_memory.hpp"
#include "solver/distributed/work_farm.hpp"
#include "solver/mechanics/mechanics.hpp"
#include "solver/mechanics/run_checks.hpp"
#include "solver/model/limits.hpp"
#include "solver/placement/afsa.hpp"
#include "solver/placement/gramian_certificate.hpp"
#include "solver/placement/lazy_greedy.hpp"
#include "solver/placement/search_summary.hpp"
#include "solver/study/analysis_setup.hpp"
#include "solver/study/robust_setup.hpp"
#include "solver/store/content_hash.hpp"
#include "solver/store/store_keys.hpp"
#include "solver/study/study.hpp"
#include "solver/uncertainty/robust.hpp"
#include "solver/uncertainty/robust_summary.hpp"
#include "solver/uncertainty/scenarios.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <sstream>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace tensegrity {

using namespace placement;

namespace {

using Clock = std::chrono::steady_clock;

// AFSA's options as the spec gives them (Visual and Step by move units).
AfsaOptions afsa_options(const SearchSpec& s, int threads) {
  AfsaOptions a;
  a.fish = s.fish;
  a.generations = s.generations;
  a.try_number = s.try_number;
  a.delta = s.delta;
  a.move_units = s.move_units;
  a.step = s.step ? *s.step : s.move_units == AfsaMoveUnits::Range ? kRangeStep : a.step;
  a.visual = s.visual ? *s.visual : s.move_units == AfsaMoveUnits::Range ? kRangeVisual : a.visual;
  a.congestion = s.congestion;
  a.stall_generations = s.stall_generations;
  a.seed = s.seed;
  a.threads = threads;
  return a;
}

bool uses_afsa(const SearchSpec& s) {
  if (s.method == SearchMethod::Afsa) return true;
  for (SearchMethod m : s.compare)
    if (m == SearchMethod::Afsa) return true;
  return false;
}

// Every option checked before anything is built for a search that cannot start.
int checked_threads(const SearchSpec& s) {
  const SpecOrigin& o = s.origin;
  if (s.stall_generations < 0)
    bad_spec(o, "stall_generations", "'" + std::to_string(s.stall_generations) +
                                         "' is neither off nor a number of generations (0 or more)");
  if (uses_afsa(s)) {
    try {
      validate(afsa_options(s, 1));
    } catch (const std::invalid_argument& e) {
      throw ModelError(o.file, o.flags ? "AFSA options" : "fish, generations, try_number, step, delta, visual",
                       e.what());
    }
  }
  if (s.count < 1) bad_spec(o, "count", "must be at least 1, got " + std::to_string(s.count));
  const auto bound = [&](const char* field, long v, long lo, long hi) {
    if (v < lo || v > hi)
      bad_spec(o, field, "'" + std::to_string(v) + "' is out of range " + std::to_string(lo) + ".." + std::to_string(hi));
  };
  bound("fish", s.fish, 1, limits::kMaxFish);
  bound("generations", s.generations, 0, limits::kMaxGenerations);
  bound("try_number", s.try_number, 1, limits::kMaxTryNumber);
  bound("verify_count", s.verify_count, 1, 100000);
  if (s.evaluations) bound("evaluations", *s.evaluations, 1, limits::kMaxRandomEvaluations);
  if (s.max_evaluations < 1) bad_spec(o, "max_evaluations", "must be at least 1");
  for (const auto& [field, v] : {std::pair{"alpha", s.alpha}, std::pair{"beta", s.beta}})
    if (v && !(*v > 0.0 && *v <= 1.0))
      bad_spec(o, field, "must be in (0, 1] (eq. 40 weights), got " + std::to_string(*v));
  if (s.node_max && !s.node)
    bad_spec(o, "objective", "node-max needs " + o.place("node") + " ID (the node whose peak displacement is minimized)");
  if (!s.node_max && s.node) bad_spec(o, "node", "applies to " + o.place("objective") + " node-max only");
  if (s.method == SearchMethod::Auto)
    for (SearchMethod m : s.compare)
      if (m == SearchMethod::Auto) bad_spec(o, "compare", "auto is not a method to compare with");
  check_robust_fields(s);
  const int threads = limits::resolve_thread_count(s.threads, o.place("threads"));
  return threads;
}

void refuse_count_above(const SearchSpec& s, size_t candidates) {
  if (static_cast<size_t>(s.count) > candidates)
    bad_spec(s.origin, "count",
             std::to_string(s.count) + " is larger than the " + std::to_string(candidates) + " actuator candidates of " +
                 s.model + " (control.candidates)");
}

// The method's options as run (optimize.json's settings, docs/optimize-format.md).
SearchSettings search_settings(SearchMethod method, const AfsaOptions& a, const SearchSpec& s, long random_evaluations) {
  SearchSettings out;
  out.threads = a.threads;
  if (method == SearchMethod::Afsa) {
    out.afsa = afsa_settings(a);
    out.seed = a.seed;
  } else if (method == SearchMethod::Random) {
    out.evaluations = random_evaluations;
    out.seed = a.seed;
  } else if (method == SearchMethod::Exhaustive) {
    out.max_evaluations = s.max_evaluations;
  } else if (method == SearchMethod::GreedySwap) {
    out.evaluations = s.evaluations.value_or(0);  // 0: swap passes to a local optimum
    out.seed = a.seed;
    out.lazy = true;
  }
  if (s.method == SearchMethod::Auto) {
    out.method_requested = SearchMethod::Auto;
    out.enumeration_limit = s.enumeration_limit;
  }
  return out;
}

// The best placements whose distributions over the training scenarios the
// robust record keeps.
constexpr int kRatedSets = 5;

void note_failed_scenarios(const uncertainty::ScenarioBank& bank, const StudyProgress& progress) {
  const int failed = bank.size() - bank.valid_count();
  if (!progress.note || failed == 0) return;
  std::string reasons;
  int shown = 0;
  for (const auto& s : bank.scenarios())
    if (!s.valid() && shown++ < 3) reasons += "; scenario " + std::to_string(s.draw.index) + ": " + s.failure;
  progress.note("optimize: " + std::to_string(failed) + " of " + std::to_string(bank.size()) + " " +
                uncertainty::to_string(bank.set()) + " scenarios failed their model checks and are left out" +
                reasons + (failed > 3 ? "; ..." : ""));
}

// The model's own actuators (control.actuators) as slots, when every one is a candidate.
std::optional<Placement> model_set(const Model& model, const PlacementProblem& problem) {
  if (model.control.default_actuators.empty()) return std::nullopt;
  Placement slots;
  const std::vector<std::string>& labels = problem.candidate_labels();
  for (const std::string& l : actuator_labels(model, model.control.default_actuators)) {
    const auto it = std::find(labels.begin(), labels.end(), l);
    if (it == labels.end()) return std::nullopt;
    slots.push_back(static_cast<int>(it - labels.begin()));
  }
  std::sort(slots.begin(), slots.end());
  if (std::adjacent_find(slots.begin(), slots.end()) != slots.end()) return std::nullopt;
  return slots;
}

}  // namespace

SearchStudy::SearchStudy(const SearchSpec& spec, const StudyProgress& progress) : base_(spec) {
  const int threads = checked_threads(spec);
  model_ = std::make_unique<Model>(load_study_model(spec.model, spec.analysis, progress));
  const Model& model = *model_;
  options_ = problem_options(model, spec.analysis, spec.origin);
  const ProblemOptions& po = options_;
  if (spec.robust) study_uncertainty(spec, model);  // a bad uncertainty file stops here
  refuse_count_above(spec, model.control.candidates.size());
  PlacementObjectiveSpec objective;
  objective.kind = spec.node_max ? PlacementObjectiveSpec::Kind::NodeMax : PlacementObjectiveSpec::Kind::Eq40;
  objective.node_id = spec.node.value_or(0);
  objective.alpha = spec.alpha;
  objective.beta = spec.beta;
  if (spec.analysis.rest_length_stroke) objective.stroke = checked_stroke(*spec.analysis.rest_length_stroke, spec.origin);
  objective.require_stable = spec.require_stable;
  const auto t0 = Clock::now();
  // The linear model about the prestressed state the model asks for.
  state_ = std::make_unique<PrestressState>(prestress_state(model, model.analysis.prestress));
  if (!spec.analysis.allow_mechanism)
    refuse_mechanism(state_->model, given_prestress(state_->model), spec.origin.place("allow_mechanism"));
  require_closed_loop_memory(state_->model, po, spec.count, threads, /*history=*/false);
  problem_ = std::make_unique<PlacementProblem>(state_->model, objective, po);
  setup_s_ = std::chrono::duration<double>(Clock::now() - t0).count();
  // The candidates that can act (free along the actuator direction).
  refuse_count_above(spec, static_cast<size_t>(problem_->candidate_count()));
  if (!problem_->excluded_labels().empty() && progress.note) {
    std::string ids;
    for (const auto& l : problem_->excluded_labels()) ids += " " + l;
    progress.note("optimize: free nodes" + ids + " cannot push along the actuator direction and are not candidates");
  }
}

SearchStudy::~SearchStudy() = default;

void SearchStudy::persist_in(store::EvaluationStore* s) {
  persistent_ = s;
  if (!s) return;
  model_sha256_ = store::file_sha256(base_.model, limits::kMaxModelFileBytes);
  nominal_context_ = s->context(store::nominal_context(base_, model_sha256_));
}

namespace {

// A farm item: the placement's slots; its result: the value and whether the loop was rated unstable.
std::string placement_item(const Placement& p) { return to_string(p); }

Placement item_placement(const std::string& item) {
  Placement p;
  std::istringstream in(item);
  for (int s; in >> s;) p.push_back(s);
  return p;
}

std::string value_bytes(const store::StoredValue& v) {
  std::string b(sizeof(double) + 1, '\0');
  std::memcpy(b.data(), &v.value, sizeof(double));
  b[sizeof(double)] = v.unstable ? 1 : 0;
  return b;
}

store::StoredValue bytes_value(const std::string& b) {
  if (b.size() != sizeof(double) + 1) throw std::runtime_error("a worker rank sent a malformed value");
  store::StoredValue v;
  std::memcpy(&v.value, b.data(), sizeof(double));
  v.unstable = b[sizeof(double)] != 0;
  return v;
}

}  // namespace

std::string SearchStudy::evaluate_item(const std::string& item) const {
  const PlacementProblem::Evaluation e = problem_->evaluate(item_placement(item), /*count_unstable=*/false);
  return value_bytes({e.value, e.unstable});
}

std::unique_ptr<EvaluationCache> SearchStudy::new_store() const {
  std::unique_ptr<EvaluationCache> c = stored_objectives();
  if (!farm_) return c;
  // A block: what the store holds read, the rest computed through the farm and written.
  const PlacementProblem& p = *problem_;
  c->set_batch([&p, farm = farm_, st = persistent_, context = nominal_context_](const std::vector<Placement>& list) {
    std::vector<double> out(list.size());
    std::vector<size_t> todo;
    std::vector<std::string> items, keys(list.size());
    for (size_t i = 0; i < list.size(); ++i) {
      if (st) {
        keys[i] = store::placement_key(p.labels(list[i]));
        if (const auto v = st->find(context, keys[i])) {
          if (v->unstable) p.note_unstable();
          out[i] = v->value;
          continue;
        }
      }
      todo.push_back(i);
      items.push_back(placement_item(list[i]));
    }
    farm->run(items, [&](size_t k, std::string&& bytes) {
      const store::StoredValue v = bytes_value(bytes);
      const size_t i = todo[k];
      if (v.unstable) p.note_unstable();
      out[i] = v.value;
      if (st) st->put(context, keys[i], v);
    });
    return out;
  });
  return c;
}

std::unique_ptr<EvaluationCache> SearchStudy::stored_objectives() const {
  const PlacementProblem& p = *problem_;
  if (!persistent_) return std::make_unique<EvaluationCache>([&p](const Placement& x) { return p(x); });
  return std::make_unique<EvaluationCache>(store::through_store(
      *persistent_, nominal_context_, [&p](const Placement& x) { return store::placement_key(p.labels(x)); },
      [&p](const Placement& x) {
        const PlacementProblem::Evaluation e = p.evaluate(x);
        return store::StoredValue{e.value, e.unstable};
      },
      [&p](const store::StoredValue& v) {
        if (v.unstable) p.note_unstable();  // as if evaluated here: the record's count of unstable placements
      }));
}

SearchRecord SearchStudy::run(const SearchSpec& spec, EvaluationCache* store, const StudyProgress& progress) const {
  if (spec.model != base_.model || !(spec.analysis == base_.analysis) || spec.node_max != base_.node_max ||
      spec.node != base_.node || spec.alpha != base_.alpha || spec.beta != base_.beta ||
      spec.require_stable != base_.require_stable)
    throw std::logic_error("SearchStudy::run: a search of another model, analysis or objective than the study's");
  const int threads = checked_threads(spec);
  refuse_count_above(spec, static_cast<size_t>(problem_->candidate_count()));
  const int n = problem_->candidate_count();
  const AfsaOptions afsa = afsa_options(spec, threads);
  const std::optional<uncertainty::Criterion> criterion = robust_criterion(spec);

  // Robust: the training scenarios first (a search that cannot start stops here).
  std::optional<UncertaintyModel> u;
  std::unique_ptr<uncertainty::ScenarioBank> training;
  uncertainty::ScenarioOptions so;
  so.problem = options_;
  so.objective = problem_->spec();
  so.prestress = state_->mode;
  so.allow_mechanism = spec.analysis.allow_mechanism;
  so.threads = threads;
  if (criterion) {
    u = study_uncertainty(spec, *model_);
    if (progress.note) progress.note("optimize: building " + std::to_string(u->scenarios) + " training scenarios");
    training = std::make_unique<uncertainty::ScenarioBank>(
        *model_, *u, uncertainty::ScenarioSet::Training, u->scenarios, so,
        spec.scenarios ? spec.origin.place("scenarios") : "uncertainty.scenarios");
    note_failed_scenarios(*training, progress);
    if (training->valid_count() == 0)
      throw ModelError(u->source, "uncertainty",
                       "no training scenario passed its model checks (first failure: " +
                           training->scenarios().front().failure + "): nothing to rate placements on");
  }
  // --method auto: enumerate while the closed-loop runs stay within the limit.
  SearchMethod method = spec.method;
  if (method == SearchMethod::Auto) {
    const std::uint64_t runs = training ? static_cast<std::uint64_t>(training->valid_count()) : 1;
    method = std::string(automatic_method(n, spec.count, spec.enumeration_limit / runs)) == "exhaustive"
                 ? SearchMethod::Exhaustive
                 : SearchMethod::GreedySwap;
    if (progress.note)
      progress.note("optimize: method auto: " + std::string(search_method_name(method)) + " (C(" + std::to_string(n) +
                    ", " + std::to_string(spec.count) + ") = " + std::to_string(binomial(n, spec.count)) +
                    " placements x " + std::to_string(runs) + " run(s) each " +
                    (method == SearchMethod::Exhaustive ? "<=" : ">") + " " + spec.origin.place("enumeration_limit") +
                    " " + std::to_string(spec.enumeration_limit) + ")");
  }

  // One store of computed objectives per objective (nominal, robust), shared
  // by every method on it (and, for the nominal one, by earlier searches when
  // given); each method counts its own evaluations through its own cache in
  // front of it.
  std::unique_ptr<EvaluationCache> own = store ? nullptr : new_store();
  EvaluationCache& nominal_store = store ? *store : *own;
  const long store_before = nominal_store.evaluations();
  const long unstable_before = problem_->unstable_count();
  // A robust greedy or greedy-swap evaluates one placement at a time with its
  // scenarios in parallel on this pool (no evaluation of a block wasted).
  std::unique_ptr<ThreadPool> scenario_threads = training ? std::make_unique<ThreadPool>(threads) : nullptr;
  ThreadPool* scenario_pool = nullptr;
  std::unique_ptr<EvaluationCache> robust_store;
  if (training) {
    Objective robust_f = [&](const Placement& p) {
      return uncertainty::criterion_value(*criterion, training->values(p, scenario_pool));
    };
    if (persistent_) {
      const std::string u_sha = spec.uncertainty ? store::file_sha256(*spec.uncertainty, limits::kMaxModelFileBytes) : "";
      const auto context = persistent_->context(store::robust_context(spec, model_sha256_, u_sha));
      const PlacementProblem& pp = *problem_;
      robust_f = store::through_store(
          *persistent_, context, [&pp](const Placement& x) { return store::placement_key(pp.labels(x)); },
          [robust_f](const Placement& x) { return store::StoredValue{robust_f(x), false}; });
    }
    robust_store = std::make_unique<EvaluationCache>(robust_f);
  }
  EvaluationCache& shared = training ? *robust_store : nominal_store;
  const Objective nominal_f = [&nominal_store](const Placement& p) { return nominal_store(p); };
  Placement nominal_greedy;  // a robust greedy-swap's start
  long afsa_evaluations = -1;
  bool enumerated = false;   // every set's nominal eq. 40 is in nominal_store
  // `robust`: configured as a robust search is (greedy and greedy-swap one
  // placement at a time; greedy-swap from the nominal lazy greedy set with
  // each pass in the order of nominal eq. 40), also for its nominal
  // counterpart, so that without scatter the two are one search.
  auto run_method = [&](SearchMethod m, EvaluationCache& base, bool robust) {
    EvaluationCache cache([&base](const Placement& p) { return base(p); });
    if (base.has_batch())  // blocks go on to the store's batch (the farm)
      cache.set_batch([&base](const std::vector<Placement>& list) {
        base.prefetch(list);
        std::vector<double> v;
        for (const Placement& p : list) v.push_back(base(p));
        return v;
      });
    Progress bar;
    if (progress.search && &base == &shared)
      bar = [&progress, m](long d, long t, double b) { progress.search(m, d, t, b); };
    const bool one_at_a_time = robust && (m == SearchMethod::Greedy || m == SearchMethod::GreedySwap);
    scenario_pool = one_at_a_time && &base == robust_store.get() ? scenario_threads.get() : nullptr;
    const int search_threads = one_at_a_time ? 1 : threads;
    SearchResult r;
    if (m == SearchMethod::Afsa) {
      AfsaOptions a = afsa;
      a.threads = search_threads;
      r = afsa_search(n, spec.count, cache, a, bar);
      if (&base == &shared) afsa_evaluations = r.evaluations;
    } else if (m == SearchMethod::Exhaustive) {
      if (binomial(n, spec.count) > spec.max_evaluations)
        bad_spec(spec.origin, "max_evaluations",
                 "exhaustive search over C(" + std::to_string(n) + ", " + std::to_string(spec.count) + ") = " +
                     std::to_string(binomial(n, spec.count)) + " placements exceeds the limit " +
                     std::to_string(spec.max_evaluations));
      ExhaustiveOptions e;
      e.max_evaluations = spec.max_evaluations;
      e.threads = search_threads;
      r = exhaustive_search(n, spec.count, cache, e, bar);
      if (&base == &nominal_store) enumerated = true;
    } else if (m == SearchMethod::Random) {
      RandomOptions ro;
      ro.evaluations = spec.evaluations ? *spec.evaluations : afsa_evaluations > 0 ? afsa_evaluations : 1000;
      ro.seed = spec.seed;
      ro.threads = search_threads;
      r = random_search(n, spec.count, cache, ro, bar);
    } else if (m == SearchMethod::GreedySwap) {
      GreedySwapOptions g;
      g.lazy = true;
      g.evaluations = spec.evaluations.value_or(0);
      g.seed = spec.seed;
      g.threads = search_threads;
      if (robust) {
        g.block = 1;
        g.lazy_block = 1;
        g.order_hint = nominal_f;
        if (nominal_greedy.empty()) {
          EvaluationCache c([&nominal_store](const Placement& p) { return nominal_store(p); });
          LazyGreedyOptions lo;
          lo.threads = threads;
          nominal_greedy = lazy_greedy_search(n, spec.count, c, lo).best;
        }
        g.start = nominal_greedy;
      }
      try {
        r = greedy_swap_search(n, spec.count, cache, g, bar);
      } catch (const std::invalid_argument& e) {
        bad_spec(spec.origin, "evaluations", e.what());
      }
    } else if (m == SearchMethod::Greedy) {
      GreedyOptions g;
      g.threads = search_threads;
      r = greedy_search(n, spec.count, cache, g, bar);
    } else {
      throw std::logic_error("SearchStudy::run: method auto left unresolved");
    }
    scenario_pool = nullptr;
    return r;
  };

  SearchRecord out = search_description(*problem_, spec.model, problem_->problem().model().name, spec.count);
  const SearchResult result = run_method(method, shared, training != nullptr);
  out.settings = search_settings(method, afsa, spec, method == SearchMethod::Random ? result.evaluations : 0);
  out.settings.plant_setup_s = setup_s_;
  const FmpcOptions& fmpc = problem_->problem().options().fmpc;
  out.settings.input_timing = fmpc.timing;
  out.settings.prediction_horizon = fmpc.prediction_horizon;
  out.settings.control_horizon = fmpc.control_horizon;
  out.settings.prestress = state_->mode;
  if (store) out.settings.store_placements_before = store_before;  // > 0: the wall time covers new placements only
  std::vector<SearchResult> others;
  for (SearchMethod m : spec.compare) {
    if (m == method) continue;
    if (m == SearchMethod::Exhaustive && binomial(n, spec.count) > spec.max_evaluations) {
      if (progress.note)
        progress.note("optimize: exhaustive comparison skipped: C(" + std::to_string(n) + ", " +
                      std::to_string(spec.count) + ") exceeds " + spec.origin.place("max_evaluations") + " " +
                      std::to_string(spec.max_evaluations));
      continue;
    }
    others.push_back(run_method(m, shared, training != nullptr));
  }
  out.settings.require_stable = spec.require_stable;
  if (spec.require_stable) out.settings.unstable_placements = problem_->unstable_count() - unstable_before;
  if (std::isfinite(problem_->case_options().stroke)) out.settings.rest_length_stroke = problem_->case_options().stroke;
  if (spec.require_stable && !std::isfinite(result.best_objective) && problem_->unstable_count() > 0)
    throw RunFailure(spec.model + ": (run): no placement of " + std::to_string(spec.count) +
                     " actuators has a stable nominal closed loop (" +
                     std::to_string(problem_->unstable_count() - unstable_before) + " rated unstable, every other "
                     "diverged); refused (" + spec.origin.place("require_stable") + "; off, every placement is "
                     "rated on its run)");
  if (spec.require_stable && *out.settings.unstable_placements > 0 && progress.note)
    progress.note("optimize: " + std::to_string(*out.settings.unstable_placements) +
                  " placement(s) with an unstable nominal closed loop (spectral radius > 1) rated +inf unrun (" +
                  spec.origin.place("require_stable") + ")");
  record_search(out, result);
  record_comparison(out, result, others);
  record_runs(out, *problem_, result.best);

  if (training) {
    if (progress.note) progress.note("optimize: the same search on the nominal model");
    const SearchResult nominal = run_method(method, nominal_store, true);
    if (progress.note) progress.note("optimize: building " + std::to_string(u->test_scenarios) + " test scenarios");
    const uncertainty::ScenarioBank test(*model_, *u, uncertainty::ScenarioSet::Test, u->test_scenarios, so,
                                         spec.test_scenarios ? spec.origin.place("test_scenarios")
                                                             : "uncertainty.test_scenarios");
    note_failed_scenarios(test, progress);
    const uncertainty::NominalVsRobust v =
        uncertainty::nominal_vs_robust(*problem_, *training, test, *criterion, nominal.best, result.best,
                                       spec.confidence, spec.tau.has_value(), spec.tau.value_or(0.0));
    RobustRecord rec = robust_record(*training, test, *problem_, v);
    rec.uncertainty = *u;
    rec.nominal_search = method_run(nominal, problem_->candidate_labels());
    std::vector<Placement> sets;
    for (const auto& [p, value] : shared.best(kRatedSets)) sets.push_back(p);
    for (const auto& r : uncertainty::rate_sets(*training, *criterion, sets))
      rec.best_sets.push_back(rated_placement(*problem_, r, nominal_store(r.slots)));
    if (const auto own_set = model_set(*model_, *problem_)) {
      uncertainty::TestRating t;
      t.slots = *own_set;
      t.nominal = nominal_store(*own_set);
      t.values = test.values(*own_set);
      t.criterion = t.values.empty() ? std::numeric_limits<double>::infinity()
                                     : uncertainty::criterion_value(*criterion, t.values);
      t.distribution = uncertainty::summarize(t.values);
      rec.model_set = rated_placement(*problem_, t);
    }
    out.robust = std::move(rec);
  }
  if (const auto kind = certificate_surrogate(spec)) {
    try {
      out.certificate = certificate_of(*problem_, *kind, result.best, spec.count, enumerated ? &nominal_store : nullptr);
    } catch (const std::invalid_argument& e) {
      if (progress.note) progress.note(std::string("optimize: no certificate: ") + e.what());
    }
  }
  if (spec.verify_nonlinear) {
    if (progress.note)
      progress.note("optimize: verifying the " + std::to_string(spec.verify_count) +
                    " best placements on the nonlinear structure");
    const PlacementVerification v =
        verify_on_nonlinear(*problem_, nominal_store.best(spec.verify_count), state_->rest_lengths);
    out.verification = verification_record(v, state_->mode);
  }
  if (persistent_) persistent_->commit();  // a finished search's values are in the file
  return out;
}

SearchRecord optimize(const SearchSpec& spec, const StudyProgress& progress) {
  const SearchStudy study(spec, progress);
  return study.run(spec, nullptr, progress);
}

}  // namespace tensegrity
