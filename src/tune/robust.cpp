#include "tune/robust.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "base/input_error.hpp"
#include "base/input_file.hpp"
#include "base/names.hpp"
#include "io/json_reader.hpp"
#include "io/scenario_json.hpp"
#include "map/map_spec.hpp"

namespace stickslip::tune {
namespace {

using json::Object;

constexpr const char* kStatisticExpected = "\"mean\", or {\"quantile\": q} with 0 < q < 1";

Statistic read_statistic(Object& root) {
    const std::optional<json::Value> v = root.get("statistic");
    if (!v) return {};  // the default: the expected cost
    if (v->json().is_string()) {
        const std::string name = v->string(32);
        if (name != "mean") {
            std::string what = "unknown statistic '" + name + "'";
            if (name == "median") what += " (the median is {\"quantile\": 0.5})";
            v->fail(what, kStatisticExpected);
        }
        return {};
    }
    if (!v->json().is_object()) v->fail("expected " + std::string(kStatisticExpected) + ", found " + v->describe());
    Object o = v->object();
    o.allow_only({"quantile"});
    Statistic s;
    s.quantile = o.number("quantile", json::Range{"", 0.0, 1.0, true, true});
    o.finish();
    return s;
}

/// A drawn value is absolute: a key the scenarios set apart (the high-WOB scenario's W_ob)
/// would lose that difference in every sample.
void refuse_keys_that_differ(const map::Uncertainty& u, const std::vector<Scenario>& scenarios, const std::string& file) {
    for (const map::UncertainParameter& p : u.parameters) {
        const double first = map::key_value(scenarios.front(), p.key);
        for (const Scenario& s : scenarios) {
            const double v = map::key_value(s, p.key);
            if (v == first || (std::isnan(v) && std::isnan(first))) continue;
            json::fail_at(file, json::child_path("$.uncertainty.parameters", p.key),
                          "'" + p.key + "' differs among the scenarios (" + shortest_number(first) + " in '" +
                              scenarios.front().name + "', " + shortest_number(v) + " in '" + s.name +
                              "'); a drawn value is absolute and would replace both",
                          "a key every scenario sets alike (or tune on the scenarios that share it)");
        }
    }
}

std::vector<std::vector<Scenario>> build_samples(const map::Uncertainty& u, const std::vector<map::ScenarioSource>& bases,
                                                 const std::vector<Scenario>& scenarios, const std::string& file) {
    std::vector<std::shared_ptr<const Scenario>> designs;
    for (const Scenario& s : scenarios) designs.push_back(std::make_shared<const Scenario>(s));
    std::vector<std::vector<Scenario>> samples(static_cast<std::size_t>(u.samples));
    for (std::size_t i = 0; i < samples.size(); ++i) {
        std::vector<std::pair<std::string, double>> keys;
        for (std::size_t p = 0; p < u.parameters.size(); ++p)
            keys.emplace_back(u.parameters[p].key, map::draw(u, 0, i, p));
        for (std::size_t k = 0; k < bases.size(); ++k) {
            try {
                Scenario s = parse_scenario(map::scenario_with_keys(bases[k].text, keys), bases[k].file.string(),
                                            {.warnings = false, .announce_plugins = false});
                s.design = designs[k];
                samples[i].push_back(std::move(s));
            } catch (const std::exception& e) {  // keys valid one by one that clash together
                json::fail_at(file, "$.uncertainty", "sample " + std::to_string(i) + " of '" + scenarios[k].name +
                                                         "' is not a valid scenario: " + e.what(),
                              "draws that make valid scenarios together");
            }
        }
    }
    return samples;
}

/// The file's keys, after the document's own checks (size, syntax, a top-level object).
RobustObjective read_robust(const json::Document& doc, const std::vector<Scenario>& scenarios,
                            const std::vector<std::string>& scenario_files) {
    if (scenarios.empty() || scenarios.size() != scenario_files.size())
        throw std::invalid_argument("read_robust: one file per scenario");
    Object root = doc.root();
    root.optional_string("$schema", 4096);  // for editors (docs/schemas.md); ignored
    root.allow_only({"uncertainty", "statistic"});
    std::vector<map::ScenarioSource> bases;
    for (const std::string& f : scenario_files) bases.push_back({read_regular_file(f), f});
    RobustObjective r;
    r.uncertainty = map::read_uncertainty(
        root.require("uncertainty", "an object: \"samples\", \"seed\", \"parameters\" (as a map's)").object(), {}, bases);
    r.statistic = read_statistic(root);
    root.finish();
    refuse_keys_that_differ(r.uncertainty, scenarios, doc.file());
    r.samples = build_samples(r.uncertainty, bases, scenarios, doc.file());
    return r;
}

}  // namespace

RobustObjective parse_robust(std::string_view text, const std::filesystem::path& file,
                             const std::vector<Scenario>& scenarios, const std::vector<std::string>& scenario_files) {
    return read_robust(json::Document::parse(text, file.string()), scenarios, scenario_files);
}

RobustObjective load_robust(const std::filesystem::path& file, const std::vector<Scenario>& scenarios,
                            const std::vector<std::string>& scenario_files) {
    return read_robust(json::Document::load(file), scenarios, scenario_files);
}

double statistic_value(const Statistic& statistic, const std::vector<double>& costs) {
    if (costs.empty()) throw std::invalid_argument("statistic_value: no costs");
    const double n = static_cast<double>(costs.size());
    if (!statistic.quantile) {
        double sum = 0.0;
        for (const double c : costs) sum += c;  // sample order: the sum is reproducible
        return sum / n;
    }
    // The ⌈q n⌉-th smallest; q n within 1e-9 of a whole number counts as it (0.1 x 30 is 3).
    const double x = *statistic.quantile * n, whole = std::round(x);
    const double k = std::abs(x - whole) <= 1e-9 * n ? whole : std::ceil(x);
    const std::size_t at = static_cast<std::size_t>(std::clamp(k, 1.0, n)) - 1;
    std::vector<double> sorted = costs;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(at), sorted.end());
    return sorted[at];
}

std::string describe(const Statistic& statistic) {
    return statistic.quantile ? shortest_number(*statistic.quantile) + " quantile" : "mean";
}

nlohmann::ordered_json statistic_to_json(const Statistic& statistic) {
    if (!statistic.quantile) return "mean";
    return {{"quantile", *statistic.quantile}};
}

}  // namespace stickslip::tune
