// The farm interface on one process: LocalFarm computes every item once and
// gives the results by index; a search whose blocks go through a farm
// (SearchStudy::distribute, the path an MPI run takes) writes the record the
// search writes without one, for every method, with and without a store,
// counting the same evaluations.
#include "solver/distributed/work_farm.hpp"
#include "solver/io/optimize_files.hpp"
#include "solver/store/evaluation_store.hpp"
#include "solver/study/study.hpp"
#include "tests/common/result_json.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <stdexcept>

#include <unistd.h>

namespace tensegrity {
namespace {
namespace fs = std::filesystem;
using testing::without_timings;

TEST(LocalFarm, ComputesEveryItemOnceAndGivesResultsByIndex) {
  std::atomic<int> calls{0};
  distributed::LocalFarm farm(
      [&calls](const std::string& item) {
        ++calls;
        return item + "!";
      },
      3);
  std::vector<std::string> items;
  for (int i = 0; i < 100; ++i) items.push_back(std::to_string(i));
  const std::vector<std::string> out = farm.map(items);
  ASSERT_EQ(out.size(), items.size());
  for (size_t i = 0; i < items.size(); ++i) EXPECT_EQ(out[i], items[i] + "!");
  EXPECT_EQ(calls.load(), 100);
  distributed::LocalFarm bad([](const std::string& item) -> std::string { throw std::runtime_error("item " + item); }, 2);
  EXPECT_THROW(bad.map({"a", "b"}), std::runtime_error);
  EXPECT_FALSE(distributed::world().distributed());  // not under mpirun
}

TEST(LocalFarm, ASearchThroughAFarmWritesTheRecordOfOneWithout) {
  SearchSpec spec;
  spec.model = std::string(TENSEGRITY_SOURCE_DIR) + "/models/clustered_tower.json";
  spec.count = 2;
  spec.analysis.modes = "6";
  spec.threads = 2;
  spec.surrogate = "off";
  spec.fish = 10;
  spec.generations = 4;
  spec.evaluations = 60;
  const fs::path store_file =
      fs::path(::testing::TempDir()) / ("farm_" + std::to_string(::getpid()) + "_store.sqlite");
  fs::remove(store_file);
  for (const SearchMethod m : {SearchMethod::Exhaustive, SearchMethod::Greedy, SearchMethod::Random,
                               SearchMethod::GreedySwap, SearchMethod::Afsa}) {
    spec.method = m;
    const SearchRecord plain = optimize(spec);
    for (const bool with_store : {false, true}) {
      SearchStudy study(spec);
      std::atomic<long> items{0};
      distributed::LocalFarm farm(
          [&study, &items](const std::string& item) {
            ++items;
            return study.evaluate_item(item);
          },
          2);
      study.distribute(&farm);
      std::unique_ptr<store::EvaluationStore> st;
      if (with_store) {
        store::StoreOptions o;
        o.path = store_file.string();
        o.reuse = true;
        st = std::make_unique<store::EvaluationStore>(o);
        study.persist_in(st.get());
      }
      const SearchRecord farmed = study.run(spec);
      EXPECT_EQ(nlohmann::json::diff(without_timings(to_json(plain)), without_timings(to_json(farmed))),
                nlohmann::json::array())
          << search_method_name(m) << (with_store ? " with a store" : "");
      // The blocks went through the farm (those in the store aside), never more than the evaluations.
      if (!with_store && m != SearchMethod::GreedySwap) {
        EXPECT_GT(items.load(), 0) << search_method_name(m);
      }
      EXPECT_LE(items.load(), plain.result.evaluations) << search_method_name(m);
    }
  }
}

}  // namespace
}  // namespace tensegrity
