# The simulation library: model, observer, controllers, integrator, metrics.
# Links neither OpenGL nor FFmpeg nor JSON (DESIGN.md: data flows one way).
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stickslip_sim STATIC ${sim_sources})
target_include_directories(stickslip_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(stickslip_sim PUBLIC Eigen3::Eigen)
