# The paper's claims (docs/model.md §5, §7): structured verdicts computed from run results and
# envelope figures. No I/O and no words: the report turns the results into text.
file(GLOB paper_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stickslip_paper STATIC ${paper_sources})
target_include_directories(stickslip_paper PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(stickslip_paper PUBLIC stickslip_sim)
