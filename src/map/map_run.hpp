#pragma once
// Running a map: one 60-s run from rest per cell and controller on the shared runner, and
// the envelope figures of docs/model.md §7 read off the grid.
#include <optional>
#include <string>
#include <vector>

#include "map/map_spec.hpp"
#include "run/runner.hpp"
#include "sim/metrics.hpp"
#include "sim/simulate.hpp"

namespace stickslip::map {

/// One run of the map: its metrics, or the time it diverged (a result, not a failure; a plugin
/// that refuses the cell's gains is recorded the same way, at t = 0, with its message), or the
/// time its controller's code failed (a plugin's step returning non-zero or crashing in its
/// code, a non-finite torque, a Python law raising): that cell failed, the map goes on.
/// The samples of one cell and controller under an uncertain plant (docs/maps.md). A sample
/// that diverged or whose controller failed has no verdict: it counts as neither.
struct EnsembleCounts {
    int samples = 0;     ///< drawn
    int stick_slip = 0;  ///< whose verdict (vibration_of, sim/metrics.hpp) is stick-slip
    int torsional = 0;   ///< whose verdict is torsional oscillation
    int bit_bounce = 0;  ///< a bit that cuts rock: whose axial verdict (axial_vibration_of) is bit bounce
    bool coupled = false;  ///< the map's bit cuts rock: bit_bounce is counted
    int diverged = 0;
    int failed = 0;
    std::string first_failure;  ///< "sample I: MESSAGE" of the first failed sample, or ""
    /// With MapSpec::keep_sample_verdicts: sample s's verdict (nullopt: diverged or failed),
    /// one per sample; else empty.
    std::vector<std::optional<Vibration>> sample_verdicts;

    int verdicts() const { return samples - diverged - failed; }
    /// stick_slip / verdicts, NaN without a verdict.
    double p_stick_slip() const;
};

/// The robust envelope's rule (docs/maps.md): P(stick-slip) at most 5 % and the upper end of
/// its 95 % Wilson interval below 10 % (so at least 35 samples with a verdict).
inline constexpr double kRobustShare = 0.05, kRobustUpper = 0.10;
bool robust(const EnsembleCounts& c);
/// The fewest samples with a verdict a robust cell needs: none in stick-slip has its upper
/// end 3.84 / (N + 3.84), below 10 % from N = 35.
int robust_min_samples();

struct RunOutcome {
    std::optional<Metrics> metrics;       ///< nullopt when the run diverged or failed
    std::optional<double> diverged_at_s;  ///< s
    std::optional<double> failed_at_s;    ///< s
    std::string error;                    ///< the divergence's or the failure's message
    std::optional<EnsembleCounts> ensemble;  ///< under an uncertain plant: its samples

    /// Stick-slip free: metrics exist and are suppressed.
    bool suppressed() const { return metrics && metrics->suppressed; }
    bool failed() const { return failed_at_s.has_value(); }
};

/// Runs jobs [first, end) of the map (job j: cell j / controllers, controller j % controllers),
/// in job order for any thread count.
std::vector<RunOutcome> run_map(const MapSpec& spec, std::size_t first, std::size_t end, const run::Options& options);

/// The run of one job, exactly `simulate` on the cell's scenario with the (scaled) gains; under
/// an uncertain plant, then each sample's plant with the same controller and observer.
RunOutcome run_job(const MapSpec& spec, std::size_t job);

/// Sample `sample` of `cell` (spec.uncertainty set): the cell's scenario with the drawn plant
/// keys, read by the scenario loader, its design (observer, controllers) the nominal cell's.
Scenario sample_scenario(const MapSpec& spec, std::size_t cell, std::size_t sample);

/// The failed runs among jobs [first, first + runs.size()) of the map, in job order, one line
/// each: "drive.omega_ref = 6, plant.W_ob = 97533: MESSAGE" (the message names the
/// controller and the time); a run with failed samples gets a line too ("CONTROLLER: N of S
/// samples failed; sample I: MESSAGE").
std::vector<std::string> failed_run_lines(const MapSpec& spec, const std::vector<RunOutcome>& runs, std::size_t first = 0);

/// What stderr says of those failed runs ("" when none): "WHAT: N of M runs failed (...); the
/// other runs are complete:" and at most `max_lines` of failed_run_lines, indented.
std::string failed_runs_report(const std::string& what, const MapSpec& spec, const std::vector<RunOutcome>& runs,
                               std::size_t first = 0, std::size_t max_lines = 20);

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
    std::size_t failed_runs = 0;       ///< cells whose run failed (not suppressed, not in the reach)
    std::optional<std::size_t> robust_cells;  ///< under an uncertain plant: cells in the robust envelope
    std::vector<AxisReach> robust_reach;      ///< under an uncertain plant: `reach` of the robust envelope
};

/// The envelope of controller `c` (index into spec.controllers); `runs` holds every job.
Envelope envelope(const MapSpec& spec, const std::vector<RunOutcome>& runs, std::size_t c);

/// Index of the axis with this key, or -1.
int find_axis(const MapSpec& spec, const std::string& key);

}  // namespace stickslip::map
