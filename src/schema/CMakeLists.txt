# JSON Schemas of the input files, for editors (`stickslip schema KIND`, docs/schemas.md), made
# from the loaders' limits and tables and the controller registry.
# stickslip_schema: the formats the executable reads itself (scenario, gains,
# map, tune); in the executable, shared with the modules.
add_library(stickslip_schema STATIC schema_kinds.cpp scenario_schema.cpp map_schema.cpp tune_schema.cpp)
target_include_directories(stickslip_schema PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(stickslip_schema PUBLIC stickslip_io stickslip_map)
stickslip_precompile_json(stickslip_schema)
# Also linked into stickslip-video.so (its report schema names controllers as the map schema does).
set_property(TARGET stickslip_schema PROPERTY POSITION_INDEPENDENT_CODE ON)
# stickslip_drawn_schemas: the formats of the drawing commands (report, check, lesson), whose
# loaders and tables live in stickslip-video.so; built into that module.
if(STICKSLIP_RENDER)
  add_library(stickslip_drawn_schemas STATIC drawn_schemas.cpp report_schema.cpp check_schema.cpp lesson_schema.cpp)
  target_link_libraries(stickslip_drawn_schemas PUBLIC stickslip_schema stickslip_report stickslip_check stickslip_lesson)
  stickslip_precompile_json(stickslip_drawn_schemas)
  set_property(TARGET stickslip_drawn_schemas PROPERTY POSITION_INDEPENDENT_CODE ON)
endif()
