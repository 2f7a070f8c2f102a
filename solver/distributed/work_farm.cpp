#include "solver/distributed/work_farm.hpp"

#include "solver/placement/placement_search.hpp"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <exception>
#include <mutex>
#include <stdexcept>

#if TENSEGRITY_HAVE_MPI
// The C API only (Open MPI's and MPICH's deprecated C++ bindings left out).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace tensegrity::distributed {

namespace {

World g_world;
bool g_started = false;

// Message tags between rank 0 and the workers.
constexpr int kTagItem = 1;    // rank 0 -> worker: [index: 8 bytes][item]
constexpr int kTagResult = 2;  // worker -> rank 0: [index: 8 bytes][ok: 1 byte][result or error message]
constexpr int kTagStop = 3;    // rank 0 -> worker: serving ends
constexpr int kInFlight = 2;   // items handed to a worker before its first result is back

Bytes frame(std::uint64_t index, const Bytes& body, int ok = -1) {
  Bytes out(8, '\0');
  std::memcpy(out.data(), &index, 8);
  if (ok >= 0) out += static_cast<char>(ok);
  return out + body;
}

std::uint64_t index_of(const Bytes& msg) {
  std::uint64_t i = 0;
  std::memcpy(&i, msg.data(), 8);
  return i;
}

bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace

bool built_with_mpi() {
#if TENSEGRITY_HAVE_MPI
  return true;
#else
  return false;
#endif
}

void init(int* argc, char*** argv) {
#if TENSEGRITY_HAVE_MPI
  if (g_started || !launched_by_mpirun()) return;
  int provided = 0;
  // Only the thread that called init talks to MPI (a search's pool threads never do).
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  g_started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_world.size);
#else
  (void)argc;
  (void)argv;
#endif
}

void finalize() {
#if TENSEGRITY_HAVE_MPI
  if (g_started) MPI_Finalize();
  g_started = false;
#endif
}

const World& world() { return g_world; }

bool all_ready(bool ok) {
#if TENSEGRITY_HAVE_MPI
  if (!g_world.distributed()) return ok;
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
  return all != 0;
#else
  return ok;
#endif
}

std::vector<Bytes> Farm::map(const std::vector<Bytes>& items) {
  std::vector<Bytes> out(items.size());
  run(items, [&out](std::size_t i, Bytes&& r) { out[i] = std::move(r); });
  return out;
}

// ---- local

struct LocalFarm::Impl {
  Compute compute;
  placement::ThreadPool pool;
  Impl(Compute c, int threads) : compute(std::move(c)), pool(threads) {}
};

LocalFarm::LocalFarm(Compute compute, int threads) : impl_(std::make_unique<Impl>(std::move(compute), threads)) {}
LocalFarm::~LocalFarm() = default;

void LocalFarm::run(const std::vector<Bytes>& items, const Done& done) {
  std::vector<Bytes> results(items.size());
  impl_->pool.parallel_for(static_cast<long>(items.size()),
                           [&](long i) { results[static_cast<size_t>(i)] = impl_->compute(items[static_cast<size_t>(i)]); });
  for (size_t i = 0; i < items.size(); ++i) done(i, std::move(results[i]));
}

// ---- MPI

#if TENSEGRITY_HAVE_MPI
namespace {

void send(const Bytes& b, int to, int tag) {
  MPI_Send(b.data(), static_cast<int>(b.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

// Waits for a message as MPI_Probe does, without its busy loop: a rank
// waiting for work (or rank 0 for the last results of a block) leaves the
// core to the ranks computing, checking every 20 microseconds.
void wait_for(int source, int tag, MPI_Status& st) {
  int flag = 0;
  while (true) {
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &st);
    if (flag) return;
    std::this_thread::sleep_for(std::chrono::microseconds(20));
  }
}

Bytes receive(const MPI_Status& probed) {
  int n = 0;
  MPI_Get_count(&probed, MPI_BYTE, &n);
  Bytes b(static_cast<size_t>(n), '\0');
  MPI_Recv(b.data(), n, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return b;
}

}  // namespace
#endif

MpiFarm::MpiFarm(Compute compute) : compute_(std::move(compute)) {
  if (!g_world.leader()) throw std::logic_error("MpiFarm: only rank 0 hands out work");
}

MpiFarm::~MpiFarm() {
#if TENSEGRITY_HAVE_MPI
  for (int w = 1; w < g_world.size; ++w) send(Bytes(), w, kTagStop);
#endif
}

void MpiFarm::run(const std::vector<Bytes>& items, const Done& done) {
#if TENSEGRITY_HAVE_MPI
  const size_t n = items.size();
  size_t next = 0, out = 0;
  std::exception_ptr error;  // the first; the items handed out are still taken back
  auto take = [&](std::size_t i, Bytes&& r) {
    if (error) return;
    try {
      done(i, std::move(r));
    } catch (...) {
      error = std::current_exception();
    }
  };
  auto hand_out = [&](int w) {
    send(frame(next, items[next]), w, kTagItem);
    ++next;
    ++out;
  };
  for (int d = 0; d < kInFlight; ++d)
    for (int w = 1; w < g_world.size && next < n; ++w) hand_out(w);
  while (out > 0 || (next < n && !error)) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &st);
    if (!flag && (next >= n || error)) {
      wait_for(MPI_ANY_SOURCE, kTagResult, st);
      flag = 1;
    }
    if (flag) {
      Bytes msg = receive(st);
      --out;
      const std::uint64_t i = index_of(msg);
      if (msg.size() < 9 || msg[8] == 0) {
        if (!error) error = std::make_exception_ptr(std::runtime_error(msg.size() > 9 ? msg.substr(9) : "a rank failed"));
      } else {
        take(i, msg.substr(9));
      }
      if (next < n && !error) hand_out(st.MPI_SOURCE);
      continue;
    }
    // Nothing back yet: one item here.
    const size_t i = next++;
    try {
      take(i, compute_(items[i]));
    } catch (...) {
      if (!error) error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
#else
  LocalFarm(compute_, 1).run(items, done);
#endif
}

void serve(const Compute& compute) {
#if TENSEGRITY_HAVE_MPI
  while (true) {
    MPI_Status st;
    wait_for(0, MPI_ANY_TAG, st);
    Bytes msg = receive(st);
    if (st.MPI_TAG == kTagStop) return;
    const std::uint64_t i = index_of(msg);
    Bytes result;
    int ok = 1;
    try {
      result = compute(msg.substr(8));
    } catch (const std::exception& e) {
      ok = 0;
      result = e.what();
    }
    send(frame(i, result, ok), 0, kTagResult);
  }
#else
  (void)compute;
#endif
}

}  // namespace tensegrity::distributed
