// Runs a shell command (or the tensegrity CLI) and captures its exit status
// and combined output. One log file per call and process: ctest runs tests
// in parallel.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace tensegrity::testing {

struct CliRun {
  int status = -1;
  std::string out;
};

// A path in the test temp folder unique to this process: PREFIX_PID_NAME.
inline std::filesystem::path scratch_path(const std::string& prefix, const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / (prefix + "_" + std::to_string(::getpid()) + "_" + name);
}

// scratch_path(prefix, name), emptied and created.
inline std::filesystem::path fresh_scratch_dir(const std::string& prefix, const std::string& name) {
  const auto d = scratch_path(prefix, name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// A file's bytes ("" when it cannot be read).
inline std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline CliRun run_shell(const std::string& command) {
  static int calls = 0;
  const auto log = scratch_path("cli_run_log", std::to_string(++calls));
  const int s = std::system((command + " >" + log.string() + " 2>&1").c_str());
  CliRun r;
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  std::ifstream in(log);
  r.out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  std::filesystem::remove(log);
  return r;
}

inline CliRun run_cli(const std::string& args) { return run_shell(std::string(TENSEGRITY_CLI) + " " + args); }

}  // namespace tensegrity::testing
