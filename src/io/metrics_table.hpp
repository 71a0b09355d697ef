#pragma once
// The plain-text metrics table printed by `simulate` (one row per controller).
#include <string>
#include <vector>

#include "sim/simulate.hpp"

namespace stickslip {

std::string metrics_table(const Scenario& scenario, const std::vector<RunResult>& runs);

}  // namespace stickslip
