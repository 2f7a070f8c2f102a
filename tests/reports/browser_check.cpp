#include "browser_check.hpp"

#include "test_support.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace tensegrity::testing {

bool chromium_available() { return std::filesystem::exists("/usr/bin/chromium"); }

namespace {
std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

int run_browser_check(const BrowserCheck& check, std::string* log) {
  std::string sections;
  for (const auto& s : check.sections) {
    if (!sections.empty()) sections += ',';
    sections += s;
  }
  std::string log_file = check.report + ".browser.log";
  std::string cmd = "cd " + shell_quoted(source_dir()) + " && REPORT_HTML=" + shell_quoted(check.report) +
                    " EXPECT_SECTIONS=" + shell_quoted(sections) + " MIN_CHARTS=" + std::to_string(check.min_charts) +
                    " MIN_PLAYERS=" + std::to_string(check.min_players) +
                    " MIN_VIEWS=" + std::to_string(check.min_views) +
                    " MAX_HEIGHT=" + std::to_string(check.max_height_px) + " SCREENSHOT=" + shell_quoted(check.screenshot) +
                    " node --test tests/browser/report.test.mjs > " + shell_quoted(log_file) + " 2>&1";
  int status = std::system(cmd.c_str());
  if (log) {
    std::ifstream in(log_file);
    std::stringstream ss;
    ss << in.rdbuf();
    *log = ss.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace tensegrity::testing
