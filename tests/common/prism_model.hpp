// Closed-form regular n-strut prism as model text: two regular n-gons of
// radius r at heights 0 and h, the top rotated by `twist_deg`; vertical
// cables from bottom i to top i (angular offset = twist), struts from bottom i
// to top i+1 (offset twist + 360/n), cables round both rings. At twist
// 90 - 180/n degrees it has one state of self-stress, every cable in tension.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

namespace tensegrity::testing {

struct PrismOptions {
  int n = 3;
  double radius = 1.0;
  double height = 1.5;
  double twist_deg = 30.0;
  bool supported = true;          // minimal supports removing the 6 rigid-body motions
  bool clustered_top_ring = false;  // top ring as one clustered cable over pulleys
  double strut_force = -1000.0;   // used for every strut
  double ring_force = 300.0;      // bottom and top ring cables
  double vertical_force = 600.0;  // vertical cables
};

inline std::string prism_model_text(const PrismOptions& o) {
  std::ostringstream s;
  s.precision(17);
  const double pi = std::acos(-1.0);
  s << R"({"format":"tensegrity-model","version":1,"name":"prism","nodes":[)";
  for (int i = 0; i < 2 * o.n; ++i) {
    bool top = i >= o.n;
    int k = i % o.n;
    double a = 2.0 * pi * k / o.n + (top ? o.twist_deg * pi / 180.0 : 0.0);
    s << (i ? "," : "") << "{\"id\":" << i + 1 << ",\"xyz\":[" << o.radius * std::cos(a) << ","
      << o.radius * std::sin(a) << "," << (top ? o.height : 0.0) << "]}";
  }
  s << "],";
  if (o.supported)
    s << R"("supports":[{"node":1,"fixed":"all"},{"node":2,"fixed":["y","z"]},{"node":3,"fixed":["z"]}],)";
  s << R"("materials":[{"name":"steel","E":2e11,"density":7850}],"members":[)";
  bool first = true;
  auto member = [&](int a, int b, const char* type, double area, double t) {
    s << (first ? "" : ",") << "{\"nodes\":[" << a << "," << b << "],\"type\":\"" << type
      << "\",\"area\":" << area << ",\"material\":\"steel\",\"prestress\":" << t << "}";
    first = false;
  };
  for (int k = 0; k < o.n; ++k) member(k + 1, o.n + (k + 1) % o.n + 1, "strut", 1e-3, o.strut_force);
  for (int k = 0; k < o.n; ++k) member(k + 1, (k + 1) % o.n + 1, "cable", 1e-4, o.ring_force);
  if (!o.clustered_top_ring)
    for (int k = 0; k < o.n; ++k) member(o.n + k + 1, o.n + (k + 1) % o.n + 1, "cable", 1e-4, o.ring_force);
  for (int k = 0; k < o.n; ++k) member(k + 1, o.n + k + 1, "cable", 1e-4, o.vertical_force);
  s << "]";
  if (o.clustered_top_ring) {
    s << R"(,"clustered_cables":[{"path":[)";
    for (int k = 0; k <= o.n; ++k) s << (k ? "," : "") << o.n + (k % o.n) + 1;
    s << R"(],"area":1e-4,"material":"steel","prestress":)" << o.ring_force << "}]";
  }
  s << "}";
  return s.str();
}

}  // namespace tensegrity::testing
