// Where the pixels come from: a headless OpenGL 3.3+ core context on Mesa's
// llvmpipe, behind a small interface. OSMesa is the default; an EGL
// surfaceless context is the same rasterizer on Mesa releases without OSMesa
// (25.1 and later). The renderer draws into its own framebuffer objects, so
// neither context needs a window-system surface.
#pragma once

#include <memory>
#include <string>

namespace tensegrity::render {

enum class GlBackend { Auto, OSMesa, EGL };

// "auto", "osmesa" or "egl"; throws std::invalid_argument otherwise.
GlBackend parse_gl_backend(const std::string& name);
// Auto resolves to the TENSEGRITY_GL environment variable if set, else
// OSMesa when built in, else EGL.
GlBackend resolve_gl_backend(GlBackend requested);
bool gl_backend_available(GlBackend backend);

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  // e.g. "OSMesa: llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6"
  virtual std::string description() const = 0;
};

// Creates a context and makes it current; throws std::runtime_error with the
// reason when the backend is missing or context creation fails.
std::unique_ptr<GlContext> create_gl_context(GlBackend backend);

// Backends (defined only when built in).
std::unique_ptr<GlContext> create_osmesa_context();
std::unique_ptr<GlContext> create_egl_context();

}  // namespace tensegrity::render
