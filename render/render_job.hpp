// `tensegrity render`: a model and zero or more result directories to a
// numbered PNG sequence (and optionally an MP4), with progress on stderr.
#pragma once

#include "render/animation.hpp"
#include "render/frame_renderer.hpp"
#include "render/frame_sink.hpp"
#include "render/image.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace tensegrity::render {

struct RenderJob {
  std::string model_path;
  std::vector<std::string> result_dirs;  // side by side, left to right
  std::string out_dir;
  std::string video_path;                // "" for none
  AnimationOptions animation;
  int msaa_samples = 0;
  GlBackend backend = GlBackend::Auto;
  PngOptions png;
  bool progress = true;
};

struct RenderSummary {
  int frames = 0;
  double seconds = 0.0;
  double displacement_scale = 1.0;
  std::string gl;
};

// Throws ModelError / std::invalid_argument for bad input (exit status 2) and
// std::runtime_error for failures while rendering or writing.
RenderSummary run_render_job(const RenderJob& job, std::ostream& log);

}  // namespace tensegrity::render
