#include "render/animation.hpp"
#include "render/view_rules.hpp"
#include "solver/model/extent.hpp"
#include "render/option_error.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace tensegrity::render {
namespace {

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// Name of a direction: "z" for the unit z axis, else "(0.6, 0.8, 0)".
std::string direction_name(const Eigen::Vector3d& d) {
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    if (std::abs(std::abs(d[i]) - 1.0) < 1e-9) return std::string(d[i] < 0 ? "-" : "") + axes[i];
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.2g, %.2g, %.2g)", d.x(), d.y(), d.z());
  return buf;
}

std::uint64_t next_backdrop_key() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}

const unsigned kText = to_imgui(palette::text);
const unsigned kMuted = to_imgui(rgb_hex(0x6b6b6b));

}  // namespace

Animation::Animation(const Model& model, std::vector<ResultSeries> cases, const AnimationOptions& options)
    : model_(model), cases_(std::move(cases)), options_(options), backdrop_key_(next_backdrop_key()) {
  if (options_.width <= 0 || options_.height <= 0)
    bad_render_option("--width/--height", "frame size " + std::to_string(options_.width) + "x" +
                                              std::to_string(options_.height) + " must be positive");
  if (options_.width < 64 || options_.height < 48)
    bad_render_option("--width/--height", "frame size " + std::to_string(options_.width) + "x" +
                                              std::to_string(options_.height) + " is below the 64x48 minimum");
  if (!(options_.thickness > 0.0)) bad_render_option("--thickness", "must be positive");
  if (model_.nodes.empty()) throw ModelError(model_.file, "nodes", "the model has no nodes");

  // Characteristic size: the undeformed structure's diagonal.
  style_.size = std::max(node_extent(model_).diagonal(), 1e-9);
  style_.thickness = options_.thickness;
  style_.colour_mode = options_.colour_mode;
  style_.grid = options_.grid;
  style_.ghost = options_.ghost && !cases_.empty();

  // Displacement scale: given, or such that the largest displacement reads as
  // about a tenth of the structure when it is smaller than that.
  double max_disp = 0.0, max_force = 0.0;
  for (const auto& c : cases_) {
    for (int r = 0; r < c.rows(); ++r)
      for (int j = 0; j + 2 < c.history().displacement.cols(); j += 3)
        max_disp = std::max(max_disp, c.history().displacement.row(r).segment<3>(j).norm());
    for (size_t a = 0; a < c.actuators.size(); ++a)
      if (c.actuators[a].kind == ActuatorKind::NodalForce)
        max_force = std::max(max_force, c.history().inputs.col(static_cast<Eigen::Index>(a)).cwiseAbs().maxCoeff());
  }
  if (options_.scale) {
    if (!(*options_.scale >= 0.0) || !std::isfinite(*options_.scale))
      bad_render_option("--scale", "must be a finite number >= 0");
    scale_ = *options_.scale;
  } else {
    scale_ = display_scale(max_disp, style_.size);
  }
  arrow_per_newton_ = max_force > 0.0 ? 0.15 * style_.size / max_force : 0.0;

  // Cable force colour range over every cable, step and case (or given).
  double fmin = std::numeric_limits<double>::infinity(), fmax = -fmin;
  auto cover = [&](double N) { fmin = std::min(fmin, N), fmax = std::max(fmax, N); };
  for (size_t e = 0; e < model_.elements.size(); ++e) {
    if (model_.elements[e].kind != MemberKind::Cable) continue;
    if (cases_.empty()) cover(model_.elements[e].prestress);
    for (const auto& c : cases_) {
      auto col = c.history().element_forces.col(static_cast<Eigen::Index>(e));
      cover(col.minCoeff()), cover(col.maxCoeff());
      if (col.minCoeff() <= 0.0) any_slack_ = true;
    }
  }
  if (!std::isfinite(fmin)) fmin = 0.0, fmax = 1.0;  // no cables
  if (options_.force_range) {
    if (!(options_.force_range->second > options_.force_range->first))
      bad_render_option("--force-range", "needs LO < HI");
    fmin = options_.force_range->first, fmax = options_.force_range->second;
  }
  double span = std::max(std::abs(fmin), std::abs(fmax));
  const ForceUnit unit = force_unit(span);
  force_unit_ = unit.newtons;
  force_unit_name_ = unit.name;
  if (options_.force_range) {
    style_.force_range = {fmin, fmax, 0.0};
    NiceRange shown = nice_range(fmin / force_unit_, fmax / force_unit_);
    style_.force_range.step = shown.step * force_unit_;
  } else {
    NiceRange r = nice_range(std::max(0.0, fmin) / force_unit_, fmax / force_unit_);
    style_.force_range = {r.lo * force_unit_, r.hi * force_unit_, r.step * force_unit_};
  }

  // Observed node of the plots.
  for (const auto& c : cases_) any_actuators_ = any_actuators_ || c.any_nodal_actuator();
  if (!cases_.empty()) {
    const auto& first = cases_[0];
    if (options_.observed_node_id != 0) {
      if (!model_.index_of_id.count(options_.observed_node_id))
        bad_render_option("--node", std::to_string(options_.observed_node_id) + " is not a node of model '" +
                                        model_.name + "'");
      observed_id_ = options_.observed_node_id;
    } else {
      // The observed node (or free node) that moves most in the first case.
      const auto& candidates = first.result().observed_nodes.empty() ? first.history().node_ids : first.result().observed_nodes;
      double best = -1.0;
      for (int id : candidates) {
        auto it = std::find(first.history().node_ids.begin(), first.history().node_ids.end(), id);
        if (it == first.history().node_ids.end()) continue;
        double m = first.u.col(it - first.history().node_ids.begin()).cwiseAbs().maxCoeff();
        if (m > best) best = m, observed_id_ = id;
      }
    }
    observed_index_ = observed_id_ ? model_.node_index(observed_id_) : -1;
    double umax = 0.0;
    for (const auto& c : cases_) {
      auto it = std::find(c.history().node_ids.begin(), c.history().node_ids.end(), observed_id_);
      int col = it == c.history().node_ids.end() ? -1 : int(it - c.history().node_ids.begin());
      if (col < 0 && options_.observed_node_id != 0)
        bad_render_option("--node", std::to_string(observed_id_) + " is a fixed node (no displacement to plot)");
      observed_column_.push_back(col);
      if (col >= 0) umax = std::max(umax, c.u.col(col).cwiseAbs().maxCoeff());
    }
    disp_unit_ = umax < 0.01 ? 1e-3 : 1.0;
    disp_unit_name_ = umax < 0.01 ? "mm" : "m";
  }

  // Frame times.
  double end = 0.0, dt = 0.0;
  for (const auto& c : cases_) {
    end = std::max(end, c.end_time());
    if (dt == 0.0) dt = c.result().time_step_s;
  }
  if (cases_.empty()) times_ = {0.0};
  else times_ = frame_times(options_.schedule, end, dt);

  // Plot axes, fixed over the whole render.
  if (!cases_.empty()) {
    // The plots span the rendered window; a single frame shows the whole history up to it.
    double t0 = times_.front(), t1 = times_.back();
    if (times_.size() == 1) t0 = 0.0, t1 = std::max(end, 1e-9);
    plot_t_ = nice_range(t0, t1, 7);
    plot_t_.lo = t0, plot_t_.hi = t1;
    double ulo = 0.0, uhi = 0.0, flo = 0.0, fhi = 0.0;
    for (size_t i = 0; i < cases_.size(); ++i) {
      const auto& c = cases_[i];
      std::vector<double> t(c.history().t.data(), c.history().t.data() + c.history().t.size());
      case_t_.push_back(std::move(t));
      // The plotted series in display units, once for every frame.
      plot_u_values_.emplace_back();
      if (observed_column_[i] >= 0) {
        ulo = std::min(ulo, c.u.col(observed_column_[i]).minCoeff() / disp_unit_);
        uhi = std::max(uhi, c.u.col(observed_column_[i]).maxCoeff() / disp_unit_);
        const auto col = c.u.col(observed_column_[i]);
        plot_u_values_.back().assign(col.data(), col.data() + col.size());
        for (double& v : plot_u_values_.back()) v /= disp_unit_;
      }
      plot_f_values_.emplace_back(c.actuators.size());
      for (size_t a = 0; a < c.actuators.size(); ++a) {
        if (c.actuators[a].kind != ActuatorKind::NodalForce) continue;
        const auto col = c.history().inputs.col(static_cast<Eigen::Index>(a));
        flo = std::min(flo, col.minCoeff() / 1e3), fhi = std::max(fhi, col.maxCoeff() / 1e3);
        plot_f_values_.back()[a].assign(col.data(), col.data() + col.size());
        for (double& v : plot_f_values_.back()[a]) v /= 1e3;
      }
    }
    plot_u_ = nice_range(ulo, uhi, 5);
    plot_f_ = nice_range(flo, fhi, 5);
  }

  // Layout and cameras: fitted to every frame's deformed shape (and the
  // actuator arrows), so the view holds still.
  layout_ = layout();
  std::vector<Eigen::Vector3d> points;
  // Nodes padded by a few node radii: spheres and support symbols stay inside.
  const double pad = 2.5 * style_.node_radius();
  for (const auto& n : model_.nodes) {
    points.push_back(n.xyz);
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : {-1.0, 1.0}) points.push_back(n.xyz + sign * pad * Eigen::Vector3d::Unit(axis));
  }
  for (const auto& c : cases_) {
    auto reference = [&](int index) {
      Eigen::Vector3d p = model_.nodes[static_cast<size_t>(index)].xyz;
      return c.reference_offset.empty() ? p : Eigen::Vector3d(p + c.reference_offset[static_cast<size_t>(index)]);
    };
    for (int r = 0; r < c.rows(); ++r) {
      for (size_t j = 0; j < c.history().node_ids.size(); ++j)
        points.push_back(reference(model_.node_index(c.history().node_ids[j])) +
                         scale_ * c.history().displacement.row(r).segment<3>(3 * j).transpose());
      for (size_t a = 0; a < c.actuators.size(); ++a) {
        const Actuator& act = c.actuators[a];
        if (act.kind != ActuatorKind::NodalForce) continue;
        const int id = model_.node_id(act.target);
        auto it = std::find(c.history().node_ids.begin(), c.history().node_ids.end(), id);
        Eigen::Vector3d p = reference(act.target);
        if (it != c.history().node_ids.end())
          p += scale_ * c.history().displacement.row(r).segment<3>(3 * (it - c.history().node_ids.begin())).transpose();
        points.push_back(p + act.direction * c.history().inputs(r, static_cast<Eigen::Index>(a)) * arrow_per_newton_);
      }
    }
  }
  Eigen::Vector3d plo = points[0], phi = points[0];
  for (const auto& p : points) plo = plo.cwiseMin(p), phi = phi.cwiseMax(p);
  if (style_.grid) grid_ = ground_grid(plo, phi, style_);
  for (const auto& vp : layout_.panels) cameras_.push_back(fit_camera(options_.view, points, vp));
}

Animation::Layout Animation::layout() const {
  Layout l;
  const float W = float(options_.width), H = float(options_.height);
  const float font = overlay_font_px(options_.height);
  const bool hud = options_.hud;
  float header = hud ? std::round(2.8f * font) : 0.0f;
  float legend = hud ? std::round(std::min(0.3f * W, 11.5f * font)) : 0.0f;
  float plots = hud && !cases_.empty() ? std::round(0.27f * H) : 0.0f;
  l.header = {0, 0, W, header};
  l.scene = {0, header, W - legend, H - plots};
  l.legend = {W - legend, header, W, H - plots};
  l.plots = {0, H - plots, W, H};
  int n = std::max<int>(1, int(cases_.size()));
  for (int i = 0; i < n; ++i) {
    int x0 = int(std::round(l.scene.x0 + l.scene.width() * i / n));
    int x1 = int(std::round(l.scene.x0 + l.scene.width() * (i + 1) / n));
    // Panel labels sit above each panel's picture.
    int top = int(l.scene.y0 + (hud && !cases_.empty() ? 1.5f * font : 0.0f));
    l.panels.push_back({x0, top, std::max(1, x1 - x0), std::max(1, int(l.scene.y1) - top)});
  }
  return l;
}

std::vector<StructureState> Animation::states(double t) const {
  std::vector<StructureState> states;
  if (cases_.empty()) states.push_back(rest_state(model_));
  for (const auto& c : cases_) states.push_back(sample_state(model_, c, t));
  return states;
}

std::vector<Eigen::Vector3d> Animation::positions(int k, int panel) const {
  const std::vector<StructureState> s = states(frame_time(k));
  return deformed_positions(model_, s.at(static_cast<size_t>(panel)), scale_);
}

void Animation::draw(FrameRenderer& renderer, int k, Image& out) const {
  if (renderer.settings().width != options_.width || renderer.settings().height != options_.height)
    throw std::invalid_argument("render: renderer size differs from the animation's");
  const double t = frame_time(k);
  const std::vector<StructureState> states = this->states(t);

  const bool backdrop = renderer.backdrop_supported();
  if (backdrop && !renderer.begin_frame_from_backdrop(backdrop_key_)) {
    draw_backdrop(renderer, states);
    if (!renderer.begin_frame_from_backdrop(backdrop_key_))
      throw std::logic_error("render: the renderer did not keep the backdrop");
  }
  if (!backdrop) renderer.begin_frame(palette::background);
  const OverlayStyle s = overlay_style(renderer);
  std::vector<PlotCurves> curves;
  if (backdrop) curves = prepare_curves(renderer, s, t, states);
  ImDrawList* dl = renderer.overlay();
  for (size_t p = 0; p < states.size(); ++p) {
    auto positions = deformed_positions(model_, states[p], scale_);
    const ActuatorSet& actuators = cases_.empty() ? model_.control.default_actuators : cases_[p].actuators;
    SceneGeometry g = build_scene(model_, positions, states[p].element_force, actuators, style_);
    if (backdrop) g.fixed_underlay.clear();  // in the backdrop
    else g.fixed_underlay.insert(g.fixed_underlay.begin(), grid_.begin(), grid_.end());
    renderer.draw_scene(cameras_[p], g);
    annotate_panel(dl, s, int(p), states[p], positions);
  }
  if (options_.hud && backdrop) draw_hud(dl, s, t, states, Layers::Changing, &renderer, &curves);
  else if (options_.hud) draw_hud(dl, s, t, states, Layers::All);
  renderer.end_frame(out);
}

OverlayStyle Animation::overlay_style(const FrameRenderer& renderer) const {
  return {renderer.font(false), renderer.font(true), renderer.font_px(), options_.height / 720.0f};
}

void Animation::draw_backdrop(FrameRenderer& renderer, const std::vector<StructureState>& states) const {
  renderer.begin_frame(palette::background);
  SceneGeometry g;
  g.fixed_underlay = grid_;
  const std::vector<Capsule> ghost = ghost_capsules(model_, style_);
  g.fixed_underlay.insert(g.fixed_underlay.end(), ghost.begin(), ghost.end());
  for (size_t p = 0; p < states.size(); ++p) renderer.draw_scene(cameras_[p], g);
  if (options_.hud) draw_hud(renderer.overlay(), overlay_style(renderer), 0.0, states, Layers::Fixed);
  renderer.keep_backdrop(backdrop_key_);
}

void Animation::annotate_panel(ImDrawList* dl, const OverlayStyle& s, int panel, const StructureState& state,
                               const std::vector<Eigen::Vector3d>& positions) const {
  const Camera& cam = cameras_[panel];
  const Viewport& vp = cam.viewport;
  const float u = s.unit;
  dl->PushClipRect(ImVec2(float(vp.x), float(vp.y)), ImVec2(float(vp.x + vp.width), float(vp.y + vp.height)), true);
  auto px = [&](const Eigen::Vector3d& p) {
    Eigen::Vector2f q = cam.to_pixel(p);
    return ImVec2(q.x(), q.y());
  };
  auto node_px = [&](int i) {
    return std::max(1.75f, float(style_.node_radius() / cam.pixel_size(positions[i])));
  };
  // Supports.
  for (size_t i = 0; i < model_.nodes.size(); ++i) {
    const auto& f = model_.fixed[i];
    if (!(f[0] || f[1] || f[2])) continue;
    ImVec2 p = px(positions[i]);
    p.y += node_px(int(i));
    draw_support(dl, p, std::max(7.0f, 11.0f * u), f[0] && f[1] && f[2], to_imgui(palette::node));
  }
  // Pulley rings: the intermediate nodes of each clustered cable, one ring per cluster.
  if (style_.colour_mode == ColourMode::Force) {
    std::vector<int> rings(model_.nodes.size(), 0);
    auto numbers = cluster_numbers(model_);
    for (size_t e = 0; e < model_.elements.size(); ++e) {
      if (numbers[e] < 0) continue;
      const auto& path = model_.elements[e].path;
      for (size_t j = 1; j + 1 < path.size(); ++j) {
        int n = path[j];
        float r = node_px(n) + (2.0f + 2.6f * rings[n]++) * u + 1.0f;
        dl->AddCircle(px(positions[n]), r, to_imgui(cluster_colour(numbers[e])), 0, std::max(1.0f, 1.6f * u));
      }
    }
  }
  // Actuator arrows, scaled by the current force.
  if (!cases_.empty()) {
    const auto& c = cases_[panel];
    for (size_t a = 0; a < c.actuators.size(); ++a) {
      const Actuator& act = c.actuators[a];
      if (act.kind != ActuatorKind::NodalForce) continue;
      const int i = act.target;
      Eigen::Vector3d tip = positions[i] + act.direction * state.actuator_force[a] * arrow_per_newton_;
      draw_arrow(dl, px(positions[i]), px(tip), std::max(2.0f, 3.0f * u), to_imgui(palette::actuator));
    }
    if (observed_index_ >= 0)
      dl->AddCircle(px(positions[observed_index_]), node_px(observed_index_) + 6.0f * u,
                    to_imgui(case_colour(panel)), 0, std::max(1.5f, 2.2f * u));
  }
  if (options_.labels)
    for (size_t i = 0; i < model_.nodes.size(); ++i) {
      ImVec2 p = px(positions[i]);
      float r = node_px(int(i));
      draw_text(dl, s, ImVec2(p.x + r + 1.5f * u, p.y - r - 0.9f * s.font_px * 0.8f), kText,
                std::to_string(model_.nodes[i].id), false, 0.8f);
    }
  if (options_.axes) {
    float len = std::max(14.0f, 26.0f * u);
    draw_axes_triad(dl, cam, ImVec2(vp.x + len + 14.0f * u, vp.y + vp.height - len - 14.0f * u), len, s);
  }
  dl->PopClipRect();
}

// Fixed: what lies outside the panels (where the scene never draws) and is
// the same in every frame. Changing: the time, the panels' separators (on
// the panels' edges) and the plots' curves and values.
void Animation::draw_hud(ImDrawList* dl, const OverlayStyle& s, double t, const std::vector<StructureState>& states,
                         Layers layers, FrameRenderer* keep, std::vector<PlotCurves>* curves) const {
  const float u = s.unit, pad = 10.0f * u;
  const Layout& l = layout_;
  // Title block.
  if (draws_fixed(layers)) draw_text(dl, s, ImVec2(pad, l.header.y0 + 0.3f * s.font_px), kText, model_.name, true, 1.15f);
  if (draws_changing(layers)) {
    std::string sub;
    if (cases_.empty()) {
      sub = "prestressed, at rest";
    } else {
      sub = "t = " + format("%.2f s", t);
      sub += scale_ == 1.0 ? "    displacements true to scale"
                           : "    displacements x " + format("%g", scale_) + (automatic_scale() ? " (auto)" : "");
    }
    draw_text(dl, s, ImVec2(pad, l.header.y0 + 1.55f * s.font_px), kMuted, sub);
  }
  // Panel labels.
  if (draws_fixed(layers))
    for (size_t p = 0; p < cases_.size(); ++p) {
      const Viewport& vp = cameras_[p].viewport;
      std::string label = cases_[p].result().case_label;
      ImVec2 ts = text_size(s, label, true);
      draw_text(dl, s, ImVec2(vp.x + 0.5f * (vp.width - ts.x), l.scene.y0 + 0.1f * s.font_px),
                to_imgui(case_colour(int(p))), label, true);
    }
  if (cases_.size() > 1 && draws_changing(layers))
    for (size_t p = 1; p < cases_.size(); ++p) {
      float x = float(cameras_[p].viewport.x);
      dl->AddLine(ImVec2(x, l.scene.y0 + 4 * u), ImVec2(x, l.scene.y1 - 4 * u), to_imgui(rgb_hex(0xdddddd)), 1.0f);
    }
  if (draws_fixed(layers)) draw_legend(dl, s);
  if (!cases_.empty()) draw_plots(dl, s, t, states, layers, keep, curves);
}

void Animation::draw_legend(ImDrawList* dl, const OverlayStyle& s) const {
  const float u = s.unit;
  // Legend column: colour bar, then the symbols.
  const Rect& g = layout_.legend;
  float x = g.x0 + 4.0f * u;
  Rect bar{x, g.y0 + 1.9f * s.font_px, x + 14.0f * u, g.y0 + 1.9f * s.font_px + 0.42f * g.height()};
  NiceRange shown{style_.force_range.lo / force_unit_, style_.force_range.hi / force_unit_,
                  style_.force_range.step / force_unit_};
  draw_colour_bar(dl, bar, shown, [](double f) { return force_colour(f); }, "cable force [" + force_unit_name_ + "]", s);
  float y = bar.y1 + 1.1f * s.font_px;
  const float fs = 0.85f, line = 1.3f * s.font_px * fs;
  auto entry = [&](std::string text, auto&& symbol) {
    if (y + line > g.y1) return;
    symbol(ImVec2(x, y), ImVec2(x + 22.0f * u, y + 0.55f * s.font_px * fs));
    // Long names are shortened to the column, not cut off by the frame edge.
    const float room = g.x1 - (x + 28.0f * u) - 3.0f * u;
    if (text_size(s, text, false, fs).x > room) {
      while (text.size() > 1 && text_size(s, text + "..", false, fs).x > room) text.pop_back();
      text += "..";
    }
    draw_text(dl, s, ImVec2(x + 28.0f * u, y), kText, text, false, fs);
    y += line;
  };
  auto swatch = [&](unsigned colour, float width) {
    return [=](ImVec2 a, ImVec2 b) { dl->AddLine(ImVec2(a.x, b.y), b, colour, width); };
  };
  entry("strut", swatch(to_imgui(palette::strut), std::max(2.5f, 5.0f * u)));
  entry("cable (by force)", [&](ImVec2 a, ImVec2 b) {
    for (int i = 0; i < 4; ++i)
      dl->AddLine(ImVec2(a.x + (b.x - a.x) * i / 4, b.y), ImVec2(a.x + (b.x - a.x) * (i + 1) / 4, b.y),
                  to_imgui(force_colour((i + 0.5) / 4)), std::max(1.6f, 2.5f * u));
  });
  if (any_slack_) entry("slack cable", swatch(to_imgui(palette::slack), std::max(1.6f, 2.5f * u)));
  auto numbers = cluster_numbers(model_);
  int clusters = model_.clustered_count();
  if (clusters > 0 && style_.colour_mode == ColourMode::Force && y + line <= g.y1) {
    draw_text(dl, s, ImVec2(x, y), kMuted, "rings = pulleys of:", false, fs);
    y += line;
  }
  for (size_t e = 0; e < model_.elements.size(); ++e) {
    if (numbers[e] < 0 || clusters > 6) continue;
    const auto& el = model_.elements[e];
    std::string name = !el.name.empty() ? el.name : "cluster " + std::to_string(numbers[e] + 1);
    unsigned c = to_imgui(cluster_colour(numbers[e]));
    if (style_.colour_mode == ColourMode::Force)
      entry(name, [&](ImVec2 a, ImVec2 b) {
        dl->AddCircle(ImVec2(0.5f * (a.x + b.x), b.y), 5.0f * u, c, 0, std::max(1.2f, 2.0f * u));
      });
    else
      entry(name, swatch(c, std::max(1.6f, 2.5f * u)));
  }
  if (clusters > 6) entry(std::to_string(clusters) + " clustered cables", swatch(to_imgui(cluster_colour(0)), 2.5f * u));
  if (style_.ghost) entry("undeformed", swatch(to_imgui(palette::ghost), std::max(1.0f, 1.5f * u)));
  entry("fixed node", [&](ImVec2 a, ImVec2 b) {
    draw_support(dl, ImVec2(0.5f * (a.x + b.x), a.y - 0.1f * s.font_px), 0.6f * s.font_px, true, to_imgui(palette::node));
  });
  if (any_actuators_ || (cases_.empty() && !model_.control.default_actuators.empty()))
    entry(cases_.empty() ? "actuator node" : "actuator force", [&](ImVec2 a, ImVec2 b) {
      if (cases_.empty()) dl->AddCircleFilled(ImVec2(0.5f * (a.x + b.x), b.y), 4.0f * u, to_imgui(palette::actuator));
      else draw_arrow(dl, ImVec2(a.x, b.y), b, std::max(2.0f, 3.0f * u), to_imgui(palette::actuator));
    });
  if (observed_index_ >= 0)
    entry("observed node " + std::to_string(observed_id_), [&](ImVec2 a, ImVec2 b) {
      dl->AddCircle(ImVec2(0.5f * (a.x + b.x), b.y), 5.0f * u, to_imgui(case_colour(0)), 0, std::max(1.5f, 2.2f * u));
    });

}

// Plots up to the current time: through `keep` (the changing layer of a
// frame started from the backdrop) each plot's curves are drawn from the
// columns that changed since the frame before, the rest kept from it.
void Animation::draw_plots(ImDrawList* dl, const OverlayStyle& s, double t, const std::vector<StructureState>& states,
                           Layers layers, FrameRenderer* keep, std::vector<PlotCurves>* curves) const {
  const std::vector<PlotSpec> specs = plot_specs(s, t, states);
  for (size_t i = 0; i < specs.size(); ++i) {
    if (!keep || !curves || i >= curves->size()) {
      draw_plot(dl, specs[i], s, layers);
      continue;
    }
    auto [callback, job] = keep->keep_curves(backdrop_key_, i);
    draw_plot(dl, specs[i], s, layers, &(*curves)[i], callback, job);
    keep->set_kept_curves(job, std::move((*curves)[i]));
  }
}

// Before the frame draws: its plots' curves, and the columns the renderer
// kept of them from the frame before copied back into the frame.
std::vector<PlotCurves> Animation::prepare_curves(FrameRenderer& renderer, const OverlayStyle& s, double t,
                                                  const std::vector<StructureState>& states) const {
  std::vector<PlotCurves> curves;
  if (!options_.hud || cases_.empty()) return curves;
  const std::vector<PlotCurves>& kept = renderer.kept_curves(backdrop_key_);
  for (const PlotSpec& spec : plot_specs(s, t, states)) {
    curves.push_back(plot_curves(spec, s));
    PlotCurves& c = curves.back();
    if (curves.size() <= kept.size()) take_unchanged_columns(c, kept[curves.size() - 1]);
    if (c.drawable && c.from_x > c.area.x0) renderer.restore_pixels({c.area.x0, c.area.y0, c.from_x, c.area.y1});
  }
  return curves;
}

std::vector<PlotSpec> Animation::plot_specs(const OverlayStyle& s, double t,
                                            const std::vector<StructureState>& states) const {
  std::vector<PlotSpec> specs;
  const float pad = 10.0f * s.unit;
  const Rect& pr = layout_.plots;
  float split = any_actuators_ ? pr.x0 + 0.5f * pr.width() : pr.x1;
  std::string dir = direction_name(cases_[0].result().observed_direction);
  auto value = [](double v, double step) {
    int decimals = std::clamp(int(std::ceil(-std::log10(step))) + 1, 0, 6);
    char buf[48];
    std::snprintf(buf, sizeof buf, "%+.*f", decimals, v);
    return std::string(buf);
  };
  PlotSpec disp;
  disp.rect = {pr.x0 + pad, pr.y0 + 0.4f * pad, split - pad, pr.y1 - 0.5f * pad};
  disp.title = "u_" + dir + " of node " + std::to_string(observed_id_) + " [" + disp_unit_name_ + "]";
  disp.x = plot_t_;
  disp.y = plot_u_;
  disp.t_now = t;
  for (size_t p = 0; p < cases_.size(); ++p) {
    if (observed_column_[p] < 0) continue;
    PlotSeries ser;
    ser.t = &case_t_[p];
    ser.y = &plot_u_values_[p];
    ser.colour = to_imgui(case_colour(int(p)));
    ser.label = cases_[p].result().case_label;
    disp.values.push_back(value(states[p].observed_u[observed_column_[p]] / disp_unit_, plot_u_.step) + " " +
                          disp_unit_name_);
    disp.series.push_back(std::move(ser));
  }
  disp.x.step = nice_range(plot_t_.lo, plot_t_.hi, 7).step;
  specs.push_back(disp);
  if (!any_actuators_) return specs;
  PlotSpec act;
  act.rect = {split + pad, pr.y0 + 0.4f * pad, pr.x1 - pad, pr.y1 - 0.5f * pad};
  Eigen::Vector3d first_direction = Eigen::Vector3d::UnitZ();
  for (const auto& c : cases_)
    for (const auto& a : c.actuators)
      if (a.kind == ActuatorKind::NodalForce) first_direction = a.direction;
  act.title = "actuator force f_" + direction_name(first_direction) + " [kN]";
  act.x = disp.x;
  act.y = plot_f_;
  act.t_now = t;
  int with_actuators = 0;
  for (const auto& c : cases_) with_actuators += c.any_nodal_actuator();
  for (size_t p = 0; p < cases_.size(); ++p) {
    const auto& c = cases_[p];
    for (size_t a = 0; a < c.actuators.size(); ++a) {
      if (c.actuators[a].kind != ActuatorKind::NodalForce) continue;
      PlotSeries ser;
      ser.t = &case_t_[p];
      ser.y = &plot_f_values_[p][a];
      // One case: a colour per actuator; several: the case's colour, fading.
      ser.colour = with_actuators == 1 ? to_imgui(case_colour(int(a) + 1 + (a >= 1)))
                                       : to_imgui(case_colour(int(p)), 1.0f - 0.18f * std::min<size_t>(a, 4));
      ser.label = (with_actuators > 1 ? c.result().case_label + " " : std::string()) + "node " +
                  std::to_string(model_.node_id(c.actuators[a].target));
      act.values.push_back(value(states[p].actuator_force[a] / 1e3, plot_f_.step) + " kN");
      act.series.push_back(std::move(ser));
    }
  }
  specs.push_back(std::move(act));
  return specs;
}

}  // namespace tensegrity::render
