# Runs batched across SIMD lanes (sim/batch/lanes.hpp) with Google Highway (Debian: libhwy-dev)
# and its run-time dispatch: one binary, AVX-512 where the CPU has it, else AVX2, SSE4 or none.
# Not in the WebAssembly tree (src/web/module/wasm_tree.cmake): the explorer runs one run at a time.
find_package(hwy REQUIRED)
add_library(stickslip_batch STATIC lanes.cpp lane_kernel.cpp)
target_link_libraries(stickslip_batch PUBLIC stickslip_sim PRIVATE hwy::hwy)
# Highway's foreach_target includes the kernel file once per target: it cannot share a unity file.
set_source_files_properties(lane_kernel.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The fuzz targets link the kernel (the map loader's library has the lane grouping) but never
# run it: there it is built without the fuzzer's and sanitizers' instrumentation, which made
# it the longest compile of that build (clang: 152 s, against 6 s without).
if(STICKSLIP_FUZZ)
  set_source_files_properties(lane_kernel.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=all)
endif()
