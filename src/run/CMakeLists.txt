# The shared parallel runner: independent jobs on a pool, results in job order.
add_library(stickslip_run STATIC runner.cpp)
target_include_directories(stickslip_run PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(stickslip_run PUBLIC stickslip_base Threads::Threads)
