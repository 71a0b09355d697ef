#pragma once
// Scenario -> scenario file: the inverse of load_scenario. Every field is written, so a
// written file reloads to the same Scenario (the fuzz target tests/fuzz/fuzz_scenario.cpp
// checks that for every file the loader accepts).
#include <nlohmann/json.hpp>

#include "sim/scenario.hpp"

namespace stickslip {

/// A scenario file's JSON (the format of docs/scenario-files.md), every key explicit. Gains named
/// by a gain-set file stay a reference to it (relative to the scenario file, as written),
/// and plugin paths stay as written; `self_contained` writes the gains out instead and plugin
/// paths absolute, so that the JSON loads from anywhere (Python's Scenario.to_dict).
nlohmann::ordered_json scenario_to_json(const Scenario& scenario, bool self_contained = false);

}  // namespace stickslip
