// `tensegrity optimize MODEL --count M --method afsa|exhaustive|random|greedy|
// greedy-swap|auto --out DIR`: which M of the candidate actuators
// (control.candidates: nodal forces, member and clustered-cable rest lengths)
// to install (paper section 4, eq. 40), by the artificial fish swarm
// algorithm or a baseline, on the FMPC closed loop; with --robust, rated on
// scenarios of the model's uncertainty (docs/afsa.md "Robust placement"). Writes DIR/optimize.json (docs/optimize-format.md) and the
// spec it ran as DIR/spec.json. Flags -> SearchSpec -> optimize (solver/study) -> files.
#include "app/command.hpp"
#include "app/option_checks.hpp"
#include "app/options.hpp"
#include "app/output_style.hpp"
#include "app/run_outputs.hpp"
#include "solver/model/limits.hpp"
#include "solver/model/uncertainty.hpp"
#include "solver/placement/afsa.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace tensegrity::app {
namespace {

using namespace tensegrity::placement;

struct OptimizeFlags {
  std::string model, out, method = "afsa", objective = "eq40", congestion = "food-share", verify;
  std::string move_units = "slots";
  std::string stall = std::to_string(kDefaultStallGenerations);
  SearchSpec spec;  // the numeric options, bound directly
  AnalysisFlags analysis;
  CLI::Option *o_visual = nullptr, *o_step = nullptr, *o_node = nullptr, *o_alpha = nullptr, *o_beta = nullptr,
              *o_evaluations = nullptr;
  // Robust placement; each taken only when given.
  std::string robust, uncertainty;
  int scenarios = 0, test_scenarios = 0;
  std::uint64_t uncertainty_seed = 0;
  double tau = 0.0;
  CLI::Option *o_robust = nullptr, *o_scenarios = nullptr, *o_test_scenarios = nullptr, *o_uncertainty = nullptr,
              *o_useed = nullptr, *o_tau = nullptr;
  double step = 0.0, visual = 0.0, alpha = 0.0, beta = 0.0;
  int node = 0;
  long evaluations = 1000;
  bool compare = false;
  std::string store;
  bool no_store = false;
  OutputStyle output;
};

std::string fraction_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// --stall-generations: "off" or a count of generations, 0 meaning off.
int parse_stall_flag(const std::string& text) {
  if (text == "off") return 0;
  size_t used = 0;
  int v = -1;
  try {
    v = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || v < 0)
    throw ModelError(kCommandLine, "--stall-generations",
                     "'" + text + "' is neither off nor a number of generations (0 or more)");
  return v;
}

SearchSpec search_spec(const OptimizeFlags& f) {
  SearchSpec s = f.spec;
  s.model = f.model;
  s.analysis = f.analysis.spec();
  parse_search_method(f.method, s.method);  // CLI11 checked the word
  s.node_max = f.objective == "node-max";
  if (f.o_node->count()) s.node = f.node;
  if (f.o_alpha->count()) s.alpha = f.alpha;
  if (f.o_beta->count()) s.beta = f.beta;
  if (f.o_step->count()) s.step = f.step;
  if (f.o_visual->count()) s.visual = f.visual;
  parse_afsa_move_units(f.move_units, s.move_units);
  parse_afsa_congestion(f.congestion, s.congestion);
  s.stall_generations = parse_stall_flag(f.stall);
  if (f.o_evaluations->count()) s.evaluations = f.evaluations;
  if (f.compare)
    for (SearchMethod m : {SearchMethod::Afsa, SearchMethod::Exhaustive, SearchMethod::Random, SearchMethod::Greedy,
                           SearchMethod::GreedySwap})
      if (m != s.method) s.compare.push_back(m);
  if (f.o_robust->count()) s.robust = f.robust;
  if (f.o_scenarios->count()) s.scenarios = f.scenarios;
  if (f.o_test_scenarios->count()) s.test_scenarios = f.test_scenarios;
  if (f.o_uncertainty->count()) s.uncertainty = f.uncertainty;
  if (f.o_useed->count()) s.uncertainty_seed = f.uncertainty_seed;
  if (f.o_tau->count()) s.tau = f.tau;
  if (!f.verify.empty() && f.verify != "nonlinear")
    throw ModelError(kCommandLine, "--verify", "'" + f.verify + "' is not nonlinear (the only plant to verify on)");
  s.verify_nonlinear = !f.verify.empty();
  if (f.no_store) s.store = "";
  else if (!f.store.empty()) s.store = f.store;
  return s;
}

RegisterCommand reg(
    "optimize", "Actuator placement (AFSA, paper section 4) or a baseline search",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<OptimizeFlags>();
      SearchSpec& s = o->spec;
      sub.add_option("MODEL", o->model, "Model file (JSON)")->required();
      sub.add_option("--count,-m", s.count, "Number of actuators")->capture_default_str();
      sub.add_option("--method", o->method,
                     "Search method: afsa (the paper's), exhaustive, random, greedy, greedy-swap (lazy greedy plus "
                     "swap passes, the method that scales) or auto (exhaustive up to --enumeration-limit closed-loop "
                     "runs, greedy-swap above)")
          ->check(CLI::IsMember({"afsa", "exhaustive", "random", "greedy", "greedy-swap", "auto"}))
          ->capture_default_str();
      sub.add_option("--enumeration-limit", s.enumeration_limit,
                     "auto: enumerate while C(n, M) x the scenarios each placement costs is at most this many "
                     "closed-loop runs")
          ->check(WholeNumber(1, UINT64_MAX))
          ->capture_default_str();
      o->o_robust = sub.add_option("--robust", o->robust,
                                   "Rate placements on scenarios of the uncertainty model: mean, cvar:ALPHA (e.g. "
                                   "cvar:0.9) or worst (docs/afsa.md \"Robust placement\")");
      o->o_scenarios = sub.add_option("--scenarios", o->scenarios,
                                      "--robust: training scenarios M (default: the model's uncertainty.scenarios)")
                           ->check(WholeNumber(1, kMaxScenarios));
      o->o_test_scenarios = sub.add_option("--test-scenarios", o->test_scenarios,
                                           "--robust: fresh test scenarios, never searched on (default: "
                                           "uncertainty.test_scenarios)")
                                ->check(WholeNumber(1, kMaxScenarios));
      o->o_uncertainty = sub.add_option("--uncertainty", o->uncertainty,
                                        "--robust: a JSON file whose uncertainty block replaces the model's");
      o->o_useed = sub.add_option("--uncertainty-seed", o->uncertainty_seed,
                                  "--robust: the scenarios' seed (default: uncertainty.seed)")
                       ->check(WholeNumber(0, UINT64_MAX));
      o->o_tau = sub.add_option("--tau", o->tau,
                                "--robust: the threshold of P(eq. 40 > tau) (default: the robust set's training "
                                "value-at-risk)")
                     ->check(FiniteNumber);
      sub.add_option("--confidence", s.confidence, "--robust: confidence 1 - beta of that statement")
          ->check(FiniteNumber)
          ->capture_default_str();
      sub.add_option("--surrogate", s.surrogate,
                     "Certificate against a bound on a surrogate: logdet or trace of the controllability Gramian, "
                     "or off (docs/afsa.md)")
          ->check(CLI::IsMember({"logdet", "trace", "off"}))
          ->capture_default_str();
      sub.add_option("--out,-o", o->out, "Output directory (gets optimize.json)")->required();
      sub.add_option("--objective", o->objective,
                     "eq40 (sum of alpha mean + beta max amplitude over the observed nodes) or "
                     "node-max (peak displacement of --node)")
          ->check(CLI::IsMember({"eq40", "node-max"}))
          ->capture_default_str();
      o->o_node = sub.add_option("--node", o->node, "Node id for --objective node-max");
      o->o_alpha = sub.add_option("--alpha", o->alpha, "eq. 40 weight of the mean amplitude, (0, 1] (default: the model's)")
                       ->check(FiniteNumber);
      o->o_beta = sub.add_option("--beta", o->beta, "eq. 40 weight of the max amplitude, (0, 1] (default: the model's)")
                      ->check(FiniteNumber);
      sub.add_option("--fish", s.fish, "AFSA: number of fish N")
          ->check(WholeNumber(1, limits::kMaxFish))
          ->capture_default_str();
      sub.add_option("--generations", s.generations, "AFSA: MaxGen")
          ->check(WholeNumber(0, limits::kMaxGenerations))
          ->capture_default_str();
      sub.add_option("--stall-generations", o->stall,
                     "AFSA: stop when the best has not changed for this many generations (off or 0: "
                     "run all MaxGen, the paper's budget; docs/afsa.md)")
          ->capture_default_str();
      sub.add_option("--try-number", s.try_number, "AFSA: Try_number")
          ->check(WholeNumber(1, limits::kMaxTryNumber))
          ->capture_default_str();
      o->step = AfsaOptions{}.step;
      o->visual = AfsaOptions{}.visual;
      o->o_step = sub.add_option("--step", o->step,
                                 "AFSA: Step, in --move-units (range: default " + fraction_text(kRangeStep) + ")")
                      ->capture_default_str();
      sub.add_option("--delta", s.delta, "AFSA: congestion factor")->capture_default_str();
      o->o_visual = sub.add_option("--visual", o->visual,
                                   "AFSA: Visual, in --move-units (range: default " + fraction_text(kRangeVisual) + ")")
                        ->capture_default_str();
      sub.add_option("--move-units", o->move_units,
                     "AFSA: units of Visual and Step: slots (the paper's) or range (fractions of the candidate "
                     "range, for large candidate counts; docs/afsa.md)")
          ->check(CLI::IsMember({"slots", "range"}))
          ->capture_default_str();
      sub.add_option("--congestion", o->congestion,
                     "AFSA congestion test: food-share (delta n_f O_c < O_i) or as-printed "
                     "(O_c / n_f < delta O_i, see docs/afsa.md)")
          ->check(CLI::IsMember({"food-share", "as-printed"}))
          ->capture_default_str();
      sub.add_option("--seed", s.seed, "Random seed (afsa, random, greedy-swap), 0 to 2^64 - 1")
          ->check(WholeNumber(0, UINT64_MAX))
          ->capture_default_str();
      sub.add_option("--threads", s.threads, "Worker threads (0: all cores)")
          ->check(CLI::NonNegativeNumber)
          ->capture_default_str();
      o->o_evaluations = sub.add_option("--evaluations", o->evaluations,
                                        "random: distinct placements to evaluate (default 1000; with "
                                        "--compare, as many as AFSA needed); greedy-swap: a budget (default none: "
                                        "swap passes to a local optimum)")
                              ->check(WholeNumber(1, limits::kMaxRandomEvaluations));
      sub.add_option("--max-evaluations", s.max_evaluations, "exhaustive: refuse search spaces larger than this")
          ->check(WholeNumber(1, UINT64_MAX))
          ->capture_default_str();
      sub.add_flag("--compare", o->compare,
                   "Also run the other methods on the same objective (gap to the exhaustive "
                   "optimum, evaluations each needed)");
      o->output.add(sub);
      o->analysis.add(sub, false, "Search on a structure whose stiffness is not positive definite (check's stability failure)");
      sub.add_option("--verify", o->verify,
                     "nonlinear: re-evaluate the best placements on the geometrically nonlinear structure and say "
                     "whether the ranking holds");
      sub.add_flag("--require-stable,!--no-require-stable", s.require_stable,
                   "Rate a placement whose nominal FMPC closed loop is unstable (spectral radius > 1) +inf without "
                   "its run, and fail (exit 1) when none is stable (default on)");
      add_store_flags(sub, o->store, o->no_store, s.reuse_store);
      sub.add_option("--verify-count", s.verify_count, "How many of the best placements --verify re-evaluates")
          ->check(WholeNumber(1, 100000))
          ->capture_default_str();
      return [o] { return run_search_spec(search_spec(*o), o->out, o->output); };
    },
    40);

}  // namespace
}  // namespace tensegrity::app
