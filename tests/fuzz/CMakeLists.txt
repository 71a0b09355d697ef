# libFuzzer targets for the input loaders, built with clang, ASan and UBSan in build-fuzz/
# (STICKSLIP_FUZZ=ON builds nothing else). tests/fuzz/run.sh runs each for a bounded time.
# Each target aborts on a broken invariant (fuzz_check.hpp), so a finding is a crash input.

# The map loader alone (not the sweep, the shards or the figures).
# map_run: find_axis, for the report loader; map_uncertainty and map_draws: an uncertain plant's
# block and its draws (Random123, header only); map_lanes: the map's runs in SIMD lanes (sim/batch).
add_library(stickslip_fuzz_map_spec STATIC ${PROJECT_SOURCE_DIR}/src/map/map_spec.cpp
            ${PROJECT_SOURCE_DIR}/src/map/map_run.cpp ${PROJECT_SOURCE_DIR}/src/map/map_uncertainty.cpp
            ${PROJECT_SOURCE_DIR}/src/map/map_draws.cpp ${PROJECT_SOURCE_DIR}/src/map/map_lanes.cpp)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
target_include_directories(stickslip_fuzz_map_spec PRIVATE ${RANDOM123_INCLUDE_DIR})
target_link_libraries(stickslip_fuzz_map_spec PUBLIC stickslip_io stickslip_run stickslip_batch)
# The report loader without the renderer and encoder: only their size and settings checks
# (and the lesson loader, for a report's "lessons").
add_library(stickslip_fuzz_report_spec STATIC
  ${PROJECT_SOURCE_DIR}/src/report/report_spec.cpp
  ${PROJECT_SOURCE_DIR}/src/lesson/lesson_spec.cpp
  ${PROJECT_SOURCE_DIR}/src/render/frame_size.cpp
  ${PROJECT_SOURCE_DIR}/src/video/encoder_settings.cpp)
target_link_libraries(stickslip_fuzz_report_spec PUBLIC stickslip_fuzz_map_spec stickslip_io)  # reports name maps
# A lesson's frame plan and WebVTT, without drawing (the lesson loader is in the report's library).
add_library(stickslip_fuzz_lesson STATIC ${PROJECT_SOURCE_DIR}/src/lesson/timeline.cpp
            ${PROJECT_SOURCE_DIR}/src/lesson/events.cpp ${PROJECT_SOURCE_DIR}/src/lesson/webvtt.cpp)
target_link_libraries(stickslip_fuzz_lesson PUBLIC stickslip_fuzz_report_spec)

function(stickslip_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE STICKSLIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

stickslip_fuzz_target(fuzz_json stickslip_io)
stickslip_fuzz_target(fuzz_scenario stickslip_io)
stickslip_fuzz_target(fuzz_report stickslip_fuzz_report_spec)
stickslip_fuzz_target(fuzz_map stickslip_fuzz_map_spec)
stickslip_fuzz_target(fuzz_lesson stickslip_fuzz_lesson)
stickslip_fuzz_target(fuzz_dict stickslip_io)
