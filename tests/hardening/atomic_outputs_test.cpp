// Files appear whole or not at all; staged folders replace their final name
// in one step; temporaries of a process that died are removed by the next
// write, those of a running one are left alone.
#include "hardening_support.hpp"

#include "solver/io/atomic_file.hpp"

#include <sys/wait.h>

using namespace tensegrity;
using namespace tensegrity::hardening;

namespace {

// A pid that is certainly not running: a child that has exited and been reaped.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST(AtomicFile, WritesTheExactBytesAndLeavesNoTemporary) {
  TempDir dir("write");
  const std::string path = (dir / "result.json").string();
  std::string bytes(100000, '\0');
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 7919 % 251);
  write_file_atomically(path, bytes);
  EXPECT_EQ(slurp(path), bytes);
  write_file_atomically(path, "second");
  EXPECT_EQ(slurp(path), "second");
  EXPECT_EQ(entries(dir.path), std::vector<std::string>{"result.json"});
  // A folder in the way: refused, the folder untouched, no temporary left.
  fs::create_directory(dir / "taken");
  EXPECT_THROW(write_file_atomically((dir / "taken").string(), "x"), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(dir / "taken"));
  EXPECT_EQ(entries(dir.path), (std::vector<std::string>{"result.json", "taken"}));
}

TEST(AtomicFile, AWriterInPiecesShowsNothingUntilCommittedAndCleansUpWhenAbandoned) {
  TempDir dir("pieces");
  const std::string path = (dir / "history.csv").string();
  write_file_atomically(path, "earlier");
  std::string whole;
  {
    AtomicFileWriter out(path);
    for (int k = 0; k < 1000; ++k) {
      const std::string piece = std::to_string(k) + ",0.5\n";
      out.write(piece);
      whole += piece;
      if (k == 500) {
        EXPECT_EQ(slurp(path), "earlier");  // the final name keeps the earlier file meanwhile
        EXPECT_EQ(entries(dir.path).size(), 2u);  // + the temporary
      }
    }
    out.commit();
    EXPECT_THROW(out.write("late"), std::logic_error);
  }
  EXPECT_EQ(slurp(path), whole);
  EXPECT_EQ(entries(dir.path), std::vector<std::string>{"history.csv"});
  {
    AtomicFileWriter abandoned(path);
    abandoned.write("half a history");
  }  // e.g. an exception between pieces
  EXPECT_EQ(slurp(path), whole);
  EXPECT_EQ(entries(dir.path), std::vector<std::string>{"history.csv"});
}

TEST(AtomicFile, StaleTemporariesOfDeadProcessesAreRemovedOthersKept) {
  TempDir dir("stale");
  const std::string dead = std::to_string(dead_pid());
  spit(dir / ("history.csv.tmp." + dead), "half a history");
  spit(dir / ("history.csv.tmp." + dead + ".3"), "another");
  spit(dir / "history.csv.tmp.1", "pid 1 always runs");                 // init: alive
  spit(dir / ("other.csv.tmp." + dead), "another file's temporary");    // not ours to judge here
  spit(dir / "history.csv.tmp.notapid", "not a temporary name");
  write_file_atomically((dir / "history.csv").string(), "t_s\n0\n");
  EXPECT_EQ(entries(dir.path), (std::vector<std::string>{"history.csv", "history.csv.tmp.1", "history.csv.tmp.notapid",
                                                          "other.csv.tmp." + dead}));
}

TEST(StagedFolder, AnUncommittedFolderLeavesNothingACommitReplacesTheWholeFolder) {
  TempDir dir("staged");
  const std::string final_path = (dir / "frames").string();
  {
    StagedFolder s(final_path);
    spit(fs::path(s.path()) / "frame_000000.png", "a");
    EXPECT_FALSE(fs::exists(final_path));
  }  // destroyed uncommitted: a refused run
  EXPECT_EQ(entries(dir.path), std::vector<std::string>{});

  for (int run = 0; run < 2; ++run) {
    StagedFolder s(final_path + "/");  // a trailing slash names the same folder
    const int frames = run == 0 ? 5 : 3;
    for (int k = 0; k < frames; ++k) spit(fs::path(s.path()) / ("frame_" + std::to_string(k)), std::to_string(run));
    s.commit();
    // Exactly this run's frames: none of the earlier, longer run survives.
    const auto names = entries(final_path);
    ASSERT_EQ(names.size(), static_cast<size_t>(frames));
    for (const auto& n : names) EXPECT_EQ(slurp(fs::path(final_path) / n), std::to_string(run));
  }
  EXPECT_EQ(entries(dir.path), std::vector<std::string>{"frames"});

  spit(dir / "file", "x");
  EXPECT_THROW(StagedFolder((dir / "file").string()), ModelError);
  EXPECT_THROW(StagedFolder("."), ModelError);
}

TEST(StagedFolder, TheStagingFolderOfAKilledRunIsRemovedByTheNext) {
  TempDir dir("killed_stage");
  const std::string dead = std::to_string(dead_pid());
  fs::create_directories(dir / ("study.tmp." + dead) / "tower");
  fs::create_directories(dir / ("study.old." + dead));
  StagedFolder s((dir / "study").string());
  s.commit();
  EXPECT_EQ(entries(dir.path), std::vector<std::string>{"study"});
}
