#include "solver/io/plant_comparison_file.hpp"

#include "solver/io/atomic_file.hpp"
#include "solver/io/file_format.hpp"
#include "solver/io/json_file.hpp"
#include "solver/io/result_files.hpp"
#include "solver/model/json_reader.hpp"

#include <filesystem>

namespace fs = std::filesystem;

namespace tensegrity {

void write_plant_comparison(const std::string& dir, const PlantComparisonFile& f) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : f.runs) {
    nlohmann::json j{{"folder", r.folder},         {"plant", plant_kind_name(r.plant)},
                     {"case", r.role},             {"actuators", r.actuators},
                     {"status", r.ok ? "ok" : "failed"}};
    if (!r.ok) j["reason"] = r.reason;
    runs.push_back(j);
  }
  nlohmann::json j{{"prestress", prestress_mode_name(f.prestress)},
                   {"status", f.ok ? "ok" : "failed"},
                   {"settle", f.settle ? prestress_json(*f.settle) : nlohmann::json(nullptr)},
                   {"runs", runs}};
  write_format(j, kPlantComparisonFormat, kPlantComparisonVersion);
  if (!f.ok) j["reason"] = f.reason;
  fs::create_directories(dir);
  write_file_atomically((fs::path(dir) / kPlantComparisonFile).string(), j.dump(2) + "\n");
}

PlantComparisonFile read_plant_comparison(const std::string& dir) {
  const std::string file = (fs::path(dir) / kPlantComparisonFile).string();
  const JsonReader r(file);
  using J = JsonReader;
  const nlohmann::json j = read_json_file(file);
  read_format(r, j, kPlantComparisonFormat, {kPlantComparisonVersion});
  auto status = [&](const nlohmann::json& o, const std::string& place) {
    const std::string s = r.string(r.require(o, "status", place), J::child(place, "status"));
    if (s != "ok" && s != "failed") r.fail(J::child(place, "status"), "not \"ok\" or \"failed\"");
    return s == "ok";
  };
  PlantComparisonFile f;
  if (!parse_prestress_mode(r.string(r.require(j, "prestress", ""), "prestress"), f.prestress))
    r.fail("prestress", "not \"as-given\", \"self-equilibrated\" or \"settled\"");
  f.ok = status(j, "");
  if (j.contains("reason")) f.reason = r.string(j["reason"], "reason");
  if (j.contains("settle") && !j["settle"].is_null()) f.settle = prestress_from_json(j["settle"], r, "settle");
  const auto& list = r.array(r.require(j, "runs", ""), "runs");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string place = J::item("runs", i);
    const auto& e = r.object(list[i], place);
    PlantRun run;
    run.folder = r.string(r.require(e, "folder", place), J::child(place, "folder"));
    if (run.folder.empty() || run.folder.find('/') != std::string::npos || run.folder.find("..") != std::string::npos)
      r.fail(J::child(place, "folder"), "must be a folder name beside comparison.json");
    if (!parse_plant_kind(r.string(r.require(e, "plant", place), J::child(place, "plant")), run.plant))
      r.fail(J::child(place, "plant"), "not \"linear\" or \"nonlinear\"");
    run.role = r.string(r.require(e, "case", place), J::child(place, "case"));
    const auto& acts = r.array(r.require(e, "actuators", place), J::child(place, "actuators"));
    for (size_t k = 0; k < acts.size(); ++k)
      run.actuators.push_back(r.string(acts[k], J::item(J::child(place, "actuators"), k)));
    run.ok = status(e, place);
    if (e.contains("reason")) run.reason = r.string(e["reason"], J::child(place, "reason"));
    f.runs.push_back(run);
  }
  return f;
}

}  // namespace tensegrity
