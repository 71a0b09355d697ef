# Runs batched across SIMD lanes (sim/batch/lanes.hpp) with Google Highway (Debian: libhwy-dev)
# and its run-time dispatch: one binary, AVX-512 where the CPU has it, else AVX2, SSE4 or none.
# Not in the WebAssembly tree (src/web/module/wasm_tree.cmake): the explorer runs one run at a time.
find_package(hwy REQUIRED)
add_library(stickslip_batch STATIC lanes.cpp lane_kernel.cpp)
target_link_libraries(stickslip_batch PUBLIC stickslip_sim PRIVATE hwy::hwy)
# Highway's foreach_target includes the kernel file once per target: it cannot share a unity file.
set_source_files_properties(lane_kernel.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
