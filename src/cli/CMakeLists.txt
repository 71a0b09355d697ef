# The command-line tool. Runs from the build tree: shaders and fonts are compiled in.
#
# Two files (issue 11; draw_module.hpp): the executable `stickslip` parses every command line
# and runs the commands that draw nothing; the module stickslip-draw.so holds the renderer,
# the encoder, the report and the check, with OSMesa (LLVM) and FFmpeg, and is opened only
# by frame, video, report, check and map's map.png. Linking those libraries into the
# executable cost every call 0.1 s of dynamic relocation, `simulate` and `--version` too.
include(GNUInstallDirs)
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# In the module: the bodies of the drawing commands.
set(draw_sources cmd_frame.cpp cmd_video.cpp cmd_report.cpp cmd_check.cpp view_options.cpp map_picture.cpp
    draw_module.cpp)
list(TRANSFORM draw_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(REMOVE_ITEM cli_sources ${draw_sources})
if(NOT STICKSLIP_RENDER)
  list(FILTER cli_sources EXCLUDE REGEX "/(cmd_map|draw_commands|draw_loader|view_args)\\.cpp$")
endif()
add_executable(stickslip ${cli_sources})
target_link_libraries(stickslip PRIVATE stickslip_io CLI11::CLI11 Threads::Threads)
target_link_libraries(stickslip PRIVATE stickslip_tune stickslip_run stickslip_map)
target_compile_definitions(stickslip PRIVATE STICKSLIP_VERSION="${PROJECT_VERSION}")
install(TARGETS stickslip RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(NOT STICKSLIP_RENDER)
  return()
endif()

# The executable: what the module takes from it (the simulation, io, the runner, maps, the
# paper's claims) whole, and exported, so that both share one copy and one state (the
# interrupt flag, the files to remove on a signal). Only names in namespace stickslip are
# exported; the module is loaded with RTLD_NOW, so a missing one fails at load, by name.
set(shared_with_module stickslip_sim stickslip_io stickslip_run stickslip_map stickslip_paper)
target_link_libraries(stickslip PRIVATE ${shared_with_module})
# Whole: one --whole-archive group (CMake's WHOLE_ARCHIVE feature repeats archives that
# depend on each other, and their objects would then be defined twice).
list(TRANSFORM shared_with_module REPLACE "(.+)" "$<TARGET_FILE:\\1>" OUTPUT_VARIABLE shared_archives)
target_link_options(stickslip PRIVATE "LINKER:--whole-archive" ${shared_archives} "LINKER:--no-whole-archive")
target_link_options(stickslip PRIVATE "LINKER:--export-dynamic-symbol=*stickslip*")
target_link_libraries(stickslip PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(stickslip PRIVATE STICKSLIP_HAVE_RENDER=1)
# Where the installed module is, relative to the installed executable.
file(RELATIVE_PATH draw_module_dir /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_LIBDIR}/stickslip)
target_compile_definitions(stickslip PRIVATE STICKSLIP_DRAW_MODULE_DIR="${draw_module_dir}")

# The module: the drawing commands' bodies and the drawing libraries, compiled as
# position-independent code. Its link names those libraries' archives and system
# libraries only, not the libraries above: those symbols stay undefined here and are
# bound to the executable's when it is opened (two copies would mean two interrupt flags).
set(drawing_libraries stickslip_check stickslip_report stickslip_video stickslip_render)
find_package(PkgConfig REQUIRED)
pkg_check_modules(DRAW_SYSTEM_LIBS REQUIRED IMPORTED_TARGET osmesa libavcodec libavformat libswscale libavutil)
add_library(stickslip_draw MODULE ${draw_sources})
set_target_properties(stickslip_draw PROPERTIES PREFIX "" OUTPUT_NAME stickslip-draw)
target_include_directories(stickslip_draw PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(stickslip_draw PRIVATE STICKSLIP_VERSION="${PROJECT_VERSION}")
# Header-only: include paths, nothing linked.
target_link_libraries(stickslip_draw PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json CLI11::CLI11)
foreach(lib ${drawing_libraries})
  set_property(TARGET ${lib} PROPERTY POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(stickslip_draw PRIVATE $<TARGET_FILE:${lib}>)
  set_property(TARGET stickslip_draw APPEND PROPERTY LINK_DEPENDS $<TARGET_FILE:${lib}>)
  add_dependencies(stickslip_draw ${lib})
endforeach()
target_link_libraries(stickslip_draw PRIVATE PkgConfig::DRAW_SYSTEM_LIBS Threads::Threads)
# `cmake --build build --target stickslip` (README, .ci/main) builds the module too.
add_dependencies(stickslip stickslip_draw)
install(TARGETS stickslip_draw LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/stickslip)
