// The sweep files (docs/sweep-format.md):
// - the sweep itself, format "tensegrity-sweep" version 1 (JSON Schema in
//   assets/schemas/sweep.schema.json): a base spec and its axes;
// - DIR/sweep.json, format "tensegrity-sweep-results" version 1: the sweep,
//   its points with their status and key figures (solver/sweep/sweep_record.hpp);
// - DIR/sweep.csv: one row per point, one column per axis and figure, the
//   tidy table pandas or a spreadsheet reads as it is.
// Written atomically (temporary file, then rename); read with located errors.
#pragma once

#include "solver/sweep/sweep_record.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace tensegrity {

inline constexpr const char* kSweepFormat = "tensegrity-sweep";
inline constexpr int kSweepVersion = 1;
inline constexpr const char* kSweepResultsFormat = "tensegrity-sweep-results";
inline constexpr int kSweepResultsVersion = 1;
inline constexpr const char* kSweepFile = "sweep.json";
inline constexpr const char* kSweepTableFile = "sweep.csv";
inline constexpr const char* kSweepPointsDir = "points";

nlohmann::json to_json(const SweepSpec& sweep);
// Throws ModelError(file, place, problem): an unknown key, an axis naming no
// field of the base's kind (or format, version, kind), an axis given twice,
// an empty axis, a list point without every axis or with another key.
SweepSpec sweep_from_json(const nlohmann::json& j, const std::string& file);
SweepSpec read_sweep_file(const std::string& path);

nlohmann::json to_json(const SweepRecord& record);
// A point's key figures as sweep.json holds them (`kind`: the base's).
nlohmann::json to_json(const PointFigures& figures, const std::string& kind);
SweepRecord sweep_record_from_json(const nlohmann::json& j, const std::string& file);
// DIR/sweep.json and DIR/sweep.csv (DIR must exist).
void write_sweep_results(const std::string& dir, const SweepRecord& record);
SweepRecord read_sweep_results(const std::string& dir);
bool holds_sweep_results(const std::string& dir);  // DIR/sweep.json is there

// sweep.csv's text: a header, then one row per point by index.
std::string sweep_table(const SweepRecord& record);

}  // namespace tensegrity
