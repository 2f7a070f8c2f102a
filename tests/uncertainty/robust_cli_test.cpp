// `tensegrity optimize --robust` (and `run` of its spec), --method auto and
// greedy-swap, the certificate block: against independent recomputation on
// a small structure (a plain loop over every set, the scenario banks built
// here, the binomial bound), zero scatter against the nominal search, and the
// same record whatever the thread count.
#include "common/cli_run.hpp"
#include "solver/io/json_file.hpp"
#include "solver/io/optimize_files.hpp"
#include "solver/mechanics/prestress_state.hpp"
#include "solver/placement/placement_problem.hpp"
#include "solver/uncertainty/robust.hpp"
#include "uncertainty/fixtures.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace tensegrity;
using tensegrity::testing::braced_column;
using tensegrity::testing::full_uncertainty;
using tensegrity::testing::run_cli;
using tensegrity::testing::scratch_path;
namespace fs = std::filesystem;

namespace {

struct Files {
  fs::path dir, model, bare, zero;
  Files() {
    dir = scratch_path("robust_cli", "files");
    fs::create_directories(dir);
    model = dir / "column.json";
    nlohmann::json j = braced_column();
    j["uncertainty"] = full_uncertainty();
    std::ofstream(model) << j.dump();
    bare = dir / "bare.json";
    std::ofstream(bare) << braced_column().dump();
    zero = dir / "zero.json";  // an uncertainty file whose quantities do not scatter
    const nlohmann::json fixed = {{"distribution", "uniform"}, {"min", 1.0}, {"max", 1.0}};
    std::ofstream(zero) << nlohmann::json{{"uncertainty", {{"EA", fixed}, {"mass", fixed}, {"load_amplitude", fixed}}}}
                               .dump();
  }
  ~Files() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string out(const std::string& name) const { return (dir / name).string(); }
};

const Files& files() {
  static const Files f;
  return f;
}

// The record without what depends on the clock or the thread count.
SearchRecord timeless(SearchRecord r) {
  r.settings.threads = 0;
  r.settings.plant_setup_s = 0.0;
  r.result.wall_time_s = 0.0;
  for (auto& h : r.history) h.elapsed_s = 0.0;
  for (auto& c : r.comparison) c.wall_time_s = 0.0;
  if (r.robust) {
    r.robust->training.build_s = r.robust->test.build_s = 0.0;
    r.robust->nominal_search.wall_time_s = 0.0;
  }
  if (r.certificate) r.certificate->wall_time_s = 0.0;
  return r;
}

}  // namespace

TEST(RobustCommand, WritesTheRobustBlockAgainstARecomputation) {
  const auto& f = files();
  const std::string out = f.out("cvar");
  const auto r = run_cli("optimize " + f.model.string() +
                         " --count 2 --method exhaustive --robust cvar:0.8 --scenarios 6 --test-scenarios 10 "
                         "--threads 2 --out " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("with confidence 0.95 from 10 test scenarios"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("a bound on the surrogate, not on eq. 40"), std::string::npos) << r.out;
  const SearchRecord rec = read_optimize_file(out);
  ASSERT_TRUE(rec.robust.has_value());
  const RobustRecord& rb = *rec.robust;
  EXPECT_EQ(rb.criterion, "cvar:0.8");
  EXPECT_EQ(rb.training.scenarios.size(), 6u);
  EXPECT_EQ(rb.test.scenarios.size(), 10u);
  EXPECT_EQ(rb.uncertainty.scenarios, 6);
  EXPECT_EQ(rb.uncertainty.seed, 7u);
  // The scenarios and both problems rebuilt here, every set rated by a plain loop.
  const Model model = load_model(f.model.string());
  for (const auto& s : rb.training.scenarios)
    EXPECT_EQ(s.seed, uncertainty::scenario_seed(*model.uncertainty, uncertainty::ScenarioSet::Training, s.index));
  for (const auto& s : rb.test.scenarios)
    EXPECT_EQ(s.seed, uncertainty::scenario_seed(*model.uncertainty, uncertainty::ScenarioSet::Test, s.index));
  const PlacementProblem nominal(prestress_state(model, model.analysis.prestress).model, {});
  uncertainty::ScenarioOptions so;
  so.problem = problem_options(model);
  so.prestress = model.analysis.prestress;
  const uncertainty::ScenarioBank training(model, *model.uncertainty, uncertainty::ScenarioSet::Training, 6, so);
  const uncertainty::Criterion c = uncertainty::parse_criterion("cvar:0.8");
  const int n = nominal.candidate_count();
  double low = 1e300, robust_low = 1e300;
  placement::Placement best, robust_best;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const double v = nominal({a, b}), w = uncertainty::criterion_value(c, training.values({a, b}));
      if (v < low) low = v, best = {a, b};
      if (w < robust_low) robust_low = w, robust_best = {a, b};
    }
  EXPECT_EQ(rb.nominal_search.best_objective, low);
  EXPECT_EQ(rb.nominal_set.actuators, nominal.labels(best));
  EXPECT_EQ(rec.result.best, nominal.labels(robust_best));
  EXPECT_EQ(rec.result.best_objective, robust_low);
  // The best sets in order, the first being the search's.
  ASSERT_EQ(rb.best_sets.size(), 5u);
  EXPECT_EQ(rb.best_sets[0].actuators, rec.result.best);
  EXPECT_EQ(rb.best_sets[0].criterion, rec.result.best_objective);
  for (size_t k = 1; k < rb.best_sets.size(); ++k) EXPECT_GE(rb.best_sets[k].criterion, rb.best_sets[k - 1].criterion);
  EXPECT_EQ(rb.robust_set.actuators, rec.result.best);
  EXPECT_DOUBLE_EQ(rb.robust_loss_under_nominal, rb.robust_set.nominal - rb.nominal_set.nominal);
  EXPECT_DOUBLE_EQ(rb.nominal_loss_under_robust, rb.nominal_set.criterion - rb.robust_set.criterion);
  EXPECT_GE(rb.robust_loss_under_nominal, 0.0);  // the nominal set is the nominal optimum
  EXPECT_EQ(rb.robust_set.values.size(), static_cast<size_t>(rb.test.valid_count()));
  EXPECT_EQ(rb.statement.scenarios, 10);
  int over = 0;
  for (double v : rb.robust_set.values) over += v > rb.statement.tau ? 1 : 0;
  EXPECT_EQ(rb.statement.exceedances, over);
  EXPECT_DOUBLE_EQ(rb.statement.upper,
                   uncertainty::clopper_pearson_upper(10, rb.statement.exceedances + rb.statement.invalid, 0.95));
  // The model has no actuators of its own: no third set.
  EXPECT_FALSE(rb.model_set.has_value());
  // The certificate: the bound never below the chosen set's surrogate.
  ASSERT_TRUE(rec.certificate.has_value());
  EXPECT_EQ(rec.certificate->surrogate, "logdet");
  EXPECT_GE(rec.certificate->bound, rec.certificate->chosen_value);
  EXPECT_EQ(rec.certificate->chosen, rec.result.best);
}

TEST(RobustCommand, TheStatementFollowsTau) {
  const auto& f = files();
  std::string text[2];
  int exceed[2];
  const char* taus[] = {"0", "1e9"};
  for (int k = 0; k < 2; ++k) {
    const std::string out = f.out(std::string("tau") + taus[k]);
    const auto r = run_cli("optimize " + f.model.string() + " --count 1 --method exhaustive --robust mean --scenarios 3 "
                           "--test-scenarios 8 --surrogate off --quiet --tau " + taus[k] + " --out " + out);
    ASSERT_EQ(r.status, 0) << r.out;
    const SearchRecord rec = read_optimize_file(out);
    text[k] = rec.robust->statement.text;
    exceed[k] = rec.robust->statement.exceedances + rec.robust->statement.invalid;
    EXPECT_FALSE(rec.certificate.has_value());
  }
  EXPECT_EQ(exceed[0], 8);  // every eq. 40 is above 0
  EXPECT_EQ(exceed[1], 0);
  EXPECT_NE(text[0].find("P(eq. 40 > 0) <= 1 "), std::string::npos) << text[0];
  EXPECT_NE(text[1].find("P(eq. 40 > 1e+09) <= "), std::string::npos) << text[1];
}

TEST(RobustCommand, ZeroScatterGivesTheNominalSearch) {
  const auto& f = files();
  for (const char* method : {"exhaustive", "greedy-swap", "greedy", "afsa"}) {
    const std::string out = f.out(std::string("zero_") + method);
    const auto r = run_cli("optimize " + f.bare.string() + " --count 3 --method " + method +
                           " --fish 6 --generations 4 --robust worst --uncertainty " + f.zero.string() +
                           " --scenarios 4 --test-scenarios 4 --surrogate off --quiet --out " + out);
    ASSERT_EQ(r.status, 0) << r.out;
    const SearchRecord rec = read_optimize_file(out);
    ASSERT_TRUE(rec.robust.has_value());
    EXPECT_EQ(rec.result.best_objective, rec.robust->nominal_search.best_objective) << method;
    EXPECT_EQ(rec.result.best, rec.robust->nominal_search.best) << method;
    EXPECT_EQ(rec.result.evaluations, rec.robust->nominal_search.evaluations) << method;
    EXPECT_EQ(rec.robust->nominal_loss_under_robust, 0.0) << method;
    EXPECT_EQ(rec.robust->uncertainty.source, f.zero.string());
  }
}

TEST(RobustCommand, SameRecordWithOneAndTwoThreads) {
  const auto& f = files();
  SearchRecord runs[2];
  for (int t = 1; t <= 2; ++t) {
    const std::string out = f.out("threads" + std::to_string(t));
    const auto r = run_cli("optimize " + f.model.string() + " --count 3 --method greedy-swap --robust cvar:0.5"
                           " --scenarios 5 --test-scenarios 6 --compare --fish 5 --generations 3 --quiet --threads " +
                           std::to_string(t) + " --out " + out);
    ASSERT_EQ(r.status, 0) << r.out;
    runs[t - 1] = timeless(read_optimize_file(out));
  }
  EXPECT_TRUE(runs[0].robust == runs[1].robust);
  EXPECT_TRUE(runs[0] == runs[1]);
  EXPECT_EQ(runs[0].result.stop_reason, "local_optimum");
}

TEST(RobustCommand, AutoEnumeratesWhileItCanAndSwapsAbove) {
  const auto& f = files();
  auto method_of = [&](const std::string& model, const std::string& extra, const std::string& name) {
    const std::string out = f.out(name);
    const auto r = run_cli("optimize " + model + " --count 2 --method auto --surrogate off --quiet " + extra +
                           " --out " + out);
    EXPECT_EQ(r.status, 0) << r.out;
    const SearchRecord rec = read_optimize_file(out);
    EXPECT_EQ(rec.settings.method_requested, SearchMethod::Auto);
    return rec.result.method;
  };
  // C(12, 2) = 66 placements.
  EXPECT_EQ(method_of(f.bare.string(), "", "auto_small"), SearchMethod::Exhaustive);
  EXPECT_EQ(method_of(f.bare.string(), "--enumeration-limit 66", "auto_66"), SearchMethod::Exhaustive);
  EXPECT_EQ(method_of(f.bare.string(), "--enumeration-limit 65", "auto_65"), SearchMethod::GreedySwap);
  // Robust: 66 placements x 4 scenarios each = 264 runs.
  const std::string robust = "--robust mean --scenarios 4 --test-scenarios 4 ";
  EXPECT_EQ(method_of(f.model.string(), robust + "--enumeration-limit 264", "auto_r264"), SearchMethod::Exhaustive);
  EXPECT_EQ(method_of(f.model.string(), robust + "--enumeration-limit 263", "auto_r263"), SearchMethod::GreedySwap);
}

TEST(RobustCommand, ItsSpecRunsAgainToTheSameRecord) {
  const auto& f = files();
  const std::string out = f.out("spec_a"), again = f.out("spec_b");
  auto r = run_cli("optimize " + f.model.string() + " --count 2 --method greedy-swap --robust worst --scenarios 3 "
                   "--test-scenarios 5 --uncertainty-seed 11 --tau 5 --confidence 0.9 --surrogate trace --quiet "
                   "--out " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  r = run_cli("run " + out + "/spec.json --quiet --out " + again);
  ASSERT_EQ(r.status, 0) << r.out;
  const SearchRecord a = timeless(read_optimize_file(out)), b = timeless(read_optimize_file(again));
  EXPECT_TRUE(a == b);
  EXPECT_EQ(a.robust->uncertainty.seed, 11u);
  EXPECT_EQ(a.robust->statement.tau, 5.0);
  EXPECT_EQ(a.robust->statement.confidence, 0.9);
  EXPECT_EQ(a.certificate->surrogate, "trace");
}

TEST(RobustCommand, TheJsonSummarySaysTheRobustPart) {
  const auto& f = files();
  const auto r = run_cli("optimize " + f.model.string() + " --count 1 --method exhaustive --robust mean --scenarios 3 "
                         "--test-scenarios 4 --json --quiet --out " + f.out("json"));
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  const SearchRecord rec = read_optimize_file(f.out("json"));
  EXPECT_EQ(j["robust"]["criterion"], "mean");
  EXPECT_EQ(j["robust"]["robust_set"]["actuators"], rec.robust->robust_set.actuators);
  EXPECT_EQ(j["robust"]["statement"]["text"], rec.robust->statement.text);
  EXPECT_EQ(j["certificate"]["bound"], rec.certificate->bound);
  EXPECT_EQ(j["spec"]["robust"], "mean");
}

TEST(RobustCommand, BadInputExitsTwoNamingTheField) {
  const auto& f = files();
  const std::string model = f.model.string(), out = " --out " + f.out("bad");
  const fs::path bad_block = f.dir / "bad_block.json";
  std::ofstream(bad_block)
      << R"({"uncertainty": {"EA": {"distribution": "normal", "mean": 1, "sd": -0.1, "min": 0.9, "max": 1.1}}})";
  const std::pair<std::string, std::string> cases[] = {
      {"--robust mean --scenarios 0", "--scenarios"},
      {"--robust mean --scenarios 100001", "--scenarios"},
      {"--robust mean --test-scenarios 0", "--test-scenarios"},
      {"--robust median", "--robust"},
      {"--robust cvar:1", "--robust"},
      {"--scenarios 5", "--scenarios"},
      {"--tau 3", "--tau"},
      {"--robust mean --confidence 1", "--confidence"},
      {"--robust mean --uncertainty " + bad_block.string(), "uncertainty.EA.sd"},
      {"--robust mean --uncertainty " + (f.dir / "missing.json").string(), "missing.json"},
      {"--surrogate det", "--surrogate"},
      {"--method greedy-swap --evaluations 3", "--evaluations"},
  };
  for (const auto& [flags, field] : cases) {
    const auto r = run_cli("optimize " + model + " --count 2 " + flags + out);
    EXPECT_EQ(r.status, 2) << flags << ": " << r.out;
    EXPECT_NE(r.out.find(field), std::string::npos) << flags << ": " << r.out;
  }
  const auto r = run_cli("optimize " + f.bare.string() + " --count 2 --robust mean" + out);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("no \"uncertainty\" block"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(fs::path(f.out("bad")) / "optimize.json"));
}

TEST(RobustCommand, AnEnumerationRanksTheSurrogateAgainstEqForty) {
  const auto& f = files();
  const std::string base = "optimize " + f.bare.string() + " --count 2 --quiet --out ";
  auto r = run_cli(base + f.out("rank_exhaustive") + " --method exhaustive");
  ASSERT_EQ(r.status, 0) << r.out;
  const SearchRecord e = read_optimize_file(f.out("rank_exhaustive"));
  ASSERT_TRUE(e.certificate && e.certificate->ranking);
  // Every set of the enumeration has a finite eq. 40 on this stable column.
  EXPECT_EQ(static_cast<std::uint64_t>(e.certificate->ranking->sets), e.search_space);
  EXPECT_LE(std::abs(e.certificate->ranking->spearman), 1.0);
  // A search that saw only some sets ranks nothing; with an exhaustive
  // comparison it ranks the same sets the same way.
  r = run_cli(base + f.out("rank_greedy") + " --method greedy");
  ASSERT_EQ(r.status, 0) << r.out;
  const SearchRecord g = read_optimize_file(f.out("rank_greedy"));
  ASSERT_TRUE(g.certificate);
  EXPECT_FALSE(g.certificate->ranking);
  r = run_cli(base + f.out("rank_compare") + " --method greedy --compare");
  ASSERT_EQ(r.status, 0) << r.out;
  const SearchRecord c = read_optimize_file(f.out("rank_compare"));
  ASSERT_TRUE(c.certificate && c.certificate->ranking);
  EXPECT_EQ(c.certificate->ranking->sets, e.certificate->ranking->sets);
  EXPECT_DOUBLE_EQ(c.certificate->ranking->spearman, e.certificate->ranking->spearman);
}
