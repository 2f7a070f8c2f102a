// A render of one model: the prestressed structure at rest, or one or more
// simulated cases side by side (e.g. uncontrolled vs FMPC), frame by frame.
// Everything that must not change between frames (displacement scale, camera,
// colour range, plot axes) is fixed here from the whole histories.
#pragma once

#include "render/camera.hpp"
#include "render/frame_renderer.hpp"
#include "render/motion.hpp"
#include "render/overlay.hpp"
#include "render/result_reader.hpp"
#include "render/scene.hpp"
#include "solver/model/model.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tensegrity::render {

struct AnimationOptions {
  int width = 1280, height = 720;
  ViewSpec view;                      // view_preset("iso") by default
  std::optional<double> scale;        // displacement scale factor; unset: automatic
  bool hud = true;                    // title, plots, colour bar and legend
  ColourMode colour_mode = ColourMode::Force;
  bool ghost = true, grid = true, axes = true, labels = false;
  double thickness = 1.0;
  int observed_node_id = 0;           // 0: the node with the largest displacement in the first case
  std::optional<std::pair<double, double>> force_range;  // N; unset: over the whole histories
  FrameSchedule schedule;
};

class Animation {
 public:
  // cases may be empty (one frame of the structure at rest). Throws
  // ModelError naming the option for options that cannot be honoured.
  Animation(const Model& model, std::vector<ResultSeries> cases, const AnimationOptions& options);

  int frame_count() const { return static_cast<int>(times_.size()); }
  double frame_time(int k) const { return times_.at(k); }
  double displacement_scale() const { return scale_; }
  bool automatic_scale() const { return !options_.scale.has_value(); }
  const NiceRange& force_range() const { return style_.force_range; }
  int observed_node_id() const { return observed_id_; }
  const std::vector<Camera>& cameras() const { return cameras_; }
  const AnimationOptions& options() const { return options_; }

  // The node positions frame k draws in panel p (per node index): the
  // structure's coordinates plus the displacement scale times the sampled displacement.
  std::vector<Eigen::Vector3d> positions(int k, int panel) const;

  // Draws frame k into `out` (renderer must be options.width x options.height).
  void draw(FrameRenderer& renderer, int k, Image& out) const;

 private:
  struct Layout {
    Rect header, scene, legend, plots;
    std::vector<Viewport> panels;
  };
  Layout layout() const;
  std::vector<StructureState> states(double t) const;
  void annotate_panel(ImDrawList* dl, const OverlayStyle& s, int panel, const StructureState& state,
                      const std::vector<Eigen::Vector3d>& positions) const;
  void draw_hud(ImDrawList* dl, const OverlayStyle& s, double t, const std::vector<StructureState>& states,
                Layers layers, FrameRenderer* keep = nullptr, std::vector<PlotCurves>* curves = nullptr) const;
  void draw_legend(ImDrawList* dl, const OverlayStyle& s) const;
  std::vector<PlotSpec> plot_specs(const OverlayStyle& s, double t, const std::vector<StructureState>& states) const;
  std::vector<PlotCurves> prepare_curves(FrameRenderer& renderer, const OverlayStyle& s, double t,
                                         const std::vector<StructureState>& states) const;
  void draw_plots(ImDrawList* dl, const OverlayStyle& s, double t, const std::vector<StructureState>& states,
                  Layers layers, FrameRenderer* keep, std::vector<PlotCurves>* curves) const;
  // The renderer's backdrop for this animation: background, ground grid,
  // ghost and the HUD's fixed parts, none of which any frame draws over but
  // through the same sequence of blends (draw() takes the rest).
  void draw_backdrop(FrameRenderer& renderer, const std::vector<StructureState>& states) const;
  OverlayStyle overlay_style(const FrameRenderer& renderer) const;

  const Model& model_;
  std::vector<ResultSeries> cases_;
  AnimationOptions options_;
  SceneStyle style_;
  double scale_ = 1.0;
  double arrow_per_newton_ = 0.0;     // world length per N of actuator force
  double force_unit_ = 1.0;           // N per display unit of the colour bar
  std::string force_unit_name_ = "N";
  int observed_id_ = 0;
  int observed_index_ = -1;           // node index
  std::vector<int> observed_column_;  // per case: u_ column of the observed node, -1 if none
  double disp_unit_ = 1.0;
  std::string disp_unit_name_ = "m";
  NiceRange plot_t_, plot_u_, plot_f_;
  bool any_actuators_ = false, any_slack_ = false;
  std::vector<double> times_;
  std::vector<std::vector<double>> case_t_;  // per case: its time axis (plots)
  std::vector<std::vector<double>> plot_u_values_;               // per case: observed u (display units)
  std::vector<std::vector<std::vector<double>>> plot_f_values_;  // per case, actuator: force (kN)
  Layout layout_;
  std::vector<Camera> cameras_;
  std::vector<Capsule> grid_;
  std::uint64_t backdrop_key_;        // names this animation's backdrop in a shared renderer
};

}  // namespace tensegrity::render
