# The headless renderer: OSMesa GL context, 3-D rig scene, 2-D canvas and plots, PNG output.
# Shaders and fonts are compiled in (embed.cmake), so nothing is read from disk at run time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(glm REQUIRED)

file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB render_shaders CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
file(GLOB render_fonts CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/fonts/*.ttf)

function(stickslip_embed output table)
  list(JOIN ARGN "|" inputs)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${output} -DTABLE=${table} "-DINPUTS=${inputs}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake ${ARGN}
    COMMENT "Embedding ${table}"
    VERBATIM)
endfunction()
set(embedded_fonts ${CMAKE_CURRENT_BINARY_DIR}/embedded_fonts.cpp)
set(embedded_shaders ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
stickslip_embed(${embedded_fonts} font_assets ${render_fonts})
stickslip_embed(${embedded_shaders} shader_assets ${render_shaders})
# Big literal arrays: no need to optimise them, only to compile them quickly.
set_source_files_properties(${embedded_fonts} PROPERTIES COMPILE_OPTIONS "-O0")

add_library(stickslip_render STATIC ${render_sources} ${embedded_fonts} ${embedded_shaders})
target_include_directories(stickslip_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
# stb lives in /usr/include/stb (libstb-dev); its implementations are compiled static here.
target_include_directories(stickslip_render SYSTEM PRIVATE /usr/include/stb)
# stickslip_io: PNGs are written with its atomic file writer.
target_link_libraries(stickslip_render PUBLIC stickslip_sim stickslip_io PRIVATE PkgConfig::OSMESA glm::glm Threads::Threads)
