# `stickslip check`: golden-image and metric regression checks against committed baselines.
file(GLOB check_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stickslip_check STATIC ${check_sources})
target_include_directories(stickslip_check PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(stickslip_check PUBLIC stickslip_report stickslip_render stickslip_io stickslip_run)
# nlohmann/json once per library rather than once per file (about 1.7 s each).
target_precompile_headers(stickslip_check PRIVATE <nlohmann/json.hpp>)
