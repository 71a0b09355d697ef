#pragma once
// Running a map: one 60-s run from rest per cell and controller on the shared runner, and
// the envelope figures of docs/model.md §7 read off the grid.
#include <optional>
#include <string>
#include <vector>

#include "map/map_spec.hpp"
#include "run/runner.hpp"
#include "sim/simulate.hpp"

namespace stickslip::map {

/// One run of the map: its metrics, or the time it diverged (a result, not a failure); a plugin
/// that refuses the cell's gains is recorded the same way, at t = 0, with its message.
struct RunOutcome {
    std::optional<Metrics> metrics;       ///< nullopt when the run diverged
    std::optional<double> diverged_at_s;  ///< s
    std::string error;                    ///< the divergence message

    /// Stick-slip free: metrics exist and are suppressed.
    bool suppressed() const { return metrics && metrics->suppressed; }
};

/// Runs jobs [first, end) of the map (job j: cell j / controllers, controller j % controllers),
/// in job order for any thread count.
std::vector<RunOutcome> run_map(const MapSpec& spec, std::size_t first, std::size_t end, const run::Options& options);

/// The run of one job, exactly `simulate` on the cell's scenario with the (scaled) gains.
RunOutcome run_job(const MapSpec& spec, std::size_t job);

/// How far from the design point an axis stays suppressed (grid values); nullopt when the
/// design cell itself is not.
struct AxisReach {
    std::optional<double> low, high;
};

/// docs/model.md §7 envelope figures of one controller.
struct Envelope {
    std::vector<int> design;        ///< grid index per axis nearest the base scenario's value
    std::vector<AxisReach> reach;   ///< per axis, along the line through the design cell
    double suppressed_fraction = 0.0;  ///< share of the grid's cells, -
};

/// The envelope of controller `c` (index into spec.controllers); `runs` holds every job.
Envelope envelope(const MapSpec& spec, const std::vector<RunOutcome>& runs, std::size_t c);

/// Index of the axis with this key, or -1.
int find_axis(const MapSpec& spec, const std::string& key);

}  // namespace stickslip::map
