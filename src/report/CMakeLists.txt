# The controller comparison report: report JSON -> simulations -> pages (PNG), videos (MP4),
# data (JSON, CSV) and an index.html, built under a temporary name and moved into place.
file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stickslip_report STATIC ${report_sources})
target_include_directories(stickslip_report PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(stickslip_report PUBLIC stickslip_render stickslip_video stickslip_lesson stickslip_io stickslip_paper stickslip_run stickslip_map Threads::Threads)
# Where `stickslip report` finds the paper's report when no file is given.
target_compile_definitions(stickslip_report PRIVATE
  STICKSLIP_DEFAULT_REPORT="${PROJECT_SOURCE_DIR}/reports/paper.json")
stickslip_precompile_json(stickslip_report)
