// Overlay drawing on Dear ImGui draw lists (anti-aliased 2D): engineering
// symbols placed at projected nodes (supports, actuator arrows, rings), the
// axes triad, time plots, the colour bar and legend entries.
#pragma once

#include "render/camera.hpp"
#include "render/colormap.hpp"

#include <imgui.h>

#include <functional>
#include <string>
#include <vector>

namespace tensegrity::render {

struct OverlayStyle {
  ImFont* regular = nullptr;
  ImFont* bold = nullptr;
  float font_px = 13.0f;
  float unit = 1.0f;  // pixels per layout unit (frame height / 720)
};

struct Rect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
};

void draw_text(ImDrawList* dl, const OverlayStyle& s, ImVec2 at, unsigned colour, const std::string& text,
               bool bold = false, float scale = 1.0f);
ImVec2 text_size(const OverlayStyle& s, const std::string& text, bool bold = false, float scale = 1.0f);

// Support symbol under a node: filled triangle when every axis is fixed,
// outlined when only some are; hatched ground line beneath.
void draw_support(ImDrawList* dl, ImVec2 node, float size, bool fully_fixed, unsigned colour);
// Arrow from `from` to `to`; no head when shorter than the head itself.
void draw_arrow(ImDrawList* dl, ImVec2 from, ImVec2 to, float thickness, unsigned colour);
// x, y, z of the world as the camera sees them, at `origin`.
void draw_axes_triad(ImDrawList* dl, const Camera& camera, ImVec2 origin, float length, const OverlayStyle& s);

struct PlotSeries {
  const std::vector<double>* t = nullptr;  // shared time axis
  const std::vector<double>* y = nullptr;  // values in display units, held by the caller for the whole render
  unsigned colour = 0xff000000;
  std::string label;
};
struct PlotSpec {
  Rect rect;
  std::string title;
  NiceRange x, y;
  double t_now = 0.0;        // curves drawn up to here, marker at the end
  std::vector<PlotSeries> series;
  std::vector<std::string> values;  // per series: current value shown in the legend
};
// What a call draws of its part of the overlay: everything, only what is the
// same in every frame of a render (kept in the renderer's backdrop), or only
// what changes. Fixed then Changing draws the pixels All draws.
enum class Layers { All, Fixed, Changing };
inline bool draws_fixed(Layers l) { return l != Layers::Changing; }
inline bool draws_changing(Layers l) { return l != Layers::Fixed; }

// Pixel rectangle, top-left origin: columns [x0, x1), rows [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// A plot's curves and end markers as Dear ImGui tessellates them, made before
// the frame draws them. The curves only grow from frame to frame: the columns
// that no changed triangle reaches can be taken from the frame before (the
// renderer keeps the curves' pixels, frame_renderer.hpp) instead of drawn.
struct PlotCurves {
  bool drawable = false;              // false: the plot has no room for curves
  ImVec4 clip;                        // the curves' clip rectangle
  PixelRect area;                     // its pixels, as the OpenGL3 backend's scissor covers them
  std::vector<ImDrawVert> vertices;   // three per triangle, in drawing order
  std::vector<size_t> item_end;       // per series its curve, then its marker: end in vertices
  int from_x = 0;                     // columns of area left of this are in the frame already
};
// Needs the current Dear ImGui frame (its draw list data and display size).
PlotCurves plot_curves(const PlotSpec& plot, const OverlayStyle& s);
// Sets now.from_x to the first column that a triangle of either frame which
// is not in the other reaches (area.x0 when they cannot be compared).
void take_unchanged_columns(PlotCurves& now, const PlotCurves& before);

// Fixed: title, grid, ticks, frame; changing: the curves up to t_now and the
// legend with the current values (drawn over the curves). With `curves`
// (from plot_curves) the changing layer draws those triangles from their
// from_x on; `after_curves` runs when the overlay is drawn, between the
// curves and the legend.
void draw_plot(ImDrawList* dl, const PlotSpec& plot, const OverlayStyle& s, Layers layers = Layers::All,
               const PlotCurves* curves = nullptr, ImDrawCallback after_curves = nullptr,
               void* after_curves_data = nullptr);

// Vertical colour bar for `range` (display units) with ticks and a title.
void draw_colour_bar(ImDrawList* dl, Rect bar, const NiceRange& range, const std::function<Rgb(double)>& colour,
                     const std::string& title, const OverlayStyle& s);

}  // namespace tensegrity::render
