#define STB_IMAGE_WRITE_IMPLEMENTATION
#include "test_support.hpp"

#include "synthetic_study.hpp"

#include <unistd.h>

namespace tensegrity::testing {

ScratchDir::ScratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "report";
  path_ = std::filesystem::temp_directory_path() /
          ("tensegrity-report-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  if (!std::getenv("KEEP_TEST_OUTPUT")) std::filesystem::remove_all(path_, ec);
}

nlohmann::json report_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"report-data\">";
  size_t a = html.find(open);
  if (a == std::string::npos) throw std::runtime_error("no report-data block");
  a += open.size();
  size_t b = html.find("</script>", a);
  return nlohmann::json::parse(html.substr(a, b - a));
}

size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

std::string source_dir() { return TENSEGRITY_SOURCE_DIR; }

}  // namespace tensegrity::testing
