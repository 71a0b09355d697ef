#pragma once
// The stick-slip limit cycle of an open-loop trace: C1's measurements.
#include <optional>

#include "paper/claims.hpp"
#include "sim/simulate.hpp"

namespace stickslip::paper {

struct LimitCycle {
    double window_s = 0.0;                 ///< span actually analysed, s
    int stick_entries = 0;                 ///< slip -> stick transitions inside the window
    std::optional<double> period_s;        ///< mean interval between stick entries (>= 2 entries), s
    std::optional<double> period_spread;   ///< max |interval - mean| / mean (>= 3 entries), -
    double stick_share = 0.0;              ///< share of window samples with the bit stuck, -
    double bit_mean = 0.0, bit_peak = 0.0; ///< omega_b over the window, rad/s
    double top_mean = 0.0;                 ///< omega_r mean over the window, rad/s
    double top_swing = 0.0;                ///< (max - min) / (2 mean) of omega_r, -
    int top_cycles = 0;                    ///< upward crossings of omega_r (with hysteresis)
    std::optional<double> top_period_s;    ///< mean interval between them (>= 2 crossings), s
    std::optional<double> top_period_spread;  ///< max |interval - mean| / mean (>= 3 crossings), -
};

/// Measures the limit cycle in the trace's last window_s (all of a shorter trace).
/// An empty trace gives a zero LimitCycle.
LimitCycle analyse_limit_cycle(const Trace& trace, double window_s = rules::window_s);

}  // namespace stickslip::paper
