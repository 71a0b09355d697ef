#pragma once
// Stick-slip map files (docs/model.md §7): a base scenario, the controllers, one or two axes over
// scenario keys or `gain_scale`, optional marked points. Loading validates everything,
// including the scenario of every cell, so a bad map costs nothing (exit code 2).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "map/map_uncertainty.hpp"
#include "sim/scenario.hpp"

namespace stickslip::map {

/// The axis key that scales every gain of a controller instead of a scenario value.
inline constexpr const char* kGainScale = "gain_scale";

namespace map_limits {
inline constexpr int max_axis_count = 1000;   ///< points on one axis
inline constexpr long max_runs = 200'000;     ///< cells x controllers (every cell's scenario is built and checked at load)
inline constexpr std::size_t max_marks = 32;
inline constexpr std::size_t max_axes = 2;
inline constexpr std::size_t max_controllers = 16;
inline constexpr std::size_t max_title_length = 120;
inline constexpr std::size_t max_label_length = 64;   ///< a mark's label
inline constexpr std::size_t max_path_length = 4096;  ///< the scenario and gain-set paths, the editors' "$schema"
}  // namespace map_limits

struct Axis {
    std::string key;              ///< "drive.omega_ref", "plant.W_ob", ..., or "gain_scale"
    double from = 0.0, to = 0.0;
    int count = 0;
    bool log = false;             ///< log spacing (values rounded to 6 significant digits)
    std::vector<double> values;   ///< the grid, from `from` to `to`
    double base = 1.0;            ///< the base scenario's value (1 for gain_scale): the design point
    std::string unit;             ///< SI unit of the key ("" for dimensionless)
    std::string label;            ///< display name, e.g. "ω_ref" (with _ subscripts)
};

/// A point drawn on the map, e.g. the paper's operating points.
struct Mark {
    std::string label;
    std::vector<double> at;  ///< one value per axis
};

struct MapSpec {
    std::filesystem::path file;           ///< the map file
    std::string name;                     ///< file stem: names the outputs and the Slurm job
    std::string title;
    std::filesystem::path scenario_file;  ///< resolved against the map file
    Scenario base;
    std::vector<ControllerSpec> controllers;  ///< in the map's order, with the gains of "gains" or the base scenario
    std::vector<Axis> axes;               ///< one or two; the first varies slowest
    std::vector<Mark> marks;
    std::vector<Scenario> cells;          ///< one scenario per cell (gain_scale applied at run time)
    std::uint64_t hash = 0;               ///< FNV-1a of the map, scenario and gain-set files' bytes
    /// An uncertain plant (docs/maps.md): every run then adds its samples; nullopt: none.
    std::optional<Uncertainty> uncertainty;
    std::string scenario_text;            ///< the base scenario file's text: a sample's scenario is built from it
    /// Keep every sample's verdict (EnsembleCounts::sample_verdicts): a report's envelope map, whose
    /// claims compare the controllers sample by sample. Off, a map keeps only the counts.
    bool keep_sample_verdicts = false;

    std::size_t cell_count() const { return cells.size(); }
    /// Runs: one per cell and controller; job j is cell j / controllers, controller j % controllers.
    std::size_t run_count() const { return cells.size() * controllers.size(); }
    /// Grid indices of a cell, one per axis.
    std::vector<int> cell_indices(std::size_t cell) const;
    /// The axis values of a cell, one per axis.
    std::vector<double> cell_values(std::size_t cell) const;
    /// 1 unless an axis is gain_scale.
    double gain_scale(std::size_t cell) const;
};

/// Keys a map axis may name (besides gain_scale), for messages and suggestions.
const std::vector<std::string>& axis_keys();

/// A key's display label ("μ_{sb}" for plant.mu_sb, with _{} subscripts), or the key itself.
std::string key_label(const std::string& key);

/// A key's value in a scenario (of axis_keys(), in its unit); NaN for another key or one the
/// scenario lacks (an axial key without a bit that cuts rock).
double key_value(const Scenario& scenario, const std::string& key);

/// An axis's "spacing" values, the default first ("linear", "log").
const std::vector<std::string>& axis_spacings();

/// Reads and validates a map file; InputError naming the file and JSON path of the problem.
MapSpec load_map(const std::filesystem::path& file);

/// The same for text in memory, as if it were the file `file` (its name and folder: the
/// scenario path is relative to it).
MapSpec parse_map(std::string_view text, const std::filesystem::path& file);

/// The text of a scenario file with the dotted keys set as a map's cell sets them (a schedule
/// scaled to end at the value; a speed in the unit the file gives it); gain_scale is not a key
/// here. The explorer builds a clicked cell's scenario with it. std::domain_error for a
/// schedule that ends at 0.
std::string scenario_with_keys(std::string_view scenario_text, const std::vector<std::pair<std::string, double>>& keys);

/// Every gain its registry entry marks `scaled`, times `factor` (the paper's: K_p, K_i, K_d,
/// lambda, epsilon, eta; not the boundary layer Phi nor the derivative filter N).
ControllerSpec scale_gains(const ControllerSpec& spec, double factor);

/// The i-th of `count` grid values from `from` to `to` (log: rounded to 6 significant digits).
double grid_value(double from, double to, int count, bool log, int i);

}  // namespace stickslip::map
