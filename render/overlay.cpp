#include "render/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tensegrity::render {
namespace {
const unsigned kText = to_imgui(rgb_hex(0x1e1e1e));
const unsigned kMuted = to_imgui(rgb_hex(0x6b6b6b));
const unsigned kAxis = to_imgui(rgb_hex(0x9a9a9a));
const unsigned kGridLine = to_imgui(rgb_hex(0xe6e6e6));

ImVec2 add(ImVec2 a, ImVec2 b) { return {a.x + b.x, a.y + b.y}; }
ImVec2 scaled(ImVec2 a, float k) { return {a.x * k, a.y * k}; }
}  // namespace

void draw_text(ImDrawList* dl, const OverlayStyle& s, ImVec2 at, unsigned colour, const std::string& text,
               bool bold, float scale) {
  ImFont* f = bold ? s.bold : s.regular;
  dl->AddText(f, s.font_px * scale, ImVec2(std::round(at.x), std::round(at.y)), colour, text.c_str());
}

ImVec2 text_size(const OverlayStyle& s, const std::string& text, bool bold, float scale) {
  ImFont* f = bold ? s.bold : s.regular;
  return f->CalcTextSizeA(s.font_px * scale, 1e9f, 0.0f, text.c_str());
}

void draw_support(ImDrawList* dl, ImVec2 n, float size, bool fully_fixed, unsigned colour) {
  ImVec2 apex(n.x, n.y + 0.35f * size), left(n.x - 0.6f * size, n.y + 1.35f * size),
      right(n.x + 0.6f * size, n.y + 1.35f * size);
  if (fully_fixed) dl->AddTriangleFilled(apex, left, right, colour);
  else dl->AddTriangle(apex, left, right, colour, std::max(1.0f, 0.14f * size));
  float base = left.y + 0.12f * size, w = 0.85f * size;
  dl->AddLine(ImVec2(n.x - w, base), ImVec2(n.x + w, base), colour, std::max(1.0f, 0.14f * size));
  for (int k = 0; k < 4; ++k) {
    float x = n.x - w + (k + 0.5f) * (2.0f * w / 4.0f);
    dl->AddLine(ImVec2(x, base), ImVec2(x - 0.35f * size, base + 0.4f * size), colour, std::max(1.0f, 0.1f * size));
  }
}

void draw_arrow(ImDrawList* dl, ImVec2 from, ImVec2 to, float thickness, unsigned colour) {
  ImVec2 d(to.x - from.x, to.y - from.y);
  float len = std::sqrt(d.x * d.x + d.y * d.y);
  if (len < 0.5f) return;
  ImVec2 t = scaled(d, 1.0f / len), n(-t.y, t.x);
  float head = std::min(len, 4.0f * thickness);
  ImVec2 base = add(to, scaled(t, -head));
  if (len > head) dl->AddLine(from, base, colour, thickness);
  dl->AddTriangleFilled(to, add(base, scaled(n, 1.5f * thickness)), add(base, scaled(n, -1.5f * thickness)), colour);
}

void draw_axes_triad(ImDrawList* dl, const Camera& cam, ImVec2 o, float length, const OverlayStyle& s) {
  struct Axis { Eigen::Vector3f e; const char* name; unsigned colour; float depth; };
  Axis axes[3] = {{Eigen::Vector3f::UnitX(), "x", to_imgui(rgb_hex(0xc92a2a)), 0},
                  {Eigen::Vector3f::UnitY(), "y", to_imgui(rgb_hex(0x2f9e44)), 0},
                  {Eigen::Vector3f::UnitZ(), "z", to_imgui(rgb_hex(0x1c7ed6)), 0}};
  for (auto& a : axes) a.depth = cam.forward.dot(a.e);
  std::sort(std::begin(axes), std::end(axes), [](const Axis& a, const Axis& b) { return a.depth > b.depth; });
  for (const auto& a : axes) {  // far first
    ImVec2 tip(o.x + length * cam.right.dot(a.e), o.y - length * cam.up.dot(a.e));
    draw_arrow(dl, o, tip, std::max(1.5f, 0.07f * length), a.colour);
    ImVec2 ts = text_size(s, a.name, true, 0.85f);
    float dx = tip.x - o.x, dy = tip.y - o.y, l = std::max(1e-3f, std::sqrt(dx * dx + dy * dy));
    if (l > 0.2f * length)
      draw_text(dl, s, ImVec2(tip.x + dx / l * 0.7f * ts.x - 0.5f * ts.x, tip.y + dy / l * 0.7f * ts.y - 0.5f * ts.y),
                a.colour, a.name, true, 0.85f);
  }
}

namespace {
// The plot's data rectangle: room for tick labels on the left and below, title above.
Rect data_area(const PlotSpec& p, const OverlayStyle& s) {
  const float u = s.unit, fs = 0.85f;
  float label_w = 0.0f;
  for (double v : p.y.ticks()) label_w = std::max(label_w, text_size(s, tick_label(v, p.y.step), false, fs).x);
  return {p.rect.x0 + label_w + 10 * u, p.rect.y0 + 1.35f * s.font_px, p.rect.x1 - 8 * u,
          p.rect.y1 - 1.3f * s.font_px * fs - 6 * u};
}
bool drawable(const Rect& r) { return !(r.width() < 20 || r.height() < 20); }

// The curves' clip rectangle (ImGui's x0, y0, x1, y1).
ImVec4 curve_clip(const Rect& r, float u) { return {r.x0, r.y0 - 4 * u, r.x1, r.y1 + 4 * u}; }

// Each series' curve up to t_now, then its end marker; `item_ends` (if
// given) gets the index count of dl after each curve and each marker.
void add_curves(ImDrawList* dl, const PlotSpec& p, const Rect& r, float u, std::vector<int>* item_ends) {
  auto X = [&](double t) { return float(r.x0 + p.x.fraction(t) * r.width()); };
  auto Y = [&](double v) { return float(r.y1 - p.y.fraction(v) * r.height()); };
  std::vector<ImVec2> pts;
  for (const auto& ser : p.series) {
    const auto& t = *ser.t;
    const auto& y = *ser.y;
    pts.clear();
    size_t n = std::min(t.size(), y.size());
    // At most the extremes of each pixel column: a 1500-step history drawn
    // point by point would cost tens of thousands of tiny triangles.
    size_t k = 0;
    while (k < n && t[k] <= p.t_now) {
      const float column = std::floor(X(t[k]));
      size_t lo = k, hi = k, first = k;
      for (; k < n && t[k] <= p.t_now && std::floor(X(t[k])) == column; ++k) {
        if (y[k] < y[lo]) lo = k;
        if (y[k] > y[hi]) hi = k;
      }
      size_t last = k - 1;
      size_t picks[4] = {first, std::min(lo, hi), std::max(lo, hi), last};
      for (int j = 0; j < 4; ++j)
        if (j == 0 || picks[j] != picks[j - 1]) pts.emplace_back(X(t[picks[j]]), Y(y[picks[j]]));
    }
    // The curve ends exactly at t_now (interpolated between samples).
    if (k > 0 && k < n && t[k] > t[k - 1]) {
      double w = (p.t_now - t[k - 1]) / (t[k] - t[k - 1]);
      pts.emplace_back(X(p.t_now), Y(y[k - 1] + w * (y[k] - y[k - 1])));
    }
    if (pts.size() >= 2) dl->AddPolyline(pts.data(), int(pts.size()), ser.colour, 0, 1.6f * u);
    if (item_ends) item_ends->push_back(dl->IdxBuffer.Size);
    if (!pts.empty()) dl->AddCircleFilled(pts.back(), 3.0f * u, ser.colour);
    if (item_ends) item_ends->push_back(dl->IdxBuffer.Size);
  }
}

// Index of the first triangle (3 vertices each) where a and b differ.
size_t common_triangles(const ImDrawVert* a, size_t na, const ImDrawVert* b, size_t nb) {
  size_t i = 0;
  for (; i + 3 <= na && i + 3 <= nb; i += 3)
    if (std::memcmp(a + i, b + i, 3 * sizeof(ImDrawVert)) != 0) break;
  return i / 3;
}

float min_x(const ImDrawVert* v, size_t n, float x) {
  for (size_t i = 0; i < n; ++i) x = std::min(x, v[i].pos.x);
  return x;
}
}  // namespace

PlotCurves plot_curves(const PlotSpec& p, const OverlayStyle& s) {
  PlotCurves c;
  const Rect r = data_area(p, s);
  if (!drawable(r) || p.series.empty()) return c;
  c.drawable = true;
  c.clip = curve_clip(r, s.unit);
  // The pixels the clip rectangle becomes, as the OpenGL3 backend truncates it.
  const float H = ImGui::GetIO().DisplaySize.y;
  c.area.x0 = int(c.clip.x);
  c.area.x1 = c.area.x0 + int(c.clip.z - c.clip.x);
  c.area.y1 = int(H) - int(H - c.clip.w);
  c.area.y0 = c.area.y1 - int(c.clip.w - c.clip.y);
  c.from_x = c.area.x0;

  ImDrawList scratch(ImGui::GetDrawListSharedData());
  scratch._ResetForNewFrame();
  scratch.Flags = ImGui::GetBackgroundDrawList()->Flags;
  scratch.PushTextureID(ImGui::GetIO().Fonts->TexID);
  scratch.PushClipRectFullScreen();
  std::vector<int> ends;
  add_curves(&scratch, p, r, s.unit, &ends);
  // Resolve the indices: each item's triangles as vertex triples.
  int begin = 0;
  for (int end : ends) {
    // An item's vertices belong to the draw command current after it (a new
    // one starts before an item that would pass 64K vertices).
    unsigned offset = 0;
    for (const ImDrawCmd& cmd : scratch.CmdBuffer)
      if (int(cmd.IdxOffset) <= begin) offset = cmd.VtxOffset;
    for (int i = begin; i < end; ++i) c.vertices.push_back(scratch.VtxBuffer[int(offset + scratch.IdxBuffer[i])]);
    c.item_end.push_back(c.vertices.size());
    begin = end;
  }
  return c;
}

void take_unchanged_columns(PlotCurves& now, const PlotCurves& before) {
  now.from_x = now.area.x0;
  if (!now.drawable || !before.drawable || before.item_end.size() != now.item_end.size() ||
      std::memcmp(&before.area, &now.area, sizeof now.area) != 0)
    return;
  // Changed triangles of either frame reach no column left of x.
  float x = float(now.area.x1);
  size_t a0 = 0, b0 = 0;
  for (size_t j = 0; j < now.item_end.size(); ++j) {
    const size_t a1 = before.item_end[j], b1 = now.item_end[j];
    const size_t same = 3 * common_triangles(&before.vertices[a0], a1 - a0, &now.vertices[b0], b1 - b0);
    x = min_x(&before.vertices[a0 + same], a1 - a0 - same, x);
    x = min_x(&now.vertices[b0 + same], b1 - b0 - same, x);
    a0 = a1, b0 = b1;
  }
  now.from_x = std::clamp(int(std::floor(x)) - 1, now.area.x0, now.area.x1);
}

void draw_plot(ImDrawList* dl, const PlotSpec& p, const OverlayStyle& s, Layers layers, const PlotCurves* curves,
               ImDrawCallback after_curves, void* after_curves_data) {
  const float u = s.unit;
  const float fs = 0.85f;
  const Rect r = data_area(p, s);
  if (!drawable(r)) return;
  auto X = [&](double t) { return float(r.x0 + p.x.fraction(t) * r.width()); };
  auto Y = [&](double v) { return float(r.y1 - p.y.fraction(v) * r.height()); };
  if (draws_fixed(layers)) {
    draw_text(dl, s, ImVec2(p.rect.x0, p.rect.y0), kText, p.title, true, 0.95f);
    for (double v : p.y.ticks()) {
      float y = Y(v);
      dl->AddLine(ImVec2(r.x0, y), ImVec2(r.x1, y), v == 0.0 ? kAxis : kGridLine, v == 0.0 ? 1.0f * u : 1.0f);
      std::string l = tick_label(v, p.y.step);
      ImVec2 ts = text_size(s, l, false, fs);
      draw_text(dl, s, ImVec2(r.x0 - 5 * u - ts.x, y - 0.5f * ts.y), kMuted, l, false, fs);
    }
    for (double t : p.x.ticks()) {
      float x = X(t);
      dl->AddLine(ImVec2(x, r.y1), ImVec2(x, r.y1 + 4 * u), kAxis, 1.0f);
      std::string l = tick_label(t, p.x.step);
      ImVec2 ts = text_size(s, l, false, fs);
      draw_text(dl, s, ImVec2(x - 0.5f * ts.x, r.y1 + 5 * u), kMuted, l, false, fs);
    }
    {
      ImVec2 ts = text_size(s, "t [s]", false, fs);
      draw_text(dl, s, ImVec2(r.x1 - ts.x, r.y1 - ts.y - 2 * u), kMuted, "t [s]", false, fs);
    }
    dl->AddRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), kAxis, 0.0f, 0, 1.0f);
  }
  if (!draws_changing(layers)) return;

  const ImVec4 clip = curve_clip(r, u);
  if (!curves || !curves->drawable) {
    dl->PushClipRect(ImVec2(clip.x, clip.y), ImVec2(clip.z, clip.w), true);
    add_curves(dl, p, r, u, nullptr);
  } else {
    // The columns left of from_x are already in the frame: the scissor starts
    // there (on whole pixels, ending where the full rectangle's does) and the
    // triangles wholly left of it are left out.
    const int from = curves->from_x;
    if (from > curves->area.x0) dl->PushClipRect(ImVec2(float(from), clip.y), ImVec2(float(curves->area.x1), clip.w), true);
    else dl->PushClipRect(ImVec2(clip.x, clip.y), ImVec2(clip.z, clip.w), true);
    const auto& v = curves->vertices;
    std::vector<size_t> kept;
    for (size_t i = 0; i + 3 <= v.size(); i += 3)
      if (std::max({v[i].pos.x, v[i + 1].pos.x, v[i + 2].pos.x}) >= float(from)) kept.push_back(i);
    for (size_t k = 0; k < kept.size();) {
      const size_t n = std::min<size_t>(kept.size() - k, 8192);  // 3 * 8192 vertices: 16-bit indices
      dl->PrimReserve(int(3 * n), int(3 * n));
      for (size_t j = k; j < k + n; ++j)
        for (int e = 0; e < 3; ++e) dl->PrimVtx(v[kept[j] + e].pos, v[kept[j] + e].uv, v[kept[j] + e].col);
      k += n;
    }
  }
  if (after_curves) dl->AddCallback(after_curves, after_curves_data);
  dl->PopClipRect();

  // Legend: one line per series, top right inside the plot.
  float y = r.y0 + 4 * u, lw = 0.0f;
  for (size_t i = 0; i < p.series.size(); ++i) {
    std::string l = p.series[i].label + (i < p.values.size() ? "  " + p.values[i] : "");
    lw = std::max(lw, text_size(s, l, false, fs).x);
  }
  float x = r.x1 - lw - 26 * u;
  if (!p.series.empty())
    dl->AddRectFilled(ImVec2(x - 6 * u, y - 2 * u),
                      ImVec2(r.x1 - 3 * u, y + p.series.size() * s.font_px * fs * 1.2f + 2 * u), 0xd8ffffff);
  for (size_t i = 0; i < p.series.size(); ++i) {
    float ly = y + i * s.font_px * fs * 1.2f;
    dl->AddLine(ImVec2(x, ly + 0.55f * s.font_px * fs), ImVec2(x + 14 * u, ly + 0.55f * s.font_px * fs),
                p.series[i].colour, 2.2f * u);
    std::string l = p.series[i].label + (i < p.values.size() ? "  " + p.values[i] : "");
    draw_text(dl, s, ImVec2(x + 19 * u, ly), kText, l, false, fs);
  }
}

void draw_colour_bar(ImDrawList* dl, Rect bar, const NiceRange& range, const std::function<Rgb(double)>& colour,
                     const std::string& title, const OverlayStyle& s) {
  const float u = s.unit, fs = 0.85f;
  draw_text(dl, s, ImVec2(bar.x0, bar.y0 - 1.5f * s.font_px), kText, title, true, 0.95f);
  const int steps = std::max(2, int(bar.height()));
  for (int i = 0; i < steps; ++i) {  // one band per pixel row, top = high
    float y0 = bar.y0 + bar.height() * i / steps, y1 = bar.y0 + bar.height() * (i + 1) / steps;
    double f = 1.0 - (i + 0.5) / steps;
    dl->AddRectFilled(ImVec2(bar.x0, y0), ImVec2(bar.x1, y1 + 0.5f), to_imgui(colour(f)));
  }
  dl->AddRect(ImVec2(bar.x0, bar.y0), ImVec2(bar.x1, bar.y1), kAxis, 0.0f, 0, 1.0f);
  for (double v : range.ticks()) {
    float y = float(bar.y1 - range.fraction(v) * bar.height());
    dl->AddLine(ImVec2(bar.x1, y), ImVec2(bar.x1 + 4 * u, y), kAxis, 1.0f);
    std::string l = tick_label(v, range.step);
    ImVec2 ts = text_size(s, l, false, fs);
    draw_text(dl, s, ImVec2(bar.x1 + 7 * u, y - 0.5f * ts.y), kText, l, false, fs);
  }
}

}  // namespace tensegrity::render
