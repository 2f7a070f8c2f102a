// Running a sweep (docs/sweep-format.md): every point of the sweep (or of
// one shard of it) through the study layer, each into its own folder
// DIR/points/NAME with the ordinary result files and its spec.json, then
// DIR/sweep.json and DIR/sweep.csv. With a store (solver/store/), the
// searches of every point read and write its values, so a point stopped in
// the middle of its search resumes where it was. Points that share a model and analysis
// share one prepared study (CaseStudy, SearchStudy). A folder of an earlier
// run is resumed: a point whose folder holds its own spec.json and whole
// result files is read back, not run again; any other is (re)run. A point
// folder appears whole or not at all (it is staged, then renamed), so a run
// killed at any moment leaves only whole points.
#pragma once

#include "solver/study/study.hpp"
#include "solver/sweep/sweep_record.hpp"

#include <functional>
#include <optional>
#include <string>

namespace tensegrity {

struct SweepRunOptions {
  std::string out;              // the sweep folder
  std::optional<Shard> shard;   // only this part of the points
  bool allow_large = false;     // more than kSweepPointLimit points
  StudyProgress progress;       // warnings and notes of the studies
  // After each point of this run: the point, whether it was read back from
  // an earlier run, and how many of this run's points are through.
  std::function<void(const PointRecord&, bool reused, std::size_t done, std::size_t total)> point_done;
  double rewrite_every_s = 5.0;  // sweep.json and sweep.csv rewritten at most this often while running
  // The evaluation store (docs/store-format.md) the points' searches read and
  // write and each point's key figures go to: absent, DIR/store.sqlite; "":
  // none. reuse_store: accept one of another program version or model.
  std::optional<std::string> store;
  bool reuse_store = false;
};

struct SweepRun {
  SweepRecord record;
  std::size_t reused = 0, ran = 0;
  nlohmann::json store;  // store_summary (solver/store/run_store.hpp); null without a store
};

// Throws ModelError for bad input (the sweep file and its place, --out,
// --shard), before any point runs where it can be seen from the document,
// else at the point (its folder named); a run that fails otherwise (a
// diverging closed loop) is that point's status "failed" with the message.
SweepRun run_sweep(const SweepSpec& sweep, const SweepRunOptions& options);

// The point's folder under `sweep_dir` holds the point's own spec and whole
// result files: its record (status done, figures from the files); nullopt
// otherwise. Never throws for a bad folder.
std::optional<PointRecord> completed_point(const std::string& sweep_dir, const SweepPoint& point);

// Refuses (ModelError naming `flag`) a folder that exists and is not a
// folder, or holds files and no sweep.json.
void require_sweep_folder(const std::string& dir, const std::string& flag);

}  // namespace tensegrity
