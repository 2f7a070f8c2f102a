// `tensegrity render MODEL_OR_RESULT [--result DIR ...] [--mode N] --out FRAMES_DIR ...`:
// headless PNG frames (and optionally an MP4) of the structure and its motion
// or of a natural mode; with no result, one frame of the prestressed structure
// at rest (docs/rendering.md, docs/cli.md).
#include "app/command.hpp"
#include "app/option_checks.hpp"
#include "app/output_style.hpp"
#include "app/progress.hpp"

#ifdef TENSEGRITY_HAVE_RENDER
#include "render/render_job.hpp"
#include "solver/io/result_files.hpp"
#include "solver/io/vtk_export.hpp"
#include "solver/model/model.hpp"
#endif

#include <cmath>
#include <cstdio>
#include <iostream>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace tensegrity::app {
namespace {

#ifdef TENSEGRITY_HAVE_RENDER
struct RenderCliOptions {
  render::RenderJob job;
  std::string view = "iso", colour = "force", gl = "auto", force_range;
  double azimuth = NAN, elevation = NAN, scale = NAN, time = NAN;
  bool no_hud = false, no_ghost = false, no_grid = false, no_axes = false, labels = false;
  bool ortho = false, perspective = false;
  int mode = 0;  // --mode N (0: none)
  render::ModeMotionOptions mode_options;
  OutputStyle output;
};

[[noreturn]] void bad(const char* flag, const std::string& problem) { throw ModelError("command line", flag, problem); }

std::pair<double, double> parse_range(const std::string& text) {
  double lo = 0, hi = 0;
  char sep = 0;
  std::istringstream in(text);
  if (!(in >> lo >> sep >> hi) || (sep != ',' && sep != ':') || !in.eof() || !(hi > lo))
    bad("--force-range", "'" + text + "' must be LO,HI in N with LO < HI");
  return {lo, hi};
}

// The --json summary (docs/cli.md).
nlohmann::json render_summary(const render::RenderJob& job, const render::RenderSummary& s) {
  nlohmann::json j = summary_json("render");
  j["model"] = job.model_path;
  j["results"] = job.result_dirs;
  j["out"] = job.out_dir;
  j["frames"] = s.frames;
  j["width"] = job.animation.width;
  j["height"] = job.animation.height;
  j["frame_times_s"] = s.frame_times;
  j["displacement_scale"] = s.displacement_scale;
  j["gl"] = s.gl;
  nlohmann::json files = nlohmann::json::array();
  for (int k = 0; k < s.frames; ++k)
    files.push_back((std::filesystem::path(job.out_dir) / render::FrameSink::frame_name(k)).string());
  j["files"] = {{"frames", files}};
  if (!job.video_path.empty()) j["files"]["video"] = job.video_path;
  if (s.mode) {
    const render::ModeMotion& m = *s.mode;
    nlohmann::json shape = nlohmann::json::object();  // per node id, largest nodal displacement 1
    for (size_t n = 0; n < m.shape.size(); ++n)
      shape[std::to_string(m.node_ids[n])] = {m.shape[n].x(), m.shape[n].y(), m.shape[n].z()};
    j["mode"] = {{"mode", m.mode},
                 {"omega2_rad2_per_s2", m.omega2},
                 {"frequency_hz", m.frequency_hz},
                 {"period_s", m.period_s},
                 {"amplitude_m", m.amplitude_m},
                 {"frames_per_cycle", job.mode->frames_per_cycle},
                 {"cycles", job.mode->cycles},
                 {"shape", shape}};
  }
  j["seconds"] = s.seconds;
  return j;
}

// MODEL_OR_RESULT: a result folder names its model (result.json's "model",
// as given, else relative to the folder) and is drawn as the first case
// (with --mode, only its model is used).
void resolve_result_argument(render::RenderJob& job, bool mode) {
  std::error_code ec;
  if (!std::filesystem::is_directory(job.model_path, ec)) return;
  const std::string dir = job.model_path;
  const SimulationResult r = read_simulation_result(dir);
  job.model_path = find_result_model(r.model, dir);
  if (!mode) job.result_dirs.insert(job.result_dirs.begin(), dir);
}

int run_render(RenderCliOptions& o) {
  auto& job = o.job;
  resolve_result_argument(job, o.mode != 0);
  auto& a = job.animation;
  if (a.width <= 0 || a.height <= 0)
    bad("--width/--height", "must be positive (got " + std::to_string(a.width) + "x" + std::to_string(a.height) + ")");
  a.view = render::view_preset(o.view);
  if (o.ortho && o.perspective) bad("--ortho", "--ortho and --perspective exclude each other");
  if (o.ortho) a.view.orthographic = true;
  if (o.perspective) a.view.orthographic = false;
  if (!std::isnan(o.azimuth)) a.view.azimuth_deg = o.azimuth;
  if (!std::isnan(o.elevation)) {
    if (std::abs(o.elevation) > 90.0) bad("--elevation", "must lie in [-90, 90]");
    a.view.elevation_deg = o.elevation;
  }
  if (!std::isnan(o.scale)) a.scale = o.scale;
  if (!std::isnan(o.time)) a.schedule.t_begin = a.schedule.t_end = o.time;
  if (!(a.schedule.fps > 0.0) || !(a.schedule.speed > 0.0))
    bad("--fps/--speed", "must be positive");
  if (a.schedule.stride < 0) bad("--stride", "must be positive");
  if (o.colour == "force") a.colour_mode = render::ColourMode::Force;
  else if (o.colour == "clusters") a.colour_mode = render::ColourMode::Clusters;
  else bad("--color", "'" + o.colour + "' is not force or clusters");
  if (!o.force_range.empty()) a.force_range = parse_range(o.force_range);
  a.hud = !o.no_hud;
  a.ghost = !o.no_ghost;
  a.grid = !o.no_grid;
  a.axes = !o.no_axes;
  a.labels = o.labels;
  if (job.msaa_samples != 0 && job.msaa_samples != 2 && job.msaa_samples != 4)
    bad("--msaa", "must be 0, 2 or 4");
  job.backend = render::parse_gl_backend(o.gl);
  if (o.mode != 0) {
    o.mode_options.mode = o.mode;
    job.mode = o.mode_options;
  }
  job.progress = o.output.progress();
  ProgressReporter progress("render", "frames", !o.output.progress());
  job.on_frame = [&progress](int done, int total) { progress(done, total); };

  const render::RenderSummary s = render::run_render_job(job, std::cerr);
  if (o.output.json) {
    print_json(render_summary(job, s));
  } else if (o.output.text()) {
    std::printf("rendered %d frame%s %dx%d to %s (%.2f s, %.1f frames/s)%s\n", s.frames, s.frames == 1 ? "" : "s",
                a.width, a.height, job.out_dir.c_str(), s.seconds, s.frames / std::max(s.seconds, 1e-9),
                job.video_path.empty() ? "" : (" and " + job.video_path).c_str());
    if (s.mode)
      std::printf("mode %d: %.6g Hz, amplitude %.6g m (largest nodal displacement) x scale %g, %d frames per period\n",
                  s.mode->mode, s.mode->frequency_hz, s.mode->amplitude_m, s.displacement_scale,
                  o.mode_options.frames_per_cycle);
  }
  return kExitOk;
}

RegisterCommand reg(
    "render", "Headless PNG frames (optionally MP4) of the structure at rest or of simulated cases side by side",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<RenderCliOptions>();
      auto& j = o->job;
      auto& a = j.animation;
      sub.add_option("MODEL", j.model_path,
                     "Model file (JSON), or a result folder of `tensegrity simulate` (its model, drawn with it)")
          ->required();
      sub.add_option("--result", j.result_dirs,
                     "Result directory of `tensegrity simulate`; several are drawn side by side")
          ->expected(1, 16);
      sub.add_option("--out", j.out_dir, "Directory for frame_000000.png, ...")->required();
      sub.add_option("--width", a.width, "Frame width in pixels")->capture_default_str();
      sub.add_option("--height", a.height, "Frame height in pixels")->capture_default_str();
      sub.add_option("--fps", a.schedule.fps, "Frames per second of the sequence")
          ->check(FiniteNumber)
          ->check(CLI::PositiveNumber)
          ->capture_default_str();
      sub.add_option("--speed", a.schedule.speed, "Simulated seconds per second of video")
          ->check(FiniteNumber)
          ->check(CLI::PositiveNumber)
          ->capture_default_str();
      sub.add_option("--stride", a.schedule.stride, "One frame every N integration steps (instead of --fps/--speed)")
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--begin", a.schedule.t_begin, "First frame time, s")->check(FiniteNumber);
      sub.add_option("--end", a.schedule.t_end, "Last frame time, s (default: end of the history)")->check(FiniteNumber);
      sub.add_option("--time", o->time, "A single frame at this time, s")->check(FiniteNumber);
      sub.add_option("--view", o->view, "iso | front | side | top")->capture_default_str();
      sub.add_option("--azimuth", o->azimuth, "Eye azimuth, degrees from +x towards +y")->check(FiniteNumber);
      sub.add_option("--elevation", o->elevation, "Eye elevation, degrees above the x-y plane")
          ->check(FiniteNumber)
          ->check(CLI::Range(-90.0, 90.0));
      sub.add_flag("--ortho", o->ortho, "Orthographic projection (default for front, side, top)");
      sub.add_flag("--perspective", o->perspective, "Perspective projection (default for iso)");
      sub.add_option("--scale", o->scale, "Displacement scale factor (default: automatic)")
          ->check(FiniteNumber)
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--color,--colour", o->colour,
                     "force: cables by force, clusters marked at pulleys | clusters: clustered cables in their own colours")
          ->capture_default_str();
      sub.add_option("--force-range", o->force_range, "Colour bar range LO,HI in N (default: over the histories)");
      sub.add_option("--node", a.observed_node_id, "Node whose displacement is plotted (default: the one moving most)");
      sub.add_option("--thickness", a.thickness, "Multiplies every member and node radius")
          ->check(FiniteNumber)
          ->check(CLI::PositiveNumber)
          ->capture_default_str();
      sub.add_flag("--no-hud", o->no_hud, "No title, plots, colour bar or legend");
      sub.add_flag("--no-ghost", o->no_ghost, "No faint undeformed shape");
      sub.add_flag("--no-grid", o->no_grid, "No ground grid");
      sub.add_flag("--no-axes", o->no_axes, "No axes triad");
      sub.add_flag("--labels", o->labels, "Node numbers");
      sub.add_option("--msaa", j.msaa_samples, "Multisampling 0, 2 or 4 on top of the analytic anti-aliasing")
          ->check(CLI::IsMember({0, 2, 4}))
          ->capture_default_str();
      sub.add_option("--gl", o->gl, "OpenGL context: auto | osmesa | egl")->capture_default_str();
      sub.add_option("--video", j.video_path, "Also write an MP4 (needs ffmpeg)");
      sub.add_option("--png-level", j.png.compression_level,
                     "PNG deflate level 0-9 (ISA-L igzip: 0 fastest to 3 smallest; 4-9 act as 3)")
          ->check(CLI::Range(0, 9))
          ->capture_default_str();
      sub.add_option("--mode", o->mode,
                     "Animate natural mode N of the model (1 = lowest, as `tensegrity modes` lists them)")
          ->check(CLI::PositiveNumber);
      sub.add_option("--mode-amplitude", o->mode_options.amplitude_m,
                     "--mode: largest nodal displacement, m (default a tenth of the structure's diagonal)")
          ->check(FiniteNumber)
          ->check(CLI::PositiveNumber);
      sub.add_option("--mode-frames", o->mode_options.frames_per_cycle, "--mode: frames per period")
          ->capture_default_str();
      sub.add_option("--mode-cycles", o->mode_options.cycles, "--mode: periods drawn")->capture_default_str();
      o->output.add(sub);
      return [o] { return run_render(*o); };
    },
    50);
#else
RegisterCommand reg(
    "render", "Headless frames (this build has no renderer)",
    [](CLI::App& sub) -> std::function<int()> {
      sub.allow_extras();
      return [] {
        std::fprintf(stderr, "error: this tensegrity was built without the renderer (TENSEGRITY_BUILD_RENDER=OFF)\n");
        return kExitCheckFailed;
      };
    },
    50);
#endif

}  // namespace
}  // namespace tensegrity::app
