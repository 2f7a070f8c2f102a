#include "solver/store/run_store.hpp"

#include "solver/io/file_names.hpp"
#include "solver/model/limits.hpp"
#include "solver/model/model.hpp"
#include "solver/store/content_hash.hpp"

#include <filesystem>
#include <set>

namespace tensegrity::store {

namespace fs = std::filesystem;

std::unique_ptr<EvaluationStore> open_run_store(const std::optional<std::string>& path, bool reuse,
                                                const std::string& out_dir, const std::vector<std::string>& models,
                                                const std::string& place) {
  if (path && path->empty()) return nullptr;
  StoreOptions o;
  o.reuse = reuse;
  o.place = place;
  if (path) {
    o.path = *path;
  } else {
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec) throw ModelError(out_dir, "", "cannot be made a folder (" + ec.message() + ")");
    o.path = (fs::path(out_dir) / kStoreFile).string();
  }
  std::set<std::string> seen;
  for (const std::string& m : models)
    if (seen.insert(m).second) o.models.push_back({m, file_sha256(m, limits::kMaxModelFileBytes)});
  return std::make_unique<EvaluationStore>(o);
}

nlohmann::json store_summary(const EvaluationStore& store) {
  const StoreCounts c = store.counts();
  return {{"path", store.path()}, {"values_read", c.values_read}, {"values_computed", c.values_computed}};
}

}  // namespace tensegrity::store
