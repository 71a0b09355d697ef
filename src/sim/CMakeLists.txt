# The simulation library: model, observer, controllers, integrator, metrics.
# Links neither OpenGL nor FFmpeg nor JSON (DESIGN.md: data flows one way).
# controllers/: one file per controller-registry entry.
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/controllers/*.cpp)
add_library(stickslip_sim STATIC ${sim_sources})
target_include_directories(stickslip_sim PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/src/include)
target_link_libraries(stickslip_sim PUBLIC stickslip_base Eigen3::Eigen)
