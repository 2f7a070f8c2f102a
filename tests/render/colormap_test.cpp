#include "render/colormap.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tensegrity::render {
namespace {

double luminance(const Rgb& c) {  // relative luminance of sRGB (WCAG)
  auto lin = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
  return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
}

TEST(ForceColormap, EndsAreTheDocumentedStops) {
  const auto& stops = force_colormap_stops();
  for (const auto& [x, c] : stops) {
    Rgb got = force_colour(x);
    EXPECT_NEAR(got.r, c.r, 1.5 / 255) << x;
    EXPECT_NEAR(got.g, c.g, 1.5 / 255) << x;
    EXPECT_NEAR(got.b, c.b, 1.5 / 255) << x;
  }
}

TEST(ForceColormap, LightnessRisesMonotonicallySoGreyscaleStillOrdersForces) {
  double previous = -1.0;
  for (int i = 0; i <= 200; ++i) {
    double y = luminance(force_colour(i / 200.0));
    EXPECT_GT(y, previous) << "at " << i / 200.0;
    previous = y;
  }
}

TEST(ForceColormap, ClampsOutsideTheUnitInterval) {
  Rgb lo = force_colour(-3.0), hi = force_colour(7.0), nan = force_colour(std::nan(""));
  EXPECT_EQ(lo.r, force_colour(0.0).r);
  EXPECT_EQ(hi.b, force_colour(1.0).b);
  EXPECT_EQ(nan.g, force_colour(0.0).g);
}

TEST(Palettes, ClusterColoursAreDistinctFromEachOtherAndFromTheColormap) {
  for (int i = 0; i < 5; ++i) {
    Rgb a = cluster_colour(i);
    for (int j = i + 1; j < 5; ++j) {
      Rgb b = cluster_colour(j);
      EXPECT_GT(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b), 0.25) << i << " " << j;
    }
    for (int k = 0; k <= 20; ++k) {
      Rgb f = force_colour(k / 20.0);
      EXPECT_GT(std::abs(a.r - f.r) + std::abs(a.g - f.g) + std::abs(a.b - f.b), 0.2) << "cluster " << i;
    }
  }
}

TEST(NiceRange, CoversTheDataWithOneTwoFiveSteps) {
  for (auto [lo, hi] : std::vector<std::pair<double, double>>{{0.0, 1.0}, {-3.7, 12.2}, {109783.7, 439134.8},
                                                               {0.00012, 0.00093}, {5.0, 5.0}, {-2.0, -1.0}}) {
    NiceRange r = nice_range(lo, hi, 6);
    EXPECT_LE(r.lo, lo);
    EXPECT_GE(r.hi, hi);
    auto ticks = r.ticks();
    EXPECT_LE(ticks.size(), 7u);
    EXPECT_GE(ticks.size(), 2u);
    double m = r.step / std::pow(10.0, std::floor(std::log10(r.step)));
    EXPECT_TRUE(std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 2.5) < 1e-9 ||
                std::abs(m - 5) < 1e-9)
        << m;
    EXPECT_NEAR(ticks.front(), r.lo, 1e-9 * r.step);
    EXPECT_NEAR(ticks.back(), r.hi, 1e-9 * r.step);
  }
}

TEST(TickLabel, ShowsEnoughDigitsForTheStep) {
  EXPECT_EQ(tick_label(0.25, 0.25), "0.25");
  EXPECT_EQ(tick_label(1.5, 0.5), "1.5");
  EXPECT_EQ(tick_label(-10.0, 5.0), "-10");
  EXPECT_EQ(tick_label(400.0, 100.0), "400");
}

}  // namespace
}  // namespace tensegrity::render
