// Comparison of a rendered image with a golden one. Exact first; otherwise a
// tolerance that survives rasterization rounding but not a real change: a
// pixel is "bad" when a channel differs by more than `channel_tolerance` and
// no pixel within `search_radius` in the other image matches it (checked both
// ways, so a line that moved, vanished or appeared is caught). RMS alone would
// let a recoloured thin cable through.
#pragma once

#include "render/image.hpp"

#include <string>

namespace tensegrity::render {

struct CompareOptions {
  int channel_tolerance = 16;
  int search_radius = 1;
  double max_bad_fraction = 1e-4;  // of all pixels
};

struct CompareResult {
  bool same_size = true;
  bool identical = false;
  long long differing_pixels = 0;  // any channel differs at all
  long long bad_pixels = 0;        // differs beyond tolerance, no match nearby
  int max_channel_difference = 0;
  bool passed = false;
  Image diff;                      // expected dimmed; bad pixels red, tolerated differences yellow
  std::string summary() const;
};

CompareResult compare_images(const Image& expected, const Image& actual, const CompareOptions& options = {});

}  // namespace tensegrity::render
