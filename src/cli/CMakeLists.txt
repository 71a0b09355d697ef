# The command-line tool. Runs from the build tree: shaders and fonts are compiled in.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(stickslip ${cli_sources})
target_link_libraries(stickslip PRIVATE stickslip_io CLI11::CLI11 Threads::Threads)
target_compile_definitions(stickslip PRIVATE STICKSLIP_VERSION="${PROJECT_VERSION}")
if(STICKSLIP_RENDER)
  target_link_libraries(stickslip PRIVATE stickslip_render stickslip_video stickslip_report)
  target_compile_definitions(stickslip PRIVATE STICKSLIP_HAVE_RENDER=1)
endif()
