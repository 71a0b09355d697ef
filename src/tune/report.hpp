#pragma once
// What `stickslip tune` prints and writes: the winners as a gain-set file (the scenario
// "controllers" format), and a plain-text table of each winner's objective terms per scenario.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tune/robust.hpp"
#include "tune/search.hpp"

namespace stickslip::tune {

/// A gain-set file (load_gain_set reads it): {"description", "tuned_on": [scenario names],
/// "budget", "controllers": {"pid": {...}, ...}} with the gains in the scenario file's keys.
/// Under a robust objective also "objective" before "controllers": {"kind": "robust",
/// "statistic", "uncertainty" (as the robust-tune file gives it, with its generator), "cost":
/// {"pid": {"robust", "nominal"}, ...}}, so the file says what robustness cost.
nlohmann::ordered_json gain_set_json(const std::vector<SearchResult>& results, const std::vector<Scenario>& scenarios,
                                     int budget, const RobustObjective* robust = nullptr);

/// The gains, evaluation counts and objective terms (total and per scenario) of each winner;
/// under a robust objective also its robust value beside the nominal cost and its samples.
std::string results_text(const std::vector<SearchResult>& results, const RobustObjective* robust = nullptr);

}  // namespace stickslip::tune
