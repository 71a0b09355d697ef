#pragma once
// The plain-text metrics table printed by `simulate` (one row per controller).
#include <string>
#include <vector>

#include "sim/simulate.hpp"

namespace stickslip {

std::string metrics_table(const Scenario& scenario, const std::vector<RunResult>& runs);

/// A warning when the scenario has no torque limit and a run asked the top drive for more than
/// kImplausibleTopDriveTorque_Nm (no top drive gives that), or when the limit held the drive
/// for a long time; "" otherwise. One line, no newline.
std::string torque_warning(const Scenario& scenario, const RunResult& run);

}  // namespace stickslip
