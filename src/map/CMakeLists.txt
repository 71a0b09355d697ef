# Stick-slip maps (docs/model.md §7): map files, the sweep on the shared runner, envelope figures,
# map.json / map.csv and the shards of Slurm array jobs. No rendering here.
file(GLOB map_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stickslip_map STATIC ${map_sources})
target_include_directories(stickslip_map PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(stickslip_map PUBLIC stickslip_sim stickslip_batch stickslip_io stickslip_run)
# Random123 (Debian: librandom123-dev), header only: the counter-based generator of an
# uncertain plant's draws (map_draws.cpp).
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
target_include_directories(stickslip_map PRIVATE ${RANDOM123_INCLUDE_DIR})
