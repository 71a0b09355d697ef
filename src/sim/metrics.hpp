#pragma once
// SPEC §6 metrics from uniformly sampled true states.
#include <optional>
#include <vector>

#include "sim/simulate.hpp"

namespace stickslip {

/// Signals sampled every dt_s from t = 0 (sample i at t = i dt).
struct MetricSeries {
    double dt_s = 0.0;
    std::vector<double> omega_b;      ///< true bit speed, rad/s
    std::vector<double> top_torque;   ///< applied T_m, N m
    std::vector<double> omega_b_hat;  ///< observer bit speed, rad/s
};

/// `reference`: the target speed; nullopt for open loop (the window's mean bit speed is
/// used instead). `window_samples`: how many trailing samples form the window W.
Metrics compute_metrics(const MetricSeries& series, std::optional<double> reference,
                        std::size_t window_samples, double stick_band);

}  // namespace stickslip
