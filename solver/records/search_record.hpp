// The record of one actuator-placement search, as optimize.json holds it
// (docs/optimize-format.md): what was searched (model, candidates, objective,
// settings), what the search found (the best placement, its convergence
// history, why it stopped), the closed loop of the best placement and of
// none, and optionally the other methods on the same objective and the best
// placements re-run on the nonlinear structure. `optimize` and the paper
// study fill it (solver/placement/search_summary.hpp);
// solver/io/optimize_files.hpp writes it and reads it back into this type.
#pragma once

#include "solver/model/input_timing.hpp"
#include "solver/model/prestress_mode.hpp"
#include "solver/model/uncertainty.hpp"
#include "solver/records/vocabulary.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tensegrity {

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// What a search minimizes (eq. 40 over the observed nodes, or one node's peak).
struct SearchObjective {
  enum class Kind { Eq40, NodeMax };
  Kind kind = Kind::Eq40;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  double alpha = 1.0, beta = 1.0;  // Eq40
  std::vector<int> observed_nodes; // Eq40: ids
  int node = 0;                    // NodeMax: id
  bool operator==(const SearchObjective&) const = default;
};

// The method's options as run (what optimize.json's `settings` holds).
struct AfsaSettings {
  int fish = 0, generations = 0, try_number = 0;
  double step = 0.0, delta = 0.0, visual = 0.0;
  AfsaCongestion congestion = AfsaCongestion::FoodShare;
  AfsaMoveUnits move_units = AfsaMoveUnits::Slots;
  int stall_generations = 0;  // 0: off
  bool operator==(const AfsaSettings&) const = default;
};
struct SearchSettings {
  int threads = 1;
  std::optional<AfsaSettings> afsa;              // method afsa
  std::optional<std::uint64_t> seed;             // afsa, random
  std::optional<long> evaluations;               // random: its budget
  std::optional<std::uint64_t> max_evaluations;  // exhaustive: the refusal limit
  std::optional<bool> lazy;                      // greedy-swap: its greedy start is lazy greedy (always, from optimize)
  // --method auto: what was asked for (the record's method is the one
  // chosen) and the limit that chose it (C(n, M) x the closed-loop runs each
  // placement costs, against it).
  std::optional<SearchMethod> method_requested;
  std::optional<std::uint64_t> enumeration_limit;
  double plant_setup_s = 0.0;
  InputTiming input_timing = InputTiming::NextSample;
  int prediction_horizon = 0, control_horizon = 0;
  PrestressMode prestress = PrestressMode::AsGiven;
  // Placements already computed in a store this search shared with earlier
  // ones (the paper study); its wall time then covers only what was new.
  std::optional<long> store_placements_before;
  // Placements whose nominal closed loop is unstable rated +infinity unrun
  // (absent in older files), and how many this search rated so.
  std::optional<bool> require_stable;
  std::optional<long> unstable_placements;
  // The stroke of rest-length candidates, a fraction of the rest length.
  std::optional<double> rest_length_stroke;
  bool operator==(const SearchSettings&) const = default;
};

// The closed loop of one placement (or of none): eq. 40 and per-node peaks.
struct NodeSummary {
  double max_abs_m = kNoValue, mean_abs_m = kNoValue;
  std::optional<double> control_rate;  // with actuators
  bool operator==(const NodeSummary&) const = default;
};
struct RunSummary {
  std::vector<std::string> actuators;  // labels; empty: uncontrolled
  bool finite = true;
  double objective = kNoValue;         // eq. 40 (NaN: diverged)
  std::map<int, NodeSummary> nodes;    // by id
  std::optional<double> peak_input, rms_input;  // with actuators
  std::optional<double> closed_loop_spectral_radius;  // with actuators (docs/fmpc.md)
  bool operator==(const RunSummary&) const = default;
};

// One method's search: the main one, or one of --compare's.
struct MethodRun {
  SearchMethod method = SearchMethod::Afsa;
  std::vector<std::string> best;  // labels
  double best_objective = kNoValue;  // NaN: every placement diverged
  long evaluations = 0, lookups = 0, cache_hits = 0, convergence_step = 0;
  // "complete", "max_generations", "stalled", "budget", "local_optimum"
  std::string stop_reason = "complete";
  std::optional<long> generations_run;  // afsa
  double wall_time_s = 0.0;
  // In a comparison with an exhaustive search: how far from its optimum.
  std::optional<double> gap_to_optimum, relative_gap;
  std::optional<bool> found_optimum;
  bool operator==(const MethodRun&) const = default;
};

struct ConvergencePoint {
  long step = 0;              // generation (0 = initial swarm), placements, actuators
  long evaluations = 0;       // distinct placements evaluated so far
  double best_objective = kNoValue;
  std::vector<std::string> best;
  double elapsed_s = kNoValue;
  bool operator==(const ConvergencePoint&) const = default;
};

// ---- Robust placement (docs/optimize-format.md "robust"): every number
// over scenarios is over the valid ones; a diverged closed loop is +infinity.

// One draw of the uncertainty model (solver/uncertainty/scenarios.hpp).
struct ScenarioSummary {
  int index = 0;
  std::uint64_t seed = 0;
  std::string failure;  // empty: its model passed every check
  double equilibrium_residual_relative = 0.0;
  std::vector<std::string> slack_cables;
  double prestress_factor = 1.0, load_amplitude_factor = 1.0, load_frequency_factor = 1.0;
  std::optional<double> damping_ratio;  // when it scatters
  bool valid() const { return failure.empty(); }
  bool operator==(const ScenarioSummary&) const = default;
};
struct ScenarioSetSummary {
  std::vector<ScenarioSummary> scenarios;
  double build_s = 0.0;
  int valid_count() const;
  bool operator==(const ScenarioSetSummary&) const = default;
};

// The distribution of eq. 40 over scenarios (robust.hpp ValueSummary).
struct ObjectiveDistribution {
  int count = 0, diverged = 0;
  double mean = 0.0, sd = 0.0, min = 0.0, worst = 0.0;
  std::vector<std::pair<double, double>> quantiles;  // (level, value), type 7
  bool operator==(const ObjectiveDistribution&) const = default;
};
// A placement rated over scenarios: its criterion, its eq. 40 on the nominal
// model and its distribution; on the test scenarios also each value.
struct RatedPlacement {
  std::vector<std::string> actuators;
  double criterion = kNoValue, nominal = kNoValue;
  ObjectiveDistribution distribution;
  std::vector<double> values;  // per valid scenario, in scenario order (test ratings)
  bool operator==(const RatedPlacement&) const = default;
};
// P(eq. 40 > tau) <= upper with confidence from the test scenarios
// (one-sided Clopper-Pearson).
struct ExceedanceRecord {
  double tau = 0.0;
  std::string tau_source;
  int scenarios = 0, invalid = 0, exceedances = 0;
  double confidence = 0.95, upper = 1.0, observed = 0.0;
  std::string text;  // the sentence
  bool operator==(const ExceedanceRecord&) const = default;
};
struct RobustRecord {
  std::string criterion;        // "mean", "cvar:ALPHA", "worst": what best_objective is
  UncertaintyModel uncertainty;  // as used (flags applied); source: the file it came from
  ScenarioSetSummary training, test;
  std::vector<RatedPlacement> best_sets;  // the best placements searched, over the training scenarios
  MethodRun nominal_search;               // the same method on the nominal model
  // On the test scenarios (never searched on): the nominal optimum, the
  // robust optimum and the model's own actuators (control.actuators), if any.
  RatedPlacement nominal_set, robust_set;
  std::optional<RatedPlacement> model_set;
  double robust_loss_under_nominal = 0.0, robust_loss_under_nominal_relative = 0.0;
  double nominal_loss_under_robust = 0.0, nominal_loss_under_robust_relative = 0.0;
  ExceedanceRecord statement;  // for the robust set
  bool operator==(const RobustRecord&) const = default;
};

// The controllability-Gramian certificate of the chosen set
// (gramian_certificate.hpp). The bound is on the surrogate, not on eq. 40.
struct CertificateRecord {
  std::string surrogate;  // "logdet" or "trace"
  int modes = 0;
  double regularization = 0.0;
  std::vector<std::string> chosen, surrogate_greedy;
  double chosen_value = 0.0, bound = 0.0, gap = 0.0;
  double surrogate_greedy_value = 0.0, surrogate_greedy_gap = 0.0;
  int relaxation_iterations = 0;
  bool relaxation_converged = false;
  double wall_time_s = 0.0;
  // When the search enumerated every set: Spearman's rank correlation of
  // eq. 40 with the negated surrogate over them (1: the same order).
  struct Ranking {
    long sets = 0;
    double spearman = 0.0;
    bool operator==(const Ranking&) const = default;
  };
  std::optional<Ranking> ranking;
  bool operator==(const CertificateRecord&) const = default;
};

// --verify nonlinear: the best placements re-run on the structure itself.
struct VerifiedRun {
  std::vector<std::string> actuators;
  double linear_objective = kNoValue, nonlinear_objective = kNoValue;
  int linear_rank = 0, nonlinear_rank = 0;  // 1 = best
  bool finite = true;
  std::string failure;  // when not finite
  bool operator==(const VerifiedRun&) const = default;
};
struct VerificationRecord {
  PrestressMode prestress = PrestressMode::AsGiven;
  std::vector<VerifiedRun> placements;  // in linear rank order
  bool best_holds = false;
  double spearman = 0.0;
  double wall_time_s = 0.0;
  bool operator==(const VerificationRecord&) const = default;
};

struct SearchRecord {
  std::string model, model_name;  // model: the path as the user gave it
  SearchObjective objective;
  int actuator_count = 0;
  std::vector<std::string> candidates;  // label of every search slot
  std::vector<std::string> excluded;    // free nodes that cannot carry an actuator
  std::uint64_t search_space = 0;       // C(candidates, actuator_count)
  SearchSettings settings;
  MethodRun result;                     // the search itself
  std::map<std::string, long> counters;  // method tallies (e.g. AFSA behaviours)
  std::vector<ConvergencePoint> history;
  std::optional<RunSummary> best_run, uncontrolled;
  std::optional<VerificationRecord> verification;
  // --compare: the search and the other methods on the same objective; an
  // exhaustive one among them certifies the global optimum.
  std::vector<MethodRun> comparison;
  std::optional<std::pair<std::vector<std::string>, double>> global_optimum;  // actuators, objective
  // --robust: the search's objective is a criterion over scenarios.
  std::optional<RobustRecord> robust;
  std::optional<CertificateRecord> certificate;  // unless the surrogate is off

  // The exhaustive optimum this record certifies (NaN / empty without one).
  double exhaustive_optimum() const { return global_optimum ? global_optimum->second : kNoValue; }
  std::vector<std::string> exhaustive_best() const { return global_optimum ? global_optimum->first : std::vector<std::string>{}; }
  // The elapsed time at the convergence step (NaN if the history lacks it).
  double convergence_time_s() const;
  bool operator==(const SearchRecord&) const = default;
};

// The word the history's "step" counts in: "generation" (afsa), "actuators"
// (greedy), "placements" (exhaustive, random).
const char* history_step_name(SearchMethod method);

}  // namespace tensegrity
