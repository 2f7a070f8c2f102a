file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Commands over an optional layer are built only with that layer.
if(NOT TARGET tensegrity_render)
  list(FILTER APP_SOURCES EXCLUDE REGEX "cmd_render\\.cpp$")
endif()
if(NOT TARGET tensegrity_reports)
  list(FILTER APP_SOURCES EXCLUDE REGEX "cmd_(report|paper)\\.cpp$")
endif()
set(TENSEGRITY_APP_EXCLUDE "" CACHE STRING
    "Development only: regex of app sources to leave out of the CLI")
if(TENSEGRITY_APP_EXCLUDE)
  list(FILTER APP_SOURCES EXCLUDE REGEX "${TENSEGRITY_APP_EXCLUDE}")
endif()
add_executable(tensegrity ${APP_SOURCES})
target_link_libraries(tensegrity PRIVATE tensegrity_solver CLI11::CLI11)
if(TARGET tensegrity_render)
  target_link_libraries(tensegrity PRIVATE tensegrity_render)
  target_compile_definitions(tensegrity PRIVATE TENSEGRITY_HAVE_RENDER=1)
endif()
if(TARGET tensegrity_reports)
  target_link_libraries(tensegrity PRIVATE tensegrity_reports)
  target_compile_definitions(tensegrity PRIVATE TENSEGRITY_HAVE_REPORTS=1)
endif()
target_compile_definitions(tensegrity PRIVATE
  TENSEGRITY_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  TENSEGRITY_VERSION="${PROJECT_VERSION}")
# The commit the CLI is built from (app/build_info.cpp), refreshed every build
# and rewritten only when it changes; build_info.cpp alone sees it and Mesa's
# version (its own properties keep it out of the unity units).
add_custom_target(tensegrity_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/tensegrity_commit.hpp
          -P ${CMAKE_SOURCE_DIR}/cmake/write_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/tensegrity_commit.hpp)
add_dependencies(tensegrity tensegrity_commit)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(TENSEGRITY_MESA_INFO QUIET dri)  # Mesa's own version (osmesa's is its API's)
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/build_info.cpp PROPERTIES
  INCLUDE_DIRECTORIES ${CMAKE_BINARY_DIR}/generated
  COMPILE_DEFINITIONS "TENSEGRITY_MESA_VERSION=\"${TENSEGRITY_MESA_INFO_VERSION}\"")
tensegrity_unity_build(tensegrity)
# Every command parses CLI11 (header-only, the heaviest header here) and nlohmann/json.
tensegrity_precompile(tensegrity <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Core>)
