#include "solver/sweep/sweep_run.hpp"

#include "solver/distributed/work_farm.hpp"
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
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <type_traits>

#include <unistd.h>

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
  // Points are written under `out` (the sweep folder, or a rank's scratch folder).
  StudyRunner(const SweepSpec& sweep, const SweepRunOptions& o, store::EvaluationStore* store, std::string out)
      : sweep_(sweep), o_(o), store_(store), out_(std::move(out)) {}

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
      StagedFolder folder((fs::path(out_) / point.folder).string());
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
      record_figures(point, rec);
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

  void record_figures(const SweepPoint& point, const PointRecord& rec) {
    if (store_ && rec.status == PointStatus::Done)
      store_->put_point(store::point_hash(point.spec, model_sha256(point.spec)), to_json(rec.figures, sweep_.kind));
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
  std::string out_;
  std::map<std::string, std::string> sha256_;  // model file -> its SHA-256
  std::string key_, setup_error_;
  std::unique_ptr<CaseStudy> case_;
  std::unique_ptr<SearchStudy> search_;
};

// ---- a point as bytes, for the ranks of an MPI run (solver/distributed/)

void put_bytes(std::string& out, const std::string& b) {
  const std::uint64_t n = b.size();
  out.append(reinterpret_cast<const char*>(&n), 8);
  out += b;
}

std::string get_bytes(const std::string& in, size_t& pos) {
  std::uint64_t n = 0;
  if (pos + 8 > in.size()) throw std::runtime_error("a rank sent a malformed point");
  std::memcpy(&n, in.data() + pos, 8);
  pos += 8;
  if (pos + n > in.size()) throw std::runtime_error("a rank sent a malformed point");
  std::string b = in.substr(pos, n);
  pos += n;
  return b;
}

std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

enum class Packed : char { Done = 'd', Failed = 'f', BadInput = 'e' };

// Runs points into this rank's scratch folder and packs what each wrote (its
// files' bytes), so that rank 0 writes exactly those bytes into the sweep
// folder.
class PointPacker {
 public:
  PointPacker(const SweepSpec& sweep, const SweepRunOptions& o, store::EvaluationStore* store)
      : scratch_((fs::temp_directory_path() / ("tensegrity-sweep-" + std::to_string(::getpid()))).string()),
        runner_(sweep, o, store, scratch_) {}
  ~PointPacker() {
    std::error_code ec;
    fs::remove_all(scratch_, ec);
  }

  std::string pack(const SweepPoint& point) {
    std::string out;
    try {
      const PointRecord rec = runner_.run(point);
      if (rec.status == PointStatus::Failed) {
        out += static_cast<char>(Packed::Failed);
        put_bytes(out, rec.message);
        return out;
      }
      out += static_cast<char>(Packed::Done);
      const fs::path dir = fs::path(scratch_) / point.folder;
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file()) files.push_back(e.path().filename());
      std::sort(files.begin(), files.end());
      put_bytes(out, std::to_string(files.size()));
      for (const auto& f : files) {
        put_bytes(out, f.string());
        put_bytes(out, file_bytes(dir / f));
      }
      fs::remove_all(dir);
    } catch (const ModelError& e) {
      out = static_cast<char>(Packed::BadInput);
      put_bytes(out, e.file());
      put_bytes(out, e.place());
      put_bytes(out, e.problem());
    }
    return out;
  }

 private:
  std::string scratch_;
  StudyRunner runner_;
};

// Rank 0: the packed point written into the sweep folder (staged, then
// renamed, as a point run here is), and its record read back from it.
PointRecord unpack(const std::string& bytes, const SweepPoint& point, const std::string& sweep_dir) {
  PointRecord rec = pending(point);
  size_t pos = 1;
  const Packed kind = bytes.empty() ? Packed::Failed : static_cast<Packed>(bytes[0]);
  if (kind == Packed::BadInput) {
    const std::string file = get_bytes(bytes, pos), place = get_bytes(bytes, pos);
    throw ModelError(file, place, get_bytes(bytes, pos));
  }
  if (kind == Packed::Failed) {
    rec.status = PointStatus::Failed;
    rec.message = bytes.empty() ? "no result" : get_bytes(bytes, pos);
    return rec;
  }
  StagedFolder folder((fs::path(sweep_dir) / point.folder).string());
  const size_t count = std::stoul(get_bytes(bytes, pos));
  for (size_t i = 0; i < count; ++i) {
    const std::string name = get_bytes(bytes, pos);
    if (name.find('/') != std::string::npos || name == ".." || name == ".")
      throw std::runtime_error("a rank sent a malformed point");
    write_file_atomically((fs::path(folder.path()) / name).string(), get_bytes(bytes, pos));
  }
  folder.commit();
  if (auto done = completed_point(sweep_dir, point)) return *done;
  rec.status = PointStatus::Failed;
  rec.message = "the point's files did not read back";
  return rec;
}

// Ranks 1..N-1 of `mpirun -np N tensegrity sweep`: points computed for rank 0.
SweepRun serve_points(const SweepSpec& sweep, const SweepRunOptions& o, const std::vector<SweepPoint>& points) {
  if (!distributed::all_ready(true)) return {};
  SweepRunOptions quiet = o;
  quiet.progress = StudyProgress{};  // rank 0 speaks for the run
  quiet.point_done = nullptr;
  // The sweep's store, opened once rank 0 has made it (it has by now).
  std::unique_ptr<store::EvaluationStore> st;
  std::unique_ptr<PointPacker> packer;
  distributed::serve([&](const std::string& item) {
    const SweepPoint& p = points.at(std::stoul(item));
    if (!packer) {
      st = store::open_run_store(o.store, o.reuse_store, o.out,
                                 {std::visit([](const auto& s) { return s.model; }, p.spec)}, "--store");
      packer = std::make_unique<PointPacker>(sweep, quiet, st.get());
    }
    return packer->pack(p);
  });
  return {};
}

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
  const distributed::World& world = distributed::world();
  if (!world.leader()) return serve_points(sweep, o, points);
  // Under mpirun what only rank 0 checks (the shard, the folder, the store)
  // is agreed on before any work is handed out.
  bool agreed = !world.distributed();
  try {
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
    if (!todo.empty() || world.distributed()) {
      std::vector<std::string> models;
      for (const SweepPoint* p : todo) models.push_back(std::visit([](const auto& s) { return s.model; }, p->spec));
      st = store::open_run_store(o.store, o.reuse_store, o.out, models, "--store");
    }
    write_now();
    if (!agreed) {
      agreed = true;
      if (!distributed::all_ready(true))
        throw std::runtime_error("sweep: a worker rank could not read the sweep (does every rank see the same files?)");
    }
    try {
      if (!world.distributed()) {
        StudyRunner runner(sweep, o, st.get(), o.out);
        for (const SweepPoint* p : todo) {
          finish(runner.run(*p), false);
          ++out.ran;
        }
      } else {
        // Rank 0 hands the points out (and runs some itself); each comes back as its files.
        PointPacker packer(sweep, o, st.get());
        StudyRunner figures(sweep, o, st.get(), o.out);
        distributed::MpiFarm farm([&](const std::string& item) { return packer.pack(points.at(std::stoul(item))); });
        std::vector<std::string> items;
        for (const SweepPoint* p : todo) items.push_back(std::to_string(p->index));
        farm.run(items, [&](size_t k, std::string&& bytes) {
          const PointRecord r = unpack(bytes, *todo[k], o.out);
          figures.record_figures(*todo[k], r);
          finish(r, false);
          ++out.ran;
        });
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
  } catch (...) {
    if (!agreed) distributed::all_ready(false);
    throw;
  }
}

}  // namespace tensegrity
