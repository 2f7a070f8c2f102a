// `tensegrity sweep`, `merge` and `report` on a sweep folder, end to end:
// the bundled example runs and each point holds what `tensegrity run` of its
// spec writes; refusals exit 2 naming the place; three shards merged give
// what one run gives; a run killed with SIGKILL resumes, redoing only the
// points that were not whole.
#include "solver/io/file_names.hpp"
#include "solver/io/json_file.hpp"
#include "solver/io/result_files.hpp"
#include "solver/io/spec_file.hpp"
#include "solver/io/sweep_file.hpp"
#include "tests/common/cli_run.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace tensegrity {
namespace {
namespace fs = std::filesystem;
using testing::scratch_path;
using testing::text_of;

// The CLI from the source folder: the example sweeps' model paths are relative to it.
testing::CliRun run_cli(const std::string& args) {
  return testing::run_shell("cd " + std::string(TENSEGRITY_SOURCE_DIR) + " && " + TENSEGRITY_CLI + " " + args);
}

const std::string kSource = TENSEGRITY_SOURCE_DIR;
const std::string kExample = kSource + "/examples/sweeps/tower_horizon_saturation.json";

fs::path write_json(const fs::path& p, const nlohmann::json& j) {
  std::ofstream(p) << j.dump(2);
  return p;
}

nlohmann::json without_timings(nlohmann::json j) {
  if (j.is_object())
    for (const char* k : {"wall_time_s", "setup_time_s", "plant_setup_s", "elapsed_s", "seconds"}) j.erase(k);
  for (auto& v : j)
    if (v.is_object() || v.is_array()) v = without_timings(v);
  return j;
}

// sweep.csv without its seconds column.
std::string table_without_seconds(const fs::path& dir) {
  std::istringstream in(text_of(dir / kSweepTableFile));
  std::string line, out;
  std::getline(in, line);
  const auto columns = std::count(line.begin(), line.begin() + static_cast<long>(line.find(",seconds,")), ',') + 1;
  out += line + "\n";
  while (std::getline(in, line)) {
    // No quoted commas before the seconds column in these sweeps.
    size_t start = 0;
    for (long c = 0; c < columns; ++c) start = line.find(',', start) + 1;
    const size_t end = line.find(',', start);
    out += line.substr(0, start) + line.substr(end) + "\n";
  }
  return out;
}

// A small, fast sweep: the two-cable mass, 9 points.
nlohmann::json small_sweep(const std::string& end_time = "0.5") {
  return {{"format", "tensegrity-sweep"},
          {"version", 1},
          {"base", {{"format", "tensegrity-spec"}, {"version", 1}, {"kind", "simulate"},
                    {"model", kSource + "/models/two_cable_mass.json"}, {"end_time", std::stod(end_time)}}},
          {"axes", {{{"field", "prediction_horizon"}, {"values", {2, 5, 10}}},
                    {{"field", "R"}, {"values", {0.01, 1, 100}}}}}};
}

// Every point folder of two sweep folders holds the same files (timings aside).
void expect_same_points(const fs::path& a, const fs::path& b) {
  const SweepRecord ra = read_sweep_results(a.string()), rb = read_sweep_results(b.string());
  EXPECT_EQ(without_timings(to_json(ra)), without_timings(to_json(rb)));
  EXPECT_EQ(table_without_seconds(a), table_without_seconds(b));
  for (const auto& p : ra.points) {
    if (p.status != PointStatus::Done) continue;
    EXPECT_EQ(text_of(a / p.folder / kHistoryFile), text_of(b / p.folder / kHistoryFile)) << p.folder;
    EXPECT_EQ(text_of(a / p.folder / kSpecFile), text_of(b / p.folder / kSpecFile)) << p.folder;
    EXPECT_EQ(without_timings(to_json(read_simulation_result((a / p.folder).string()))),
              without_timings(to_json(read_simulation_result((b / p.folder).string()))))
        << p.folder;
  }
}

TEST(SweepCli, TheBundledExampleRunsAndEachPointIsWhatRunWrites) {
  const fs::path out = scratch_path("sweep", "example");
  fs::remove_all(out);
  const testing::CliRun r = run_cli("sweep " + kExample + " --out " + out.string() + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const SweepRecord s = read_sweep_results(out.string());
  ASSERT_EQ(s.points.size(), 25u);
  EXPECT_EQ(s.count(PointStatus::Done), 25u);
  for (const auto& p : s.points) {
    const SimulationResult res = read_simulation_result((out / p.folder).string());
    EXPECT_EQ(p.figures.objective, res.objective) << p.folder;
    EXPECT_EQ(p.figures.uncontrolled_objective, *res.uncontrolled_objective) << p.folder;
    // The point ran the values its folder is named by.
    EXPECT_EQ(res.fmpc->prediction_horizon, p.values[0].get<int>());
    if (p.values[1].is_number()) EXPECT_EQ(*res.saturation_N, p.values[1].get<double>());
    else EXPECT_FALSE(res.saturation_N && std::isfinite(*res.saturation_N));
    // The control rate agrees with the node's peaks as result.json holds them.
    const NodeResult& n = res.nodes.at(p.figures.control_rate_node);
    EXPECT_NEAR(p.figures.control_rate, 1.0 - n.max_abs_m / *n.uncontrolled_max_abs_m, 1e-12) << p.folder;
  }
  // At the model's own horizon and without a limit FMPC does better than no control.
  EXPECT_LT(s.points[20].figures.objective, s.points[20].figures.uncontrolled_objective) << s.points[20].folder;
  // The same uncontrolled baseline everywhere: one structure, one load.
  for (const auto& p : s.points) EXPECT_EQ(p.figures.uncontrolled_objective, s.points[0].figures.uncontrolled_objective);
  // One point again on its own, from the spec its folder keeps.
  const SweepPoint* none = nullptr;
  const auto points = expand_points(read_sweep_file(kExample), false);
  for (const auto& p : points)
    if (p.folder == "points/prediction_horizon=20_saturation_N=5000") none = &p;
  ASSERT_NE(none, nullptr);
  const fs::path alone = scratch_path("sweep", "alone");
  fs::remove_all(alone);
  const testing::CliRun again = run_cli("run " + (out / none->folder / kSpecFile).string() + " --quiet --out " + alone.string());
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_EQ(text_of(alone / kHistoryFile), text_of(out / none->folder / kHistoryFile));
  EXPECT_EQ(without_timings(to_json(read_simulation_result(alone.string()))),
            without_timings(to_json(read_simulation_result((out / none->folder).string()))));

  // The report: a chart of each figure against each axis, a heatmap of each over the 5 x 5 grid.
  const fs::path html = out / "report.html";
  const testing::CliRun rep = run_cli("report " + out.string() + " --out " + html.string() + " --quiet");
  ASSERT_EQ(rep.status, 0) << rep.out;
  const std::string page = text_of(html);
  const auto count = [&page](const std::string& what) {
    size_t n = 0;
    for (size_t at = page.find(what); at != std::string::npos; at = page.find(what, at + 1)) ++n;
    return n;
  };
  // objective, uncontrolled objective, control rate, peak force: 4 figures x 2 axes.
  EXPECT_EQ(count("class=\"chart\" id="), 8u);
  EXPECT_EQ(count("<svg class=\"heatmap\""), 4u);
  EXPECT_EQ(count("<g class=\"cell\""), 4u * 25u);
  EXPECT_NE(page.find("prediction_horizon = 20, saturation_N = 5000"), std::string::npos);
}

// Every sweep the repository ships runs with every point done (a failed
// point exits 1): a bundled example that fails teaches the wrong thing.
TEST(SweepCli, EveryBundledExampleRunsWithEveryPointDone) {
  int examples = 0;
  for (const auto& e : fs::directory_iterator(kSource + "/examples/sweeps")) {
    if (e.path().extension() != ".json") continue;
    ++examples;
    const fs::path out = scratch_path("sweep_example", e.path().stem().string());
    fs::remove_all(out);
    const auto r = run_cli("sweep '" + e.path().string() + "' --json --out '" + out.string() + "' 2>&1");
    EXPECT_EQ(r.status, 0) << e.path() << "\n" << r.out;
    EXPECT_TRUE(fs::exists(out / "sweep.csv")) << e.path();
    fs::remove_all(out);
  }
  EXPECT_GE(examples, 2);
}

TEST(SweepCli, BadSweepsAreRefusedWithExitTwoNamingThePlace) {
  const fs::path dir = scratch_path("sweep", "refusals");
  fs::remove_all(dir);
  fs::create_directories(dir);
  nlohmann::json j = small_sweep();
  j["axes"][0]["field"] = "horizon";
  testing::CliRun r = run_cli("sweep " + write_json(dir / "unknown.json", j).string() + " --out " + (dir / "o1").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown.json: axes[0].field: 'horizon' is not a field of a simulate spec"), std::string::npos) << r.out;
  j = small_sweep();
  j["axes"][1]["values"] = nlohmann::json::array();
  r = run_cli("sweep " + write_json(dir / "empty.json", j).string() + " --out " + (dir / "o2").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("empty.json: axes[1].values: is empty"), std::string::npos) << r.out;
  j = small_sweep();
  nlohmann::json many = nlohmann::json::array();
  for (int i = 1; i <= 400; ++i) many.push_back(i);
  j["axes"][0]["values"] = many;
  r = run_cli("sweep " + write_json(dir / "large.json", j).string() + " --out " + (dir / "o3").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("large.json: axes: 1200 points, more than 1000 (give --allow-large"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "o3"));  // refused before anything is written
  j = small_sweep();
  j["axes"][0]["values"] = {2, 0};  // the spec reader takes it, the study refuses it
  r = run_cli("sweep " + write_json(dir / "zero.json", j).string() + " --out " + (dir / "o4").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("zero.json: point 3 (prediction_horizon = 0, R = 0.01): "), std::string::npos) << r.out;
  r = run_cli("sweep " + write_json(dir / "ok.json", small_sweep()).string() + " --shard 3/3 --out " + (dir / "o5").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("command line: --shard: '3/3': the index is out of range 0..2"), std::string::npos) << r.out;
  // A folder of other files is not a sweep folder.
  fs::create_directories(dir / "busy");
  std::ofstream(dir / "busy" / "notes.txt") << "mine";
  r = run_cli("sweep " + (dir / "ok.json").string() + " --out " + (dir / "busy").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("holds files and no sweep.json"), std::string::npos) << r.out;
}

TEST(SweepCli, ThreeShardsMergedAreWhatOneRunWrites) {
  const fs::path dir = scratch_path("sweep", "shards");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string sweep = write_json(dir / "small.json", small_sweep()).string();
  ASSERT_EQ(run_cli("sweep " + sweep + " --quiet --out " + (dir / "one").string()).status, 0);
  std::string parts;
  for (int i = 0; i < 3; ++i) {
    const fs::path part = dir / ("part" + std::to_string(i));
    const testing::CliRun r = run_cli("sweep " + sweep + " --quiet --shard " + std::to_string(i) + "/3 --out " + part.string());
    ASSERT_EQ(r.status, 0) << r.out;
    const SweepRecord rec = read_sweep_results(part.string());
    EXPECT_EQ(rec.points.size(), 3u);
    for (const auto& p : rec.points) EXPECT_EQ(p.index % 3, static_cast<size_t>(i));
    parts += " " + part.string();
  }
  // A part missing, or a part of another sweep, is refused.
  testing::CliRun r = run_cli("merge " + (dir / "part0").string() + " " + (dir / "part2").string() + " --out " +
                              (dir / "partial").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("point 1 is in no part (shard 1/3 is missing?)"), std::string::npos) << r.out;
  const std::string other = write_json(dir / "other.json", small_sweep("0.4")).string();
  ASSERT_EQ(run_cli("sweep " + other + " --quiet --shard 1/3 --out " + (dir / "other1").string()).status, 0);
  r = run_cli("merge " + (dir / "part0").string() + " " + (dir / "other1").string() + " " + (dir / "part2").string() +
              " --out " + (dir / "mixed").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("other1/sweep.json: id: is a part of another sweep"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "mixed" / kSweepFile));
  r = run_cli("merge" + parts + " --quiet --out " + (dir / "merged").string());
  ASSERT_EQ(r.status, 0) << r.out;
  expect_same_points(dir / "one", dir / "merged");
}

// Point folders committed so far under DIR/points.
size_t whole_points(const fs::path& dir) {
  size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / kSweepPointsDir, ec))
    if (e.path().filename().string().find(".tmp.") == std::string::npos &&
        e.path().filename().string().find(".old.") == std::string::npos && fs::exists(e.path() / kSpecFile))
      ++n;
  return n;
}

TEST(SweepCli, AKilledSweepResumesRedoingOnlyWhatWasNotWhole) {
  const fs::path dir = scratch_path("sweep", "resume");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path out = dir / "killed";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (::chdir(kSource.c_str()) != 0) _exit(126);
    execl(TENSEGRITY_CLI, TENSEGRITY_CLI, "sweep", kExample.c_str(), "--quiet", "--out", out.c_str(), nullptr);
    _exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (whole_points(out) < 3 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(300))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it could be killed";
  const size_t whole = whole_points(out);
  ASSERT_GE(whole, 3u);
  ASSERT_LT(whole, 25u);
  // A point made not whole by hand is redone too.
  fs::path broken;
  for (const auto& e : fs::directory_iterator(out / kSweepPointsDir))
    if (e.path().filename().string().find(".tmp.") == std::string::npos &&
        e.path().filename().string().find(".old.") == std::string::npos && fs::exists(e.path() / kSpecFile))
      broken = e.path();
  fs::resize_file(broken / kResultFile, 100);
  const testing::CliRun r = run_cli("sweep " + kExample + " --json --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json summary = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  EXPECT_EQ(summary["reused"].get<size_t>(), whole - 1);
  EXPECT_EQ(summary["ran"].get<size_t>(), 25 - (whole - 1));
  EXPECT_EQ(summary["done"].get<size_t>(), 25u);
  // No temporary left behind; the same files as a run never stopped.
  for (const auto& e : fs::directory_iterator(out / kSweepPointsDir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  const fs::path fresh = dir / "fresh";
  ASSERT_EQ(run_cli("sweep " + kExample + " --quiet --out " + fresh.string()).status, 0);
  expect_same_points(out, fresh);
  // A third run over the finished folder runs nothing.
  const testing::CliRun done = run_cli("sweep " + kExample + " --json --out " + out.string());
  ASSERT_EQ(done.status, 0) << done.out;
  EXPECT_EQ(nlohmann::json::parse(done.out.substr(done.out.find('{')))["ran"].get<size_t>(), 0u);
}

}  // namespace
}  // namespace tensegrity
