# Training lessons: a lesson file (shots, captions, anchors) -> one MP4 with chapters and a
# caption track, its WebVTT captions and a poster.
file(GLOB lesson_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stickslip_lesson STATIC ${lesson_sources})
target_include_directories(stickslip_lesson PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(stickslip_lesson PUBLIC stickslip_render stickslip_video stickslip_io stickslip_sim stickslip_map stickslip_run)
stickslip_precompile_json(stickslip_lesson)
