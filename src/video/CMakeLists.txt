# Video output: RGB frames -> H.264/MP4 (libx264 via libav), plus a small reader for tests.
# Knows nothing of drill strings.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)

file(GLOB video_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stickslip_video STATIC ${video_sources})
target_include_directories(stickslip_video PUBLIC ${PROJECT_SOURCE_DIR}/src)
# libav stays out of the public headers, so it is a private dependency
# (CMake still propagates the link for the static library).
# stickslip_base: input errors (exit code 2), the "did you mean" hint, interrupts.
target_link_libraries(stickslip_video PRIVATE PkgConfig::LIBAV PUBLIC stickslip_base Threads::Threads)
