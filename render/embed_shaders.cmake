# cmake -DSHADER_DIR=<assets/shaders> -DOUT=<file.cpp> -P embed_shaders.cmake
# Writes a C++ table of every shader as a raw string literal; rewrites OUT only
# when its contents change, so an untouched shader triggers no rebuild.
file(GLOB shaders ${SHADER_DIR}/*.vert ${SHADER_DIR}/*.frag ${SHADER_DIR}/*.glsl)
list(SORT shaders)
set(entries "")
foreach(path ${shaders})
  get_filename_component(name ${path} NAME)
  file(READ ${path} text)
  string(FIND "${text}" ")glsl\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${path} contains the raw-string delimiter )glsl\"")
  endif()
  string(APPEND entries "    {\"${name}\", R\"glsl(${text})glsl\"},\n")
endforeach()
set(code "// Generated from assets/shaders by render/embed_shaders.cmake: do not edit.
#include \"render/shaders.hpp\"

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace tensegrity::render {

std::string shader_source(std::string_view name) {
  if (const char* dir = std::getenv(\"TENSEGRITY_SHADER_DIR\"); dir && *dir) {
    std::string path = std::string(dir) + \"/\" + std::string(name);
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + \": cannot read shader (TENSEGRITY_SHADER_DIR)\");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static const std::map<std::string_view, std::string_view> table{
${entries}  };
  auto it = table.find(name);
  if (it == table.end()) throw std::runtime_error(\"render: no shader named \" + std::string(name));
  return std::string(it->second);
}

}  // namespace tensegrity::render
")
file(WRITE ${OUT}.tmp "${code}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OUT}.tmp ${OUT})
file(REMOVE ${OUT}.tmp)
