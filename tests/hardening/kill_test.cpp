// kill -9 at random moments of simulate, optimize, render, report and paper:
// the final names hold the previous complete output or none (parsed in full:
// JSON, CSV, PNG headers, HTML), never a truncated file or a mix of two runs;
// the next run removes the killed run's temporaries and succeeds.
#include "hardening_support.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <random>
#include <regex>
#include <set>
#include <thread>

extern char** environ;

using namespace tensegrity;
using namespace tensegrity::hardening;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

// Starts the CLI with `args` (output to /dev/null), kills it with SIGKILL
// after `delay` unless it ended first; returns true if it was killed.
bool run_and_kill(const std::vector<std::string>& args, std::chrono::milliseconds delay) {
  std::vector<char*> argv;
  std::string cli = TENSEGRITY_CLI;
  argv.push_back(cli.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&io, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, cli.c_str(), &io, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&io);
  if (spawned != 0) {
    ADD_FAILURE() << "cannot start " << cli;
    return false;
  }
  const auto deadline = Clock::now() + delay;
  int status = 0;
  while (Clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;  // ended by itself
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return WIFSIGNALED(status);
}

// Seconds a complete run takes (it also leaves a complete output).
double timed_run(const std::vector<std::string>& args, const TempDir& dir) {
  std::string line;
  for (const auto& a : args) line += " '" + a + "'";
  const auto t0 = Clock::now();
  const CliRun r = cli(line, dir.path);
  EXPECT_EQ(r.status, 0) << line << "\n" << r.err;
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Kill moments spread over a run of `seconds`, jittered by a fixed seed: early,
// mid-way and in the writing at the end.
std::vector<std::chrono::milliseconds> moments(double seconds, unsigned seed, int count = 6) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(0.9, 1.1);
  std::vector<std::chrono::milliseconds> out;
  for (int i = 0; i < count; ++i) {
    const double fraction = count == 1 ? 0.5 : 0.05 + 0.97 * i / (count - 1);
    out.emplace_back(static_cast<long>(1000.0 * seconds * std::min(fraction * jitter(rng), 1.0)));
  }
  return out;
}

// Names left by a killed run: "<name>.tmp.<pid>..." or "<name>.old.<pid>...".
bool is_temporary(const std::string& name) { return std::regex_search(name, std::regex(R"(\.(tmp|old)\.\d+)")); }

int temporaries_under(const fs::path& dir) {
  int n = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) n += is_temporary(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(dir.parent_path())) n += is_temporary(e.path().filename().string());
  return n;
}

// Rows of a complete history.csv: every row has the header's column count
// and only numbers (a cut row fails).
int history_rows(const fs::path& csv) {
  std::istringstream in(slurp(csv));
  std::string line;
  EXPECT_TRUE(std::getline(in, line)) << csv;
  const size_t columns = std::count(line.begin(), line.end(), ',') + 1;
  int rows = 0;
  while (std::getline(in, line)) {
    EXPECT_EQ(static_cast<size_t>(std::count(line.begin(), line.end(), ',') + 1), columns) << csv << " row " << rows;
    EXPECT_EQ(line.find_first_not_of("0123456789.eE+-,"), std::string::npos) << csv << " row " << rows;
    ++rows;
  }
  EXPECT_FALSE(slurp(csv).empty() || slurp(csv).back() != '\n') << csv << " does not end with a line break";
  return rows;
}

// Width and height from a PNG's signature and IHDR chunk; {0, 0} if it is not one.
std::pair<int, int> png_size(const fs::path& file) {
  const std::string b = slurp(file);
  static const std::string signature("\x89PNG\r\n\x1a\n", 8);
  if (b.size() < 33 || b.compare(0, 8, signature) != 0 || b.compare(12, 4, "IHDR") != 0) return {0, 0};
  const auto be32 = [&](size_t at) {
    return (static_cast<unsigned char>(b[at]) << 24) | (static_cast<unsigned char>(b[at + 1]) << 16) |
           (static_cast<unsigned char>(b[at + 2]) << 8) | static_cast<unsigned char>(b[at + 3]);
  };
  // A complete file ends with the IEND chunk.
  if (b.compare(b.size() - 8, 4, "IEND") != 0) return {0, 0};
  return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

bool complete_html(const fs::path& file) {
  const std::string s = slurp(file);
  return s.rfind("<!DOCTYPE html>", 0) == 0 && s.find("</html>") != std::string::npos &&
         s.find_last_not_of(" \n") == s.find("</html>") + 6;
}

}  // namespace

TEST(KillNine, SimulateLeavesTheEarlierResultOrNoneNeverAMix) {
  TempDir dir("kill_simulate");
  const std::string tower = source_path("models/clustered_tower.json"), out = (dir / "run").string();
  const auto args = [&](const char* end) {
    return std::vector<std::string>{"simulate", tower, "--end-time", end, "--out", out};
  };
  timed_run(args("100"), dir);  // the earlier output: 5000 steps
  const double seconds = timed_run(args("150"), dir) * 1.05;
  timed_run(args("100"), dir);
  int killed = 0;
  for (const auto delay : moments(seconds, 11)) {
    killed += run_and_kill(args("150"), delay);
    const fs::path result = fs::path(out) / "result.json", history = fs::path(out) / "history.csv";
    if (fs::exists(result)) {
      const json j = json::parse(slurp(result));  // throws (fails) on a cut file
      const int steps = j.at("steps");
      EXPECT_TRUE(steps == 5000 || steps == 7500) << steps;
      ASSERT_TRUE(fs::exists(history));
      EXPECT_EQ(history_rows(history), steps + 1) << "result.json and history.csv of two different runs";
    } else if (fs::exists(history)) {
      const int rows = history_rows(history);
      EXPECT_TRUE(rows == 5001 || rows == 7501) << rows;
    }
  }
  EXPECT_GT(killed, 0) << "no run was killed: the moments are too late";
  timed_run(args("100"), dir);
  EXPECT_EQ(history_rows(fs::path(out) / "history.csv"), 5001);
  EXPECT_EQ(temporaries_under(out), 0);
}

TEST(KillNine, OptimizeLeavesACompleteOptimizeJsonOrNone) {
  TempDir dir("kill_optimize");
  const std::string tower = source_path("models/clustered_tower.json"), out = (dir / "opt").string();
  const auto args = [&](const char* count) {
    return std::vector<std::string>{"optimize", tower, "--count", count, "--fish", "8", "--generations", "4",
                                    "--quiet", "--out", out};
  };
  const double seconds = timed_run(args("3"), dir) * 1.05;
  timed_run(args("2"), dir);
  for (const auto delay : moments(seconds, 12)) {
    run_and_kill(args("3"), delay);
    const fs::path file = fs::path(out) / "optimize.json";
    ASSERT_TRUE(fs::exists(file)) << "the earlier optimize.json is gone";
    const json j = json::parse(slurp(file));
    const int count = j.at("actuator_count");
    EXPECT_TRUE(count == 2 || count == 3);
    EXPECT_EQ(j.at("best_actuators").size(), static_cast<size_t>(count));
  }
  timed_run(args("2"), dir);
  EXPECT_EQ(temporaries_under(out), 0);
}

TEST(KillNine, RenderNeverLeavesFramesOfTwoRunsUnderTheFinalName) {
  TempDir dir("kill_render");
  const std::string tower = source_path("models/clustered_tower.json"), run = (dir / "run").string();
  ASSERT_EQ(cli("simulate " + tower + " --end-time 12 --out " + run, dir.path).status, 0);
  const std::string frames = (dir / "frames").string();
  const auto args = [&](const char* width, const char* stride) {
    return std::vector<std::string>{"render", tower, "--result", run, "--width", width, "--height", "200",
                                    "--stride", stride, "--quiet", "--out", frames};
  };
  // The earlier render: 61 frames 320 wide; the killed ones: 121 frames 400 wide.
  const double seconds = timed_run(args("400", "5"), dir) * 1.05;
  timed_run(args("320", "10"), dir);
  for (const auto delay : moments(seconds, 13)) {
    run_and_kill(args("400", "5"), delay);
    ASSERT_TRUE(fs::is_directory(frames));
    std::set<int> widths;
    int count = 0;
    for (const auto& e : fs::directory_iterator(frames)) {
      ++count;
      const auto [w, h] = png_size(e.path());
      EXPECT_GT(w, 0) << e.path() << " is not a complete PNG";
      EXPECT_EQ(h, 200);
      widths.insert(w);
    }
    ASSERT_EQ(widths.size(), 1u) << "frames of two renders under one name";
    const int width = *widths.begin();
    EXPECT_EQ(count, width == 320 ? 61 : 121) << "a partial set of frames";
  }
  timed_run(args("320", "10"), dir);
  EXPECT_EQ(temporaries_under(frames), 0);
}

TEST(KillNine, ReportLeavesACompleteHtmlFileOrNone) {
  TempDir dir("kill_report");
  const std::string tower = source_path("models/clustered_tower.json"), run = (dir / "run").string();
  ASSERT_EQ(cli("simulate " + tower + " --end-time 20 --out " + run, dir.path).status, 0);
  const std::string html = (dir / "report.html").string();
  const auto args = [&](const char* title) {
    return std::vector<std::string>{"report", run, "--title", title, "--out", html};
  };
  const double seconds = timed_run(args("second"), dir) * 1.05;
  timed_run(args("first"), dir);
  for (const auto delay : moments(seconds, 14)) {
    run_and_kill(args("second"), delay);
    ASSERT_TRUE(fs::exists(html));
    EXPECT_TRUE(complete_html(html)) << "a cut report.html";
    const std::string s = slurp(html);
    EXPECT_TRUE(s.find("<title>first") != std::string::npos || s.find("<title>second") != std::string::npos);
  }
  timed_run(args("first"), dir);
  EXPECT_EQ(temporaries_under(dir.path / "run"), 0);
  for (const auto& e : fs::directory_iterator(dir.path)) EXPECT_FALSE(is_temporary(e.path().filename().string())) << e.path();
}

TEST(KillNine, PaperKilledEarlyOrMidwayKeepsTheEarlierStudyAndTheRerunCompletes) {
  TempDir dir("kill_paper");
  const fs::path out = dir / "paper";
  // An earlier study folder stands for the previous complete output.
  const auto earlier_study = [&out] {
    fs::remove_all(out);
    fs::create_directories(out / "tower");
    spit(out / "study.json", R"({"format": "tensegrity-study", "version": 1, "structures": []})");
    spit(out / "tower" / "marker", "earlier study");
  };
  const std::string models = source_path("models");
  // Without frames: the render's own kill test covers them; the study's
  // staging folder and its replacement of the earlier study are the same.
  const std::vector<std::string> args{"paper", "--quick", "--no-render", "--models", models,
                                      "--threads", "2", "--out", out.string()};
  // Early, a third of the way and mid-way through a complete run's duration.
  const double seconds = timed_run({"paper", "--quick", "--no-render", "--models", models, "--threads", "2", "--out",
                                    (dir / "measured").string()},
                                   dir);
  for (const double fraction : {0.1, 0.3, 0.55}) {
    // A shared machine may run the study faster than it was measured: when it
    // ends before the kill, the earlier study is put back and the kill comes
    // sooner (a run that ends by itself is no failure of the product).
    auto delay = std::chrono::milliseconds(static_cast<long>(1000 * fraction * seconds));
    bool killed = false;
    for (int attempt = 0; attempt < 5 && !killed; ++attempt, delay /= 2) {
      earlier_study();
      killed = run_and_kill(args, delay);
    }
    ASSERT_TRUE(killed) << "the quick study ended before every kill, the last at " << (2 * delay).count() << " ms";
    EXPECT_EQ(slurp(out / "tower" / "marker"), "earlier study");
    EXPECT_FALSE(fs::exists(out / "report.html"));
    EXPECT_GT(temporaries_under(out), 0) << "the killed run's staging folder should still be there";
  }
  timed_run(args, dir);
  EXPECT_TRUE(complete_html(out / "report.html"));
  EXPECT_FALSE(fs::exists(out / "tower" / "marker"));
  EXPECT_TRUE(fs::exists(out / "tower" / "uncontrolled" / "result.json"));
  EXPECT_EQ(temporaries_under(out), 0);
}
