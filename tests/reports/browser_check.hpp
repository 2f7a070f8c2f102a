// Runs tests/browser/report.test.mjs (node --test) on one report.
#pragma once

#include <string>
#include <vector>

namespace tensegrity::testing {

struct BrowserCheck {
  std::string report;
  std::vector<std::string> sections;
  int min_charts = 1;
  int min_players = 0;
  int min_views = 0;   // interactive 3-D views
  int max_height_px = 20000;  // the page's height at 1440 px wide (0: no limit)
  std::string screenshot;
};

bool chromium_available();
// Exit status of node (0: every check passed); its output goes to *log.
int run_browser_check(const BrowserCheck& check, std::string* log);

}  // namespace tensegrity::testing
