#pragma once
// What `stickslip tune` prints and writes: the winners as a scenario "controllers" block,
// and a plain-text table of each winner's objective terms per scenario.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tune/search.hpp"

namespace stickslip::tune {

/// {"controllers": {"pid": {...}, ...}} in the scenario file format (gains in the file's keys).
nlohmann::ordered_json controllers_snippet(const std::vector<SearchResult>& results);

/// The gains, evaluation counts and objective terms (total and per scenario) of each winner.
std::string results_text(const std::vector<SearchResult>& results);

}  // namespace stickslip::tune
