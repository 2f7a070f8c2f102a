#include "render/image_compare.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace tensegrity::render {
namespace {

bool close(const std::uint8_t* p, const std::uint8_t* q, int tolerance) {
  return std::abs(p[0] - q[0]) <= tolerance && std::abs(p[1] - q[1]) <= tolerance &&
         std::abs(p[2] - q[2]) <= tolerance;
}

// Does any pixel of `other` within `radius` of (x, y) match `p`?
bool matched_nearby(const std::uint8_t* p, const Image& other, int x, int y, int radius, int tolerance) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      int u = x + dx, v = y + dy;
      if (u < 0 || v < 0 || u >= other.width || v >= other.height) continue;
      if (close(p, other.pixel(u, v), tolerance)) return true;
    }
  return false;
}

}  // namespace

std::string CompareResult::summary() const {
  std::ostringstream s;
  if (!same_size) return "image sizes differ";
  if (identical) return "identical";
  s << differing_pixels << " pixels differ (max channel difference " << max_channel_difference << "), "
    << bad_pixels << " beyond tolerance with no match within reach";
  return s.str();
}

CompareResult compare_images(const Image& expected, const Image& actual, const CompareOptions& o) {
  CompareResult r;
  if (expected.width != actual.width || expected.height != actual.height) {
    r.same_size = false;
    return r;
  }
  r.identical = expected.rgb == actual.rgb;
  r.diff = Image(expected.width, expected.height);
  for (int y = 0; y < expected.height; ++y)
    for (int x = 0; x < expected.width; ++x) {
      const std::uint8_t* e = expected.pixel(x, y);
      const std::uint8_t* a = actual.pixel(x, y);
      std::uint8_t* d = r.diff.pixel(x, y);
      int grey = (e[0] + e[1] + e[2]) / 3;
      d[0] = d[1] = d[2] = static_cast<std::uint8_t>(160 + grey * 95 / 255);  // faint copy
      int m = std::max({std::abs(e[0] - a[0]), std::abs(e[1] - a[1]), std::abs(e[2] - a[2])});
      if (m == 0) continue;
      ++r.differing_pixels;
      r.max_channel_difference = std::max(r.max_channel_difference, m);
      bool bad = m > o.channel_tolerance &&
                 (!matched_nearby(a, expected, x, y, o.search_radius, o.channel_tolerance) ||
                  !matched_nearby(e, actual, x, y, o.search_radius, o.channel_tolerance));
      if (bad) {
        ++r.bad_pixels;
        d[0] = 230, d[1] = 0, d[2] = 0;
      } else {
        d[0] = 240, d[1] = 200, d[2] = 0;
      }
    }
  const double total = double(expected.width) * expected.height;
  r.passed = r.identical || r.bad_pixels <= o.max_bad_fraction * total;
  return r;
}

}  // namespace tensegrity::render
