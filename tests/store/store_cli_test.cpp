// The evaluation store through the CLI: results are the same with and
// without a store and on any thread count; a second search over the same
// model computes nothing its store holds; an exhaustive search and a sweep
// killed with SIGKILL resume, computing no stored value again and writing
// what a run never stopped writes; two processes writing one store both
// finish and leave every value once in a sound database; a store of another
// model is refused (exit 2) unless --reuse-store.
#include "solver/io/file_names.hpp"
#include "solver/io/json_file.hpp"
#include "solver/io/sweep_file.hpp"
#include "solver/store/evaluation_store.hpp"
#include "tests/common/cli_run.hpp"
#include "tests/common/result_json.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace tensegrity {
namespace {
namespace fs = std::filesystem;
using testing::run_cli;
using testing::scratch_path;
using testing::summary_of;
using testing::without_timings;

const std::string kSource = TENSEGRITY_SOURCE_DIR;
const std::string kTower = kSource + "/models/clustered_tower.json";

fs::path fresh_dir(const std::string& name) { return testing::fresh_scratch_dir("store", name); }

// optimize.json without its timings and the thread count it records.
nlohmann::json optimize_file(const fs::path& dir) {
  nlohmann::json j = without_timings(read_json_file((dir / kOptimizeFile).string()));
  j["settings"].erase("threads");
  return j;
}

// The JSON patch from a to b: empty when they are the same (a short message when not).
nlohmann::json differences(const nlohmann::json& a, const nlohmann::json& b) { return nlohmann::json::diff(a, b); }

long rows(const fs::path& store) {
  const auto s = store::store_size(store.string());
  return s ? s->values : -1;
}

std::string integrity(const fs::path& store) {
  sqlite3* db = nullptr;
  std::string out = "cannot open";
  if (sqlite3_open_v2(store.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW)
      out = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
    sqlite3_finalize(s);
  }
  sqlite3_close(db);
  return out;
}

// The exhaustive search the kill and concurrency tests run: a few seconds.
// (Six modes: about 1.5 ms a placement, C(24, 3) = 2024 placements.)
const std::string kSearch = "optimize " + kTower + " --method exhaustive --count 3 --modes 6 --surrogate off";

TEST(StoreCli, ResultsAreTheSameWithAndWithoutAStoreAndASecondSearchComputesNothingStored) {
  const fs::path dir = fresh_dir("same");
  const std::string search = "optimize " + kTower + " --method exhaustive --count 2 --modes 6 --json --out ";
  const testing::CliRun none = run_cli(search + (dir / "none").string() + " --no-store --threads 1");
  ASSERT_EQ(none.status, 0) << none.out;
  EXPECT_FALSE(summary_of(none).contains("store"));
  EXPECT_FALSE(fs::exists(dir / "none" / kStoreFile));
  const long total = summary_of(none)["evaluations"].get<long>();
  ASSERT_GT(total, 10);

  // The default store: in the output folder, every value computed there.
  const testing::CliRun first = run_cli(search + (dir / "first").string() + " --threads 2");
  ASSERT_EQ(first.status, 0) << first.out;
  const fs::path store = dir / "first" / kStoreFile;
  EXPECT_EQ(summary_of(first)["store"]["path"], store.string());
  EXPECT_EQ(summary_of(first)["store"]["values_computed"], total);
  EXPECT_EQ(summary_of(first)["store"]["values_read"], 0);
  EXPECT_EQ(rows(store), total);

  // The same search again on that store: nothing computed, the same files.
  const testing::CliRun again =
      run_cli(search + (dir / "again").string() + " --threads 1 --store " + store.string());
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_EQ(summary_of(again)["store"]["values_computed"], 0);
  EXPECT_EQ(summary_of(again)["store"]["values_read"], total);
  EXPECT_EQ(differences(optimize_file(dir / "first"), optimize_file(dir / "none")), nlohmann::json::array());
  EXPECT_EQ(differences(optimize_file(dir / "again"), optimize_file(dir / "none")), nlohmann::json::array());

  // Another method over the same model and objective: AFSA asks for placements
  // of 2 actuators only, every one of them in the store.
  const std::string afsa =
      "optimize " + kTower + " --method afsa --count 2 --modes 6 --fish 12 --generations 6 --seed 5 --json --out ";
  const testing::CliRun a_none = run_cli(afsa + (dir / "afsa_none").string() + " --no-store");
  const testing::CliRun a_store = run_cli(afsa + (dir / "afsa").string() + " --store " + store.string());
  ASSERT_EQ(a_store.status, 0) << a_store.out;
  EXPECT_EQ(summary_of(a_store)["store"]["values_computed"], 0);
  EXPECT_EQ(summary_of(a_store)["store"]["values_read"], summary_of(a_none)["evaluations"]);
  EXPECT_EQ(differences(optimize_file(dir / "afsa"), optimize_file(dir / "afsa_none")), nlohmann::json::array());
  // Another objective is another context: computed, not read.
  const testing::CliRun beta =
      run_cli(search + (dir / "beta").string() + " --beta 0.5 --store " + store.string());
  ASSERT_EQ(beta.status, 0) << beta.out;
  EXPECT_EQ(summary_of(beta)["store"]["values_computed"], total);
  EXPECT_EQ(rows(store), 2 * total);
  // The text summary says the same.
  const testing::CliRun text = run_cli(search.substr(0, search.find(" --json")) + " --out " + (dir / "text").string() +
                                       " --store " + store.string());
  EXPECT_NE(text.out.find("store " + store.string() + ": " + std::to_string(total) + " value(s) read, 0 computed"),
            std::string::npos)
      << text.out;
}

TEST(StoreCli, AStoreOfAnotherModelIsRefusedUnlessReused) {
  const fs::path dir = fresh_dir("refuse");
  const fs::path store = dir / "s.sqlite";
  ASSERT_EQ(run_cli("optimize " + kTower + " --method greedy --count 1 --quiet --out " + (dir / "a").string() +
                    " --store " + store.string())
                .status,
            0);
  // The same model with one byte changed is another model.
  const fs::path edited = dir / "tower.json";
  {
    std::ifstream in(kTower);
    std::ofstream(edited) << std::string(std::istreambuf_iterator<char>(in), {}) << "\n";
  }
  const std::string other = "optimize " + edited.string() + " --method greedy --count 1 --quiet --out " +
                            (dir / "b").string() + " --store " + store.string();
  testing::CliRun r = run_cli(other);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(store.string() + ": models: holds values of " + kTower), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not of " + edited.string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--reuse-store"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "b" / kOptimizeFile));
  r = run_cli(other + " --reuse-store");
  EXPECT_EQ(r.status, 0) << r.out;
  // A store written by another program version.
  {
    store::StoreOptions o;
    o.path = (dir / "old.sqlite").string();
    o.program_version = "0.0.1-old";
    o.models = {};
    store::EvaluationStore s(o);
  }
  r = run_cli("optimize " + kTower + " --method greedy --count 1 --quiet --out " + (dir / "c").string() + " --store " +
              (dir / "old.sqlite").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("old.sqlite: meta.program_version: the store was written by tensegrity 0.0.1-old"),
            std::string::npos)
      << r.out;
  // Not a store at all.
  r = run_cli("optimize " + kTower + " --method greedy --count 1 --quiet --out " + (dir / "d").string() + " --store " +
              kTower);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(kTower + ": is not a tensegrity store"), std::string::npos) << r.out;
}

// Starts the CLI with `args` (split at spaces) in the background.
pid_t spawn(const std::string& args, const fs::path& log) {
  std::vector<std::string> words{TENSEGRITY_CLI};
  std::istringstream in(args);
  for (std::string w; in >> w;) words.push_back(w);
  const pid_t child = fork();
  if (child == 0) {
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    if (!freopen(log.c_str(), "w", stdout) || !freopen(log.c_str(), "a", stderr)) _exit(126);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return child;
}

// Kills the child with SIGKILL once the store holds at least `values` values.
void kill_when(pid_t child, const fs::path& store, long values) {
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  while (rows(store) < values && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(300)) {
    if (::waitpid(child, &status, WNOHANG) == child) FAIL() << "the run ended before it could be killed";
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(child, SIGKILL);
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
}

TEST(StoreCli, AKilledExhaustiveSearchResumesComputingNoStoredValueAgain) {
  const fs::path dir = fresh_dir("kill_search");
  const testing::CliRun ref = run_cli(kSearch + " --json --no-store --out " + (dir / "ref").string());
  ASSERT_EQ(ref.status, 0) << ref.out;
  const long total = summary_of(ref)["evaluations"].get<long>();
  const fs::path out = dir / "killed", store = out / kStoreFile;
  const pid_t child = spawn(kSearch + " --quiet --threads 2 --out " + out.string(), dir / "killed.log");
  ASSERT_GT(child, 0);
  kill_when(child, store, total / 4);
  const long stored = rows(store);
  ASSERT_GE(stored, total / 4);
  ASSERT_LT(stored, total);
  EXPECT_EQ(integrity(store), "ok");
  const testing::CliRun resumed = run_cli(kSearch + " --json --threads 1 --out " + out.string());
  ASSERT_EQ(resumed.status, 0) << resumed.out;
  EXPECT_EQ(summary_of(resumed)["store"]["values_read"], stored);
  EXPECT_EQ(summary_of(resumed)["store"]["values_computed"], total - stored);
  EXPECT_EQ(rows(store), total);
  EXPECT_EQ(differences(optimize_file(out), optimize_file(dir / "ref")), nlohmann::json::array());
}

TEST(StoreCli, AKilledSweepResumesComputingNoStoredValueAgain) {
  const fs::path dir = fresh_dir("kill_sweep");
  // Three searches on one objective: the exhaustive one computes every value, the others read them.
  const nlohmann::json sweep = {
      {"format", "tensegrity-sweep"},
      {"version", 1},
      {"base", {{"format", "tensegrity-spec"}, {"version", 1}, {"kind", "optimize"}, {"model", kTower},
                {"count", 3}, {"modes", "6"}, {"surrogate", "off"}, {"fish", 20}, {"generations", 10}, {"evaluations", 300}}},
      {"axes", {{{"field", "method"}, {"values", {"greedy", "exhaustive", "afsa", "random"}}}}}};
  const fs::path file = dir / "sweep.json";
  std::ofstream(file) << sweep.dump(2);
  const testing::CliRun ref = run_cli("sweep " + file.string() + " --json --out " + (dir / "ref").string());
  ASSERT_EQ(ref.status, 0) << ref.out;
  const long total = summary_of(ref)["store"]["values_computed"].get<long>();
  const testing::CliRun none = run_cli("sweep " + file.string() + " --quiet --no-store --out " + (dir / "none").string());
  ASSERT_EQ(none.status, 0) << none.out;
  EXPECT_FALSE(fs::exists(dir / "none" / kStoreFile));

  const fs::path out = dir / "killed", store = out / kStoreFile;
  const pid_t child = spawn("sweep " + file.string() + " --quiet --out " + out.string(), dir / "killed.log");
  kill_when(child, store, total / 3);
  const long stored = rows(store);
  ASSERT_LT(stored, total);
  const testing::CliRun resumed = run_cli("sweep " + file.string() + " --json --out " + out.string());
  ASSERT_EQ(resumed.status, 0) << resumed.out;
  EXPECT_EQ(summary_of(resumed)["store"]["values_computed"], total - stored);
  EXPECT_EQ(rows(store), total);
  EXPECT_EQ(summary_of(resumed)["done"], 4);
  // The same files as the run never stopped and the run without a store.
  const SweepRecord a = read_sweep_results(out.string()), b = read_sweep_results((dir / "none").string());
  EXPECT_EQ(without_timings(to_json(a)), without_timings(to_json(b)));
  for (const auto& p : a.points) EXPECT_EQ(differences(optimize_file(out / p.folder), optimize_file(dir / "none" / p.folder)), nlohmann::json::array()) << p.folder;
  for (const auto& p : a.points)
    EXPECT_EQ(differences(optimize_file(dir / "ref" / p.folder), optimize_file(dir / "none" / p.folder)), nlohmann::json::array()) << p.folder;
  // Each point's key figures are in the store.
  EXPECT_EQ(store::store_size(store.string())->points, 4);
}

TEST(StoreCli, TwoProcessesWritingOneStoreBothFinishAndLeaveEveryValueOnce) {
  const fs::path dir = fresh_dir("concurrent");
  const fs::path store = dir / "shared.sqlite";
  const testing::CliRun ref = run_cli(kSearch + " --json --no-store --out " + (dir / "ref").string());
  ASSERT_EQ(ref.status, 0) << ref.out;
  const long total = summary_of(ref)["evaluations"].get<long>();
  const pid_t a = spawn(kSearch + " --json --threads 1 --store " + store.string() + " --out " + (dir / "a").string(),
                        dir / "a.log");
  const pid_t b = spawn(kSearch + " --json --threads 1 --store " + store.string() + " --out " + (dir / "b").string(),
                        dir / "b.log");
  int sa = 0, sb = 0;
  ::waitpid(a, &sa, 0);
  ::waitpid(b, &sb, 0);
  auto log = [&dir](const char* name) {
    std::ifstream in(dir / name);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  ASSERT_TRUE(WIFEXITED(sa) && WEXITSTATUS(sa) == 0) << log("a.log");
  ASSERT_TRUE(WIFEXITED(sb) && WEXITSTATUS(sb) == 0) << log("b.log");
  EXPECT_EQ(integrity(store), "ok");
  EXPECT_EQ(rows(store), total);  // each value once (the key is the primary key; a second write is ignored)
  for (const char* name : {"a.log", "b.log"}) {
    const testing::CliRun r{0, log(name)};
    const nlohmann::json s = summary_of(r)["store"];
    EXPECT_EQ(s["values_read"].get<long>() + s["values_computed"].get<long>(), total) << name;
  }
  EXPECT_EQ(differences(optimize_file(dir / "a"), optimize_file(dir / "ref")), nlohmann::json::array());
  EXPECT_EQ(differences(optimize_file(dir / "b"), optimize_file(dir / "ref")), nlohmann::json::array());
}

}  // namespace
}  // namespace tensegrity
