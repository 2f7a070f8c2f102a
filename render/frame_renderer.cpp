#include "render/frame_renderer.hpp"

#include "render/gl.hpp"
#include "render/option_error.hpp"
#include "render/shaders.hpp"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <filesystem>
#include <mutex>
#include <numeric>
#include <stdexcept>

namespace tensegrity::render {
namespace {

GLuint compile(GLenum type, const std::string& name) {
  std::string src = shader_source(name);
  GLuint s = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw std::runtime_error("render: shader " + name + " does not compile: " + log);
  }
  return s;
}

GLuint link(const std::string& vert, const std::string& frag) {
  GLuint v = compile(GL_VERTEX_SHADER, vert), f = compile(GL_FRAGMENT_SHADER, frag);
  GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw std::runtime_error("render: shaders " + vert + " + " + frag + " do not link: " + log);
  }
  return p;
}

// llvmpipe's vertex stage mallocs a buffer for the vertices of every draw call
// and frees it when the call is done: a few MB a frame for the overlay's plot
// curves. glibc's default thresholds hand such blocks back to the kernel on
// free (munmap, or trimming the heap), so every frame faulted them in again:
// a fifth of the render's CPU time, most of it in the kernel. Keeping freed
// memory in the heap costs at most the largest frame's worth of it.
void keep_freed_memory() {
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);   // blocks up to 32 MiB from the heap (glibc's maximum)
    mallopt(M_TRIM_THRESHOLD, 256 << 20);  // the heap shrinks only past 256 MiB of free space at its top
  });
}

// Overlay fonts: DejaVu (Debian's fonts-dejavu-core), else ImGui's built-in.
const char* const kFontDirs[] = {"/usr/share/fonts/truetype/dejavu/", "/usr/share/fonts/dejavu/"};

}  // namespace

float overlay_font_px(int frame_height) {
  return std::max(11.0f, std::round(frame_height / 720.0f * 17.0f));
}

struct FrameRenderer::Impl {
  FrameSettings settings;
  std::unique_ptr<GlContext> context;
  GLuint scene_fbo = 0, scene_colour = 0, scene_depth = 0;    // multisampled when msaa > 0
  GLuint final_fbo = 0, final_colour = 0, final_depth = 0;
  GLuint backdrop_fbo = 0, backdrop_colour = 0;               // made by the first keep_backdrop
  std::uint64_t backdrop_key = 0;
  bool has_backdrop = false;
  GLuint keep_fbo = 0, keep_colour = 0;                       // made by the first keep_curves
  std::uint64_t kept_key = 0;
  std::vector<PlotCurves> kept;                               // per plot: the curves kept_key's pixels show
  struct KeepJob {
    Impl* impl;
    std::uint64_t key;
    size_t plot;
    PlotCurves curves;
  };
  std::deque<KeepJob> keep_jobs;                              // this frame's, run by end_frame
  GLuint program = 0, vao = 0, corner_vbo = 0, instance_vbo = 0;
  size_t instance_capacity = 0;
  struct {
    GLint view, projection, viewport_origin, viewport_size, half_extent, orthographic, key, fill;
  } u{};
  ImGuiContext* imgui = nullptr;
  ImFont* regular = nullptr;
  ImFont* bold = nullptr;
  std::string font_name = "Dear ImGui built-in";
  float font_px = 13.0f;
  std::vector<std::uint8_t> readback;
  std::vector<Capsule> sorted;

  void make_framebuffers() {
    const int w = settings.width, h = settings.height, n = settings.msaa_samples;
    auto storage = [&](GLuint rb, GLenum format, int samples) {
      glBindRenderbuffer(GL_RENDERBUFFER, rb);
      if (samples > 0) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
      else glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
    };
    auto make = [&](GLuint& fbo, GLuint& colour, GLuint& depth, int samples) {
      glGenFramebuffers(1, &fbo);
      glGenRenderbuffers(1, &colour);
      glGenRenderbuffers(1, &depth);
      storage(colour, GL_RGBA8, samples);
      storage(depth, GL_DEPTH_COMPONENT24, samples);
      glBindFramebuffer(GL_FRAMEBUFFER, fbo);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("render: framebuffer " + std::to_string(w) + "x" + std::to_string(h) +
                                 (samples ? " with " + std::to_string(samples) + "x MSAA" : "") +
                                 " is incomplete");
    };
    make(final_fbo, final_colour, final_depth, 0);
    if (n > 0) make(scene_fbo, scene_colour, scene_depth, n);
    else scene_fbo = final_fbo;
  }

  // Colour of the whole frame from one framebuffer to another (scissor off:
  // it would clip the copy).
  void copy_colour(GLuint from, GLuint to) const {
    const int w = settings.width, h = settings.height;
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }

  // A rectangle of colour (top-left pixel coordinates) between framebuffers.
  void copy_rect(GLuint from, GLuint to, const PixelRect& r) const {
    const int h = settings.height;
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
    glBlitFramebuffer(r.x0, h - r.y1, r.x1, h - r.y0, r.x0, h - r.y1, r.x1, h - r.y0, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  }

  // A colour-only framebuffer of the frame's size.
  void make_colour_target(GLuint& fbo, GLuint& colour, const char* what) const {
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(1, &colour);
    glBindRenderbuffer(GL_RENDERBUFFER, colour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, settings.width, settings.height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error(std::string("render: ") + what + " framebuffer is incomplete");
  }
  void make_backdrop() { make_colour_target(backdrop_fbo, backdrop_colour, "backdrop"); }

  // Dear ImGui callback: the curves' pixels into the keep buffer, then the
  // backend's state back (it draws on into the final framebuffer, scissored).
  static void keep_job(const ImDrawList*, const ImDrawCmd* cmd) {
    auto* job = static_cast<KeepJob*>(cmd->UserCallbackData);
    Impl& m = *job->impl;
    if (!job->curves.drawable) return;
    m.copy_rect(m.final_fbo, m.keep_fbo, job->curves.area);
    glBindFramebuffer(GL_FRAMEBUFFER, m.final_fbo);
    glEnable(GL_SCISSOR_TEST);
    if (m.kept_key != job->key) m.kept.clear(), m.kept_key = job->key;
    if (m.kept.size() <= job->plot) m.kept.resize(job->plot + 1);
    m.kept[job->plot] = std::move(job->curves);
  }

  void new_imgui_frame() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::GetIO().DeltaTime = 1.0f / 25.0f;
    ImGui::NewFrame();
  }

  void make_program() {
    program = link("capsule.vert", "capsule.frag");
    u.view = glGetUniformLocation(program, "uView");
    u.projection = glGetUniformLocation(program, "uProjection");
    u.viewport_origin = glGetUniformLocation(program, "uViewportOrigin");
    u.viewport_size = glGetUniformLocation(program, "uViewportSize");
    u.half_extent = glGetUniformLocation(program, "uHalfExtent");
    u.orthographic = glGetUniformLocation(program, "uOrthographic");
    u.key = glGetUniformLocation(program, "uKeyLight");
    u.fill = glGetUniformLocation(program, "uFillLight");

    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    const float corners[] = {0, -1, 0, 1, 1, -1, 1, 1};  // triangle strip
    glGenBuffers(1, &corner_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, corner_vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glGenBuffers(1, &instance_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, instance_vbo);
    const GLsizei stride = sizeof(Capsule);
    auto attrib = [&](GLuint loc, int n, size_t offset) {
      glEnableVertexAttribArray(loc);
      glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offset));
      glVertexAttribDivisor(loc, 1);
    };
    attrib(1, 3, offsetof(Capsule, a));
    attrib(2, 3, offsetof(Capsule, b));
    attrib(3, 2, offsetof(Capsule, radius));  // radius, min_px
    attrib(4, 4, offsetof(Capsule, rgba));
    attrib(5, 1, offsetof(Capsule, flat));
    glBindVertexArray(0);
  }

  void make_imgui() {
    IMGUI_CHECKVERSION();
    imgui = ImGui::CreateContext();
    ImGui::SetCurrentContext(imgui);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // never write imgui.ini
    io.LogFilename = nullptr;
    io.DisplaySize = ImVec2(float(settings.width), float(settings.height));
    font_px = settings.font_px > 0.0f ? settings.font_px : overlay_font_px(settings.height);
    ImFontConfig cfg;
    cfg.OversampleH = 2;
    cfg.OversampleV = 1;
    for (const char* dir : kFontDirs) {
      std::string r = std::string(dir) + "DejaVuSans.ttf", b = std::string(dir) + "DejaVuSans-Bold.ttf";
      if (!std::filesystem::exists(r)) continue;
      regular = io.Fonts->AddFontFromFileTTF(r.c_str(), font_px, &cfg);
      bold = std::filesystem::exists(b) ? io.Fonts->AddFontFromFileTTF(b.c_str(), font_px, &cfg) : regular;
      if (regular) font_name = r;
      break;
    }
    if (!regular) {
      ImFontConfig def;
      def.SizePixels = std::round(font_px);
      regular = bold = io.Fonts->AddFontDefault(&def);
    }
    if (!ImGui_ImplOpenGL3_Init("#version 330 core"))
      throw std::runtime_error("render: Dear ImGui OpenGL3 backend failed to initialise");
  }

  void upload(const std::vector<Capsule>& capsules) {
    glBindBuffer(GL_ARRAY_BUFFER, instance_vbo);
    size_t bytes = capsules.size() * sizeof(Capsule);
    if (capsules.size() > instance_capacity) {
      instance_capacity = std::max(capsules.size(), 2 * instance_capacity);
      glBufferData(GL_ARRAY_BUFFER, instance_capacity * sizeof(Capsule), nullptr, GL_STREAM_DRAW);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), capsules.data());
  }
};

FrameRenderer::FrameRenderer(const FrameSettings& settings) : impl_(std::make_unique<Impl>()) {
  if (settings.width <= 0 || settings.height <= 0 || settings.width > 8192 || settings.height > 8192)
    bad_render_option("--width/--height", "frame size " + std::to_string(settings.width) + "x" +
                                              std::to_string(settings.height) + " is not in 1..8192 pixels");
  if (settings.msaa_samples < 0 || settings.msaa_samples > 16)
    bad_render_option("--msaa", "must be 0, 2 or 4");
  impl_->settings = settings;
  keep_freed_memory();
  impl_->context = create_gl_context(settings.backend);
  if (settings.msaa_samples > 0) {
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (settings.msaa_samples > max_samples)
      bad_render_option("--msaa", std::to_string(settings.msaa_samples) + " exceeds this OpenGL's maximum of " +
                                      std::to_string(max_samples));
  }
  impl_->make_framebuffers();
  impl_->make_program();
  impl_->make_imgui();
}

FrameRenderer::~FrameRenderer() {
  auto& m = *impl_;
  if (m.context) {
    m.context->make_current();
    if (m.imgui) {
      ImGui::SetCurrentContext(m.imgui);
      ImGui_ImplOpenGL3_Shutdown();
      ImGui::DestroyContext(m.imgui);
    }
    if (m.backdrop_fbo) glDeleteFramebuffers(1, &m.backdrop_fbo);
    if (m.backdrop_colour) glDeleteRenderbuffers(1, &m.backdrop_colour);
    if (m.keep_fbo) glDeleteFramebuffers(1, &m.keep_fbo);
    if (m.keep_colour) glDeleteRenderbuffers(1, &m.keep_colour);
    glDeleteProgram(m.program);
    glDeleteBuffers(1, &m.corner_vbo);
    glDeleteBuffers(1, &m.instance_vbo);
    glDeleteVertexArrays(1, &m.vao);
    GLuint fbos[] = {m.final_fbo, m.scene_fbo != m.final_fbo ? m.scene_fbo : 0};
    GLuint rbs[] = {m.final_colour, m.final_depth, m.scene_colour, m.scene_depth};
    glDeleteFramebuffers(2, fbos);
    glDeleteRenderbuffers(4, rbs);
  }
}

const FrameSettings& FrameRenderer::settings() const { return impl_->settings; }
std::string FrameRenderer::gl_description() const { return impl_->context->description(); }
std::string FrameRenderer::font_name() const { return impl_->font_name; }
ImFont* FrameRenderer::font(bool bold) const { return bold ? impl_->bold : impl_->regular; }
float FrameRenderer::font_px() const { return impl_->font_px; }

void FrameRenderer::begin_frame(const Rgb& background) {
  auto& m = *impl_;
  m.context->make_current();
  ImGui::SetCurrentContext(m.imgui);
  glBindFramebuffer(GL_FRAMEBUFFER, m.scene_fbo);
  glViewport(0, 0, m.settings.width, m.settings.height);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(background.r, background.g, background.b, 1.0f);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  m.keep_jobs.clear();
  m.new_imgui_frame();
}

bool FrameRenderer::backdrop_supported() const {
  return impl_->settings.backdrop && impl_->scene_fbo == impl_->final_fbo;
}

void FrameRenderer::keep_backdrop(std::uint64_t key) {
  auto& m = *impl_;
  if (!backdrop_supported()) throw std::logic_error("render: this renderer keeps no backdrop");
  glBindFramebuffer(GL_FRAMEBUFFER, m.final_fbo);
  glViewport(0, 0, m.settings.width, m.settings.height);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (!m.backdrop_fbo) m.make_backdrop();
  m.copy_colour(m.final_fbo, m.backdrop_fbo);
  m.backdrop_key = key;
  m.has_backdrop = true;
  GLenum err = glGetError();
  if (err != GL_NO_ERROR) throw std::runtime_error("render: OpenGL error " + std::to_string(err) + " in a backdrop");
}

bool FrameRenderer::begin_frame_from_backdrop(std::uint64_t key) {
  auto& m = *impl_;
  if (!backdrop_supported() || !m.has_backdrop || m.backdrop_key != key) return false;
  m.context->make_current();
  ImGui::SetCurrentContext(m.imgui);
  m.copy_colour(m.backdrop_fbo, m.final_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, m.final_fbo);
  glViewport(0, 0, m.settings.width, m.settings.height);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
  m.keep_jobs.clear();
  m.new_imgui_frame();
  return true;
}

const std::vector<PlotCurves>& FrameRenderer::kept_curves(std::uint64_t key) {
  auto& m = *impl_;
  if (m.kept_key != key) m.kept.clear(), m.kept_key = key;
  return m.kept;
}

void FrameRenderer::restore_pixels(const PixelRect& rect) {
  auto& m = *impl_;
  if (!m.keep_fbo || rect.x1 <= rect.x0 || rect.y1 <= rect.y0) return;
  m.copy_rect(m.keep_fbo, m.final_fbo, rect);
  glBindFramebuffer(GL_FRAMEBUFFER, m.final_fbo);
}

std::pair<ImDrawCallback, void*> FrameRenderer::keep_curves(std::uint64_t key, size_t plot) {
  auto& m = *impl_;
  if (!m.keep_fbo) m.make_colour_target(m.keep_fbo, m.keep_colour, "kept pixels");
  glBindFramebuffer(GL_FRAMEBUFFER, m.final_fbo);
  m.keep_jobs.push_back({&m, key, plot, PlotCurves{}});
  return {&Impl::keep_job, &m.keep_jobs.back()};
}

void FrameRenderer::set_kept_curves(void* keep, PlotCurves curves) {
  static_cast<Impl::KeepJob*>(keep)->curves = std::move(curves);
}

void FrameRenderer::draw_scene(const Camera& cam, const SceneGeometry& g) {
  auto& m = *impl_;
  const Viewport& vp = cam.viewport;
  const int gl_y = m.settings.height - vp.y - vp.height;  // GL's origin is bottom-left
  glBindFramebuffer(GL_FRAMEBUFFER, m.scene_fbo);
  glViewport(vp.x, gl_y, vp.width, vp.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vp.x, gl_y, vp.width, vp.height);
  glUseProgram(m.program);
  glUniformMatrix4fv(m.u.view, 1, GL_FALSE, cam.view.data());
  glUniformMatrix4fv(m.u.projection, 1, GL_FALSE, cam.projection.data());
  glUniform2f(m.u.viewport_origin, float(vp.x), float(gl_y));
  glUniform2f(m.u.viewport_size, float(vp.width), float(vp.height));
  glUniform2f(m.u.half_extent, cam.half_extent.x(), cam.half_extent.y());
  glUniform1i(m.u.orthographic, cam.orthographic ? 1 : 0);
  Eigen::Vector3f key = Eigen::Vector3f(-0.45f, 0.65f, 0.62f).normalized();
  Eigen::Vector3f fill = Eigen::Vector3f(0.6f, -0.3f, 0.45f).normalized();
  glUniform3f(m.u.key, key.x(), key.y(), key.z());
  glUniform3f(m.u.fill, fill.x(), fill.y(), fill.z());
  glBindVertexArray(m.vao);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_CULL_FACE);

  // Underlay (grid, ghost, halos): behind everything, so it writes no depth.
  if (!g.fixed_underlay.empty() || !g.underlay.empty()) {
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    m.sorted.assign(g.fixed_underlay.begin(), g.fixed_underlay.end());
    m.sorted.insert(m.sorted.end(), g.underlay.begin(), g.underlay.end());
    m.upload(m.sorted);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(m.sorted.size()));
  }
  // Structure, far to near: each edge fringe blends over what lies behind it.
  if (!g.solid.empty()) {
    std::vector<float> depth(g.solid.size());
    for (size_t i = 0; i < g.solid.size(); ++i) {
      const Capsule& c = g.solid[i];
      Eigen::Vector3d mid(0.5 * (c.a[0] + c.b[0]), 0.5 * (c.a[1] + c.b[1]), 0.5 * (c.a[2] + c.b[2]));
      depth[i] = cam.depth(mid) - c.radius;  // nodes (spheres) after the members meeting there
    }
    std::vector<size_t> order(g.solid.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return depth[a] > depth[b]; });
    m.sorted.clear();
    for (size_t i : order) m.sorted.push_back(g.solid[i]);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    m.upload(m.sorted);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(m.sorted.size()));
  }
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
}

ImDrawList* FrameRenderer::overlay() { return ImGui::GetBackgroundDrawList(); }

void FrameRenderer::end_frame(Image& out) {
  auto& m = *impl_;
  const int w = m.settings.width, h = m.settings.height;
  if (m.scene_fbo != m.final_fbo) {  // MSAA resolve, then the overlay on top
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.scene_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m.final_fbo);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, m.final_fbo);
  glViewport(0, 0, w, h);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

  m.readback.resize(static_cast<size_t>(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, m.readback.data());
  if (out.width != w || out.height != h) out = Image(w, h);
  for (int y = 0; y < h; ++y) {  // GL rows run bottom to top
    const std::uint8_t* src = m.readback.data() + static_cast<size_t>(h - 1 - y) * w * 4;
    std::uint8_t* dst = out.pixel(0, y);
    // Four bytes a pixel, the next pixel overwriting the alpha byte: one load
    // and one store each instead of three of a byte (the last pixel of a row
    // takes its three bytes alone, not to spill into the next row).
    for (int x = 0; x + 1 < w; ++x, src += 4, dst += 3) std::memcpy(dst, src, 4);
    dst[0] = src[0], dst[1] = src[1], dst[2] = src[2];
  }
  GLenum err = glGetError();
  if (err != GL_NO_ERROR) throw std::runtime_error("render: OpenGL error " + std::to_string(err) + " in a frame");
}

}  // namespace tensegrity::render
