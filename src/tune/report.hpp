#pragma once
// What `stickslip tune` prints and writes: the winners as a gain-set file (the scenario
// "controllers" format), and a plain-text table of each winner's objective terms per scenario.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tune/search.hpp"

namespace stickslip::tune {

/// A gain-set file (load_gain_set reads it): {"description", "tuned_on": [scenario names],
/// "budget", "controllers": {"pid": {...}, ...}} with the gains in the scenario file's keys.
nlohmann::ordered_json gain_set_json(const std::vector<SearchResult>& results, const std::vector<Scenario>& scenarios,
                                     int budget);

/// The gains, evaluation counts and objective terms (total and per scenario) of each winner.
std::string results_text(const std::vector<SearchResult>& results);

}  // namespace stickslip::tune
