// The check output: a CheckReport computed in mechanics, written by the one
// writer and read back by the one reader into the same record, field by
// field; verdicts that do not follow from the numbers are refused.
#include "solver/io/check_file.hpp"
#include "solver/io/json_file.hpp"
#include "solver/model/model.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace tensegrity {
namespace {
namespace fs = std::filesystem;

std::string bundled(const char* name) { return std::string(TENSEGRITY_SOURCE_DIR) + "/models/" + name + ".json"; }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("check_file_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

// Every optional part present (closest self-stress found, form-finding run)
// on prism4; the tabulated, out-of-balance tower with its sign offenders.
TEST(CheckFile, EveryFieldRoundTrips) {
  for (const char* name : {"prism4", "clustered_tower", "two_cable_mass"}) {
    CheckReportOptions o;
    o.model_path = bundled(name);
    o.form_finding = std::string(name) != "clustered_tower";  // a skipped form-finding below
    const CheckReport computed = check_model(load_model(bundled(name)), o);
    const fs::path file = scratch(std::string(name) + ".json");
    write_check_file(file.string(), computed);
    const CheckReport back = read_check_file(file.string());
    EXPECT_TRUE(back == computed) << name;
    EXPECT_EQ(back.frequencies_hz, computed.frequencies_hz) << name;
    EXPECT_EQ(back.corrected.has_value(), computed.corrected.has_value()) << name;
  }
  CheckReportOptions skip;
  skip.form_finding_max_unknowns = 1;
  const CheckReport skipped = check_model(load_model(bundled("prism3")), skip);
  ASSERT_TRUE(skipped.form_finding && skipped.form_finding->skipped);
  write_check_file(scratch("skipped.json").string(), skipped);
  EXPECT_TRUE(read_check_file(scratch("skipped.json").string()) == skipped);
}

TEST(CheckFile, VerdictsThatDoNotFollowFromTheNumbersAreRefused) {
  const CheckReport c = check_model(load_model(bundled("prism3")), CheckReportOptions{});
  nlohmann::json j = to_json(c);
  j["passed"] = !j["passed"].get<bool>();
  try {
    check_report_from_json(j, "c.json");
    ADD_FAILURE() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.place(), "checks");
  }
  j = to_json(c);
  j["format"] = "tensegrity-result";
  try {
    check_report_from_json(j, "c.json");
    ADD_FAILURE() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.place(), "format");
  }
}

}  // namespace
}  // namespace tensegrity
