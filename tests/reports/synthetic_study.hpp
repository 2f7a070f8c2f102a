// A whole study folder in the shape `tensegrity paper` writes (study.json +
// one folder per structure), made of synthetic result files: the three paper
// structures by node numbering, the paper's actuator sets, AFSA runs for the
// tower, a few PNG frames.
#pragma once

#include "synthetic_results.hpp"

#include <stb/stb_image_write.h>

#include <string>
#include <vector>

namespace tensegrity::testing {

inline double synthetic_fmpc_scale() { return 0.4; }

inline std::string nodes_folder(const std::vector<int>& a) {
  std::string s = "fmpc";
  for (int n : a) {
    s += '_';
    s += std::to_string(n);
  }
  return s;
}

// Frames: small gradients whose colour changes with the frame index.
inline void write_frames(const fs::path& dir, int count) {
  fs::create_directories(dir / "frames");
  const int w = 48, h = 32;
  for (int f = 0; f < count; ++f) {
    std::vector<unsigned char> px(w * h * 3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        unsigned char* p = &px[(y * w + x) * 3];
        p[0] = static_cast<unsigned char>(255 * x / w);
        p[1] = static_cast<unsigned char>(255 * y / h);
        p[2] = static_cast<unsigned char>(40 * f);
      }
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", f);
    stbi_write_png((dir / "frames" / name).string().c_str(), w, h, 3, px.data(), w * 3);
  }
}

inline SyntheticStructure synthetic_beam(const std::string& name) {
  SyntheticStructure s;
  s.name = name;
  s.description = "synthetic beam for the report tests";
  s.fixed_ids = {1, 2, 3};
  for (int id = 4; id <= 33; ++id) {
    s.free_ids.push_back(id);
    s.amplitude[id] = 0.05 * id;
  }
  s.provenance = {{"source", "tests/reports/synthetic_study.hpp"},
                  {"reconstruction", {"node coordinates on a line", "amplitudes 0.05 m per node id"}}};
  return s;
}

inline SyntheticStructure synthetic_tower() {
  SyntheticStructure s;
  s.name = "synthetic tower";
  s.fixed_ids = {3, 10, 17, 24};
  for (int id = 1; id <= 28; ++id) {
    if (id == 3 || id == 10 || id == 17 || id == 24) continue;
    s.free_ids.push_back(id);
    s.amplitude[id] = 0.07 * id;
  }
  return s;
}

// The best placements the synthetic tower "found" per actuator count.
inline std::vector<int> synthetic_tower_best(int count) {
  std::vector<std::vector<int>> best = {{4, 11, 18}, {4, 11, 12, 19}, {4, 5, 11, 12, 18},
                                        {4, 11, 12, 13, 18, 19}, {4, 5, 6, 11, 12, 18, 19}};
  return best.at(count - 3);
}

inline std::vector<std::vector<int>> table5_policies() {
  return {{6, 11, 16}, {17, 22, 27}, {8, 13, 18}, {18, 23, 28}, {11, 12, 13}, {21, 22, 23},
          {11, 12, 16, 17}, {13, 14, 15, 18}, {6, 11, 16, 21}, {17, 22, 27, 32}, {21, 22, 26, 27}, {23, 24, 25, 28}};
}

// Writes the study under `root`; returns nothing, the layout is fixed:
// root/study.json, root/{standard_beam,clustered_beam,tower}/<case>/...
inline void write_synthetic_study(const fs::path& root, bool frames = true) {
  nlohmann::json study;
  study["format"] = "tensegrity-study";
  study["version"] = 1;
  study["title"] = "Synthetic study";
  study["metadata"] = {{"version", "test"},
                       {"parameters", {{"quick", true}}},
                       {"seeds", {{"afsa", 7}}},
                       {"timings_s", {{"simulate", 1.5}, {"optimize", 2.25}}}};
  struct Entry {
    std::string dir, role;
    SyntheticStructure s;
  };
  std::vector<Entry> entries = {{"standard_beam", "standard_beam", synthetic_beam("synthetic standard beam")},
                                {"clustered_beam", "clustered_beam", synthetic_beam("synthetic clustered beam")},
                                {"tower", "tower", synthetic_tower()}};
  entries[1].s.amplitude[33] = 0.9;  // make the two beams differ
  for (auto& e : entries) {
    fs::path dir = root / e.dir;
    std::string model = write_model(dir, e.s);
    write_case(dir / "uncontrolled", model, e.s, {"uncontrolled", "uncontrolled", {}, 1.0});
    if (frames) write_frames(dir / "uncontrolled", 6);
    nlohmann::json entry = {{"dir", e.dir}, {"paper_role", e.role}};
    if (e.role != "tower") {
      std::vector<int> main = {28, 31, 32, 33};
      write_case(dir / nodes_folder(main), model, e.s,
                 {nodes_folder(main), "fmpc 28 31 32 33", main, synthetic_fmpc_scale(), 20000.0});
      for (const auto& p : table5_policies())
        write_case(dir / nodes_folder(p), model, e.s, {nodes_folder(p), "fmpc policy", p, 0.5});
      entry["primary_case"] = nodes_folder(main);
      entry["plot_nodes"] = {10, 12, 15, 17, 20, 25, 30, 32};
    } else {
      for (int count = 3; count <= 7; ++count) {
        auto best = synthetic_tower_best(count);
        write_optimize(dir / ("afsa_" + std::to_string(count)), model, e.s.name, count, 50, 100, best,
                       10.0 - count, count == 4 ? 6.0 : NAN);
        write_case(dir / nodes_folder(best), model, e.s, {nodes_folder(best), "fmpc best", best, 1.0 - 0.08 * count});
      }
      write_optimize(dir / "afsa_4_fish30_gen30", model, e.s.name, 4, 30, 30, {4, 11, 12, 18}, 6.5);
      entry["primary_case"] = nodes_folder(synthetic_tower_best(4));
    }
    study["structures"].push_back(entry);
  }
  write_text(root / "study.json", study.dump(2));
}

}  // namespace tensegrity::testing
