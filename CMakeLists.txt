cmake_minimum_required(VERSION 3.25)
project(stickslip VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Link-time optimisation lets the integrator's inner loop inline the controller parts.
# STICKSLIP_LTO=OFF gives quicker development builds (same results: no FMA, no fast-math).
option(STICKSLIP_LTO "Link-time optimisation in Release builds" ON)
include(CheckIPOSupported)
check_ipo_supported(RESULT stickslip_ipo OUTPUT stickslip_ipo_error)
if(stickslip_ipo AND STICKSLIP_LTO)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
  # Fat LTO objects hold machine code too, so the test executables (tests/CMakeLists.txt) link
  # the libraries without LTO: about 45 s less per test executable on 2 cores, and the tests
  # then check that the plain code gives the results of the LTO-built CLI they also run.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options($<$<CONFIG:Release>:-ffat-lto-objects>)
  endif()
endif()

option(STICKSLIP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STICKSLIP_RENDER "Build the renderer, video encoder and report (OSMesa, FFmpeg)" ON)
option(STICKSLIP_TESTS "Build the tests" ON)
option(STICKSLIP_BENCHMARKS "Build the benchmarks" ON)
option(STICKSLIP_PYTHON "Build the Python module (pybind11, numpy) into build/python/stickslip" ON)
# The libFuzzer targets alone (tests/fuzz, clang only), in a build of their own: build-fuzz/.
option(STICKSLIP_FUZZ "Build only the fuzz targets of the input loaders (clang, libFuzzer, ASan, UBSan)" OFF)

# Determinism: no fused multiply-add contraction, no fast-math (DESIGN.md §5).
add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra -Wpedantic)
if(STICKSLIP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The explorer's WebAssembly module (src/web/module): this same tree configured with Emscripten's
# toolchain builds the simulation core and the scenario loader alone (src/web/CMakeLists.txt
# starts it from the ordinary build). No threads, no plugin loading, no drawing.
if(EMSCRIPTEN)
  include(src/web/module/wasm_tree.cmake)
  return()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# nlohmann/json takes about 1.7 s to parse: once per library that reads JSON, not once per file.
function(stickslip_precompile_json target)
  target_precompile_headers(${target} PRIVATE <nlohmann/json.hpp>)
endfunction()

add_subdirectory(src/base)
add_subdirectory(src/run)

if(STICKSLIP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "STICKSLIP_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++): libFuzzer is clang's")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(src/sim)
  add_subdirectory(src/sim/batch)
  add_subdirectory(src/plugin)
  add_subdirectory(src/io)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(src/sim)
add_subdirectory(src/sim/batch)
add_subdirectory(src/plugin)
add_subdirectory(src/paper)
add_subdirectory(src/io)
add_subdirectory(src/tune)
add_subdirectory(src/map)
if(STICKSLIP_RENDER)
  add_subdirectory(src/render)
  add_subdirectory(src/video)
  add_subdirectory(src/report)
  add_subdirectory(src/check)
  add_subdirectory(src/lesson)
endif()
add_subdirectory(src/schema)
add_subdirectory(src/web)
add_subdirectory(src/explore)
add_subdirectory(src/cli)
if(STICKSLIP_PYTHON)
  # The libraries the extension holds are position-independent code (a shared object).
  foreach(lib stickslip_base stickslip_sim stickslip_batch stickslip_plugin stickslip_io stickslip_run stickslip_map stickslip_paper stickslip_tune
              stickslip_explore)
    set_property(TARGET ${lib} PROPERTY POSITION_INDEPENDENT_CODE ON)
  endforeach()
  add_subdirectory(src/python)
endif()

if(STICKSLIP_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(STICKSLIP_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/bench)
endif()
