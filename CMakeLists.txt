cmake_minimum_required(VERSION 3.20)
project(spudsim VERSION 0.1.0 LANGUAGES C CXX)

# ---- options (kept few on purpose) ----
option(SPUDSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SPUDSIM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SPUDSIM_WERROR "Treat warnings as errors" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

find_package(PkgConfig REQUIRED)
# Bullet in double precision: the float64 .pc adds -DBT_USE_DOUBLE_PRECISION; src/core/bullet_double.h
# static_asserts it, because a float build links cleanly against these libraries and then crashes.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG QUIET)
find_package(HDF5 REQUIRED COMPONENTS C)
# Mesh files (STL, OBJ, PLY) of machine parts; through pkg-config like Bullet, since the Debian assimp
# CMake config also pulls in draco's and minizip's.
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
# JSON (the runs' summary.json, the sweep's sweep.json): a well-kept, header-only library instead of a
# hand-written parser.
find_package(nlohmann_json 3 REQUIRED)

add_compile_options(-Wall -Wextra)
# Reproducibility: no fused multiply-add contraction, so results do not depend on the compiler's choice.
add_compile_options(-ffp-contract=off)
if(SPUDSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(SPUDSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- the library: one folder per layer (core -> device -> experiments, io -> app); see README "Layout" ----
file(GLOB_RECURSE SPUDSIM_SOURCES CONFIGURE_DEPENDS src/core/*.cpp src/device/*.cpp src/experiments/*.cpp
     src/io/*.cpp src/verify/*.cpp)
add_library(spudsim_lib STATIC ${SPUDSIM_SOURCES})
# The LIGGGHTS oblique-impact reference, compiled in so `spudsim verify` needs no source tree.
file(READ ${PROJECT_SOURCE_DIR}/tests/reference/liggghts/oblique_impact.csv SPUDSIM_LIGGGHTS_CSV)
file(WRITE ${PROJECT_BINARY_DIR}/generated/liggghts_oblique_csv.h.in
     "#pragma once\nstatic const char* const kLiggghtsObliqueCsv = R\"csv(@SPUDSIM_LIGGGHTS_CSV@)csv\";\n")
configure_file(${PROJECT_BINARY_DIR}/generated/liggghts_oblique_csv.h.in
               ${PROJECT_BINARY_DIR}/generated/liggghts_oblique_csv.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS tests/reference/liggghts/oblique_impact.csv)
target_include_directories(spudsim_lib PUBLIC src ${HDF5_INCLUDE_DIRS} PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(spudsim_lib PUBLIC PkgConfig::BULLET Eigen3::Eigen yaml-cpp ${HDF5_C_LIBRARIES} PkgConfig::ASSIMP)
target_link_libraries(spudsim_lib PUBLIC nlohmann_json::nlohmann_json)

target_compile_definitions(spudsim_lib PUBLIC SPUDSIM_VERSION="${PROJECT_VERSION}")

# ---- render/: PNG frames drawn off-screen from results files (the rendering issue). A library of its
# own on top of spudsim_lib, at the top level: it reads results.h5 only and never reaches into the step,
# so nothing in src/ may depend on it. OSMesa (Mesa's software OpenGL: no display, no GPU) and libpng. ----
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
file(GLOB SPUDSIM_RENDER_SOURCES CONFIGURE_DEPENDS render/*.cpp)
add_library(spudsim_render STATIC ${SPUDSIM_RENDER_SOURCES})
target_include_directories(spudsim_render PUBLIC ${PROJECT_SOURCE_DIR})   # #include "render/xxx.h"
target_link_libraries(spudsim_render PUBLIC spudsim_lib PkgConfig::OSMESA PNG::PNG)

file(GLOB SPUDSIM_APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
add_executable(spudsim ${SPUDSIM_APP_SOURCES})
target_link_libraries(spudsim PRIVATE spudsim_lib spudsim_render)
# Optional: Open MPI spreads an ensemble's runs over machines (src/app/mpi_ranks.h). Only the executable
# links it, and only under an MPI launcher does it call MPI_Init; without it spudsim builds and runs alike.
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  target_link_libraries(spudsim PRIVATE MPI::MPI_C)
  target_compile_definitions(spudsim PRIVATE SPUDSIM_HAVE_MPI=1)
endif()

file(GLOB SPUDSIM_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
if(SPUDSIM_BENCH_SOURCES)
  add_executable(spudsim_bench ${SPUDSIM_BENCH_SOURCES})
  target_link_libraries(spudsim_bench PRIVATE spudsim_lib)
endif()

if(SPUDSIM_BUILD_TESTS AND CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB SPUDSIM_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  add_executable(spudsim_tests ${SPUDSIM_TEST_SOURCES})
  target_link_libraries(spudsim_tests PRIVATE spudsim_lib spudsim_render GTest::gmock GTest::gtest GTest::gtest_main)
  target_compile_definitions(spudsim_tests PRIVATE SPUDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The sweep test runs the real executable as its child processes.
  target_compile_definitions(spudsim_tests PRIVATE SPUDSIM_EXECUTABLE="$<TARGET_FILE:spudsim>")
  if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)   # tests/mpi_ranks_test.cpp runs the executable under it
    target_compile_definitions(spudsim_tests PRIVATE SPUDSIM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
  add_dependencies(spudsim_tests spudsim)
  include(GoogleTest)
  gtest_discover_tests(spudsim_tests DISCOVERY_TIMEOUT 60)
endif()
