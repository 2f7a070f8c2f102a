// "Evaluate these items": the one interface the sweep runner and the
// placement searches hand their work to (docs/distributed.md). An item and
// its result are bytes (a placement's slots, a sweep point's index; a value,
// a point's files), so that the work can cross processes.
//
// - LocalFarm: a thread pool of this process.
// - MpiFarm (built when CMake finds MPI; `mpirun -np N tensegrity ...`):
//   rank 0 hands the items out one at a time, two in flight per worker rank
//   so that none waits for its next item (dynamic load balancing), and works
//   on items itself between messages; ranks 1..N-1 serve() until rank 0's
//   farm ends. Every rank runs the same command on the same input, so each
//   builds what computing an item needs (the study) itself.
//
// Results reach the caller's `done` on the calling thread, in the order
// they come in; callers key them by index, so what they write does not
// depend on which rank computed what.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace tensegrity::distributed {

using Bytes = std::string;
using Compute = std::function<Bytes(const Bytes& item)>;
using Done = std::function<void(std::size_t index, Bytes&& result)>;

// This process in the run: MPI's world under mpirun (when built with MPI),
// else rank 0 of 1.
struct World {
  int rank = 0, size = 1;
  bool leader() const { return rank == 0; }
  bool distributed() const { return size > 1; }
};
// MPI_Init when the process was started by mpirun (Open MPI's or a PMI
// launcher's environment) and the build has MPI; call once, from main.
void init(int* argc, char*** argv);
void finalize();  // MPI_Finalize when init started MPI
const World& world();
bool built_with_mpi();

// Every rank says whether its set-up succeeded; true when all did
// (collective: every rank calls it once before serving or handing out work).
bool all_ready(bool ok);

class Farm {
 public:
  virtual ~Farm() = default;
  // compute(items[i]) for every i; done(i, result) for each (on this thread).
  // An item that throws on any rank: std::runtime_error with its message,
  // after the items already handed out are back.
  virtual void run(const std::vector<Bytes>& items, const Done& done) = 0;
  // The results in the items' order.
  std::vector<Bytes> map(const std::vector<Bytes>& items);
};

class LocalFarm : public Farm {
 public:
  LocalFarm(Compute compute, int threads);
  ~LocalFarm() override;
  void run(const std::vector<Bytes>& items, const Done& done) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Rank 0 of a distributed world: `compute` is what rank 0 runs on items
// itself. The destructor tells every worker rank to stop serving.
class MpiFarm : public Farm {
 public:
  explicit MpiFarm(Compute compute);
  ~MpiFarm() override;
  void run(const std::vector<Bytes>& items, const Done& done) override;

 private:
  Compute compute_;
};

// Ranks 1..N-1: computes the items rank 0 sends until its farm ends. An item
// that throws is sent back as its error (and serving goes on).
void serve(const Compute& compute);

}  // namespace tensegrity::distributed
