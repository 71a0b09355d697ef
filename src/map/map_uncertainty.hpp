#pragma once
// A map under an uncertain plant (docs/maps.md): the map file's "uncertainty" names plant keys
// with a distribution each and a number of samples; every cell and controller then runs the
// nominal scenario and `samples` plants drawn from those distributions, with the controllers
// and the observer designed on the nominal one. The draws depend only on (seed, cell, sample,
// parameter): any thread count or shard cut gives the same bytes.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/json_reader.hpp"

namespace stickslip::map {

namespace uncertainty_limits {
inline constexpr int max_samples = 10'000;         ///< per cell: the interval is ±0.01 at most by then
inline constexpr std::size_t max_parameters = 16;
inline constexpr double min_kept_share = 1e-3;     ///< of a truncated distribution's mass, between its bounds
inline constexpr int max_attempts = 100'000;       ///< draws of one truncated value before it counts as failed
}  // namespace uncertainty_limits

enum class Distribution { Uniform, Normal, Lognormal };

/// One uncertain scenario key, its values absolute.
struct UncertainParameter {
    std::string key;  ///< a plant key as map axes name it, e.g. "plant.J_b"
    Distribution dist = Distribution::Uniform;
    double mean = 0.0, sd = 0.0;             ///< normal
    double median = 0.0, sigma_log = 0.0;    ///< lognormal: median exp(sigma_log z)
    /// uniform: its bounds; normal: the truncation (required); lognormal: the truncation, or
    /// -inf / +inf without one
    double low = -std::numeric_limits<double>::infinity(), high = std::numeric_limits<double>::infinity();
};

struct Uncertainty {
    int samples = 0;             ///< per cell
    std::uint64_t seed = 0;
    std::vector<UncertainParameter> parameters;  ///< in the file's order (the parameter index of a draw)
};

/// "uniform", "normal", "lognormal" (Distribution's order).
const std::vector<std::string>& distribution_names();

/// |z| of a Box–Muller normal from 53-bit uniforms never exceeds sqrt(-2 ln 2^-53) = 8.5716.
double max_normal_draw();

/// [lowest, highest] value a parameter's draws can take: what the scenario loader is asked
/// to accept when the map is read.
std::pair<double, double> support(const UncertainParameter& p);

/// The map file's "uncertainty" object, checked: keys (plant keys of the axis table, none an
/// axis), distributions, bounds, and the base scenario loaded at both ends of each support.
/// InputError with the file and JSON path.
Uncertainty read_uncertainty(json::Object o, const std::vector<std::string>& axis_keys_in_use,
                             const std::string& scenario_text, const std::filesystem::path& scenario_file);

/// A scenario file's text and path, which every draw must leave valid.
struct ScenarioSource {
    std::string text;
    std::filesystem::path file;
};
/// The same with several base scenarios (a tune's): each is loaded at both ends of each support.
Uncertainty read_uncertainty(json::Object o, const std::vector<std::string>& axis_keys_in_use,
                             const std::vector<ScenarioSource>& scenarios);

/// The value of `parameter` in `sample` of `cell`: Philox4x32-10 (Random123) keyed by the seed,
/// its counter (cell, sample, parameter, attempt). std::runtime_error when a truncated draw
/// misses its bounds max_attempts times (the read refuses bounds that keep so little).
double draw(const Uncertainty& u, std::size_t cell, std::size_t sample, std::size_t parameter);

/// The 95 % Wilson score interval of k successes in n trials; [0, 1] for n = 0.
struct Interval {
    double low = 0.0, high = 1.0;
};
Interval wilson_interval(int k, int n);

/// The "uncertainty" block of map.json: samples, seed, the generator, each parameter.
nlohmann::ordered_json uncertainty_to_json(const Uncertainty& u);

}  // namespace stickslip::map
