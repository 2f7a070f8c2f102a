// study.json (format "tensegrity-study", version 1), written by the paper
// study and read by the reports, and animation.json (beside a frames/ folder
// of rendered PNGs: its title, the cases shown and the simulated time of
// every frame). Paths in study.json are relative to its folder.
#pragma once

#include "solver/io/file_names.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace tensegrity {

inline constexpr const char* kStudyFormat = "tensegrity-study";
inline constexpr int kStudyVersion = 1;

struct StudyStructure {
  std::string dir;           // folder of the structure's runs, relative to study.json
  std::string paper_role;    // "standard_beam", "clustered_beam", "tower" or empty
  std::string primary_case;  // folder of the case the plots show (may be empty)
  std::vector<int> plot_nodes;
};

struct StudyFile {
  std::string title;
  std::vector<StudyStructure> structures;
  nlohmann::json metadata = nlohmann::json::object();  // version, command, parameters, seeds, timings
};

void write_study_file(const std::string& dir, const StudyFile& study);  // DIR/study.json, atomically
StudyFile read_study_file(const std::string& dir);                      // ModelError on a bad document

struct AnimationIndex {
  std::string title;
  std::vector<std::string> cases;  // case folders shown side by side
  std::vector<double> times_s;     // simulated time of every frame (may be empty)
  double fps = 0.0;                // frames per simulated second (0: not given)
  double motion_hz = 0.0;          // the fastest motion the rate resolves (0: not given)
};
void write_animation_index(const std::string& path, const AnimationIndex& a);
AnimationIndex read_animation_index(const std::string& path);

}  // namespace tensegrity
