#pragma once
// The robust objective of `stickslip tune --robust FILE` (docs/commands/tune.md): every gain
// set is scored on the nominal scenarios and on `samples` plants drawn from an uncertain plant
// (a map's "uncertainty" block: its parser and its draws, map/map_uncertainty.hpp), the same
// plants for every gain set (common random numbers). The objective is the mean or a stated
// quantile of the per-sample costs. The samples perturb the plant only: the controllers and the
// observer stay designed on the nominal scenario.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "map/map_uncertainty.hpp"
#include "sim/scenario.hpp"

namespace stickslip::tune {

/// What the per-sample costs are reduced to: their mean (the expected cost), or a quantile.
struct Statistic {
    std::optional<double> quantile;  ///< in (0, 1); nullopt: the mean
};

struct RobustObjective {
    map::Uncertainty uncertainty;
    Statistic statistic;
    /// samples[i][k]: scenario k with sample i's drawn plant keys, designed on scenario k. Sample
    /// i's values are those of a map's sample i in its first cell: draw(u, 0, i, parameter),
    /// the same for every scenario (one uncertain rig, several operating points).
    std::vector<std::vector<Scenario>> samples;
};

/// Reads a robust-tune file, {"uncertainty": {...}, "statistic": "mean" | {"quantile": q}},
/// for the tune's scenarios (loaded from scenario_files, in that order): the uncertainty as a
/// map's (plant keys, distributions, every scenario valid at both ends of each support), no
/// key whose value differs among the scenarios (a drawn value is absolute), and every sample's
/// scenarios built. InputError naming the file and the JSON path.
RobustObjective load_robust(const std::filesystem::path& file, const std::vector<Scenario>& scenarios,
                            const std::vector<std::string>& scenario_files);
/// The same for text in memory, as if it were the file `file`.
RobustObjective parse_robust(std::string_view text, const std::filesystem::path& file,
                             const std::vector<Scenario>& scenarios, const std::vector<std::string>& scenario_files);

/// The statistic of the costs (in sample order; not empty): the mean is their sum in sample
/// order over their number; the q-quantile is the ⌈q n⌉-th smallest (the inverse of the
/// empirical distribution, no interpolation: always one of the costs).
double statistic_value(const Statistic& statistic, const std::vector<double>& costs);

/// "mean" or "0.9 quantile".
std::string describe(const Statistic& statistic);
/// "mean" or {"quantile": 0.9}: as the robust-tune file gives it.
nlohmann::ordered_json statistic_to_json(const Statistic& statistic);

}  // namespace stickslip::tune
