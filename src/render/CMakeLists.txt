# The headless renderer: a GL context (EGL or OSMesa, chosen at run time), 3-D rig scene, 2-D
# canvas and plots, PNG output. Shaders and fonts are compiled in (embed.cmake), so nothing is
# read from disk at run time.
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)

# The GL back ends. Each needs only its headers here: its libraries are opened at run time
# when it is chosen (gl_library.hpp), so nothing GL is linked.
option(STICKSLIP_EGL "Build the EGL back end (libegl-dev)" ON)
option(STICKSLIP_OSMESA "Build the OSMesa back end (libosmesa6-dev; Mesa 25.1 dropped OSMesa)" ON)
set(gl_backends "")
if(NOT STICKSLIP_EGL)
  message(STATUS "stickslip: STICKSLIP_EGL=OFF: no EGL back end")
else()
  pkg_check_modules(EGL_HEADERS QUIET egl)
  if(EGL_HEADERS_FOUND)
    list(APPEND gl_backends egl)
  else()
    message(STATUS "stickslip: EGL headers (libegl-dev) not found: no EGL back end")
  endif()
endif()
if(NOT STICKSLIP_OSMESA)
  message(STATUS "stickslip: STICKSLIP_OSMESA=OFF: no OSMesa back end")
else()
  pkg_check_modules(OSMESA_HEADERS QUIET osmesa)
  if(OSMESA_HEADERS_FOUND)
    list(APPEND gl_backends osmesa)
  else()
    message(STATUS "stickslip: OSMesa headers (libosmesa6-dev) not found: no OSMesa back end")
  endif()
endif()
if(NOT gl_backends)
  message(FATAL_ERROR "stickslip: no GL back end to build: install libegl-dev (EGL) or libosmesa6-dev (OSMesa), "
                      "or configure with -DSTICKSLIP_RENDER=OFF")
endif()
list(JOIN gl_backends " and " gl_backends_text)
list(LENGTH gl_backends gl_backend_count)
if(gl_backend_count EQUAL 1)
  string(APPEND gl_backends_text " alone")
endif()
message(STATUS "stickslip: GL back ends: ${gl_backends_text}")

file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT "egl" IN_LIST gl_backends)
  list(REMOVE_ITEM render_sources ${CMAKE_CURRENT_SOURCE_DIR}/egl_context.cpp)
endif()
if(NOT "osmesa" IN_LIST gl_backends)
  list(REMOVE_ITEM render_sources ${CMAKE_CURRENT_SOURCE_DIR}/osmesa_context.cpp)
endif()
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
target_link_libraries(stickslip_render PUBLIC stickslip_sim stickslip_io ${CMAKE_DL_LIBS} PRIVATE glm::glm Threads::Threads)
if("egl" IN_LIST gl_backends)
  target_include_directories(stickslip_render SYSTEM PRIVATE ${EGL_HEADERS_INCLUDE_DIRS})
  target_compile_definitions(stickslip_render PRIVATE STICKSLIP_HAVE_EGL=1)
endif()
if("osmesa" IN_LIST gl_backends)
  target_include_directories(stickslip_render SYSTEM PRIVATE ${OSMESA_HEADERS_INCLUDE_DIRS})
  target_compile_definitions(stickslip_render PRIVATE STICKSLIP_HAVE_OSMESA=1)
endif()
