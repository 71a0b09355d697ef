#pragma once
// Metric regression rule of `stickslip check`: a run's docs/model.md §6 metrics (as metrics_to_json
// writes them) against the baseline's, each metric within its tolerance.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace stickslip::check {

/// How far a metric may move: |new - old| <= abs + rel * |old| (numpy's isclose rule).
/// Booleans and missing values (null: "never settled") must match exactly.
struct MetricTolerance {
    bool held = true;    ///< false: the metric is computed but not compared ("ignore")
    double abs = 1e-9;   ///< in the metric's own unit (rad/s, N m, s, ...)
    double rel = 1e-6;   ///< share of |old|, -
};

/// Tolerance per metric name; every name of metric_names() is present.
using MetricTolerances = std::map<std::string, MetricTolerance>;

/// The metric names, in metrics_to_json order ("ssi", "p2p_rad_s", ...).
const std::vector<std::string>& metric_names();

/// Every metric at the default tolerance (tight: the simulation is deterministic, so any
/// change of the model, the gains or the code shows; loosen per metric where wanted).
MetricTolerances default_tolerances();

/// One metric that moved beyond its tolerance (or could not be compared).
struct MetricChange {
    std::string name;
    std::string old_text;  ///< baseline value as shown ("0.01234", "null", "missing")
    std::string new_text;  ///< actual value as shown
    std::string detail;    ///< "+12.3 %, tolerance 1e-09 + 1e-06 x |old|" or why it could not compare
};

struct MetricComparison {
    std::vector<MetricChange> changes;  ///< empty: passed
    int compared = 0;                   ///< metrics held and compared
    int ignored = 0;                    ///< metrics marked "ignore"
    bool passed() const { return changes.empty(); }
    /// "ssi 0.0123 -> 0.0456 (...); itae ..." for the item line.
    std::string summary() const;
};

/// Compares the metric objects (metrics_to_json form); a held metric missing from the
/// baseline is a change (the baseline predates it).
MetricComparison compare_metrics(const nlohmann::ordered_json& actual, const nlohmann::ordered_json& expected,
                                 const MetricTolerances& tolerances);

/// A metric value for messages: enough digits that a change shows ("0.123457", "null").
std::string metric_text(const nlohmann::ordered_json& value);

}  // namespace stickslip::check
