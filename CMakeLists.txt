cmake_minimum_required(VERSION 3.20)
project(spudsim VERSION 0.1.0 LANGUAGES C CXX)

# ---- options (kept few on purpose) ----
option(SPUDSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SPUDSIM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SPUDSIM_WERROR "Treat warnings as errors" OFF)
option(SPUDSIM_FUZZ "Build the libFuzzer targets in fuzz/ (clang; everything under ASan + UBSan)" OFF)
option(SPUDSIM_TSAN "Build with ThreadSanitizer, and spudsim_thread_tests: the threaded step's tests" OFF)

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
  # -O1 after the build type's -O3 (the last one counts): gcc compiles an instrumented file in less than
  # half the time at -O1 (device_results.cpp 59 s -> 29 s, sweep_test.cpp 138 s -> 52 s), which is most
  # of what the sanitizer half of CI spends; the sanitizers find the same faults at either level.
  add_compile_options(-O1)
endif()
if(SPUDSIM_TSAN)
  # The threaded step under ThreadSanitizer (run_tests.sh): -O1 as the ASan build, for compile time.
  add_compile_options(-fsanitize=thread -O1 -g)
  add_link_options(-fsanitize=thread)
endif()
if(SPUDSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SPUDSIM_FUZZ needs clang (libFuzzer): CXX=clang++-14 CC=clang-14 cmake ... (fuzz/README.md)")
  endif()
  # The sanitizers everywhere; the fuzzer's coverage on the formats (io/, below) and the targets. The
  # geometry kernels that loading a potato template runs (sphere fill, union integration) are left
  # uninstrumented: under coverage tracing and the sanitizers one template took 47 s instead of 0.15 s,
  # which would make every shipped scene a timeout. The gcc sanitizer build tests them (run_tests.sh).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  set_source_files_properties(src/device/sphere_fill.cpp src/core/clump_template.cpp src/device/potato_shapes.cpp
                              PROPERTIES COMPILE_OPTIONS "-fno-sanitize=address,undefined")
endif()

# ---- the layers: one static library per folder, each linking only the layers below it ----
#   stats      statistics: special functions, quantiles (no spudsim dependency)
#   core       the engine: contact law, clump templates, the Bullet-backed World, parts, integrator
#   device     the metering device: geometry, chain, sensors, indices              (core, stats)
#   io         formats: scenes, meshes, checkpoints, results files                 (device)
#   run        the run: Simulation, its step and observers, the run loop           (io)
#   verify     checks of the engine                                                (core)
#   experiments  sweeps, calibration, diagnosis                                    (run, verify)
#   render     pictures from results files                                         (io)
#   app        the command line                                                    (everything)
# A layer sees the headers of the layers it links and no others: each has an include root of its own
# (build/layers/<name>/<name> -> the layer's folder) that it passes on only to what links it, so an
# include of a layer above fails to compile ("io/scene.h: No such file or directory").
# tools/check_layers.sh (a test) also refuses `#include "../..."` paths around the roots.
function(spudsim_layer name dir)
  set(root ${PROJECT_BINARY_DIR}/layers/${name})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${root}/${name} SYMBOLIC)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.cpp)
  add_library(spudsim_${name} STATIC ${sources})
  target_include_directories(spudsim_${name} PUBLIC ${root})
endfunction()

spudsim_layer(stats src/stats)
# Boost.Math (headers only) for the t, F and normal distributions and the incomplete beta function.
find_package(Boost 1.74 REQUIRED)
target_link_libraries(spudsim_stats PUBLIC Boost::headers)

spudsim_layer(core src/core)
target_link_libraries(spudsim_core PUBLIC PkgConfig::BULLET Eigen3::Eigen)

spudsim_layer(device src/device)
target_link_libraries(spudsim_device PUBLIC spudsim_core spudsim_stats)

spudsim_layer(io src/io)
target_include_directories(spudsim_io PUBLIC ${HDF5_INCLUDE_DIRS})
target_compile_definitions(spudsim_io PUBLIC SPUDSIM_VERSION="${PROJECT_VERSION}")   # io/version.h
target_link_libraries(spudsim_io PUBLIC spudsim_device yaml-cpp ${HDF5_C_LIBRARIES} PkgConfig::ASSIMP
                      nlohmann_json::nlohmann_json)
if(SPUDSIM_FUZZ)
  target_compile_options(spudsim_io PRIVATE -fsanitize=fuzzer-no-link)
endif()

spudsim_layer(run src/run)
target_link_libraries(spudsim_run PUBLIC spudsim_io)

spudsim_layer(verify src/verify)
target_link_libraries(spudsim_verify PUBLIC spudsim_core)
# The LIGGGHTS oblique-impact reference, compiled in so `spudsim verify` needs no source tree.
file(READ ${PROJECT_SOURCE_DIR}/tests/reference/liggghts/oblique_impact.csv SPUDSIM_LIGGGHTS_CSV)
file(WRITE ${PROJECT_BINARY_DIR}/generated/liggghts_oblique_csv.h.in
     "#pragma once\nstatic const char* const kLiggghtsObliqueCsv = R\"csv(@SPUDSIM_LIGGGHTS_CSV@)csv\";\n")
configure_file(${PROJECT_BINARY_DIR}/generated/liggghts_oblique_csv.h.in
               ${PROJECT_BINARY_DIR}/generated/liggghts_oblique_csv.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS tests/reference/liggghts/oblique_impact.csv)
target_include_directories(spudsim_verify PRIVATE ${PROJECT_BINARY_DIR}/generated)

spudsim_layer(experiments src/experiments)
target_link_libraries(spudsim_experiments PUBLIC spudsim_run spudsim_verify nlohmann_json::nlohmann_json)

# render/: PNG frames drawn off-screen from results files. It reads results.h5 (through io) and never
# reaches into the step. OSMesa (Mesa's software OpenGL: no display, no GPU) and libpng.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
spudsim_layer(render render)
# FreeType draws the labels over frames (render/text/font_face.h), in Debian's DejaVu Sans.
find_package(Freetype REQUIRED)
target_link_libraries(spudsim_render PUBLIC spudsim_io PkgConfig::OSMESA PNG::PNG Freetype::Freetype)

# app: the command line. A library (every command, main.cpp aside) so the tests can call the commands'
# parts, and the executable over it.
spudsim_layer(app src/app)
get_target_property(SPUDSIM_APP_SOURCES spudsim_app SOURCES)
list(FILTER SPUDSIM_APP_SOURCES EXCLUDE REGEX "/main\\.cpp$")
set_target_properties(spudsim_app PROPERTIES SOURCES "${SPUDSIM_APP_SOURCES}")
target_link_libraries(spudsim_app PUBLIC spudsim_experiments spudsim_render)
add_executable(spudsim src/app/main.cpp)
target_link_libraries(spudsim PRIVATE spudsim_app)
# Optional: Open MPI spreads an ensemble's runs over machines (src/app/mpi_ranks.h). Only the executable
# links it, and only under an MPI launcher does it call MPI_Init; without it spudsim builds and runs alike.
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  target_link_libraries(spudsim_app PUBLIC MPI::MPI_C)
  target_compile_definitions(spudsim_app PUBLIC SPUDSIM_HAVE_MPI=1)
endif()

# Fuzz targets: one per input format (fuzz/fuzz_entries.h), all run by fuzz/run_fuzz.sh.
if(SPUDSIM_FUZZ)
  add_custom_target(fuzz_all)
  foreach(format scene measurements checkpoint mesh results)
    # The formats live in io/, and the measurements file in experiments/: that one file is compiled in
    # rather than the whole experiments layer (and run and verify under it), which halves the fuzz build.
    add_executable(fuzz_${format} fuzz/targets/fuzz_${format}.cpp fuzz/fuzz_entries.cpp
                                  src/experiments/diagnosis/measurements_file.cpp
                                  src/experiments/diagnosis/stage_data.cpp)
    target_include_directories(fuzz_${format} PRIVATE ${PROJECT_SOURCE_DIR}/fuzz ${PROJECT_BINARY_DIR}/layers/experiments)
    target_compile_definitions(fuzz_${format} PRIVATE SPUDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_libraries(fuzz_${format} PRIVATE spudsim_io)
    target_compile_options(fuzz_${format} PRIVATE -fsanitize=fuzzer-no-link)
    target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_all fuzz_${format})
  endforeach()
endif()

file(GLOB SPUDSIM_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
if(SPUDSIM_BENCH_SOURCES)
  add_executable(spudsim_bench ${SPUDSIM_BENCH_SOURCES})
  target_link_libraries(spudsim_bench PRIVATE spudsim_experiments)
endif()

# The threaded step's tests alone (the pool, and the same bytes on 1, 2 and 3 threads on the device), for the
# ThreadSanitizer build: the whole suite under it would cost CI more than it finds.
if(SPUDSIM_TSAN)
  find_package(GTest REQUIRED)
  add_executable(spudsim_thread_tests tests/run/thread_identity_test.cpp)
  target_link_libraries(spudsim_thread_tests PRIVATE spudsim_run spudsim_verify GTest::gtest GTest::gtest_main)
  target_compile_definitions(spudsim_thread_tests PRIVATE SPUDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(SPUDSIM_BUILD_TESTS AND CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  enable_testing()
  find_package(GTest REQUIRED)
  # One folder per layer under test (tests/core, tests/device, ...); the shared fixtures at the top.
  file(GLOB_RECURSE SPUDSIM_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  # fuzz/fuzz_entries.cpp: the fuzz targets' entries, replayed on the committed inputs (fuzz_regressions_test).
  add_executable(spudsim_tests ${SPUDSIM_TEST_SOURCES} fuzz/fuzz_entries.cpp)
  target_link_libraries(spudsim_tests PRIVATE spudsim_app GTest::gmock GTest::gtest GTest::gtest_main)
  target_include_directories(spudsim_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests    # "test_support.h"
                                                   ${PROJECT_SOURCE_DIR}/fuzz)    # "fuzz_entries.h"
  target_compile_definitions(spudsim_tests PRIVATE SPUDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The tests' own code (GoogleTest's expansions, mostly) at -O1: it drives the layers, which keep the
  # build type's level, and at -O3 its compilation was half of the whole build for no speed that matters.
  target_compile_options(spudsim_tests PRIVATE -O1)
  # The sweep test runs the real executable as its child processes.
  target_compile_definitions(spudsim_tests PRIVATE SPUDSIM_EXECUTABLE="$<TARGET_FILE:spudsim>")
  if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)   # tests/app/mpi_ranks_test.cpp runs the executable under it
    target_compile_definitions(spudsim_tests PRIVATE SPUDSIM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
  add_dependencies(spudsim_tests spudsim)
  # An include up the layers, or around them with "../", fails this test (the build refuses the first).
  add_test(NAME LayerIncludes COMMAND ${PROJECT_SOURCE_DIR}/tools/check_layers.sh)
  # The screening runner's summary (scenes/paper/screening/summarise.py, python3) on hand-made runs.
  add_test(NAME ScreeningSummarise COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/screening_summarise_test.sh)
  # The 95 % intervals for a series of 32 spoons (scenes/paper/screening/series_intervals.py, numpy).
  add_test(NAME ScreeningSeriesIntervals COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/series_intervals_test.sh)
  # The device calibration's Latin-hypercube design (scenes/paper/screening/design.py, python3).
  add_test(NAME ScreeningDesign COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/screening_design_test.sh)
  # The Python reader (python/, pytest) on results files the executable makes; in the optimised build only,
  # as its C++ side is what the other tests already run under the sanitizers.
  if(NOT SPUDSIM_SANITIZE)
    add_test(NAME PythonPackage COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/python_package_test.sh
                                        $<TARGET_FILE:spudsim>)
  endif()
  include(GoogleTest)
  gtest_discover_tests(spudsim_tests DISCOVERY_TIMEOUT 60)
endif()
