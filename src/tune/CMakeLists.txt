# Gain search: one gain set per controller for a set of closed-loop scenarios, by a
# deterministic, equal-budget search on a drilling-performance objective (docs/results.md).
file(GLOB tune_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stickslip_tune STATIC ${tune_sources})
target_include_directories(stickslip_tune PUBLIC ${PROJECT_SOURCE_DIR}/src)
# stickslip_map: the robust objective's uncertain plant is a map's (its parser, its draws, its
# SIMD-lane batches).
target_link_libraries(stickslip_tune PUBLIC stickslip_sim stickslip_io stickslip_map PRIVATE stickslip_run stickslip_batch)
