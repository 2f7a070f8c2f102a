// The backdrop and the kept curves (frame_renderer.hpp): frames that start
// from a copy of the layers every frame draws alike, and take the plots'
// unchanged columns from the frame before, must be the frames drawn layer by
// layer, byte for byte, whatever is on screen and whichever animation drew last.
#include "render/animation.hpp"
#include "tests/render/render_support.hpp"
#include "tests/render/synthetic_result.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace tensegrity::render {
namespace {
using namespace testing;

constexpr int kWidth = 640, kHeight = 360;

FrameSettings settings(bool backdrop) {
  FrameSettings s;
  s.width = kWidth, s.height = kHeight;
  s.backdrop = backdrop;
  return s;
}

struct Scene {
  std::string name;
  std::unique_ptr<Model> model;
  std::unique_ptr<Animation> animation;
};

TEST(Backdrop, FramesStartedFromItAreTheFramesDrawnLayerByLayer) {
  TempDir dir("backdrop");
  std::vector<Scene> scenes;
  auto add = [&](const std::string& name, const std::string& model, std::vector<SyntheticMotion> motions,
                 AnimationOptions o) {
    Scene sc{name, std::make_unique<Model>(bundled_model(model)), nullptr};
    std::vector<ResultSeries> cases;
    for (size_t i = 0; i < motions.size(); ++i) {
      const std::string d = dir / (name + std::to_string(i));
      write_synthetic_result(d, *sc.model, motions[i]);
      cases.push_back(read_result(d, *sc.model));
    }
    o.width = kWidth, o.height = kHeight;
    o.schedule.stride = 1;
    sc.animation = std::make_unique<Animation>(*sc.model, std::move(cases), o);
    scenes.push_back(std::move(sc));
  };
  Model tower = bundled_model("clustered_tower");
  SyntheticMotion free_sway, controlled;
  free_sway.case_label = "uncontrolled";
  controlled.case_label = "fmpc";
  controlled.controller = "fmpc";
  for (const Actuator& a : tower.control.default_actuators) controlled.actuator_ids.push_back(tower.node_id(a.target));
  // Two panels (separator, both plots), the HUD over grid and ghost.
  add("tower", "clustered_tower", {free_sway, controlled}, AnimationOptions{});
  // Rest-length actuators: halos under the members, drawn per frame after the ghost.
  SyntheticMotion halos;
  halos.actuated_members = {1, 2};
  AnimationOptions labelled;
  labelled.labels = true;
  labelled.colour_mode = ColourMode::Clusters;
  add("beam", "clustered_beam", {halos}, labelled);
  // At rest: one frame, no plots.
  add("rest", "prism3", {}, AnimationOptions{});
  AnimationOptions bare;
  bare.hud = false;
  add("bare", "prism4", {free_sway}, bare);

  FrameRenderer cached(settings(true)), direct(settings(false));
  ASSERT_TRUE(cached.backdrop_supported());
  ASSERT_FALSE(direct.backdrop_supported());
  // The scenes take turns on one renderer: each frame starts from the wrong
  // animation's backdrop unless the renderer tells them apart.
  for (int pass = 0; pass < 2; ++pass)
    for (auto& sc : scenes) {
      const int n = sc.animation->frame_count();
      std::vector<int> frames = pass == 0 ? std::vector<int>{0, n / 2} : std::vector<int>{n - 1, 0};
      for (int k : frames) {
        Image a, b;
        sc.animation->draw(cached, k, a);
        sc.animation->draw(direct, k, b);
        ASSERT_EQ(a.rgb.size(), b.rgb.size());
        size_t differ = 0;
        for (size_t i = 0; i < a.rgb.size(); ++i) differ += a.rgb[i] != b.rgb[i];
        EXPECT_EQ(differ, 0u) << sc.name << " frame " << k << " of " << n;
      }
    }
  // Frame after frame, as a render draws them: the plots' curves grow, and
  // each frame takes the columns that did not change from the one before
  // (FrameRenderer::kept_curves); then jumps back and forth, and a repeat.
  for (auto& sc : scenes) {
    const int n = sc.animation->frame_count();
    std::vector<int> frames;
    for (int k = 0; k < n; ++k) frames.push_back(k);
    for (int k : {n - 1, n / 3, n / 3, 2 * n / 3, 1}) frames.push_back(std::clamp(k, 0, n - 1));
    for (int k : frames) {
      Image a, b;
      sc.animation->draw(cached, k, a);
      sc.animation->draw(direct, k, b);
      size_t differ = 0;
      for (size_t i = 0; i < a.rgb.size(); ++i) differ += a.rgb[i] != b.rgb[i];
      EXPECT_EQ(differ, 0u) << sc.name << " frame " << k << " of " << n << " after the one before";
      if (differ) break;
    }
  }
  // The frames compared do change: a backdrop holding a moving part would show.
  for (auto& sc : scenes) {
    if (sc.animation->frame_count() < 2) continue;
    Image first, last;
    sc.animation->draw(cached, 0, first);
    sc.animation->draw(cached, sc.animation->frame_count() - 1, last);
    EXPECT_NE(first.rgb, last.rgb) << sc.name;
  }
}

TEST(Backdrop, MultisamplingDrawsEveryLayer) {
  FrameSettings s = settings(true);
  s.msaa_samples = 4;
  EXPECT_FALSE(FrameRenderer(s).backdrop_supported());
  EXPECT_FALSE(FrameRenderer(settings(true)).begin_frame_from_backdrop(1));  // none kept yet
}

}  // namespace
}  // namespace tensegrity::render
