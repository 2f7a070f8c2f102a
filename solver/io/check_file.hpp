// The check output (docs/check-output.md, format "tensegrity-check",
// version 1): the one writer (`check --json`, the paper study's check.json,
// the reports when a folder has none) and the one reader (the reports) of a
// CheckReport (solver/mechanics/check_report.hpp).
#pragma once

#include "solver/mechanics/check_report.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace tensegrity {

inline constexpr const char* kCheckFormat = "tensegrity-check";
inline constexpr int kCheckVersion = 1;

nlohmann::json to_json(const CheckReport& report);
// Throws ModelError(file, field, problem) on a bad document.
CheckReport check_report_from_json(const nlohmann::json& j, const std::string& file);

void write_check_file(const std::string& path, const CheckReport& report);  // atomically
CheckReport read_check_file(const std::string& path);

}  // namespace tensegrity
