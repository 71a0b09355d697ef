# `stickslip check`: golden-image and metric regression checks against committed baselines.
file(GLOB check_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stickslip_check STATIC ${check_sources})
target_include_directories(stickslip_check PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(stickslip_check PUBLIC stickslip_report stickslip_render stickslip_io stickslip_run)
stickslip_precompile_json(stickslip_check)
