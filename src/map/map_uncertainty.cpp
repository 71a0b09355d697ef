#include "map/map_uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "base/input_error.hpp"
#include "base/names.hpp"
#include "io/scenario_json.hpp"
#include "map/map_spec.hpp"

namespace stickslip::map {
namespace {

using json::Object;
using json::Range;

std::string joined_names(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

/// Share of a standard normal between a and b (either may be infinite).
double normal_share(double a, double b) {
    const auto cdf = [](double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); };
    return cdf(b) - cdf(a);
}

/// The plant keys of the axis table: the samples perturb the plant only.
std::vector<std::string> plant_keys() {
    std::vector<std::string> keys;
    for (const std::string& k : axis_keys())
        if (k.rfind("plant.", 0) == 0) keys.push_back(k);
    return keys;
}

UncertainParameter read_parameter(Object o, const std::string& key) {
    UncertainParameter p;
    p.key = key;
    const std::string dist = o.string("dist", 16);
    const std::vector<std::string>& names = distribution_names();
    const auto it = std::find(names.begin(), names.end(), dist);
    if (it == names.end()) {
        std::string what = "unknown distribution '" + dist + "'";
        if (const auto near = nearest_name(dist, names)) what += "; did you mean '" + *near + "'?";
        o.fail("dist", what, "one of: " + joined_names(names));
    }
    p.dist = static_cast<Distribution>(it - names.begin());
    const Range any = Range::any("the key's unit");
    switch (p.dist) {
        case Distribution::Uniform:
            o.allow_only({"dist", "low", "high"});
            p.low = o.number("low", any);
            p.high = o.number("high", any);
            break;
        case Distribution::Normal:
            o.allow_only({"dist", "mean", "sd", "low", "high"});
            p.mean = o.number("mean", any);
            p.sd = o.number("sd", Range::positive("the key's unit"));
            p.low = o.number("low", any);
            p.high = o.number("high", any);
            break;
        case Distribution::Lognormal:
            o.allow_only({"dist", "median", "sigma_log", "low", "high"});
            p.median = o.number("median", Range::positive("the key's unit"));
            p.sigma_log = o.number("sigma_log", Range::positive(""));
            p.low = o.optional_number("low", Range::positive("the key's unit")).value_or(0.0);  // 0: none
            p.high = o.optional_number("high", Range::positive("the key's unit")).value_or(p.high);
            break;
    }
    if (!(p.low < p.high))
        o.fail("high", "the bounds " + shortest_number(p.low) + " to " + shortest_number(p.high) + " are empty or reversed",
               "high greater than low");
    double kept = 1.0;
    if (p.dist == Distribution::Normal) kept = normal_share((p.low - p.mean) / p.sd, (p.high - p.mean) / p.sd);
    if (p.dist == Distribution::Lognormal)
        kept = normal_share(std::log(p.low / p.median) / p.sigma_log, std::log(p.high / p.median) / p.sigma_log);
    if (!(kept >= uncertainty_limits::min_kept_share))
        o.fail("high", "the bounds keep a share " + shortest_number(kept) + " of the distribution",
               "bounds that keep at least " + shortest_number(uncertainty_limits::min_kept_share) + " of it");
    o.finish();
    return p;
}

}  // namespace

const std::vector<std::string>& distribution_names() {
    static const std::vector<std::string> names = {"uniform", "normal", "lognormal"};
    return names;
}

double max_normal_draw() { return std::sqrt(-2.0 * std::log(0x1p-53)); }

std::pair<double, double> support(const UncertainParameter& p) {
    if (p.dist != Distribution::Lognormal) return {p.low, p.high};
    const double spread = std::exp(p.sigma_log * max_normal_draw());
    return {std::max(p.low, p.median / spread), std::min(p.high, p.median * spread)};
}

Uncertainty read_uncertainty(Object o, const std::vector<std::string>& axis_keys_in_use, const std::string& scenario_text,
                             const std::filesystem::path& scenario_file) {
    return read_uncertainty(std::move(o), axis_keys_in_use, {ScenarioSource{scenario_text, scenario_file}});
}

Uncertainty read_uncertainty(Object o, const std::vector<std::string>& axis_keys_in_use,
                             const std::vector<ScenarioSource>& scenarios) {
    o.allow_only({"samples", "seed", "parameters"});
    Uncertainty u;
    u.samples = static_cast<int>(o.integer("samples", 1, uncertainty_limits::max_samples, "samples"));
    u.seed = static_cast<std::uint64_t>(o.integer("seed", 0, (std::int64_t{1} << 53) - 1));
    Object params = o.object("parameters");
    const std::vector<std::string> keys = params.keys();
    if (keys.empty()) o.fail("parameters", "no parameters", "one or more plant keys, each with a distribution");
    if (keys.size() > uncertainty_limits::max_parameters)
        o.fail("parameters", std::to_string(keys.size()) + " parameters",
               "at most " + std::to_string(uncertainty_limits::max_parameters));
    const std::vector<std::string> known = plant_keys();
    for (const std::string& key : keys) {
        if (std::find(known.begin(), known.end(), key) == known.end()) {
            const std::vector<std::string>& all = axis_keys();
            if (std::find(all.begin(), all.end(), key) != all.end())
                params.fail(key, "'" + key + "' is not a plant key: the samples perturb the plant only",
                            "one of: " + joined_names(known));
            std::string what = "unknown key '" + key + "'";
            if (const auto near = nearest_name(key, known)) what += "; did you mean '" + *near + "'?";
            params.fail(key, what, "one of: " + joined_names(known));
        }
        if (std::find(axis_keys_in_use.begin(), axis_keys_in_use.end(), key) != axis_keys_in_use.end())
            params.fail(key, "'" + key + "' is also an axis of the map", "a key no axis varies");
        UncertainParameter p = read_parameter(params.object(key), key);
        // Every draw must make a valid scenario: the loader itself judges both ends.
        const auto [lowest, highest] = support(p);
        for (const ScenarioSource& base : scenarios) {
            for (const double end : {lowest, highest}) {
                try {
                    parse_scenario(scenario_with_keys(base.text, {{key, end}}), base.file.string(),
                                   {.warnings = false, .announce_plugins = false});
                } catch (const InputError& e) {
                    params.fail(key, "its draws reach " + shortest_number(end) + ", where the scenario is invalid: " + e.what(),
                                "a distribution inside the key's allowed range");
                } catch (const std::domain_error& e) {
                    params.fail(key, e.what(), "a key the base scenario sets as a number");
                }
            }
        }
        u.parameters.push_back(std::move(p));
    }
    params.finish();
    o.finish();
    return u;
}

Interval wilson_interval(int k, int n) {
    if (n <= 0) return {};
    constexpr double z = 1.959963984540054;  // the standard normal's 97.5 % quantile
    const double p = static_cast<double>(k) / n, z2n = z * z / n;
    const double centre = (p + z2n / 2.0) / (1.0 + z2n);
    const double half = z / (1.0 + z2n) * std::sqrt(p * (1.0 - p) / n + z2n / (4.0 * n));
    return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

nlohmann::ordered_json uncertainty_to_json(const Uncertainty& u) {
    nlohmann::ordered_json j;
    j["samples"] = u.samples;
    j["seed"] = u.seed;
    j["generator"] = "Philox4x32-10 (Random123), counter (cell, sample, parameter, attempt); normal by Box-Muller; "
                     "truncation by rejection";
    j["interval"] = "95 % Wilson score";
    nlohmann::ordered_json params = nlohmann::ordered_json::object();
    for (const UncertainParameter& p : u.parameters) {
        nlohmann::ordered_json pj;
        pj["dist"] = distribution_names()[static_cast<std::size_t>(p.dist)];
        if (p.dist == Distribution::Normal) {
            pj["mean"] = p.mean;
            pj["sd"] = p.sd;
        }
        if (p.dist == Distribution::Lognormal) {
            pj["median"] = p.median;
            pj["sigma_log"] = p.sigma_log;
        }
        if (std::isfinite(p.low) && !(p.dist == Distribution::Lognormal && p.low == 0.0)) pj["low"] = p.low;
        if (std::isfinite(p.high)) pj["high"] = p.high;
        params[p.key] = pj;
    }
    j["parameters"] = params;
    return j;
}

}  // namespace stickslip::map
