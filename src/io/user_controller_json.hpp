#pragma once
// A user controller's block in a scenario or gain-set file:
//   "my-law": {"plugin": "law.so", "sample_rate_hz": 100, "gains": {"K_p": 1200, ...}}
// The name is the user's; the plugin path is relative to the file that names it. A gain is
// a number, or {"value": v, "scaled": false, "tune": [low, high]} to keep a map's gain_scale
// off it or give `stickslip tune` its own box (without one, tune searches a decade either
// side of a positive value and holds the others).
#include "io/json_reader.hpp"
#include "sim/scenario.hpp"

namespace stickslip {

/// True for a block that names a plugin (the loader then reads it here).
bool is_plugin_block(const json::Object& block);

/// Reads the block of user controller `name`. With `scenario` (its solver step, design data and
/// torque limit known) the rate is checked against the step and the plugin's create() is tried
/// with the gains, so that a refusal costs nothing; a gain-set file read on its own only loads
/// the plugin. InputError naming the file and JSON path: a bad name, a missing file, a missing
/// symbol, another ABI version, a rate that does not fit the step, the plugin's own message.
ControllerSpec read_plugin_controller(json::Object& block, const std::string& name, const Scenario* scenario);

/// The block as read_plugin_controller reads it back: "plugin" as written, or with
/// `absolute_path` the plugin's absolute path (for a file written elsewhere, e.g. by tune).
json::Json plugin_controller_to_json(const ControllerSpec& spec, bool absolute_path = false);

}  // namespace stickslip
