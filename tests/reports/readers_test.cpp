// Reading result.json / history.csv / optimize.json / model files and
// gathering folders into a report input.
#include "reports/collect.hpp"
#include "reports/html.hpp"
#include "reports/model_summary.hpp"
#include "reports/optimize_reader.hpp"
#include "reports/result_reader.hpp"
#include "solver/io/check_file.hpp"
#include "solver/model/model.hpp"
#include "synthetic_study.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

using namespace tensegrity;
using namespace tensegrity::reports;
using namespace tensegrity::testing;

namespace {

SyntheticStructure small() {
  SyntheticStructure s;
  s.name = "small <b>model</b>";
  s.fixed_ids = {1};
  s.free_ids = {2, 3};
  s.amplitude = {{2, 0.5}, {3, 1.5}};
  return s;
}

// Bad input: the message names the file and the place.
template <class F>
void expect_error_naming(F f, const std::string& file, const std::string& place) {
  try {
    f();
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(place), std::string::npos) << e.what();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(place), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(ResultReader, ReadsSummaryAndHistoryAsWritten) {
  ScratchDir dir;
  auto s = small();
  std::string model = write_model(dir.path(), s);
  write_case(dir / "c", model, s, {"c", "fmpc 3", {3}, 0.25, 900.0});
  CaseResult c = read_case((dir / "c").string(), true);
  EXPECT_EQ(c.label(), "fmpc 3");
  EXPECT_EQ(c.result.controller, Controller::Fmpc);
  EXPECT_TRUE(c.controlled());
  EXPECT_EQ(c.actuators(), std::vector<std::string>{"n3"});
  EXPECT_DOUBLE_EQ(c.saturation_N(), 900.0);
  EXPECT_EQ(c.result.steps, synthetic_steps());
  ASSERT_TRUE(c.history);
  ASSERT_EQ(c.history->rows(), synthetic_steps() + 1);
  const std::vector<double> u3 = c.node_displacement(3);
  ASSERT_EQ(u3.size(), static_cast<size_t>(synthetic_steps() + 1));
  for (int k : {0, 17, synthetic_steps()}) EXPECT_DOUBLE_EQ(u3[k], synthetic_u(1.5, 0.25, k * synthetic_dt()));
  // max |u| over the samples, recomputed here from the formula
  double mx = 0;
  for (int k = 0; k <= synthetic_steps(); ++k) mx = std::max(mx, std::abs(synthetic_u(1.5, 0.25, k * synthetic_dt())));
  EXPECT_DOUBLE_EQ(c.max_abs(3), mx);
  EXPECT_TRUE(std::isnan(c.max_abs(99)));
}

TEST(ResultReader, RejectsWrongFormatAndVersionNamingTheFile) {
  ScratchDir dir;
  auto s = small();
  write_case(dir / "c", write_model(dir.path(), s), s, {"c", "none", {}, 1.0});
  auto path = dir / "c" / "result.json";
  auto j = nlohmann::json::parse(read_text_file(path.string()));
  j["version"] = 1;  // the earlier format
  write_text(path, j.dump());
  expect_error_naming([&] { read_case((dir / "c").string(), false); }, path.string(), "version");
  j["version"] = 2;
  j["format"] = "something";
  write_text(path, j.dump());
  expect_error_naming([&] { read_case((dir / "c").string(), false); }, path.string(), "format");
  write_text(path, "{ not json");
  expect_error_naming([&] { read_case((dir / "c").string(), false); }, path.string(), "");
}

TEST(ResultReader, RejectsHistoryOfWrongLengthOrBadNumber) {
  ScratchDir dir;
  auto s = small();
  write_case(dir / "c", write_model(dir.path(), s), s, {"c", "none", {}, 1.0});
  auto hist = dir / "c" / "history.csv";
  std::string text = read_text_file(hist.string());
  write_text(hist, text.substr(0, text.rfind('\n', text.size() - 2) + 1));  // drop the last row
  expect_error_naming([&] { read_case((dir / "c").string(), true); }, hist.string(), "");
  std::string bad = text;
  bad.replace(bad.find('\n') + 1, 1, "x");
  write_text(hist, bad);
  expect_error_naming([&] { read_case((dir / "c").string(), true); }, hist.string(), "line 2");
}

TEST(OptimizeReader, ReadsHistoryAndBest) {
  ScratchDir dir;
  write_optimize(dir / "o", "m.json", "m", 4, 30, 60, {4, 11, 12, 18}, 22.5, 22.0);
  OptimizeResult o = read_optimize((dir / "o").string());
  EXPECT_EQ(o.method(), SearchMethod::Afsa);
  EXPECT_EQ(o.actuator_count, 4);
  EXPECT_EQ(o.fish(), 30);
  EXPECT_EQ(o.generations(), 60);
  EXPECT_EQ(o.best(), (std::vector<std::string>{"n4", "n11", "n12", "n18"}));
  EXPECT_DOUBLE_EQ(o.best_objective(), 22.5);
  EXPECT_DOUBLE_EQ(o.exhaustive_optimum(), 22.0);
  ASSERT_EQ(o.history.size(), 61u);
  EXPECT_EQ(o.history.back().step, 60);
}

TEST(ModelSummary, CountsFromTheFileAndKeepsProvenance) {
  ScratchDir dir;
  auto s = small();
  s.provenance = {{"reconstruction", {"a", "b"}}};
  ModelSummary m = summarize_model(write_model(dir.path(), s));
  ASSERT_TRUE(m.loaded) << m.error;
  EXPECT_EQ(m.name, s.name);
  EXPECT_EQ(m.nodes, 3);
  EXPECT_EQ(m.free_nodes, 2);
  EXPECT_EQ(m.supported_nodes, 1);
  EXPECT_EQ(m.struts, 1);
  EXPECT_EQ(m.cables, 1);
  EXPECT_EQ(m.provenance["reconstruction"][1], "b");
}

TEST(ModelSummary, AMissingFileIsReportedNotThrown) {
  ModelSummary m = summarize_model("/nonexistent/model.json");
  EXPECT_FALSE(m.loaded);
  EXPECT_FALSE(m.error.empty());
}

TEST(Collect, GroupsRunsByModelAndChoosesPlotDefaults) {
  ScratchDir dir;
  auto a = small();
  auto b = small();
  b.name = "other";
  std::string ma = write_model(dir / "a", a), mb = write_model(dir / "b", b);
  write_case(dir / "a" / "unc", ma, a, {"unc", "uncontrolled", {}, 1.0});
  write_case(dir / "a" / "f1", ma, a, {"f1", "fmpc 2", {2}, 0.5});
  write_case(dir / "a" / "f2", ma, a, {"f2", "fmpc 3", {3}, 0.3});
  write_case(dir / "b" / "unc", mb, b, {"unc", "uncontrolled", {}, 1.0});
  ReportInput in = collect_report({dir.path().string()});
  ASSERT_EQ(in.structures.size(), 2u);
  const auto& sa = in.structures[0].title == a.name ? in.structures[0] : in.structures[1];
  EXPECT_EQ(sa.cases.size(), 3u);
  // the FMPC case with the lowest objective is the one plotted
  ASSERT_GE(sa.primary_case, 0);
  EXPECT_EQ(sa.cases[sa.primary_case].label(), "fmpc 3");
  EXPECT_EQ(sa.plot_nodes, (std::vector<int>{2, 3}));
  EXPECT_NE(in.structures[0].key, in.structures[1].key);
}

TEST(Collect, ReadsAStudyWithRolesAndMetadata) {
  ScratchDir dir;
  write_synthetic_study(dir.path(), false);
  ReportInput in = collect_report({dir.path().string()});
  EXPECT_EQ(in.title, "Synthetic study");
  ASSERT_NE(in.by_role(kRoleStandardBeam), nullptr);
  ASSERT_NE(in.by_role(kRoleTower), nullptr);
  const auto* beam = in.by_role(kRoleStandardBeam);
  EXPECT_EQ(beam->cases.size(), 14u);
  EXPECT_EQ(beam->cases[beam->primary_case].actuators(), (std::vector<std::string>{"n28", "n31", "n32", "n33"}));
  EXPECT_EQ(beam->plot_nodes.size(), 8u);
  EXPECT_EQ(in.by_role(kRoleTower)->optimizations.size(), 6u);
  EXPECT_EQ(in.metadata["seeds"]["afsa"], 7);
}

TEST(Collect, AFolderWithoutResultsIsBadInput) {
  ScratchDir dir;
  EXPECT_THROW(collect_report({dir.path().string()}), ModelError);
  EXPECT_THROW(collect_report({(dir / "missing").string()}), ModelError);
}

TEST(Collect, UsesTheCheckProviderOnlyWhenNoCheckFile) {
  ScratchDir dir;
  auto s = small();
  std::string m = write_model(dir / "s", s);
  write_case(dir / "s" / "unc", m, s, {"unc", "uncontrolled", {}, 1.0});
  int calls = 0;
  CheckReportOptions co;
  co.form_finding = false;
  const CheckReport computed = check_model(load_model(m), co);
  auto provider = [&](const std::string&) {
    ++calls;
    CheckReport c = computed;
    c.model_name = "from the provider";
    return c;
  };
  ReportInput in = collect_report({dir.path().string()}, provider);
  EXPECT_EQ(calls, 1);
  ASSERT_TRUE(in.structures[0].check.has_value());
  EXPECT_EQ(in.structures[0].check->model_name, "from the provider");
  CheckReport saved = computed;  // as `check --json` writes it
  saved.model_name = "from check.json";
  write_check_file((dir / "s" / "check.json").string(), saved);
  in = collect_report({dir.path().string()}, provider);
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(*in.structures[0].check == saved);
  // A provider that fails says why, and the report goes on.
  fs::remove(dir / "s" / "check.json");
  in = collect_report({dir.path().string()}, [](const std::string&) -> CheckReport {
    throw std::runtime_error("no stiffness");
  });
  EXPECT_FALSE(in.structures[0].check.has_value());
  EXPECT_NE(in.structures[0].check_error.find("no stiffness"), std::string::npos);
}
