find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per area, so that each area builds and runs on its own.
# Tests find bundled files through TENSEGRITY_SOURCE_DIR.
function(tensegrity_test_suite name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    TENSEGRITY_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    TENSEGRITY_CLI="$<TARGET_FILE:tensegrity>")
  add_dependencies(${name} tensegrity)
  # Test files are compiled one by one (their helpers share names too often
  # for a unity build); every one of them parses these.
  tensegrity_precompile(${name} <gtest/gtest.h> <Eigen/Core> <nlohmann/json.hpp> <filesystem> <string> <vector>)
  # Suites holding minute-long tests (the paper study, the browser, the kill
  # tests) start first under ctest -j, so that no long test is left alone at
  # the end of a run (ctest has no timings of its own on a fresh build).
  set(cost 0)
  if(name IN_LIST TENSEGRITY_LONG_SUITES)
    set(cost 10)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES COST ${cost})
endfunction()
set(TENSEGRITY_LONG_SUITES report_tests hardening_tests sweep_tests store_tests distributed_tests)

tensegrity_test_suite(solver_tests solver tensegrity_solver)
tensegrity_test_suite(control_tests control tensegrity_solver)
tensegrity_test_suite(placement_tests placement tensegrity_solver)
# Uncertainty model, scenarios, robust placement, certificates.
tensegrity_test_suite(uncertainty_tests uncertainty tensegrity_solver)
if(TARGET tensegrity_render)
  tensegrity_test_suite(render_tests render tensegrity_render tensegrity_solver)
endif()
if(TARGET tensegrity_reports)
  tensegrity_test_suite(report_tests reports tensegrity_reports tensegrity_solver)
endif()
tensegrity_test_suite(dynamics_tests dynamics tensegrity_solver)
# Generators: the tower topology test runs Boost's VF2 graph isomorphism (header-only).
find_package(Boost 1.74 REQUIRED)
tensegrity_test_suite(generate_tests generate tensegrity_solver Boost::headers)
# ParaView export, read back with VTK's reader (python3-vtk9; skipped without it).
tensegrity_test_suite(export_tests export tensegrity_solver)
tensegrity_test_suite(hardening_tests hardening tensegrity_solver)
# The file formats: each record written and read back field by field.
tensegrity_test_suite(io_tests io tensegrity_solver)
# The study layer (spec -> record) and the CLI's spec runs.
tensegrity_test_suite(study_tests study tensegrity_solver)
tensegrity_test_suite(app_tests app tensegrity_solver)
# Parameter sweeps: the sweep document, its points, shards, merge and resume.
tensegrity_test_suite(sweep_tests sweep tensegrity_solver)
# The evaluation store (SQLite): the library, and the CLI killed, resumed and run twice at once.
find_package(SQLite3 REQUIRED)
tensegrity_test_suite(store_tests store tensegrity_solver SQLite::SQLite3)
# MPI: mpirun -np 3 against one process (skipped without MPI or mpirun).
tensegrity_test_suite(distributed_tests distributed tensegrity_solver)

# The model schema against the loader (python3-jsonschema; skipped without it).
add_test(NAME ModelSchema.AgreesWithTheLoaderOnBothVersions
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema/model_schema_test.py
                 ${CMAKE_SOURCE_DIR} $<TARGET_FILE:tensegrity> ${CMAKE_CURRENT_BINARY_DIR}/model_schema_scratch)
set_tests_properties(ModelSchema.AgreesWithTheLoaderOnBothVersions PROPERTIES SKIP_RETURN_CODE 77)
# The spec schema against the spec reader (`tensegrity run`).
add_test(NAME SpecSchema.AgreesWithTheReader
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema/spec_schema_test.py
                 ${CMAKE_SOURCE_DIR} $<TARGET_FILE:tensegrity> ${CMAKE_CURRENT_BINARY_DIR}/spec_schema_scratch)
set_tests_properties(SpecSchema.AgreesWithTheReader PROPERTIES SKIP_RETURN_CODE 77)
# The sweep schema against the sweep reader (`tensegrity sweep`).
add_test(NAME SweepSchema.AgreesWithTheReader
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema/sweep_schema_test.py
                 ${CMAKE_SOURCE_DIR} $<TARGET_FILE:tensegrity> ${CMAKE_CURRENT_BINARY_DIR}/sweep_schema_scratch)
set_tests_properties(SweepSchema.AgreesWithTheReader PROPERTIES SKIP_RETURN_CODE 77)

# The unity build's groups (docs/building.md): the planner and checker on
# made-up sources, then the groups of this build.
if(Python3_Interpreter_FOUND)
  add_test(NAME Build.UnityPlannerKeepsClashingFilesApart
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/build/unity_groups_test.py
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/unity_groups_scratch)
endif()
if(TENSEGRITY_UNITY_BUILD)
  add_test(NAME Build.UnityGroupsShareNoFileLocalName
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_unity_groups.py ${CMAKE_BINARY_DIR})
endif()

# A short fuzz run of the readers (60 s in all; scripts/fuzz.sh builds the
# harnesses with clang and libFuzzer, which scripts/setup.sh installs).
find_program(TENSEGRITY_CLANGXX clang++)
if(TENSEGRITY_CLANGXX)
  add_test(NAME Fuzz.ReadersShortRunFindsNoCrash
           COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh --seconds 15 --jobs 1 --build-dir ${CMAKE_BINARY_DIR}/fuzz)
  set_tests_properties(Fuzz.ReadersShortRunFindsNoCrash PROPERTIES TIMEOUT 1200 COST 100)  # builds, then fuzzes: first
endif()
