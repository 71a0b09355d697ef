#pragma once
// The JSON Schemas of the input files (`stickslip schema KIND`, docs/schemas.md), generated
// from the loaders' limits and tables and the controller registry: one function per format.
// What a schema cannot say (a step that must divide a second, a file that must exist, ...)
// only the loader checks; docs/schemas.md lists it.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/schema_builder.hpp"

namespace stickslip::schema {

/// The formats this executable builds the schema of itself (scenario, gains, map, tune).
Json scenario_schema();
Json gains_schema();
Json map_schema();
/// A robust-tune file (`stickslip tune --robust`): a map's "uncertainty" and a statistic.
Json tune_schema();

/// The formats the drawing commands read: built in stickslip-video.so, where their loaders
/// are (report_schema.cpp, check_schema.cpp, lesson_schema.cpp).
Json report_schema();
Json check_schema();
Json lesson_schema();

/// Every kind `stickslip schema` knows, in --help order.
const std::vector<std::string>& schema_kinds();
/// True for the kinds built in stickslip-video.so.
bool drawn_kind(const std::string& kind);
/// The schema of a kind built here; nullopt for a drawn kind or an unknown one.
std::optional<Json> local_schema(const std::string& kind);

/// A user controller's name (user_controller_name_problem): 1 to 64 of a-z 0-9 -, not starting with -.
inline constexpr const char* kUserControllerNamePattern = "^[a-z0-9][a-z0-9-]{0,63}$";

/// The "controllers" object of a scenario or gain-set file: the registry's closed-loop
/// controllers and the user's plugin blocks.
Json closed_loop_controllers();
/// The "uncertainty" object of a map file and of a robust-tune file: one schema for both, with
/// the block's and its "samples"' descriptions.
Json uncertainty_schema(std::string_view what, std::string_view samples_what);

/// A controller's name in a list: one of the registry's closed-loop names, or a user controller's.
Json controller_name_schema(std::string_view what);

}  // namespace stickslip::schema
