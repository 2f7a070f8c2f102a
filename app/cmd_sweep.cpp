// `tensegrity sweep SWEEP.json --out DIR [--shard i/N] [--allow-large]`: a
// parameter sweep (docs/sweep-format.md) run point by point through the
// study layer (solver/sweep/), each point's files in DIR/points/NAME, the
// whole in DIR/sweep.json and DIR/sweep.csv; a rerun over DIR resumes it.
// `tensegrity merge PART... --out DIR` joins shards (docs/distributed.md).
#include "app/command.hpp"
#include "app/options.hpp"
#include "app/output_style.hpp"
#include "solver/distributed/work_farm.hpp"
#include "solver/io/sweep_file.hpp"
#include "solver/sweep/sweep_merge.hpp"
#include "solver/sweep/sweep_run.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace tensegrity::app {
namespace {

namespace fs = std::filesystem;

struct SweepFlags {
  std::string sweep, out, shard, store;
  bool allow_large = false, list = false, no_store = false, reuse_store = false;
  OutputStyle output;
};

// "i/N": part i (0-based) of N.
Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  auto whole = [](const std::string& s, std::size_t& v) {
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return !s.empty() && ec == std::errc() && p == s.data() + s.size() && s.find_first_not_of("0123456789") == std::string::npos;
  };
  Shard s;
  if (slash == std::string::npos || !whole(text.substr(0, slash), s.index) || !whole(text.substr(slash + 1), s.count))
    throw ModelError(kCommandLine, "--shard", "'" + text + "' is not i/N (part i of N, counted from 0)");
  if (s.count < 1 || s.count > kSweepPointCap)
    throw ModelError(kCommandLine, "--shard", "'" + text + "': N must be 1.." + std::to_string(kSweepPointCap));
  if (s.index >= s.count)
    throw ModelError(kCommandLine, "--shard",
                     "'" + text + "': the index is out of range 0.." + std::to_string(s.count - 1) + " (counted from 0)");
  return s;
}

std::string figure_text(const PointRecord& p) {
  if (p.status == PointStatus::Failed) return "failed: " + p.message;
  char buf[96];
  std::snprintf(buf, sizeof buf, "objective %.6g", p.figures.objective);
  return buf;
}

nlohmann::json counts_json(const SweepRecord& r) {
  return {{"points", r.points.size()},
          {"done", r.count(PointStatus::Done)},
          {"failed", r.count(PointStatus::Failed)},
          {"pending", r.count(PointStatus::Pending)}};
}

// --list: the points (of the shard) and their folders, nothing run.
int list_points(const SweepFlags& f, const SweepSpec& sweep) {
  const std::vector<SweepPoint> points = expand_points(sweep, f.allow_large);
  const std::optional<Shard> shard = f.shard.empty() ? std::nullopt : std::optional<Shard>(parse_shard(f.shard));
  nlohmann::json listed = nlohmann::json::array();
  for (const auto& p : points) {
    if (shard && !shard->holds(p.index)) continue;
    if (f.output.json) listed.push_back({{"index", p.index}, {"folder", p.folder}, {"spec", to_json(p.spec)}});
    else if (f.output.text()) std::printf("%zu %s\n", p.index, p.folder.c_str());
  }
  if (f.output.json) {
    nlohmann::json j = summary_json("sweep");
    j["sweep"] = f.sweep;
    j["id"] = sweep_id(sweep);
    j["point_count"] = points.size();
    if (shard) j["shard"] = shard->text();
    j["points"] = listed;
    print_json(j);
  }
  return kExitOk;
}

int run_sweep_command(const SweepFlags& f) {
  const SweepSpec sweep = read_sweep_file(f.sweep);
  if (f.list) return distributed::world().leader() ? list_points(f, sweep) : kExitOk;
  if (f.out.empty()) throw ModelError(kCommandLine, "--out", "is required (the sweep folder), unless --list");
  SweepRunOptions o;
  o.out = f.out;
  o.allow_large = f.allow_large;
  if (!f.shard.empty()) o.shard = parse_shard(f.shard);
  if (f.no_store) o.store = "";
  else if (!f.store.empty()) o.store = f.store;
  o.reuse_store = f.reuse_store;
  o.progress.warning = [](const std::string& line) { std::cerr << line << "\n"; };
  if (f.output.progress()) {
    o.progress.note = [](const std::string& line) { std::cerr << line << "\n"; };
    o.point_done = [](const PointRecord& p, bool reused, std::size_t done, std::size_t total) {
      std::cerr << "sweep: " << done << "/" << total << " " << p.folder << ": "
                << (reused ? "already done, " : "") << figure_text(p) << "\n";
    };
  }
  if (!distributed::world().leader()) {  // a worker rank of mpirun: rank 0 writes and reports
    o.progress = StudyProgress{};
    o.point_done = nullptr;
    run_sweep(sweep, o);
    return kExitOk;
  }
  const SweepRun run = run_sweep(sweep, o);
  const SweepRecord& r = run.record;
  const std::string json_file = (fs::path(f.out) / kSweepFile).string(), csv = (fs::path(f.out) / kSweepTableFile).string();
  if (f.output.json) {
    nlohmann::json j = summary_json("sweep");
    j["sweep"] = f.sweep;
    j["id"] = r.id;
    j["point_count"] = r.point_count;
    if (r.shard) j["shard"] = r.shard->text();
    j.update(counts_json(r));
    j["ran"] = run.ran;
    j["reused"] = run.reused;
    j["out"] = f.out;
    j["files"] = {{"sweep", json_file}, {"table", csv}};
    j["seconds"] = r.seconds;
    if (!run.store.is_null()) j["store"] = run.store;
    print_json(j);
  } else if (f.output.text()) {
    std::printf("sweep: %zu point(s)%s: %zu done (%zu run, %zu already done), %zu failed (%.2f s)\n", r.points.size(),
                r.shard ? (" of " + std::to_string(r.point_count) + " (shard " + r.shard->text() + ")").c_str() : "",
                r.count(PointStatus::Done), run.ran - r.count(PointStatus::Failed), run.reused,
                r.count(PointStatus::Failed), r.seconds);
    if (!run.store.is_null())
      std::printf("store %s: %ld value(s) read, %ld computed\n", run.store["path"].get<std::string>().c_str(),
                  run.store["values_read"].get<long>(), run.store["values_computed"].get<long>());
    std::printf("wrote %s and %s\n", json_file.c_str(), csv.c_str());
  }
  return r.count(PointStatus::Failed) ? kExitCheckFailed : kExitOk;
}

RegisterCommand reg_sweep(
    "sweep", "Run a parameter sweep (a base spec and axes): a folder per point, sweep.json and sweep.csv",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<SweepFlags>();
      sub.add_option("SWEEP", o->sweep, "Sweep file (JSON, docs/sweep-format.md)")->required();
      sub.add_option("--out,-o", o->out, "Sweep folder (a rerun over it resumes the sweep)");
      sub.add_flag("--list", o->list, "List the points (index and folder; with --json their specs) and run nothing");
      sub.add_option("--shard", o->shard,
                     "Run only part i of N (i counted from 0: the points whose index is i modulo N), for job arrays; "
                     "join the parts with `tensegrity merge`");
      sub.add_flag("--allow-large", o->allow_large,
                   "Run a sweep of more than " + std::to_string(kSweepPointLimit) + " points");
      add_store_flags(sub, o->store, o->no_store, o->reuse_store);
      o->output.add(sub);
      return [o] { return run_sweep_command(*o); };
    },
    45);

struct MergeFlags {
  std::vector<std::string> parts;
  std::string out;
  OutputStyle output;
};

int run_merge_command(const MergeFlags& f) {
  const SweepMerge m = merge_sweeps(f.parts, f.out);
  const SweepRecord& r = m.record;
  if (f.output.json) {
    nlohmann::json j = summary_json("merge");
    j["parts"] = f.parts;
    j["id"] = r.id;
    j.update(counts_json(r));
    j["copied"] = m.copied;
    j["kept"] = m.kept;
    j["out"] = f.out;
    j["files"] = {{"sweep", (fs::path(f.out) / kSweepFile).string()}, {"table", (fs::path(f.out) / kSweepTableFile).string()}};
    print_json(j);
  } else if (f.output.text()) {
    std::printf("merge: %zu part(s), %zu point(s): %zu done, %zu failed; %zu folder(s) copied into %s\n",
                f.parts.size(), r.points.size(), r.count(PointStatus::Done), r.count(PointStatus::Failed), m.copied,
                f.out.c_str());
  }
  return r.count(PointStatus::Failed) ? kExitCheckFailed : kExitOk;
}

RegisterCommand reg_merge(
    "merge", "Join the shards of one sweep (sweep --shard i/N) into the folder one run writes",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<MergeFlags>();
      sub.add_option("PART", o->parts, "Folders of the parts (each a sweep --shard output)")->required();
      sub.add_option("--out,-o", o->out, "Folder of the whole sweep")->required();
      o->output.add(sub);
      return [o] { return run_merge_command(*o); };
    },
    46);

}  // namespace
}  // namespace tensegrity::app
