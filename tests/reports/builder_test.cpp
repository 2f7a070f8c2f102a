// The HTML report as a document: sections, charts and their data, escaping
// of model strings, the inline assets, a clear failure without uPlot.
#include "reports/collect.hpp"
#include "reports/html.hpp"
#include "reports/report_builder.hpp"
#include "synthetic_study.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <regex>

using namespace tensegrity::reports;
using namespace tensegrity::testing;

namespace {
std::string build_study(ScratchDir& dir, bool frames) {
  write_synthetic_study(dir / "study", frames);
  ReportInput in = collect_report({(dir / "study").string()});
  ReportAssets assets = load_assets(source_dir());
  write_report(in, assets, (dir / "report.html").string());
  return read_text_file((dir / "report.html").string());
}
}  // namespace

TEST(ReportBuilder, HasEverySectionTheIssueAsksFor) {
  ScratchDir dir;
  std::string html = build_study(dir, true);
  for (const char* id : {"summary", "structure-synthetic-standard-beam", "structure-synthetic-clustered-beam",
                         "structure-synthetic-tower", "structure-synthetic-standard-beam-model",
                         "structure-synthetic-standard-beam-check", "structure-synthetic-standard-beam-histories",
                         "structure-synthetic-standard-beam-frames", "structure-synthetic-tower-optimization",
                         "structure-synthetic-tower-figures-8-9", "reconstruction-gap",
                         "paper-tables", "table-4", "table-5", "table-8", "table-10", "table-11", "metadata"})
    EXPECT_NE(html.find(std::string("data-section=\"") + id + "\""), std::string::npos) << id;
  EXPECT_NE(html.find("Table 4:"), std::string::npos);
  EXPECT_NE(html.find("Table 10:"), std::string::npos);
  EXPECT_NE(html.find("Content-Security-Policy"), std::string::npos);
}

TEST(ReportBuilder, EveryChartHasItsDataAndHistoriesMatchTheFiles) {
  ScratchDir dir;
  std::string html = build_study(dir, false);
  nlohmann::json data = report_data(html);
  std::regex chart_div("class=\"chart\" id=\"[^\"]+\" data-chart=\"([^\"]+)\"");
  size_t divs = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), chart_div); it != std::sregex_iterator(); ++it) {
    ++divs;
    EXPECT_TRUE(data["charts"].contains((*it)[1].str())) << (*it)[1];
  }
  EXPECT_EQ(divs, data["charts"].size());
  // beams: 8 nodes + forces + two Figure-5 charts each; tower: 4 nodes + forces
  // + 6 convergence charts + Figure 8 (our AFSA's one stage; none of the
  // paper's stages is run) + Figure 9 (3 nodes); Table 11 chart
  EXPECT_EQ(divs, 2 * (8 + 1 + 2) + (4 + 1 + 6 + 1 + 3) + 1u);
  bool found = false;
  for (const auto& [id, c] : data["charts"].items()) {
    // the title names the node and the cases in words
    if (c["title"] != "Node 10: uncontrolled and FMPC, actuators at nodes 28, 31, 32, 33" || found) continue;
    found = true;
    ASSERT_EQ(c["series"].size(), 2u);
    const auto& unc = c["series"][0]["values"];
    ASSERT_EQ(unc.size(), static_cast<size_t>(synthetic_steps() + 1));
    for (int k : {5, 100, synthetic_steps()})
      EXPECT_NEAR(unc[k].get<double>(), synthetic_u(0.5, 1.0, k * synthetic_dt()), 1e-6);
    EXPECT_NEAR(c["series"][1]["values"][100].get<double>(),
                synthetic_u(0.5, synthetic_fmpc_scale(), 100 * synthetic_dt()), 1e-6);
    EXPECT_EQ(c["x_label"], "time t (s)");
  }
  EXPECT_TRUE(found);
}

TEST(ReportBuilder, SaturationLimitIsDrawnOnTheForceChart) {
  ScratchDir dir;
  nlohmann::json data = report_data(build_study(dir, false));
  bool found = false;
  for (const auto& [id, c] : data["charts"].items()) {
    if (c["y_label"] != "actuator force (N)" || c["series"].size() != 6) continue;
    found = true;  // four actuators + two limit lines at +/- 20000 N
    EXPECT_EQ(c["series"][4]["values"][0], 20000.0);
    EXPECT_EQ(c["series"][5]["values"][0], -20000.0);
  }
  EXPECT_TRUE(found);
}

TEST(ReportBuilder, EscapesEveryStringFromTheModelFile) {
  ScratchDir dir;
  SyntheticStructure s;
  s.name = "<script>alert('name')</script>";
  s.description = "desc <img src=x onerror=alert(1)>";
  s.provenance = {{"source", "</script><script>alert(2)</script>"}, {"<key>", {"a & b"}}};
  s.fixed_ids = {1};
  s.free_ids = {2};
  s.amplitude = {{2, 1.0}};
  std::string model = write_model(dir / "runs", s);
  write_case(dir / "runs" / "unc", model, s, {"unc", "label <i>x</i>", {}, 1.0});
  ReportInput in = collect_report({(dir / "runs").string()});
  std::string html = build_report_html(in, load_assets(source_dir()));
  EXPECT_EQ(html.find("<script>alert"), std::string::npos);
  EXPECT_EQ(html.find("<img src=x"), std::string::npos);
  EXPECT_EQ(html.find("<key>"), std::string::npos);
  EXPECT_EQ(html.find("<i>x</i>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(&#39;name&#39;)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(html.find("a &amp; b"), std::string::npos);
  // the only script elements are the data block and the report's own:
  // uPlot, report.js, three.js and view3d.js (the 3-D view of the run)
  EXPECT_EQ(count_of(html, "<script"), 5u);
  // a report of separate runs has no paper tables
  EXPECT_EQ(html.find("data-section=\"paper-tables\""), std::string::npos);
}

TEST(ReportBuilder, InlinesUplotAndFramesSoTheFileStandsAlone) {
  ScratchDir dir;
  std::string html = build_study(dir, true);
  EXPECT_NE(html.find("uPlot"), std::string::npos);
  EXPECT_NE(html.find("data:image/webp;base64,"), std::string::npos);
  EXPECT_EQ(html.find("src=\"file:"), std::string::npos);
  nlohmann::json data = report_data(html);
  ASSERT_EQ(data["players"].size(), 3u);  // the uncontrolled case of each structure has frames
  for (const auto& [id, p] : data["players"].items()) {
    EXPECT_EQ(p["frames"].size(), 6u);
    EXPECT_DOUBLE_EQ(p["times"].back().get<double>(), synthetic_steps() * synthetic_dt());
  }
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos);
}

TEST(ReportBuilder, MissingUplotFailsNamingTheNpmCommand) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "assets");
  try {
    load_assets(dir.path().string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("npm ci"), std::string::npos) << e.what();
  }
}

TEST(ReportBuilder, LinkedFramesAreRelativeUrlsThatResolveBesideTheReport) {
  ScratchDir dir;
  write_synthetic_study(dir / "my study", true);  // a space in the path
  ReportInput in = collect_report({(dir / "my study").string()});
  BuildOptions o;
  o.frames = BuildOptions::Frames::Link;
  write_report(in, load_assets(source_dir()), (dir / "report.html").string(), o);
  nlohmann::json data = report_data(read_text_file((dir / "report.html").string()));
  ASSERT_FALSE(data["players"].empty());
  for (const auto& [id, p] : data["players"].items())
    for (const auto& f : p["frames"]) {
      std::string url = f.get<std::string>();
      EXPECT_EQ(url.rfind("my%20study/", 0), 0u) << url;
      std::string path = "my study/" + url.substr(std::string("my%20study/").size());
      EXPECT_TRUE(std::filesystem::exists(dir / path)) << url;
    }
  EXPECT_EQ(relative_url("/a/b c/d#e.png", "/a"), "b%20c/d%23e.png");
}
