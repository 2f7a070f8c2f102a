// What one panel draws, as GPU-ready primitives: every member segment and
// node is a capsule (a sphere when both ends coincide) that the shaders
// ray-cast with analytic edge coverage (assets/shaders/capsule.*).
#pragma once

#include "render/colormap.hpp"
#include "solver/model/model.hpp"

#include <Eigen/Core>

#include <vector>

namespace tensegrity::render {

// One instance of the capsule shader; the layout is the vertex attributes'.
struct Capsule {
  float a[3];
  float b[3];
  float radius;   // world units
  float min_px;   // drawn at least this wide on screen (thin cables stay unbroken)
  float rgba[4];
  float flat;     // 0: fully lit ... 1: unlit (ghost, grid); thin cables keep their colour legible
};
static_assert(sizeof(Capsule) == 13 * sizeof(float));

enum class ColourMode {
  Force,     // every cable by its force; clusters marked at their pulleys
  Clusters,  // clustered cables in their own colours (the paper's figures), others by force
};

struct SceneStyle {
  double size = 1.0;           // characteristic length: the undeformed structure's diagonal
  double thickness = 1.0;      // multiplies every radius
  ColourMode colour_mode = ColourMode::Force;
  NiceRange force_range;       // cable force mapped onto the colormap, N
  bool ghost = true;           // faint undeformed shape behind the deformed one
  bool grid = true;            // ground grid under the structure

  double strut_radius() const { return 0.0065 * size * thickness; }
  double cable_radius() const { return 0.0022 * size * thickness; }
  double node_radius() const { return 0.0105 * size * thickness; }
};

// Fixed colours of the drawing (documented in docs/rendering.md).
namespace palette {
inline const Rgb background = rgb_hex(0xffffff);
inline const Rgb strut = rgb_hex(0x646c74);
inline const Rgb node = rgb_hex(0x3b3f44);
inline const Rgb actuator = rgb_hex(0x2b8a3e);
inline const Rgb slack = rgb_hex(0xb4b4b4);
inline const Rgb ghost = rgb_hex(0x9aa0a6);
inline const Rgb grid = rgb_hex(0xd5d8dc);
inline const Rgb text = rgb_hex(0x1e1e1e);
}  // namespace palette

// Colour of a cable carrying force N (slack colour when N <= 0).
Rgb cable_colour(double N, const SceneStyle& style);

struct SceneGeometry {
  // Behind everything, writing no depth: first what every frame of a render
  // draws alike (ground grid, ghost), which a frame may take from its
  // renderer's backdrop instead, then the halos of rest-length actuators.
  std::vector<Capsule> fixed_underlay;
  std::vector<Capsule> underlay;
  std::vector<Capsule> solid;     // the deformed structure
};

// positions: deformed node positions; forces: per element; actuators: nodal
// forces draw their node in the actuator colour, rest-length actuators a halo
// around their member (or every segment of their clustered cable).
SceneGeometry build_scene(const Model& model, const std::vector<Eigen::Vector3d>& positions,
                          const Eigen::VectorXd& forces, const ActuatorSet& actuators,
                          const SceneStyle& style);

// The ghost: the undeformed shape, faint, behind the deformed one (none
// unless style.ghost).
std::vector<Capsule> ghost_capsules(const Model& model, const SceneStyle& style);

// Grid lines on the plane z = lo.z() covering [lo, hi] in x and y.
std::vector<Capsule> ground_grid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                 const SceneStyle& style);

// Index of the cluster (0-based among clustered elements) each element is, or -1.
std::vector<int> cluster_numbers(const Model& model);

}  // namespace tensegrity::render
