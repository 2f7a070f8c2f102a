// `mpirun --oversubscribe -np 3 tensegrity optimize|sweep ...` against one
// process with --threads 1: the same files, byte for byte apart from
// timings (and the thread count optimize.json records), the store filled
// with every value once. Skipped when the build has no MPI or mpirun is
// not on PATH.
#include "solver/distributed/work_farm.hpp"
#include "solver/io/file_names.hpp"
#include "solver/io/json_file.hpp"
#include "solver/io/sweep_file.hpp"
#include "solver/store/evaluation_store.hpp"
#include "tests/common/cli_run.hpp"
#include "tests/common/result_json.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

namespace tensegrity {
namespace {
namespace fs = std::filesystem;
using testing::run_cli;
using testing::run_shell;
using testing::scratch_path;
using testing::text_of;
using testing::summary_of;
using testing::without_timings;

const std::string kSource = TENSEGRITY_SOURCE_DIR;
const std::string kTower = kSource + "/models/clustered_tower.json";

bool have_mpirun() { return run_shell("command -v mpirun").status == 0; }

// mpirun with N ranks on this machine, whatever its core count (and as root when the suite runs as root).
testing::CliRun mpirun(int ranks, const std::string& args) {
  return run_shell(std::string("mpirun --oversubscribe") + (::getuid() == 0 ? " --allow-run-as-root" : "") + " -np " +
                   std::to_string(ranks) + " " + TENSEGRITY_CLI + " " + args);
}

#define SKIP_WITHOUT_MPI()                                                                      \
  do {                                                                                          \
    if (!distributed::built_with_mpi()) GTEST_SKIP() << "built without MPI (libopenmpi-dev)";   \
    if (!have_mpirun()) GTEST_SKIP() << "mpirun is not on PATH (openmpi-bin)";                  \
  } while (0)

fs::path fresh_dir(const std::string& name) { return testing::fresh_scratch_dir("mpi", name); }

nlohmann::json optimize_file(const fs::path& dir) {
  return without_timings(read_json_file((dir / kOptimizeFile).string()));
}

TEST(MpiCli, ExhaustiveAndGreedyOverThreeRanksWriteWhatOneProcessWrites) {
  SKIP_WITHOUT_MPI();
  const fs::path dir = fresh_dir("search");
  for (const std::string method : {"exhaustive", "greedy"}) {
    const std::string search = "optimize " + kTower + " --method " + method + " --count 3 --modes 6 --threads 1 ";
    const testing::CliRun one = run_cli(search + "--quiet --no-store --out " + (dir / (method + "_one")).string());
    ASSERT_EQ(one.status, 0) << one.out;
    const testing::CliRun three = mpirun(3, search + "--json --out " + (dir / (method + "_mpi")).string());
    ASSERT_EQ(three.status, 0) << three.out;
    EXPECT_EQ(nlohmann::json::diff(optimize_file(dir / (method + "_mpi")), optimize_file(dir / (method + "_one"))),
              nlohmann::json::array())
        << method;
    // Rank 0 alone wrote the summary and the store, every value once.
    const nlohmann::json s = summary_of(three);
    EXPECT_EQ(s["store"]["values_computed"], s["evaluations"]) << three.out;
    EXPECT_EQ(store::store_size((dir / (method + "_mpi") / kStoreFile).string())->values, s["evaluations"].get<long>());
  }
}

TEST(MpiCli, ASweepOverThreeRanksWritesWhatOneProcessWrites) {
  SKIP_WITHOUT_MPI();
  const fs::path dir = fresh_dir("sweep");
  const nlohmann::json simulate = {
      {"format", "tensegrity-sweep"},
      {"version", 1},
      {"base", {{"format", "tensegrity-spec"}, {"version", 1}, {"kind", "simulate"},
                {"model", kSource + "/models/two_cable_mass.json"}, {"end_time", 0.5}}},
      {"axes", {{{"field", "prediction_horizon"}, {"values", {2, 5, 10}}}, {{"field", "R"}, {"values", {0.01, 1, 100}}}}}};
  const nlohmann::json optimize = {
      {"format", "tensegrity-sweep"},
      {"version", 1},
      {"base", {{"format", "tensegrity-spec"}, {"version", 1}, {"kind", "optimize"}, {"model", kTower}, {"count", 2},
                {"modes", "6"}, {"threads", 1}, {"surrogate", "off"}, {"fish", 10}, {"generations", 5}}},
      {"axes", {{{"field", "method"}, {"values", {"exhaustive", "greedy", "afsa"}}}, {{"field", "seed"}, {"values", {1, 2}}}}}};
  for (const auto& [name, sweep] : {std::pair{"simulate", simulate}, std::pair{"optimize", optimize}}) {
    const fs::path file = dir / (std::string(name) + ".json");
    std::ofstream(file) << sweep.dump(2);
    const fs::path one = dir / (std::string(name) + "_one"), many = dir / (std::string(name) + "_mpi");
    const testing::CliRun r1 = run_cli("sweep " + file.string() + " --quiet --no-store --out " + one.string());
    ASSERT_EQ(r1.status, 0) << r1.out;
    const testing::CliRun r3 = mpirun(3, "sweep " + file.string() + " --json --out " + many.string());
    ASSERT_EQ(r3.status, 0) << r3.out;
    EXPECT_EQ(summary_of(r3)["done"], 9 - 3 * (name == std::string("optimize"))) << r3.out;
    const SweepRecord a = read_sweep_results(one.string()), b = read_sweep_results(many.string());
    EXPECT_EQ(nlohmann::json::diff(without_timings(to_json(a)), without_timings(to_json(b))), nlohmann::json::array());
    for (const auto& p : a.points) {
      for (const auto& e : fs::directory_iterator(one / p.folder)) {
        const std::string f = e.path().filename().string();
        if (f == kResultFile || f == kOptimizeFile)
          EXPECT_EQ(nlohmann::json::diff(without_timings(read_json_file(e.path().string())),
                                         without_timings(read_json_file((many / p.folder / f).string()))),
                    nlohmann::json::array())
              << p.folder << "/" << f;
        else
          EXPECT_EQ(text_of(e.path()), text_of(many / p.folder / f)) << p.folder << "/" << f;
      }
    }
  }
}

TEST(MpiCli, ABadInputIsRefusedOnceAndNoRankHangs) {
  SKIP_WITHOUT_MPI();
  const fs::path dir = fresh_dir("bad");
  // Bad on every rank: the spec.
  testing::CliRun r = mpirun(3, "optimize " + kTower + " --method exhaustive --count 99 --out " + (dir / "a").string());
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("count"), std::string::npos) << r.out;
  // Bad on rank 0 only: the store is not a store.
  r = mpirun(3, "optimize " + kTower + " --method exhaustive --count 2 --modes 6 --out " + (dir / "b").string() +
                    " --store " + kTower);
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("is not a tensegrity store"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace tensegrity
