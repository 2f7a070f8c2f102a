# Every .cpp under solver/ belongs to the library: no OpenGL. The subfolders
# are the stages of the data flow (docs/architecture.md): model -> mechanics
# -> dynamics -> control -> placement, with io/ reading and writing the files.
file(GLOB_RECURSE SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(TENSEGRITY_SOLVER_EXCLUDE "" CACHE STRING
    "Development only: regex of solver sources to leave out of the library")
if(TENSEGRITY_SOLVER_EXCLUDE)
  list(FILTER SOLVER_SOURCES EXCLUDE REGEX "${TENSEGRITY_SOLVER_EXCLUDE}")
endif()
# Boost.Math (header-only): normal quantiles for the scenario draws, the
# binomial (Clopper-Pearson) bounds of the robust placement.
find_package(Boost 1.74 REQUIRED)
# The evaluation store (solver/store/): SQLite (libsqlite3-dev), keyed by
# SHA-256 (OpenSSL's libcrypto, libssl-dev).
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SOLVER_CRYPTO REQUIRED IMPORTED_TARGET libcrypto)
add_library(tensegrity_solver STATIC ${SOLVER_SOURCES})
target_include_directories(tensegrity_solver PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tensegrity_solver
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE Ceres::ceres Boost::headers SQLite::SQLite3 PkgConfig::SOLVER_CRYPTO)
# MPI (optional; libopenmpi-dev): `mpirun -np N tensegrity sweep|optimize`
# spreads the work over ranks (solver/distributed/); without it one process.
# Only work_farm.cpp sees mpi.h, so that the other sources compile the same
# with or without MPI.
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  set_source_files_properties(distributed/work_farm.cpp PROPERTIES
    COMPILE_DEFINITIONS TENSEGRITY_HAVE_MPI=1
    INCLUDE_DIRECTORIES "${MPI_C_INCLUDE_DIRS}"
    COMPILE_OPTIONS "${MPI_C_COMPILE_OPTIONS}")
  target_link_libraries(tensegrity_solver PRIVATE ${MPI_C_LIBRARIES})
endif()
# The program version a store records (solver/store/evaluation_store.cpp).
target_compile_definitions(tensegrity_solver PRIVATE TENSEGRITY_VERSION="${PROJECT_VERSION}")
tensegrity_unity_build(tensegrity_solver)
