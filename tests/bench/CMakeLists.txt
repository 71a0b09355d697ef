# Benchmarks (Google Benchmark). Run them from the build tree; figures go in docs/ (report.md, developer.md).
add_executable(bench_simulate bench_simulate.cpp)
target_link_libraries(bench_simulate PRIVATE stickslip_io benchmark::benchmark_main)
target_compile_definitions(bench_simulate PRIVATE STICKSLIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(STICKSLIP_RENDER)
  add_executable(bench_video bench_video.cpp)
  target_link_libraries(bench_video PRIVATE stickslip_video benchmark::benchmark_main)
endif()

if(STICKSLIP_RENDER)
  add_executable(bench_render bench_render.cpp)
  target_link_libraries(bench_render PRIVATE stickslip_render benchmark::benchmark_main)
  target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endif()

if(STICKSLIP_RENDER)
  add_executable(bench_pipeline bench_pipeline.cpp)
  target_link_libraries(bench_pipeline PRIVATE stickslip_io stickslip_render stickslip_video benchmark::benchmark_main)
  target_compile_definitions(bench_pipeline PRIVATE STICKSLIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Sampled controllers: a plugin and a C++ sampled law against the built-in law (issue 17).
add_executable(bench_sampled bench_sampled.cpp)
target_link_libraries(bench_sampled PRIVATE stickslip_io benchmark::benchmark_main)
target_include_directories(bench_sampled PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_sampled PRIVATE STICKSLIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           STICKSLIP_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(bench_sampled stickslip_test_plugins)

# Scenario loading with the string plant's step check (the cost a map pays per cell).
add_executable(bench_load bench_load.cpp)
target_link_libraries(bench_load PRIVATE stickslip_io benchmark::benchmark_main)

# Runs batched across SIMD lanes beside the same runs through simulate (issue 31).
add_executable(bench_map_lanes bench_map_lanes.cpp)
target_link_libraries(bench_map_lanes PRIVATE stickslip_map benchmark::benchmark_main)
target_compile_definitions(bench_map_lanes PRIVATE STICKSLIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# A robust tune's evaluations, the samples in SIMD lanes beside one by one (tune --robust).
add_executable(bench_tune bench_tune.cpp)
target_link_libraries(bench_tune PRIVATE stickslip_tune benchmark::benchmark_main)
target_compile_definitions(bench_tune PRIVATE STICKSLIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
