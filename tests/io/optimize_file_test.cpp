// optimize.json version 3: a record with every robust and certificate field
// survives the file (==), +infinity (a diverged loop) included; a version 2
// file written by the previous writer still reads; other versions do not.
#include "solver/io/json_file.hpp"
#include "solver/io/optimize_files.hpp"
#include "solver/model/model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

using namespace tensegrity;
namespace fs = std::filesystem;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

RatedPlacement rated(std::vector<std::string> labels, double c, std::vector<double> values) {
  RatedPlacement r;
  r.actuators = std::move(labels);
  r.criterion = c;
  r.nominal = 0.5 * c;
  r.distribution = {values.empty() ? 4 : static_cast<int>(values.size()), 1, kInf, kInf, 1.25, kInf, {{0.05, 1.3}, {0.95, kInf}}};
  r.values = std::move(values);
  return r;
}

SearchRecord full_record() {
  SearchRecord s;
  s.model = "m.json";
  s.model_name = "m";
  s.actuator_count = 2;
  s.candidates = {"n4", "n7", "n9"};
  s.search_space = 3;
  s.result.method = SearchMethod::GreedySwap;
  s.result.best = {"n4", "n9"};
  s.result.best_objective = 2.5;
  s.result.stop_reason = "local_optimum";
  s.settings.seed = 9;
  s.settings.evaluations = 0;
  s.settings.lazy = true;
  s.settings.method_requested = SearchMethod::Auto;
  s.settings.enumeration_limit = 2;
  RobustRecord r;
  r.criterion = "cvar:0.9";
  r.uncertainty.seed = 18446744073709551615ull;
  r.uncertainty.scenarios = 3;
  r.uncertainty.test_scenarios = 4;
  r.uncertainty.EA = Distribution{Distribution::Kind::Normal, 0.9, 1.1, 1.0, 0.03};
  r.uncertainty.prestress_groups = {{"cross", Distribution{Distribution::Kind::Uniform, 0.9, 1.1, 0.0, 0.0}}};
  r.uncertainty.rest_length_error_per_kind = true;
  r.uncertainty.rest_length_error_cables_m = Distribution{Distribution::Kind::Uniform, -0.001, 0.001, 0.0, 0.0};
  r.uncertainty.source = "u.json";
  ScenarioSummary ok;
  ok.index = 0, ok.seed = 123456789012345ull, ok.prestress_factor = 1.02, ok.damping_ratio = 0.021;
  ScenarioSummary bad = ok;
  bad.index = 1, bad.failure = "cable m3 slack", bad.slack_cables = {"m3"}, bad.damping_ratio.reset();
  r.training = {{ok, bad}, 0.75};
  r.test = {{ok}, 0.25};
  r.best_sets = {rated({"n4", "n9"}, 2.5, {}), rated({"n7", "n9"}, kInf, {})};
  r.nominal_search.method = SearchMethod::GreedySwap;
  r.nominal_search.best = {"n7", "n9"};
  r.nominal_search.best_objective = 2.0;
  r.nominal_set = rated({"n7", "n9"}, kInf, {1.5, kInf, 2.0});
  r.robust_set = rated({"n4", "n9"}, 3.0, {1.6, 2.1, 2.9});
  r.model_set = rated({"n4", "n7"}, 4.0, {3.0, 3.5, 4.0});
  r.robust_loss_under_nominal = 0.25, r.robust_loss_under_nominal_relative = 0.125;
  r.nominal_loss_under_robust = kInf, r.nominal_loss_under_robust_relative = kInf;
  r.statement = {2.5, "given", 4, 1, 1, 0.95, 0.9, 0.5, "P(eq. 40 > 2.5) <= 0.9 ..."};
  s.robust = r;
  s.certificate = CertificateRecord{"logdet", 12, 1e-9, {"n4", "n9"}, {"n4", "n7"}, -3.5, -3.0, 0.5, -3.1, 0.1,
                                    77, true, 0.01};
  s.certificate->ranking = CertificateRecord::Ranking{45, 0.25};
  return s;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("optimize_file_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

}  // namespace

TEST(OptimizeFile, RobustAndCertificateBlocksRoundTrip) {
  const SearchRecord s = full_record();
  const fs::path d = temp_dir("round");
  write_optimize_file(d.string(), s);
  const nlohmann::json j = read_json_file((d / "optimize.json").string());
  EXPECT_EQ(j["version"], 3);
  EXPECT_TRUE(j["robust"]["nominal_vs_robust"]["nominal_set"]["values"][1].is_null());  // +infinity is not JSON
  EXPECT_EQ(j["certificate"]["bound_is_on"], "the surrogate, not eq. 40");
  EXPECT_EQ(j["certificate"]["ranking"]["sets"], 45);
  EXPECT_EQ(j["settings"]["method_requested"], "auto");
  const SearchRecord back = read_optimize_file(d.string());
  EXPECT_TRUE(back.robust == s.robust);
  EXPECT_TRUE(back.certificate == s.certificate);
  EXPECT_TRUE(back == s);
  // Each block's change is seen (the comparison is not vacuous).
  SearchRecord t = s;
  t.robust->test.scenarios[0].seed += 1;
  EXPECT_FALSE(t == back);
  t = s;
  t.robust->uncertainty.EA->sd = 0.04;
  EXPECT_FALSE(t == back);
  t = s;
  t.certificate->ranking->spearman = 0.5;
  EXPECT_FALSE(t == back);
  // Without an enumeration there is no ranking, and none reads back.
  t = s;
  t.certificate->ranking.reset();
  write_optimize_file(d.string(), t);
  EXPECT_FALSE(read_json_file((d / "optimize.json").string())["certificate"].contains("ranking"));
  EXPECT_TRUE(read_optimize_file(d.string()) == t);
}

TEST(OptimizeFile, ABadRobustBlockIsRefusedNamingTheField) {
  nlohmann::json j = to_json(full_record());
  j["robust"]["uncertainty"]["EA"]["sd"] = -1;
  try {
    search_record_from_json(j, "o.json");
    FAIL() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.file(), "o.json");
    EXPECT_EQ(e.place(), "robust.uncertainty.EA.sd");
  }
  j = to_json(full_record());
  j["robust"]["scenarios"]["training"]["count"] = 5;
  EXPECT_THROW(search_record_from_json(j, "o.json"), ModelError);
  j = to_json(full_record());
  j["robust"]["nominal_vs_robust"]["statement"]["exceedances"] = 9;
  EXPECT_THROW(search_record_from_json(j, "o.json"), ModelError);  j = to_json(full_record());
  j["certificate"]["ranking"]["spearman"] = 1.5;  // no correlation is above 1
  try {
    search_record_from_json(j, "o.json");
    FAIL() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.place(), "certificate.ranking.spearman");
  }
}

TEST(OptimizeFile, AVersion2FileStillReadsAndVersion4DoesNot) {
  // Written by the version 2 writer (optimize --method greedy --compare on
  // the bundled tower without its uncertainty block).
  const std::string dir = std::string(TENSEGRITY_SOURCE_DIR) + "/tests/io/data/optimize_v2";
  const nlohmann::json j = read_json_file(dir + "/optimize.json");
  ASSERT_EQ(j["version"], 2);
  const SearchRecord r = read_optimize_file(dir);
  EXPECT_EQ(r.result.method, SearchMethod::Greedy);
  EXPECT_EQ(r.result.best, j["best_actuators"].get<std::vector<std::string>>());
  EXPECT_EQ(r.result.best_objective, j["best_objective"].get<double>());
  ASSERT_EQ(r.comparison.size(), j["comparison"].size());
  EXPECT_EQ(r.comparison[2].method, SearchMethod::Exhaustive);
  EXPECT_EQ(r.exhaustive_optimum(), j["global_optimum"]["objective"].get<double>());
  EXPECT_EQ(r.history.size(), j["history"].size());
  EXPECT_FALSE(r.robust);
  EXPECT_FALSE(r.certificate);
  EXPECT_FALSE(r.settings.method_requested);
  // Written again it is a version 3 file with the same record.
  const fs::path d = temp_dir("v2");
  write_optimize_file(d.string(), r);
  EXPECT_EQ(read_json_file((d / "optimize.json").string())["version"], 3);
  SearchRecord again = read_optimize_file(d.string());
  EXPECT_TRUE(again == r);
  nlohmann::json v4 = j;
  v4["version"] = 4;
  EXPECT_THROW(search_record_from_json(v4, "o.json"), ModelError);
}
