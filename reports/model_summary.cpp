#include "reports/model_summary.hpp"

#include "reports/html.hpp"

#include <array>
#include <map>
#include <set>

namespace tensegrity::reports {

namespace {

// Fixed axes of one supports[] entry ("all" or a list of "x", "y", "z").
std::array<bool, 3> fixed_axes(const nlohmann::json& support) {
  std::array<bool, 3> axes{false, false, false};
  const auto& f = support.at("fixed");
  if (f.is_string() && f.get<std::string>() == "all") return {true, true, true};
  for (const auto& a : f) {
    std::string s = a.get<std::string>();
    if (s == "x") axes[0] = true;
    if (s == "y") axes[1] = true;
    if (s == "z") axes[2] = true;
  }
  return axes;
}

}  // namespace

ModelSummary summarize_model(const std::string& path) {
  ModelSummary s;
  s.file = path;
  try {
    nlohmann::json j = nlohmann::json::parse(read_text_file(path));
    if (!j.is_object() || j.value("format", "") != "tensegrity-model") {
      s.error = "not a tensegrity-model file";
      return s;
    }
    s.name = j.value("name", "");
    s.description = j.value("description", "");
    s.provenance = j.value("provenance", nlohmann::json());
    s.analysis = j.value("analysis", nlohmann::json());
    s.damping = j.value("damping", nlohmann::json());
    s.control = j.value("control", nlohmann::json());
    const auto nodes = j.value("nodes", nlohmann::json::array());
    s.nodes = static_cast<int>(nodes.size());
    std::map<int, std::array<bool, 3>> fixed;
    for (const auto& sup : j.value("supports", nlohmann::json::array())) {
      auto axes = fixed_axes(sup);
      auto& f = fixed[sup.at("node").get<int>()];
      for (int a = 0; a < 3; ++a) f[a] = f[a] || axes[a];
    }
    for (const auto& n : nodes) {
      auto it = fixed.find(n.at("id").get<int>());
      bool any_fixed = false, all_fixed = false;
      if (it != fixed.end()) {
        any_fixed = it->second[0] || it->second[1] || it->second[2];
        all_fixed = it->second[0] && it->second[1] && it->second[2];
      }
      if (any_fixed) ++s.supported_nodes;
      if (!all_fixed) ++s.free_nodes;
    }
    for (const auto& m : j.value("members", nlohmann::json::array())) {
      if (m.value("type", "") == "strut") ++s.struts;
      else ++s.cables;
    }
    for (const auto& c : j.value("clustered_cables", nlohmann::json::array())) {
      ++s.clustered_cables;
      s.clustered_segments += static_cast<int>(c.at("path").size()) - 1;
    }
    s.loads = static_cast<int>(j.value("loads", nlohmann::json::array()).size());
    s.loaded = true;
  } catch (const std::exception& e) {
    s.loaded = false;
    s.error = e.what();
  }
  return s;
}

}  // namespace tensegrity::reports
