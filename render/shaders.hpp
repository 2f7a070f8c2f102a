// GLSL sources of assets/shaders/, embedded at build time
// (render/embed_shaders.cmake) so the binary runs from any directory.
#pragma once

#include <string>
#include <string_view>

namespace tensegrity::render {

// Source of e.g. "capsule.vert". With TENSEGRITY_SHADER_DIR set, read from
// that directory instead (edit shaders without rebuilding). Throws
// std::runtime_error for an unknown name.
std::string shader_source(std::string_view name);

}  // namespace tensegrity::render
