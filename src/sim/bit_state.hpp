#pragma once
// What the bit is doing at each sample, in the words a driller uses: off bottom, stuck,
// slipping (the slip phase of a stick-slip cycle), or drilling (turning on bottom, no
// stick-slip). One rule for the lesson badge, the lessons' caption assertions and, through
// bit_stuck, the metrics' stick fraction and stick-slip verdict.
#include <cmath>
#include <vector>

#include "sim/scenario.hpp"
#include "sim/simulate.hpp"

namespace stickslip {

/// docs/model.md §6: the bit counts as stuck while |ω_b| is below the stick band (the
/// plant's D_v). The metrics' stick fraction and stick events count these samples.
inline bool bit_stuck(double omega_b, double stick_band) { return std::abs(omega_b) < stick_band; }

/// The friction law's weight on bit at time t, N: the scenario's schedule ("W_ob": [[t, N],
/// ...]), else the plant's constant W_ob. 0 is off bottom.
inline double friction_W_ob(const Scenario& sc, double t_s) {
    return sc.W_ob_schedule.empty() ? sc.plant.W_ob : sc.W_ob_schedule.at(t_s);
}

enum class BitState { OffBottom, Stick, Slip, Drilling };
/// "off_bottom", "stick", "slip", "drilling" (lesson files name them so).
const std::vector<std::string>& bit_state_names();
/// "OFF BOTTOM", "STICK", "SLIP", "DRILLING": the badge's label.
const char* bit_state_label(BitState s);

/// Every sample's state:
/// - off bottom: no weight on the bit (W_ob(t) = 0 for the friction law), or a bit that cuts
///   rock has left it (the trace's off_bottom column);
/// - stick: bit_stuck(ω_b, D_v);
/// - slip: moving between two sticks: the slip phase of a cycle; after the last stick too
///   when the run has stuck twice or more and its metrics say stick-slip (vibration_of), as
///   the end cuts its last slip short. Not when the bit turned steadily in between (2 s or
///   more within 10 % of ω_r): it drilled. A bit that breaks away from rest and never sticks
///   again is not slipping either: it has started to drill;
/// - drilling: otherwise (on bottom, turning: every on-bottom bit of the models cuts rock).
std::vector<BitState> bit_states(const Scenario& scenario, const RunResult& run);

}  // namespace stickslip
