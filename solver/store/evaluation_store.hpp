// The persistent evaluation store (docs/store-format.md): an SQLite file
// (Debian's libsqlite3) of values already computed, so that a search or a
// sweep stopped at any moment (Ctrl-C, kill -9) resumes where it was and a
// second search over the same model reuses the first's values.
//
// A value is keyed by its CONTEXT, the SHA-256 of a canonical JSON
// description of everything that decides it (the model file's SHA-256, the
// analysis, the objective, the scenarios: store_keys.hpp), and its KEY in
// that context (a placement's actuator labels). A value is written once
// (INSERT OR IGNORE), in batched transactions (every `commit_every_values`
// values or `commit_every_s` seconds, and at the end), in WAL mode with a busy
// timeout, so that several processes may read and write one store at a time.
// A kill loses at most the batch not yet committed; those values are
// computed again, never any committed one.
//
// The meta table names the format, its version and the program version
// that created the store; the models table the model files (by SHA-256) its
// values are of. A store of another program version, or one that holds no
// value of a model this run uses while holding others', is refused
// (ModelError naming the file and the mismatch) unless `reuse` (--reuse-store).
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tensegrity::store {

inline constexpr const char* kStoreFormat = "tensegrity-store";
inline constexpr int kStoreVersion = 1;

struct StoredValue {
  double value = 0.0;     // may be +infinity (an infeasible placement); never NaN
  bool unstable = false;  // rated +infinity unrun: its nominal closed loop is unstable
  bool operator==(const StoredValue&) const = default;
};

struct ModelIdentity {
  std::string file;    // as the run names it (messages)
  std::string sha256;  // of its bytes
};

struct StoreOptions {
  std::string path;
  std::string place = "--store";     // where the path came from, for messages
  std::string program_version;       // empty: this program's (meta.program_version)
  std::vector<ModelIdentity> models;  // the models this run's values are of
  bool reuse = false;                 // --reuse-store: accept another version or model
  double commit_every_s = 0.5;
  std::size_t commit_every_values = 512;
};

// This process's traffic with the store.
struct StoreCounts {
  long values_read = 0;      // found in the store, not computed
  long values_computed = 0;  // computed here and written
  long points_read = 0, points_written = 0;
};

class EvaluationStore {
 public:
  // Opens (or creates) the store. ModelError(path, place, problem): not an
  // SQLite file or not a store, another format version, another program
  // version or model without reuse; std::runtime_error for an I/O failure.
  explicit EvaluationStore(const StoreOptions& options);
  ~EvaluationStore();  // commits what is pending (errors ignored: a value lost is computed again)
  EvaluationStore(const EvaluationStore&) = delete;
  EvaluationStore& operator=(const EvaluationStore&) = delete;

  using Context = std::int64_t;
  // The context of a description (its canonical dump's SHA-256), added when new.
  Context context(const nlohmann::json& description);

  // Thread-safe. find() counts a hit as read; put() a value as computed.
  std::optional<StoredValue> find(Context context, const std::string& key);
  void put(Context context, const std::string& key, const StoredValue& value);

  // A sweep point's key figures, by the hash of what decides them.
  std::optional<nlohmann::json> find_point(const std::string& hash);
  void put_point(const std::string& hash, const nlohmann::json& figures);

  void commit();  // every pending write, now
  StoreCounts counts() const;
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Rows of each table, for tests and `--json` summaries: opens the file
// read-only; nullopt when it cannot be read.
struct StoreSize {
  long contexts = 0, values = 0, points = 0;
};
std::optional<StoreSize> store_size(const std::string& path);

}  // namespace tensegrity::store
