// Shared helpers of the report tests: scratch folders, the report's data
// block, counting matches.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace tensegrity::testing {

// A fresh folder per test, removed at the end.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& p) const { return path_ / p; }

 private:
  std::filesystem::path path_;
};

// The JSON of <script type="application/json" id="report-data">.
nlohmann::json report_data(const std::string& html);
size_t count_of(const std::string& text, const std::string& what);
std::string source_dir();

}  // namespace tensegrity::testing
