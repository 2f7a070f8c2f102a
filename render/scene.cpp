#include "render/scene.hpp"

#include <algorithm>
#include <cmath>

namespace tensegrity::render {
namespace {

Capsule capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, float min_px,
                const Rgb& c, float alpha, float flat) {
  Capsule k{};
  for (int i = 0; i < 3; ++i) k.a[i] = float(a[i]), k.b[i] = float(b[i]);
  k.radius = float(radius);
  k.min_px = min_px;
  k.rgba[0] = c.r, k.rgba[1] = c.g, k.rgba[2] = c.b, k.rgba[3] = alpha;
  k.flat = flat;
  return k;
}

}  // namespace

Rgb cable_colour(double N, const SceneStyle& style) {
  if (!(N > 0.0)) return palette::slack;
  return force_colour(style.force_range.fraction(N));
}

std::vector<int> cluster_numbers(const Model& model) {
  std::vector<int> number(model.elements.size(), -1);
  int next = 0;
  for (size_t e = 0; e < model.elements.size(); ++e)
    if (model.elements[e].clustered) number[e] = next++;
  return number;
}

std::vector<Capsule> ghost_capsules(const Model& model, const SceneStyle& style) {
  std::vector<Capsule> ghost;
  if (!style.ghost) return ghost;
  for (const auto& el : model.elements)
    for (int s = 0; s + 1 < static_cast<int>(el.path.size()); ++s)
      ghost.push_back(capsule(model.nodes[el.path[s]].xyz, model.nodes[el.path[s + 1]].xyz,
                              0.5 * style.cable_radius(), 1.0f, palette::ghost, 0.55f, 1.0f));
  return ghost;
}

SceneGeometry build_scene(const Model& model, const std::vector<Eigen::Vector3d>& positions,
                          const Eigen::VectorXd& forces, const ActuatorSet& actuators,
                          const SceneStyle& style) {
  SceneGeometry g;
  // Minimum widths in pixels: without them a 1 px cable breaks into dashes.
  const float cable_px = 1.6f, strut_px = 2.5f, node_px = 3.5f;
  g.fixed_underlay = ghost_capsules(model, style);
  // A member whose rest length is driven: a halo in the actuator colour
  // around every segment, under the member itself.
  for (const Actuator& a : actuators) {
    if (a.kind == ActuatorKind::NodalForce) continue;
    const auto& path = model.elements.at(a.target).path;
    for (size_t s = 0; s + 1 < path.size(); ++s)
      g.underlay.push_back(capsule(positions[path[s]], positions[path[s + 1]], 2.6 * style.strut_radius(), 7.0f,
                                   palette::actuator, 0.5f, 1.0f));
  }
  const auto clusters = cluster_numbers(model);
  for (size_t e = 0; e < model.elements.size(); ++e) {
    const auto& el = model.elements[e];
    const bool strut = el.kind == MemberKind::Strut;
    Rgb colour = strut ? palette::strut
                 : (clusters[e] >= 0 && style.colour_mode == ColourMode::Clusters)
                     ? cluster_colour(clusters[e])
                     : cable_colour(forces[static_cast<Eigen::Index>(e)], style);
    double radius = strut ? style.strut_radius() : style.cable_radius();
    for (int s = 0; s + 1 < static_cast<int>(el.path.size()); ++s)
      g.solid.push_back(capsule(positions[el.path[s]], positions[el.path[s + 1]], radius,
                                strut ? strut_px : cable_px, colour, 1.0f, strut ? 0.0f : 0.6f));
  }
  std::vector<bool> actuated(model.nodes.size(), false);
  for (const Actuator& a : actuators)
    if (a.kind == ActuatorKind::NodalForce) actuated[a.target] = true;
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    const Rgb& c = actuated[i] ? palette::actuator : palette::node;
    double r = style.node_radius() * (actuated[i] ? 1.35 : 1.0);
    g.solid.push_back(capsule(positions[i], positions[i], r, node_px, c, 1.0f, 0.0f));
  }
  return g;
}

std::vector<Capsule> ground_grid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                 const SceneStyle& style) {
  std::vector<Capsule> lines;
  double span = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  NiceRange rx = nice_range(lo.x() - 0.08 * span, hi.x() + 0.08 * span, 12);
  NiceRange ry = nice_range(lo.y() - 0.08 * span, hi.y() + 0.08 * span, 12);
  double step = std::max(rx.step, ry.step);
  rx = {std::floor(rx.lo / step) * step, std::ceil(rx.hi / step) * step, step};
  ry = {std::floor(ry.lo / step) * step, std::ceil(ry.hi / step) * step, step};
  const double z = lo.z(), r = 0.3 * style.cable_radius();
  for (double x : rx.ticks())
    lines.push_back(capsule({x, ry.lo, z}, {x, ry.hi, z}, r, 1.0f, palette::grid, 1.0f, 1.0f));
  for (double y : ry.ticks())
    lines.push_back(capsule({rx.lo, y, z}, {rx.hi, y, z}, r, 1.0f, palette::grid, 1.0f, 1.0f));
  return lines;
}

}  // namespace tensegrity::render
