// What this program was built from and with, for the records a study keeps
// (study.json's metadata "build", shown by the report's reproducibility
// block): the commit (and whether the tree differed from it), Eigen, Ceres
// and Mesa versions.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace tensegrity::app {

struct BuildInfo {
  std::string commit;  // "unknown" outside a git checkout
  bool dirty = false;  // tracked files differed from the commit
  std::string eigen, ceres, mesa;  // versions ("" when not built with it)
};
BuildInfo build_info();
nlohmann::json build_info_json();

// The command line as the user typed it (main sets it), each argument
// quoted for a POSIX shell when it needs to be.
void set_command_line(int argc, const char* const* argv);
const std::string& command_line();

}  // namespace tensegrity::app
