#include "solver/store/evaluation_store.hpp"

#include "solver/model/model.hpp"
#include "solver/store/content_hash.hpp"

#include <sqlite3.h>

#include <chrono>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <tuple>

namespace tensegrity::store {

// Named (not file-local): EvaluationStore::Impl holds Statements.
namespace sqlite {

using Clock = std::chrono::steady_clock;

constexpr int kBusyTimeoutMs = 60'000;  // another process's commit is milliseconds; a minute is a stuck writer

const char* const kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS models(sha256 TEXT PRIMARY KEY, file TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS contexts(id INTEGER PRIMARY KEY, hash TEXT NOT NULL UNIQUE, description TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS evaluations(
  context INTEGER NOT NULL REFERENCES contexts(id),
  key TEXT NOT NULL,
  value REAL NOT NULL,
  unstable INTEGER NOT NULL,
  PRIMARY KEY(context, key)) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS points(hash TEXT PRIMARY KEY, figures TEXT NOT NULL) WITHOUT ROWID;
)sql";

// One prepared statement, reset after each use.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) != SQLITE_OK)
      throw std::runtime_error(std::string("SQLite: ") + sqlite3_errmsg(db) + " in " + sql);
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& bind(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, std::int64_t v) {
    sqlite3_bind_int64(s_, i, v);
    return *this;
  }
  Statement& bind(int i, double v) {
    sqlite3_bind_double(s_, i, v);
    return *this;
  }
  // true: a row (read it with the column accessors); false: done.
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    const std::string msg = sqlite3_errmsg(db_);
    sqlite3_reset(s_);
    throw std::runtime_error("SQLite: " + msg);
  }
  void reset() {
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  std::string text(int i) const {
    const auto* p = sqlite3_column_text(s_, i);
    return p ? std::string(reinterpret_cast<const char*>(p), static_cast<size_t>(sqlite3_column_bytes(s_, i))) : "";
  }
  double real(int i) const { return sqlite3_column_double(s_, i); }
  std::int64_t integer(int i) const { return sqlite3_column_int64(s_, i); }

 private:
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
};

void exec(sqlite3* db, const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errmsg(db);
    sqlite3_free(err);
    throw std::runtime_error("SQLite: " + msg);
  }
}

std::string short_hash(const std::string& h) { return h.substr(0, 12) + "..."; }

}  // namespace sqlite

using namespace sqlite;

struct EvaluationStore::Impl {
  StoreOptions o;
  sqlite3* db = nullptr;
  std::mutex mutex;
  std::unique_ptr<Statement> find_value, put_value, find_point, put_point;
  // Written here, not yet committed (and found by find before they are).
  std::map<std::pair<Context, std::string>, StoredValue> pending;
  std::map<std::string, std::string> pending_points;
  Clock::time_point last_commit = Clock::now();
  StoreCounts counts;

  ModelError refused(const std::string& place, const std::string& problem) const {
    return ModelError(o.path, place, problem);
  }

  void open() {
    const int opened = sqlite3_open_v2(o.path.c_str(), &db,
                                       SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX, nullptr);
    if (opened != SQLITE_OK)
      throw refused("", std::string("cannot be opened as a store (") + (db ? sqlite3_errmsg(db) : sqlite3_errstr(opened)) +
                            "; given by " + o.place + ")");
    sqlite3_busy_timeout(db, kBusyTimeoutMs);
    // Journal mode is the first read of the file: a file that is not SQLite
    // fails here. Two processes opening a new store at once may find it
    // locked while the other switches it to WAL, and SQLite's busy handler
    // does not cover that switch: retried here for as long.
    const auto t0 = Clock::now();
    int rc = SQLITE_BUSY;
    std::string why;
    while (true) {
      char* err = nullptr;
      rc = sqlite3_exec(db, "PRAGMA journal_mode=WAL", nullptr, nullptr, &err);
      why = err ? err : sqlite3_errmsg(db);
      sqlite3_free(err);
      if ((rc != SQLITE_BUSY && rc != SQLITE_LOCKED) ||
          std::chrono::duration<double>(Clock::now() - t0).count() * 1000 > kBusyTimeoutMs)
        break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (rc != SQLITE_OK) throw refused("", "is not a tensegrity store (SQLite: " + why + "; given by " + o.place + ")");
    exec(db, "PRAGMA synchronous=NORMAL");  // WAL: a commit survives the process's death (not a power cut)
  }

  void check_meta() {
    exec(db, "BEGIN IMMEDIATE");
    try {
      {
        Statement tables(db, "SELECT count(*) FROM sqlite_schema WHERE type='table' AND name NOT IN "
                             "('meta','models','contexts','evaluations','points')");
        tables.step();
        if (tables.integer(0) > 0)
          throw refused("", "is an SQLite file but not a tensegrity store (it has other tables; given by " + o.place + ")");
      }
      exec(db, kSchema);
      std::map<std::string, std::string> meta;
      {
        Statement m(db, "SELECT key, value FROM meta");
        while (m.step()) meta[m.text(0)] = m.text(1);
      }
      if (meta.empty()) {
        Statement put(db, "INSERT INTO meta(key, value) VALUES(?1, ?2)");
        for (const auto& [k, v] : std::map<std::string, std::string>{{"format", kStoreFormat},
                                                                      {"format_version", std::to_string(kStoreVersion)},
                                                                      {"program_version", o.program_version}}) {
          put.bind(1, k).bind(2, v).step();
          put.reset();
        }
      } else {
        if (meta["format"] != kStoreFormat)
          throw refused("meta.format", "is '" + meta["format"] + "', not " + kStoreFormat);
        if (meta["format_version"] != std::to_string(kStoreVersion))
          throw refused("meta.format_version", "is " + meta["format_version"] + "; this program reads version " +
                                                   std::to_string(kStoreVersion) + " (give another " + o.place + ")");
        if (meta["program_version"] != o.program_version && !o.reuse)
          throw refused("meta.program_version",
                        "the store was written by tensegrity " + meta["program_version"] + ", this is " +
                            o.program_version + " (its values may differ); give --reuse-store to use it anyway, or "
                            "another " + o.place);
      }
      std::map<std::string, std::string> known;  // sha256 -> file
      {
        Statement m(db, "SELECT sha256, file FROM models");
        while (m.step()) known[m.text(0)] = m.text(1);
      }
      if (!known.empty() && !o.reuse)
        for (const ModelIdentity& mi : o.models)
          if (!known.count(mi.sha256)) {
            const auto& [h, f] = *known.begin();
            throw refused("models", "holds values of " + f + " (sha256 " + short_hash(h) + ")" +
                                        (known.size() > 1 ? " and " + std::to_string(known.size() - 1) + " other model(s)" : "") +
                                        ", not of " + mi.file + " (sha256 " + short_hash(mi.sha256) +
                                        "): the model changed or is another; give --reuse-store to add its values "
                                        "to this store, or another " + o.place);
          }
      Statement add(db, "INSERT OR IGNORE INTO models(sha256, file) VALUES(?1, ?2)");
      for (const ModelIdentity& mi : o.models) {
        add.bind(1, mi.sha256).bind(2, mi.file).step();
        add.reset();
      }
      exec(db, "COMMIT");
    } catch (...) {
      sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
  }

  void prepare() {
    find_value = std::make_unique<Statement>(db, "SELECT value, unstable FROM evaluations WHERE context=?1 AND key=?2");
    put_value = std::make_unique<Statement>(
        db, "INSERT OR IGNORE INTO evaluations(context, key, value, unstable) VALUES(?1, ?2, ?3, ?4)");
    find_point = std::make_unique<Statement>(db, "SELECT figures FROM points WHERE hash=?1");
    put_point = std::make_unique<Statement>(db, "INSERT OR IGNORE INTO points(hash, figures) VALUES(?1, ?2)");
  }

  void close() {  // the statements first: a connection with live statements does not close
    find_value.reset();
    put_value.reset();
    find_point.reset();
    put_point.reset();
    sqlite3_close(db);
    db = nullptr;
  }

  // Called with the mutex held.
  void commit_locked() {
    if (pending.empty() && pending_points.empty()) {
      last_commit = Clock::now();
      return;
    }
    exec(db, "BEGIN IMMEDIATE");
    try {
      for (const auto& [ck, v] : pending) {
        put_value->bind(1, ck.first).bind(2, ck.second).bind(3, v.value).bind(4, std::int64_t{v.unstable});
        put_value->step();
        put_value->reset();
      }
      for (const auto& [h, f] : pending_points) {
        put_point->bind(1, h).bind(2, f).step();
        put_point->reset();
      }
      exec(db, "COMMIT");
    } catch (const std::exception& e) {
      sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
      throw std::runtime_error(o.path + ": writing the store failed: " + e.what());
    }
    pending.clear();
    pending_points.clear();
    last_commit = Clock::now();
  }

  void maybe_commit_locked() {
    if (pending.size() + pending_points.size() >= o.commit_every_values ||
        std::chrono::duration<double>(Clock::now() - last_commit).count() >= o.commit_every_s)
      commit_locked();
  }
};

EvaluationStore::EvaluationStore(const StoreOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->o = options;
  if (impl_->o.program_version.empty()) impl_->o.program_version = TENSEGRITY_VERSION;
  try {
    impl_->open();
    impl_->check_meta();
    impl_->prepare();
  } catch (...) {
    impl_->close();
    throw;
  }
}

EvaluationStore::~EvaluationStore() {
  try {
    std::lock_guard lock(impl_->mutex);
    impl_->commit_locked();
  } catch (...) {
  }
  impl_->close();
}

EvaluationStore::Context EvaluationStore::context(const nlohmann::json& description) {
  const std::string text = description.dump();  // nlohmann orders object keys: canonical
  const std::string hash = sha256_hex(text);
  std::lock_guard lock(impl_->mutex);
  sqlite3* db = impl_->db;
  Statement add(db, "INSERT OR IGNORE INTO contexts(hash, description) VALUES(?1, ?2)");
  add.bind(1, hash).bind(2, text).step();
  Statement get(db, "SELECT id FROM contexts WHERE hash=?1");
  get.bind(1, hash);
  if (!get.step()) throw std::runtime_error(impl_->o.path + ": a context was not written");
  return get.integer(0);
}

std::optional<StoredValue> EvaluationStore::find(Context context, const std::string& key) {
  std::lock_guard lock(impl_->mutex);
  Impl& s = *impl_;
  if (auto it = s.pending.find({context, key}); it != s.pending.end()) {
    ++s.counts.values_read;
    return it->second;
  }
  Statement& q = *s.find_value;
  q.bind(1, context).bind(2, key);
  std::optional<StoredValue> out;
  if (q.step()) out = StoredValue{q.real(0), q.integer(1) != 0};
  q.reset();
  if (out) ++s.counts.values_read;
  return out;
}

void EvaluationStore::put(Context context, const std::string& key, const StoredValue& value) {
  std::lock_guard lock(impl_->mutex);
  impl_->pending.emplace(std::pair{context, key}, value);
  ++impl_->counts.values_computed;
  impl_->maybe_commit_locked();
}

std::optional<nlohmann::json> EvaluationStore::find_point(const std::string& hash) {
  std::lock_guard lock(impl_->mutex);
  Impl& s = *impl_;
  std::optional<std::string> text;
  if (auto it = s.pending_points.find(hash); it != s.pending_points.end()) text = it->second;
  if (!text) {
    Statement& q = *s.find_point;
    q.bind(1, hash);
    if (q.step()) text = q.text(0);
    q.reset();
  }
  if (!text) return std::nullopt;
  ++s.counts.points_read;
  return nlohmann::json::parse(*text);
}

void EvaluationStore::put_point(const std::string& hash, const nlohmann::json& figures) {
  std::lock_guard lock(impl_->mutex);
  impl_->pending_points.emplace(hash, figures.dump());
  ++impl_->counts.points_written;
  impl_->maybe_commit_locked();
}

void EvaluationStore::commit() {
  std::lock_guard lock(impl_->mutex);
  impl_->commit_locked();
}

StoreCounts EvaluationStore::counts() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->counts;
}

const std::string& EvaluationStore::path() const { return impl_->o.path; }

std::optional<StoreSize> store_size(const std::string& path) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    return std::nullopt;
  }
  sqlite3_busy_timeout(db, kBusyTimeoutMs);
  std::optional<StoreSize> out;
  try {
    StoreSize s;
    for (auto [table, n] : {std::pair{"contexts", &s.contexts}, std::pair{"evaluations", &s.values},
                            std::pair{"points", &s.points}}) {
      Statement q(db, (std::string("SELECT count(*) FROM ") + table).c_str());
      q.step();
      *n = q.integer(0);
    }
    out = s;
  } catch (const std::exception&) {
  }
  sqlite3_close(db);
  return out;
}

}  // namespace tensegrity::store
