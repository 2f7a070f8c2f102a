// The drawing machine for one frame size: a headless GL context, the frame's
// framebuffer objects (optionally 4x MSAA), the capsule shader and a Dear
// ImGui context whose draw lists form the overlay. The overlay is drawn after
// the MSAA resolve, straight into the final image. Without MSAA, frames start
// from a backdrop of what every frame draws alike and take the plots' curves
// that did not change from the frame before (docs/rendering.md, "Backdrop").
#pragma once

#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/overlay.hpp"
#include "render/scene.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

struct ImDrawList;
struct ImFont;

namespace tensegrity::render {

struct FrameSettings {
  int width = 1280, height = 720;
  int msaa_samples = 0;          // 0: analytic anti-aliasing only; 2 or 4: also MSAA
  GlBackend backend = GlBackend::Auto;
  float font_px = 0.0f;          // 0: scaled with the frame height
  // Frames may start from a backdrop, a copy of the layers every frame of a
  // render draws alike, instead of drawing them again: the same pixels for
  // less work. Without MSAA only (the overlay is drawn after the resolve).
  // false draws every layer of every frame (tests compare the two).
  bool backdrop = true;
};

// Overlay font size for a frame height (17 px at 720 lines, at least 11).
float overlay_font_px(int frame_height);

class FrameRenderer {
 public:
  explicit FrameRenderer(const FrameSettings& settings);  // throws std::runtime_error / invalid_argument
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  const FrameSettings& settings() const;
  std::string gl_description() const;
  // Name of the overlay font file, or "Dear ImGui built-in" when none was found.
  std::string font_name() const;

  void begin_frame(const Rgb& background);
  // One panel: its camera's viewport is the panel's pixel rectangle.
  void draw_scene(const Camera& camera, const SceneGeometry& geometry);
  // Overlay draw list of the current frame (frame pixels, top-left origin).
  ImDrawList* overlay();
  ImFont* font(bool bold = false) const;
  float font_px() const;
  // Resolves, draws the overlay, reads the frame back (rows top to bottom).
  void end_frame(Image& out);

  // The backdrop: begin_frame(), draw the fixed layers (scene and overlay),
  // then keep_backdrop(key) instead of end_frame(); later frames start with
  // begin_frame_from_backdrop(key), which is false (and does nothing) unless
  // the backdrop kept last holds `key`. Keys name what was drawn: one per
  // Animation, so a renderer shared by several never mixes their backdrops.
  bool backdrop_supported() const;
  void keep_backdrop(std::uint64_t key);
  bool begin_frame_from_backdrop(std::uint64_t key);

  // Pixels one frame keeps for the next: the plots' curves only grow, so a
  // frame takes the columns no changed triangle reaches from the frame before
  // (PlotCurves, overlay.hpp). kept_curves(key) is, per plot, the curves whose
  // pixels the last frame of animation `key` kept (none when another
  // animation kept pixels since); restore_pixels copies kept pixels into the
  // current frame now (right after begin_frame_from_backdrop, before drawing);
  // keep_curves returns the callback for draw_plot that, where the overlay
  // has drawn them, keeps the curves' pixels (and the curves, moved in with
  // set_kept_curves before end_frame).
  const std::vector<PlotCurves>& kept_curves(std::uint64_t key);
  void restore_pixels(const PixelRect& rect);
  std::pair<ImDrawCallback, void*> keep_curves(std::uint64_t key, size_t plot);
  void set_kept_curves(void* keep, PlotCurves curves);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tensegrity::render
