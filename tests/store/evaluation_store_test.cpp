// The evaluation store as a library: values written are read back after the
// store is closed (infinity and the unstable flag included), each once;
// contexts are told apart by content; a store of another program version or
// model, or a file that is not a store, is refused naming the file and the
// mismatch; the spec fields store and reuse_store round-trip.
#include "solver/io/spec_file.hpp"
#include "solver/model/model.hpp"
#include "solver/store/content_hash.hpp"
#include "solver/store/evaluation_store.hpp"
#include "solver/store/store_keys.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include <unistd.h>

namespace tensegrity::store {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("store_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

StoreOptions options(const fs::path& path, const std::string& model_sha = "aaaa") {
  StoreOptions o;
  o.path = path.string();
  o.models = {{"a.json", model_sha}};
  return o;
}

TEST(EvaluationStore, ValuesWrittenAreReadBackAfterReopening) {
  const fs::path file = scratch("roundtrip.sqlite");
  const double inf = std::numeric_limits<double>::infinity();
  {
    EvaluationStore s(options(file));
    const auto c = s.context({{"value", "x"}});
    EXPECT_FALSE(s.find(c, "n1 n2"));
    s.put(c, "n1 n2", {0.25, false});
    s.put(c, "n1 n3", {inf, true});
    s.put(c, "", {3.0, false});
    // Found before they are committed (another study of the same process asks).
    ASSERT_TRUE(s.find(c, "n1 n2"));
    EXPECT_EQ(s.find(c, "n1 n2")->value, 0.25);
    EXPECT_EQ(s.counts().values_computed, 3);
    EXPECT_EQ(s.counts().values_read, 2);
  }
  EvaluationStore s(options(file));
  const auto c = s.context({{"value", "x"}});
  const auto other = s.context({{"value", "y"}});
  EXPECT_NE(c, other);
  EXPECT_EQ(s.find(c, "n1 n2"), (StoredValue{0.25, false}));
  EXPECT_EQ(s.find(c, "n1 n3"), (StoredValue{inf, true}));
  EXPECT_EQ(s.find(c, ""), (StoredValue{3.0, false}));
  EXPECT_FALSE(s.find(other, "n1 n2"));  // another context holds none of them
  EXPECT_EQ(s.counts().values_read, 3);
  EXPECT_EQ(s.counts().values_computed, 0);
  // Written once: a second put of a key is ignored, not a second row.
  s.put(c, "n1 n2", {0.5, false});
  s.commit();
  EXPECT_EQ(s.find(c, "n1 n2")->value, 0.25);
  const auto size = store_size(file.string());
  ASSERT_TRUE(size);
  EXPECT_EQ(size->values, 3);
  EXPECT_EQ(size->contexts, 2);
}

TEST(EvaluationStore, BatchesCommitByCountAndTime) {
  const fs::path file = scratch("batch.sqlite");
  StoreOptions o = options(file);
  o.commit_every_values = 10;
  o.commit_every_s = 1e9;
  EvaluationStore s(o);
  const auto c = s.context({{"value", "x"}});
  for (int i = 0; i < 9; ++i) s.put(c, std::to_string(i), {double(i), false});
  EXPECT_EQ(store_size(file.string())->values, 0);  // another reader sees no pending batch
  s.put(c, "9", {9.0, false});
  EXPECT_EQ(store_size(file.string())->values, 10);
}

TEST(EvaluationStore, AStoreOfAnotherVersionOrModelIsRefusedUnlessReused) {
  const fs::path file = scratch("refuse.sqlite");
  { EvaluationStore s(options(file)); }
  StoreOptions older = options(file);
  older.program_version = "0.0.1-old";
  try {
    EvaluationStore s(older);
    FAIL() << "another program version was accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.place(), "meta.program_version");
    EXPECT_NE(e.problem().find("0.0.1-old"), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("--reuse-store"), std::string::npos) << e.what();
  }
  older.reuse = true;
  EXPECT_NO_THROW(EvaluationStore{older});

  StoreOptions other = options(file, "bbbb");
  other.models[0].file = "b.json";
  try {
    EvaluationStore s(other);
    FAIL() << "another model was accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.place(), "models");
    EXPECT_NE(e.problem().find("a.json"), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("b.json"), std::string::npos) << e.what();
  }
  other.reuse = true;
  { EvaluationStore s(other); }
  other.reuse = false;
  EXPECT_NO_THROW(EvaluationStore{other});  // added by the reuse: now one of the store's models
  EXPECT_NO_THROW(EvaluationStore{options(file)});
}

TEST(EvaluationStore, AFileThatIsNotAStoreIsRefused) {
  const fs::path text = scratch("text.sqlite");
  std::ofstream(text) << "{\"format\": \"tensegrity-spec\"}\n";
  try {
    EvaluationStore s(options(text));
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_EQ(e.file(), text.string());
    EXPECT_NE(e.problem().find("is not a tensegrity store"), std::string::npos) << e.what();
  }
  const fs::path dir = scratch("dir.sqlite");
  fs::create_directories(dir);
  EXPECT_THROW(EvaluationStore{options(dir)}, ModelError);
}

TEST(StoreKeys, TheContextLeavesOutWhatDoesNotChangeAValue) {
  SearchSpec a;
  a.model = "models/x.json";
  SearchSpec b = a;
  b.method = SearchMethod::Exhaustive;
  b.count = 3;
  b.seed = 7;
  b.threads = 2;
  b.fish = 12;
  b.model = "elsewhere/x.json";  // the same bytes under another name
  EXPECT_EQ(nominal_context(a, "h"), nominal_context(b, "h"));
  b.analysis.prediction_horizon = 5;
  EXPECT_NE(nominal_context(a, "h"), nominal_context(b, "h"));
  EXPECT_NE(nominal_context(a, "h"), nominal_context(a, "g"));
  SearchSpec n = a;
  n.node_max = true;
  n.node = 4;
  EXPECT_NE(nominal_context(a, "h"), nominal_context(n, "h"));
  SearchSpec r = a;
  r.robust = "mean";
  r.uncertainty_seed = 3;
  EXPECT_EQ(nominal_context(a, "h"), nominal_context(r, "h"));  // the nominal values of a robust search
  SearchSpec r2 = r;
  r2.uncertainty_seed = 4;
  EXPECT_NE(robust_context(r, "h", ""), robust_context(r2, "h", ""));
  EXPECT_NE(robust_context(r, "h", ""), robust_context(r, "h", "u"));
  r2 = r;
  r2.test_scenarios = 40;
  r2.tau = 1.0;
  EXPECT_EQ(robust_context(r, "h", ""), robust_context(r2, "h", ""));
  EXPECT_EQ(placement_key({"n4", "n11"}), "n4 n11");
  EXPECT_EQ(placement_key({}), "");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");  // FIPS 180-2
}

TEST(StoreSpecFields, RoundTripAndBadValuesAreRefused) {
  SearchSpec s;
  s.model = "m.json";
  for (const std::optional<std::string>& store : {std::optional<std::string>(), std::optional<std::string>(""),
                                                  std::optional<std::string>("runs/s.sqlite")}) {
    s.store = store;
    s.reuse_store = store.has_value();
    const nlohmann::json j = to_json(s);
    EXPECT_EQ(std::get<SearchSpec>(spec_from_json(j, "spec.json")), s) << j.dump();
  }
  s.store = "";
  EXPECT_EQ(to_json(s)["store"], false);
  nlohmann::json bad = to_json(s);
  for (const nlohmann::json& v : {nlohmann::json(true), nlohmann::json(""), nlohmann::json(3)}) {
    bad["store"] = v;
    try {
      spec_from_json(bad, "spec.json");
      FAIL() << v.dump();
    } catch (const ModelError& e) {
      EXPECT_EQ(e.place(), "store");
    }
  }
}

}  // namespace
}  // namespace tensegrity::store
