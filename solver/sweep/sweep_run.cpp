#include "solver/sweep/sweep_run.hpp"

#include "solver/io/atomic_file.hpp"
#include "solver/io/file_names.hpp"
#include "solver/io/optimize_files.hpp"
#include "solver/io/result_files.hpp"
#include "solver/io/spec_file.hpp"
#include "solver/io/sweep_file.hpp"
#include "solver/model/input_file.hpp"
#include "solver/model/limits.hpp"
#include "solver/model/model.hpp"
#include "solver/store/content_hash.hpp"
#include "solver/store/run_store.hpp"
#include "solver/store/store_keys.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <type_traits>

namespace tensegrity {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// Points that may share one prepared study: the same model and analysis
// (and, for a search, the same objective).
std::string study_key(const AnySpec& spec) {
  if (const auto* c = std::get_if<CaseSpec>(&spec)) {
    CaseSpec k;
    k.model = c->model;
    k.analysis = c->analysis;
    return to_json(k).dump();
  }
  const auto& s = std::get<SearchSpec>(spec);
  SearchSpec k;
  k.model = s.model;
  k.analysis = s.analysis;
  k.node_max = s.node_max;
  k.node = s.node;
  k.alpha = s.alpha;
  k.beta = s.beta;
  return to_json(k).dump();
}

std::string point_name(const SweepSpec& sweep, const SweepPoint& p) {
  std::string s = "point " + std::to_string(p.index) + " (";
  for (size_t a = 0; a < sweep.axes.size(); ++a)
    s += (a ? ", " : "") + sweep.axes[a].field + " = " + value_text(p.values[a]);
  return s + ")";
}

PointRecord pending(const SweepPoint& p) {
  PointRecord r;
  r.index = p.index;
  r.folder = p.folder;
  r.values = p.values;
  return r;
}

// One study and the points it runs, each written to its staged folder.
class StudyRunner {
 public:
  StudyRunner(const SweepSpec& sweep, const SweepRunOptions& o, store::EvaluationStore* store)
      : sweep_(sweep), o_(o), store_(store) {}

  // Runs `point` (building the study when its key changed).
  PointRecord run(const SweepPoint& point) {
    PointRecord rec = pending(point);
    const std::string key = study_key(point.spec);
    try {
      if (key != key_) {
        case_.reset();
        search_.reset();
        key_.clear();
        setup_error_.clear();
        try {
          if (const auto* c = std::get_if<CaseSpec>(&point.spec)) case_ = std::make_unique<CaseStudy>(*c, o_.progress);
          else {
            search_ = std::make_unique<SearchStudy>(std::get<SearchSpec>(point.spec), o_.progress);
            search_->persist_in(store_);
          }
        } catch (const ModelError&) {
          throw;
        } catch (const std::exception& e) {
          setup_error_ = e.what();  // every point of this study fails so
        }
        key_ = key;
      }
      if (!setup_error_.empty()) throw std::runtime_error(setup_error_);
      StagedFolder folder((fs::path(o_.out) / point.folder).string());
      if (case_) {
        const CaseOutcome c = case_->run(std::get<CaseSpec>(point.spec), StudyProgress{});
        write_simulation(folder.path(), c.record);
        rec.figures = figures_of(c.record.result);
        rec.seconds = c.record.result.wall_time_s;
      } else {
        const SearchRecord s = search_->run(std::get<SearchSpec>(point.spec), nullptr, StudyProgress{});
        write_optimize_file(folder.path(), s);
        rec.figures = figures_of(s);
        rec.seconds = s.result.wall_time_s;
      }
      write_spec_file((fs::path(folder.path()) / kSpecFile).string(), point.spec);  // last: the point is whole
      folder.commit();
      rec.status = PointStatus::Done;
      if (store_) store_->put_point(store::point_hash(point.spec, model_sha256(point.spec)), to_json(rec.figures, sweep_.kind));
    } catch (const ModelError& e) {
      throw ModelError(sweep_.file, point_name(sweep_, point), e.what());
    } catch (const std::logic_error&) {
      throw;
    } catch (const std::exception& e) {
      rec.status = PointStatus::Failed;
      rec.message = e.what();
    }
    return rec;
  }

 private:
  std::string model_sha256(const AnySpec& spec) {
    const std::string model = std::visit([](const auto& s) { return s.model; }, spec);
    auto it = sha256_.find(model);
    if (it == sha256_.end()) it = sha256_.emplace(model, store::file_sha256(model, limits::kMaxModelFileBytes)).first;
    return it->second;
  }

  const SweepSpec& sweep_;
  const SweepRunOptions& o_;
  store::EvaluationStore* store_;
  std::map<std::string, std::string> sha256_;  // model file -> its SHA-256
  std::string key_, setup_error_;
  std::unique_ptr<CaseStudy> case_;
  std::unique_ptr<SearchStudy> search_;
};

}  // namespace

void require_sweep_folder(const std::string& dir, const std::string& flag) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st)) throw ModelError(dir, flag, "exists and is not a folder");
  if (fs::is_empty(dir, ec) || holds_sweep_results(dir)) return;
  throw ModelError(dir, flag,
                   std::string("holds files and no ") + kSweepFile +
                       "; give a new or empty folder, or the folder of an earlier run of a sweep to resume it");
}

std::optional<PointRecord> completed_point(const std::string& sweep_dir, const SweepPoint& point) {
  const fs::path dir = fs::path(sweep_dir) / point.folder;
  std::error_code ec;
  if (!fs::is_regular_file(dir / kSpecFile, ec)) return std::nullopt;
  const InputRecordsPaused own_files;  // read back to resume, not inputs
  try {
    if (to_json(read_spec_file((dir / kSpecFile).string())) != to_json(point.spec)) return std::nullopt;
    PointRecord rec = pending(point);
    if (std::holds_alternative<CaseSpec>(point.spec)) {
      const SimulationRecord s = read_simulation(dir.string());
      rec.figures = figures_of(s.result);
      rec.seconds = s.result.wall_time_s;
    } else {
      const SearchRecord s = read_optimize_file(dir.string());
      rec.figures = figures_of(s);
      rec.seconds = s.result.wall_time_s;
    }
    rec.status = PointStatus::Done;
    return rec;
  } catch (const std::exception&) {
    return std::nullopt;  // not whole, or another point's: run it again
  }
}

SweepRun run_sweep(const SweepSpec& sweep, const SweepRunOptions& o) {
  const auto t0 = Clock::now();
  std::vector<SweepPoint> points = expand_points(sweep, o.allow_large);
  if (o.shard && (o.shard->count < 1 || o.shard->index >= o.shard->count))
    throw ModelError("command line", "--shard", "'" + o.shard->text() + "': the index must be below the count");
  require_sweep_folder(o.out, "--out");
  fs::create_directories(fs::path(o.out) / kSweepPointsDir);

  SweepRun out;
  SweepRecord& rec = out.record;
  rec.sweep = sweep;
  rec.id = sweep_id(sweep);
  rec.point_count = points.size();
  rec.shard = o.shard;
  std::vector<const SweepPoint*> mine;
  for (const auto& p : points)
    if (!o.shard || o.shard->holds(p.index)) mine.push_back(&p);
  for (const SweepPoint* p : mine) rec.points.push_back(pending(*p));
  std::map<std::size_t, std::size_t> slot;  // point index -> rec.points
  for (size_t i = 0; i < mine.size(); ++i) slot[mine[i]->index] = i;

  auto elapsed = [&t0] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  auto last_write = Clock::now();
  auto write_now = [&] {
    rec.seconds = elapsed();
    write_sweep_results(o.out, rec);
    last_write = Clock::now();
  };
  std::size_t through = 0;
  auto finish = [&](const PointRecord& r, bool reused) {
    rec.points[slot.at(r.index)] = r;
    ++through;
    if (o.point_done) o.point_done(r, reused, through, mine.size());
    if (std::chrono::duration<double>(Clock::now() - last_write).count() >= o.rewrite_every_s) write_now();
  };

  // Points already whole in the folder first; then the rest grouped by
  // study (in order of first appearance), so each study is prepared once.
  std::vector<const SweepPoint*> todo;
  for (const SweepPoint* p : mine) {
    if (auto done = completed_point(o.out, *p)) {
      ++out.reused;
      finish(*done, true);
    } else {
      todo.push_back(p);
    }
  }
  std::map<std::string, size_t> group_of;
  std::map<std::size_t, size_t> group;  // point index -> its study's order
  for (const SweepPoint* p : todo) group[p->index] = group_of.emplace(study_key(p->spec), group_of.size()).first->second;
  std::stable_sort(todo.begin(), todo.end(), [&group](const SweepPoint* a, const SweepPoint* b) {
    return group.at(a->index) < group.at(b->index);
  });
  std::unique_ptr<store::EvaluationStore> st;
  if (!todo.empty()) {
    std::vector<std::string> models;
    for (const SweepPoint* p : todo) models.push_back(std::visit([](const auto& s) { return s.model; }, p->spec));
    st = store::open_run_store(o.store, o.reuse_store, o.out, models, "--store");
  }
  write_now();
  StudyRunner runner(sweep, o, st.get());
  try {
    for (const SweepPoint* p : todo) {
      finish(runner.run(*p), false);
      ++out.ran;
    }
  } catch (...) {
    write_now();  // the points through so far, the others pending
    throw;
  }
  write_now();
  if (st) {
    st->commit();
    out.store = store::store_summary(*st);
  }
  return out;
}

}  // namespace tensegrity
