cmake_minimum_required(VERSION 3.22)
project(tensegrity VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(TENSEGRITY_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TENSEGRITY_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(TENSEGRITY_BUILD_RENDER "Build the OSMesa renderer" ON)
option(TENSEGRITY_BUILD_REPORTS "Build the HTML report layer" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra)

# Paths the CLI needs at run time (bundled assets), baked in for the build tree.
set(TENSEGRITY_SOURCE_DIR ${CMAKE_SOURCE_DIR})

add_subdirectory(solver)
if(TENSEGRITY_BUILD_RENDER AND EXISTS ${CMAKE_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
if(TENSEGRITY_BUILD_REPORTS AND EXISTS ${CMAKE_SOURCE_DIR}/reports/CMakeLists.txt)
  add_subdirectory(reports)
endif()
add_subdirectory(app)

if(TENSEGRITY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TENSEGRITY_BUILD_BENCHMARKS AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
