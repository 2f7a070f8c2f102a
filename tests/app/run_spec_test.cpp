// `tensegrity run SPEC.json` does exactly what the equivalent flags do: the
// spec a command's --json summary carries, saved to a file and run again,
// gives the same result files (timings aside), and the output folder keeps
// the spec too.
#include "solver/io/file_names.hpp"
#include "solver/io/json_file.hpp"
#include "solver/io/optimize_files.hpp"
#include "solver/io/result_files.hpp"
#include "solver/io/spec_file.hpp"
#include "tests/common/cli_run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace tensegrity {
namespace {
namespace fs = std::filesystem;
using testing::run_cli;
using testing::scratch_path;
using testing::text_of;

const std::string kModels = std::string(TENSEGRITY_SOURCE_DIR) + "/models/";

// The spec object of a --json summary, written as a spec file.
fs::path save_spec(const std::string& summary, const fs::path& file) {
  const nlohmann::json j = nlohmann::json::parse(summary.substr(summary.find('{')));
  std::ofstream(file) << j.at("spec").dump(2);
  return file;
}

nlohmann::json without_timings(nlohmann::json j) {
  if (j.is_object())
    for (const char* k : {"wall_time_s", "setup_time_s", "plant_setup_s", "elapsed_s", "seconds"}) j.erase(k);
  for (auto& v : j)
    if (v.is_object() || v.is_array()) v = without_timings(v);
  return j;
}

TEST(RunSpec, ASimulateSpecGivesTheFilesItsFlagsGave) {
  const fs::path a = scratch_path("run_spec", "sim_a"), b = scratch_path("run_spec", "sim_b");
  fs::remove_all(a), fs::remove_all(b);
  const testing::CliRun flags = run_cli("simulate " + kModels + "clustered_tower.json --actuators n4,m30,c2 "
                                        "--saturation 20000 --saturation-mode qp --end-time 2 --prediction-horizon 12 "
                                        "--case 'spec test' --json --out " + a.string());
  ASSERT_EQ(flags.status, 0) << flags.out;
  const fs::path spec = save_spec(flags.out, scratch_path("run_spec", "sim.json"));
  // The folder keeps the spec, and it is the summary's.
  EXPECT_EQ(nlohmann::json::parse(text_of(a / kSpecFile)), nlohmann::json::parse(text_of(spec)));
  const testing::CliRun again = run_cli("run " + spec.string() + " --json --out " + b.string());
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_EQ(text_of(a / kHistoryFile), text_of(b / kHistoryFile));
  EXPECT_EQ(without_timings(to_json(read_simulation_result(a.string()))),
            without_timings(to_json(read_simulation_result(b.string()))));
  EXPECT_EQ(read_simulation_result(b.string()).case_label, "spec test");
}

TEST(RunSpec, AnOptimizeSpecGivesTheSearchItsFlagsGave) {
  const fs::path a = scratch_path("run_spec", "opt_a"), b = scratch_path("run_spec", "opt_b");
  fs::remove_all(a), fs::remove_all(b);
  const testing::CliRun flags = run_cli("optimize " + kModels + "clustered_tower.json --count 2 --fish 10 "
                                        "--generations 4 --compare --threads 2 --json --out " + a.string());
  ASSERT_EQ(flags.status, 0) << flags.out;
  const fs::path spec = save_spec(flags.out, scratch_path("run_spec", "opt.json"));
  const testing::CliRun again = run_cli("run " + spec.string() + " --quiet --out " + b.string());
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_EQ(without_timings(to_json(read_optimize_file(a.string()))),
            without_timings(to_json(read_optimize_file(b.string()))));
  EXPECT_EQ(read_optimize_file(b.string()).comparison.size(), 5u);  // the search and the four others
}

TEST(RunSpec, ACheckSpecPrintsTheCheck) {
  const testing::CliRun flags = run_cli("check " + kModels + "prism3.json --no-form-finding --json");
  ASSERT_EQ(flags.status, 0) << flags.out;
  const fs::path spec = save_spec(flags.out, scratch_path("run_spec", "check.json"));
  const testing::CliRun again = run_cli("run " + spec.string() + " --json");
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_EQ(nlohmann::json::parse(flags.out), nlohmann::json::parse(again.out));
}

TEST(RunSpec, BadSpecsAreRefusedNamingTheFileAndField) {
  const fs::path spec = scratch_path("run_spec", "bad.json");
  std::ofstream(spec) << R"({"format": "tensegrity-spec", "version": 1, "kind": "simulate",
    "model": ")" << kModels << R"(clustered_tower.json", "prediction_horizon": 0})";
  testing::CliRun r = run_cli("run " + spec.string() + " --out " + scratch_path("run_spec", "bad_out").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(spec.string() + ": prediction_horizon: must be a positive number of steps"), std::string::npos)
      << r.out;
  std::ofstream(spec) << R"({"format": "tensegrity-spec", "version": 1, "kind": "simulate",
    "model": ")" << kModels << R"(clustered_tower.json", "saturation_mode": "qp"})";
  r = run_cli("run " + spec.string() + " --out " + scratch_path("run_spec", "bad_out").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(spec.string() + ": saturation_mode: needs an input limit (saturation_N"), std::string::npos)
      << r.out;
  // A simulate spec needs an output folder.
  std::ofstream(spec) << R"({"format": "tensegrity-spec", "version": 1, "kind": "simulate", "model": "m.json"})";
  r = run_cli("run " + spec.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("command line: --out"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace tensegrity
