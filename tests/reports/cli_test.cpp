// The two commands end to end through the built CLI: `tensegrity report`
// on synthetic result folders, `tensegrity paper --quick` on the bundled
// models (then opened in chromium), and their bad-input exits.
#include "browser_check.hpp"
#include "study_checks.hpp"
#include "reports/collect.hpp"
#include "reports/headline.hpp"
#include "reports/html.hpp"
#include "reports/report_builder.hpp"
#include "solver/io/json_file.hpp"
#include "solver/io/optimize_files.hpp"
#include "solver/io/result_files.hpp"
#include "synthetic_study.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include <sys/wait.h>

using namespace tensegrity;
using namespace tensegrity::reports;
using namespace tensegrity::testing;

namespace {

// Exit status of the CLI with these arguments; output to `log`.
int cli(const std::string& args, const fs::path& log) {
  std::string cmd = std::string(TENSEGRITY_CLI) + " " + args + " > '" + log.string() + "' 2>&1";
  int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

TEST(ReportCommand, WritesAReportOfAnyResultFolders) {
  ScratchDir dir;
  write_synthetic_study(dir / "study", false);
  // the beams' folders without the study: a report of the user's own runs
  fs::path out = dir / "own.html";
  ASSERT_EQ(cli("report '" + (dir / "study" / "standard_beam").string() + "' '" +
                    (dir / "study" / "tower").string() + "' --no-checks --out '" + out.string() + "'",
                dir / "log"),
            0)
      << read_text_file((dir / "log").string());
  std::string html = read_text_file(out.string());
  EXPECT_NE(html.find("data-section=\"structure-synthetic-standard-beam\""), std::string::npos);
  EXPECT_NE(html.find("data-section=\"structure-synthetic-tower-optimization\""), std::string::npos);
  EXPECT_EQ(html.find("data-section=\"paper-tables\""), std::string::npos);  // no study, no roles
  // the study folder itself gives the paper tables
  ASSERT_EQ(cli("report '" + (dir / "study").string() + "' --no-checks --out '" + out.string() + "'", dir / "log"), 0);
  EXPECT_NE(read_text_file(out.string()).find("data-section=\"table-11\""), std::string::npos);
}

TEST(ReportCommand, BadInputExitsTwoNamingTheProblem) {
  ScratchDir dir;
  EXPECT_EQ(cli("report '" + (dir / "nothing").string() + "' --out '" + (dir / "r.html").string() + "'", dir / "log"), 2);
  EXPECT_NE(read_text_file((dir / "log").string()).find("not a folder"), std::string::npos);
  EXPECT_EQ(cli("report '" + dir.path().string() + "' --out '" + (dir / "r.html").string() + "'", dir / "log"), 2);
  // a broken result.json: the message names the file
  auto s = synthetic_tower();
  write_case(dir / "runs" / "c", write_model(dir / "runs", s), s, {"c", "none", {}, 1.0});
  write_text(dir / "runs" / "c" / "result.json", "{\"format\": \"tensegrity-result\"}");
  EXPECT_EQ(cli("report '" + (dir / "runs").string() + "' --out '" + (dir / "r.html").string() + "'", dir / "log"), 2);
  EXPECT_NE(read_text_file((dir / "log").string()).find("result.json"), std::string::npos);
  // a frame that is not a PNG: exit 2, the message names the frame
  write_synthetic_study(dir / "study", true);
  write_text(dir / "study" / "tower" / "uncontrolled" / "frames" / "frame_0002.png", "not a png");
  EXPECT_EQ(cli("report '" + (dir / "study").string() + "' --no-checks --out '" + (dir / "f.html").string() + "'",
                dir / "log"), 2);
  EXPECT_NE(read_text_file((dir / "log").string()).find("frame_0002.png"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "f.html"));
  EXPECT_FALSE(fs::exists(dir / "r.html"));
}

TEST(PaperCommand, RefusesAFolderItDidNotWrite) {
  ScratchDir dir;
  write_text(dir / "foreign" / "notes.txt", "mine");
  EXPECT_EQ(cli("paper --quick --models '" TENSEGRITY_SOURCE_DIR "/models' --out '" + (dir / "foreign").string() + "'", dir / "log"), 2);
  EXPECT_TRUE(fs::exists(dir / "foreign" / "notes.txt"));
  write_text(dir / "file", "x");
  EXPECT_EQ(cli("paper --quick --models '" TENSEGRITY_SOURCE_DIR "/models' --out '" + (dir / "file").string() + "'", dir / "log"), 2);
}

TEST(PaperCommand, QuickStudyRunsEveryCaseAndOpensCleanInChromium) {
  ScratchDir dir;
  fs::path out = dir / "paper";
  // --certify-beams: the beams' searches are rated against every placement too.
  ASSERT_EQ(cli("paper --quick --certify-beams --models '" TENSEGRITY_SOURCE_DIR "/models' --out '" + out.string() + "'",
                dir / "log"),
            0)
      << read_text_file((dir / "log").string());
  ASSERT_TRUE(fs::exists(out / "report.html"));
  ReportInput in = collect_report({out.string()});
  ASSERT_EQ(in.structures.size(), 3u);
  const StructureReport* beams[] = {in.by_role(kRoleStandardBeam), in.by_role(kRoleClusteredBeam)};
  for (const StructureReport* b : beams) {
    ASSERT_NE(b, nullptr);
    ASSERT_GE(b->uncontrolled_case(), 0);
    const int k = b->fmpc_case({28, 31, 32, 33});
    ASSERT_GE(k, 0);
    EXPECT_EQ(b->primary_case, k);
    for (const auto& p : table5_policies()) EXPECT_GE(b->fmpc_case(p), 0) << b->title;
    // The report's control rate (from two max displacements) against the
    // one the closed loop wrote, node by node.
    const auto& unc = b->cases[b->uncontrolled_case()];
    for (const auto& [id, n] : b->cases[k].result.nodes) {
      ASSERT_TRUE(n.control_rate && !std::isnan(*n.control_rate)) << id;
      EXPECT_NEAR(*n.control_rate, (unc.max_abs(id) - n.max_abs_m) / unc.max_abs(id), 1e-12) << id;
    }
    EXPECT_TRUE(b->check.has_value());
    // The beams' certified optimum (--certify-beams): no search below it,
    // and no FMPC run of the study with 4 actuators (Table 5's policies, the
    // AFSA best: simulate's code path, not the search's) below it either.
    const OptimizeResult* search = nullptr;
    for (const auto& o : b->optimizations)
      if (o.afsa()) search = &o;
    ASSERT_NE(search, nullptr) << b->title;
    const double optimum = search->exhaustive_optimum();
    ASSERT_TRUE(std::isfinite(optimum)) << b->title;
    EXPECT_EQ(search->search_space, 27405u);
    EXPECT_GE(search->best_objective(), optimum * (1 - 1e-12)) << b->title;
    int four = 0;
    for (const auto& c : b->cases) {
      if (c.actuators().size() != 4) continue;
      ++four;
      EXPECT_GE(c.objective(), optimum * (1 - 1e-9)) << b->title << " " << c.dir;
    }
    EXPECT_GE(four, 5) << b->title;
    ASSERT_TRUE(search->certificate && search->certificate->ranking) << b->title;
    EXPECT_EQ(search->certificate->ranking->sets, 27405);
  }
  // A paper case is `simulate` of the same spec: result.json field by field
  // (timings aside) and history.csv byte for byte.
  {
    const fs::path again = dir / "simulate";
    ASSERT_EQ(cli("simulate '" TENSEGRITY_SOURCE_DIR "/models/standard_beam.json' --actuators n28,n31,n32,n33 "
                  "--end-time 6 --quiet --out '" + again.string() + "'",
                  dir / "log_simulate"),
              0)
        << read_text_file((dir / "log_simulate").string());
    const fs::path paper_case = out / "standard_beam" / "fmpc_n28_n31_n32_n33";
    nlohmann::json a = read_json_file((paper_case / "result.json").string());
    nlohmann::json b = read_json_file((again / "result.json").string());
    for (auto* j : {&a, &b}) {
      j->erase("setup_time_s");
      j->erase("wall_time_s");
    }
    EXPECT_TRUE(a.contains("prestress"));
    EXPECT_EQ(a.dump(1), b.dump(1));
    EXPECT_EQ(read_text_file((paper_case / "history.csv").string()), read_text_file((again / "history.csv").string()));
  }
  const StructureReport* tower = in.by_role(kRoleTower);
  ASSERT_NE(tower, nullptr);
  for (int count = 3; count <= 7; ++count) {
    int o = tower->best_optimization(count);
    ASSERT_GE(o, 0) << count;
    const auto& opt = tower->optimizations[o];
    EXPECT_EQ(static_cast<int>(opt.best().size()), count);
    // The search's objective of its best placement equals the simulate run's
    // objective of the same placement (two code paths, same closed loop).
    int run = tower->fmpc_case(opt.best());
    ASSERT_GE(run, 0) << count;
    EXPECT_NEAR(tower->cases[run].objective(), opt.best_objective(), 1e-9 * opt.best_objective());
  }
  // Figure 7: no AFSA result beats the certified optimum over every placement.
  bool certified = false;
  for (const auto& o : tower->optimizations)
    if (std::isfinite(o.exhaustive_optimum())) {
      certified = true;
      for (const auto& p : o.history) EXPECT_GE(p.best_objective, o.exhaustive_optimum() * (1 - 1e-12));
    }
  EXPECT_TRUE(certified);
  EXPECT_TRUE(in.metadata["timings_s"].contains("optimize: Table 11"));
  // Under scatter: the robust search went through the study layer (not the
  // paper's own search code), yet rates the nominal model as Figure 7's
  // exhaustive search does: no set below the certified optimum, and the
  // certified set at exactly its value.
  const OptimizeResult* figure7 = nullptr;
  for (const auto& o : tower->optimizations)
    if (std::isfinite(o.exhaustive_optimum())) figure7 = &o;
  ASSERT_NE(figure7, nullptr);
  ASSERT_TRUE(figure7->certificate && figure7->certificate->ranking);  // every set rated
  EXPECT_GT(figure7->certificate->ranking->sets, 10000);
  EXPECT_LE(figure7->certificate->ranking->sets, 10626);
  const double optimum = figure7->exhaustive_optimum();
  int robust = 0;
  for (const auto& o : tower->optimizations) {
    if (!o.robust) continue;
    ++robust;
    EXPECT_EQ(o.robust->training.scenarios.size(), 16u);
    EXPECT_EQ(o.robust->test.scenarios.size(), 32u);
    EXPECT_GE(o.robust->nominal_set.nominal, optimum * (1 - 1e-9));
    if (o.robust->nominal_set.actuators == figure7->exhaustive_best())
      EXPECT_NEAR(o.robust->nominal_set.nominal, optimum, 1e-9 * optimum);
    EXPECT_TRUE(o.certificate.has_value());
  }
  EXPECT_EQ(robust, 1);
  // Sensitivity: the run at the study's own settings is the study's paper
  // FMPC case again (a second code path to the same closed loop); the other
  // horizons differ from it.
  for (const auto& st : in.structures) {
    const int k = st.fmpc_case(paper_actuators(st.paper_role, load_paper_tables(source_dir() + "/assets/paper-tables")));
    ASSERT_GE(k, 0) << st.title;
    const auto& study_case = st.cases[k].result;
    int same = 0, horizons = 0;
    for (const auto& r : st.sensitivity) {
      if (r.parameter != "prediction_horizon") continue;
      ++horizons;
      ASSERT_TRUE(r.run.result.fmpc && study_case.fmpc) << st.title;
      if (r.run.result.fmpc->prediction_horizon == study_case.fmpc->prediction_horizon) {
        ++same;
        EXPECT_DOUBLE_EQ(r.run.result.objective, study_case.objective) << st.title;
      } else {
        EXPECT_NE(r.run.result.objective, study_case.objective) << st.title << " " << r.run.dir;
      }
    }
    EXPECT_EQ(horizons, 5) << st.title;
    EXPECT_EQ(same, 1) << st.title;
  }
  // Verdict first: the headline, the findings and the linear model vs the
  // structure, each against the result files.
  expect_headlines_match_result_files(in);
  expect_findings_match_result_files(in);
  expect_plant_comparison_consistent(in, out);

  // Frames resolve the motion: at least 8 per period of the load (omega =
  // 2 rad/s, section 5) and, for the beams, of the first natural frequency
  // the checks give (the start-up transient shows that mode).
  for (const auto& st : in.structures) {
    ASSERT_EQ(st.animations.size(), 1u) << st.title;
    const FrameSet& f = st.animations.front();
    EXPECT_GE(f.fps, 8.0 * 2.0 / (2.0 * std::numbers::pi)) << st.title;
    if (st.paper_role != kRoleTower) {
      ASSERT_TRUE(st.check && !st.check->frequencies_hz.empty()) << st.title;
      const double f1 = st.check->frequencies_hz.front();
      EXPECT_GE(f.fps, 8.0 * f1) << st.title;
    }
    ASSERT_GE(f.times.size(), 2u);
    EXPECT_NEAR(f.times[1] - f.times[0], 1.0 / f.fps, 1e-9) << st.title;
    EXPECT_EQ(f.case_dirs.size(), 2u);
  }
  // Self-contained: every frame embedded, nothing linked, within the budget.
  const std::string html = read_text_file((out / "report.html").string());
  EXPECT_EQ(html.find("src=\"file:"), std::string::npos);
  EXPECT_EQ(html.find(".png\""), std::string::npos);
  EXPECT_LE(html.size(), kReportSizeBudgetBytes);
  EXPECT_NE(html.find("Uncontrolled (left) and FMPC, actuators at nodes 28, 31, 32, 33 (right)"), std::string::npos);
  EXPECT_NE(html.find("Robust placement (cvar:0.9, 4 actuators)"), std::string::npos);
  EXPECT_NE(html.find("surrogate orders placements against eq. 40 with Spearman"), std::string::npos);

  if (!chromium_available()) GTEST_SKIP() << "no /usr/bin/chromium: browser part skipped";
  BrowserCheck check;
  check.report = (out / "report.html").string();
  check.sections = {"summary", "structure-standard-tensegrity-cantilever-beam",
                    "structure-six-layer-clustered-tensegrity-tower-figures-8-9", "paper-tables",
                    "reconstruction-gap", "sensitivity", "table-4", "table-5", "table-8", "table-10", "table-11",
                    "metadata"};
  check.min_charts = 24;
  check.min_players = 3;
  check.min_views = 3;
  check.screenshot = (dir / "paper.png").string();
  std::string log;
  EXPECT_EQ(run_browser_check(check, &log), 0) << log;
}

