// The report in a real headless browser: tests/browser/report.test.mjs run by
// node's test runner on a report of the synthetic study. Skipped (with the
// reason) only when Debian's chromium is not installed.
#include "browser_check.hpp"
#include "reports/collect.hpp"
#include "reports/report_builder.hpp"
#include "synthetic_study.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

using namespace tensegrity::reports;
using namespace tensegrity::testing;

TEST(BrowserReport, SyntheticStudyOpensCleanInChromium) {
  if (!chromium_available()) GTEST_SKIP() << "no /usr/bin/chromium (apt-get install chromium)";
  ScratchDir dir;
  write_synthetic_study(dir / "study", true);
  ReportInput in = collect_report({(dir / "study").string()});
  write_report(in, load_assets(source_dir()), (dir / "report.html").string());
  BrowserCheck check;
  check.report = (dir / "report.html").string();
  check.sections = {"summary", "structure-synthetic-standard-beam", "structure-synthetic-tower-optimization",
                    "structure-synthetic-tower-frames", "structure-synthetic-tower-view3d",
                    "structure-synthetic-tower-figures-8-9", "paper-tables", "reconstruction-gap", "table-4",
                    "table-5", "table-8", "table-10", "table-11", "metadata"};
  check.min_charts = 38;
  check.min_players = 3;
  check.min_views = 3;
  check.screenshot = (dir / "report.png").string();
  std::string log;
  EXPECT_EQ(run_browser_check(check, &log), 0) << log;
  EXPECT_TRUE(std::filesystem::exists(check.screenshot));
}
