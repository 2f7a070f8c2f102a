#include "solver/io/study_file.hpp"

#include "solver/io/atomic_file.hpp"
#include "solver/io/file_format.hpp"
#include "solver/io/json_file.hpp"
#include "solver/model/json_reader.hpp"

#include <filesystem>

namespace tensegrity {

void write_study_file(const std::string& dir, const StudyFile& s) {
  nlohmann::json j;
  write_format(j, kStudyFormat, kStudyVersion);
  j["title"] = s.title;
  j["structures"] = nlohmann::json::array();
  for (const auto& e : s.structures)
    j["structures"].push_back(
        {{"dir", e.dir}, {"paper_role", e.paper_role}, {"primary_case", e.primary_case}, {"plot_nodes", e.plot_nodes}});
  j["metadata"] = s.metadata;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  write_file_atomically((std::filesystem::path(dir) / kStudyFileName).string(), j.dump(2) + "\n");
}

StudyFile read_study_file(const std::string& dir) {
  const std::string file = (std::filesystem::path(dir) / kStudyFileName).string();
  const JsonReader r(file);
  using J = JsonReader;
  const nlohmann::json j = read_json_file(file);
  read_format(r, j, kStudyFormat, {kStudyVersion});
  StudyFile s;
  if (j.contains("title")) s.title = r.string(j["title"], "title");
  if (j.contains("metadata")) s.metadata = r.object(j["metadata"], "metadata");
  const auto& list = r.array(r.require(j, "structures", ""), "structures");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string place = J::item("structures", i);
    const auto& e = r.object(list[i], place);
    StudyStructure st;
    st.dir = r.string(r.require(e, "dir", place), J::child(place, "dir"));
    if (st.dir.empty() || std::filesystem::path(st.dir).is_absolute() || st.dir.find("..") != std::string::npos)
      r.fail(J::child(place, "dir"), "must be a folder inside the study's folder");
    if (e.contains("paper_role")) st.paper_role = r.string(e["paper_role"], J::child(place, "paper_role"));
    if (e.contains("primary_case")) st.primary_case = r.string(e["primary_case"], J::child(place, "primary_case"));
    if (e.contains("plot_nodes")) {
      const auto& arr = r.array(e["plot_nodes"], J::child(place, "plot_nodes"));
      for (size_t k = 0; k < arr.size(); ++k)
        st.plot_nodes.push_back(r.integer(arr[k], J::item(J::child(place, "plot_nodes"), k)));
    }
    s.structures.push_back(st);
  }
  return s;
}

void write_animation_index(const std::string& path, const AnimationIndex& a) {
  nlohmann::json j{{"title", a.title}, {"cases", a.cases}};
  if (!a.times_s.empty()) j["times_s"] = a.times_s;
  if (a.fps > 0) j["fps"] = a.fps;
  if (a.motion_hz > 0) j["motion_hz"] = a.motion_hz;
  write_file_atomically(path, j.dump(2) + "\n");
}

AnimationIndex read_animation_index(const std::string& path) {
  const JsonReader r(path);
  const nlohmann::json j = read_json_file(path);
  r.object(j, "(top level)");
  AnimationIndex a;
  if (j.contains("title")) a.title = r.string(j["title"], "title");
  if (j.contains("cases")) {
    const auto& c = r.array(j["cases"], "cases");
    for (size_t i = 0; i < c.size(); ++i) a.cases.push_back(r.string(c[i], JsonReader::item("cases", i)));
  }
  if (j.contains("times_s")) {
    const auto& t = r.array(j["times_s"], "times_s");
    for (size_t i = 0; i < t.size(); ++i) a.times_s.push_back(r.number(t[i], JsonReader::item("times_s", i)));
  }
  if (j.contains("fps")) a.fps = r.positive(j["fps"], "fps");
  if (j.contains("motion_hz")) a.motion_hz = r.non_negative(j["motion_hz"], "motion_hz");
  return a;
}

}  // namespace tensegrity
