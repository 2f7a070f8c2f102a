#include "render/image_compare.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace tensegrity::render {
namespace {

// A white image with a 2 px dark line at x = x0 and a block.
Image picture(int x0, std::array<int, 3> line = {40, 60, 160}) {
  Image img(400, 300);
  std::fill(img.rgb.begin(), img.rgb.end(), 255);
  for (int y = 20; y < 130; ++y)
    for (int x = x0; x < x0 + 2; ++x)
      for (int c = 0; c < 3; ++c) img.pixel(x, y)[c] = std::uint8_t(line[c]);
  for (int y = 60; y < 80; ++y)
    for (int x = 120; x < 150; ++x) img.pixel(x, y)[0] = 200, img.pixel(x, y)[1] = 90, img.pixel(x, y)[2] = 30;
  return img;
}

TEST(CompareImages, IdenticalImagesPassExactly) {
  auto r = compare_images(picture(50), picture(50));
  EXPECT_TRUE(r.identical);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.differing_pixels, 0);
}

TEST(CompareImages, RoundingNoiseWithinToleranceStillPasses) {
  Image a = picture(50), b = a;
  for (size_t i = 0; i < b.rgb.size(); i += 7) b.rgb[i] = std::uint8_t(std::clamp(int(b.rgb[i]) + (i % 2 ? 9 : -9), 0, 255));
  auto r = compare_images(a, b);
  EXPECT_FALSE(r.identical);
  EXPECT_TRUE(r.passed) << r.summary();
  EXPECT_EQ(r.bad_pixels, 0);
}

TEST(CompareImages, SubPixelEdgeShiftsPass) {
  // An anti-aliasing fringe pixel that changed a lot but has its match 1 px away.
  Image a = picture(50), b = a;
  for (int y = 20; y < 130; y += 10) b.pixel(52, y)[0] = 40, b.pixel(52, y)[1] = 60, b.pixel(52, y)[2] = 160;
  auto r = compare_images(a, b);
  EXPECT_GT(r.max_channel_difference, 16);
  EXPECT_TRUE(r.passed) << r.summary();
}

TEST(CompareImages, RecolouredThinLineFailsThoughItsRmsIsSmall) {
  Image a = picture(50), b = picture(50, {160, 60, 40});
  double sq = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) sq += std::pow(double(a.rgb[i]) - b.rgb[i], 2);
  double rms = std::sqrt(sq / double(a.rgb.size()));
  EXPECT_LT(rms, 6.0);  // an RMS threshold of a few levels would pass it
  auto r = compare_images(a, b);
  EXPECT_FALSE(r.passed) << r.summary();
  EXPECT_EQ(r.bad_pixels, 2 * 110);
  EXPECT_EQ(r.diff.pixel(50, 60)[0], 230);  // marked red in the diff image
  EXPECT_EQ(r.diff.pixel(50, 60)[1], 0);
}

TEST(CompareImages, MovedLineFailsAndSizeMismatchFails) {
  EXPECT_FALSE(compare_images(picture(50), picture(56)).passed);
  EXPECT_FALSE(compare_images(picture(50), Image(100, 100)).passed);
}

}  // namespace
}  // namespace tensegrity::render
