// Camera fitted to the structure: view presets (iso, front, side, top) or any
// azimuth/elevation, perspective or orthographic; z is up.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tensegrity::render {

struct ViewSpec {
  double azimuth_deg = -50.0;   // eye direction from +x towards +y
  double elevation_deg = 25.0;  // above the x-y plane
  bool orthographic = false;
  double fov_deg = 30.0;        // vertical field of view (perspective)
  double margin = 1.06;         // free space around the fitted points
};

// "iso", "front" (looks along +y at the x-z plane), "side" (looks along -x
// at the y-z plane), "top" (looks down -z). Throws std::invalid_argument.
ViewSpec view_preset(const std::string& name);

// A pixel rectangle of the frame, top-left origin (as the overlay draws).
struct Viewport {
  int x = 0, y = 0, width = 1, height = 1;
};

struct Camera {
  Viewport viewport;
  bool orthographic = false;
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();
  // Ray set-up for the shaders: the view-space half extent of the image at
  // depth 1 (perspective) or in world units (orthographic).
  Eigen::Vector2f half_extent{1.0f, 1.0f};
  Eigen::Vector3f eye = Eigen::Vector3f::Zero(), right = Eigen::Vector3f::UnitX(),
                  up = Eigen::Vector3f::UnitZ(), forward = Eigen::Vector3f::UnitY();

  // Frame pixel (top-left origin) of a world point, and its view depth.
  Eigen::Vector2f to_pixel(const Eigen::Vector3d& p) const;
  float depth(const Eigen::Vector3d& p) const;  // distance along the view axis
  // World length of one pixel at a world point.
  float pixel_size(const Eigen::Vector3d& p) const;
};

// Camera that frames every point (all frames' deformed shapes) in viewport.
Camera fit_camera(const ViewSpec& spec, const std::vector<Eigen::Vector3d>& points,
                  const Viewport& viewport);

}  // namespace tensegrity::render
