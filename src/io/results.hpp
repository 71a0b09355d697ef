#pragma once
// Result files of `stickslip simulate` (and the report's data/): JSON and long-format CSV.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/simulate.hpp"

namespace stickslip {

/// docs/model.md §6 keys; non-finite values and a missing settling time are null.
nlohmann::ordered_json metrics_to_json(const Metrics& m);

/// {"gains": [K1..K4], "poles": [[re, im], ...]}
nlohmann::ordered_json observer_to_json(const ObserverDesign& d);

/// The gains the controller ran with (only the parts it uses).
nlohmann::ordered_json controller_gains_to_json(const ControllerSpec& spec);

/// A sampled controller's law: {"sample_rate_hz", and its provenance (a plugin: "plugin"
/// with the absolute path, "sha256")}.
nlohmann::ordered_json sampled_law_to_json(const SampledSource& source);

/// {"model": "two-mass"}, or for a string {"model": "string", "elements", "length_m", "depth_m"
/// (of each node), "design_model": the equivalent two-mass parameters (docs/model.md §8)}.
nlohmann::ordered_json plant_summary_json(const Scenario& scenario);

/// {"scenario", "omega_ref_rad_s", "plant", "results": [{"controller", "observer", "metrics",
/// "trace"?}]}; with_nodes adds a string run's per-node samples to its trace (one array per
/// sample: node_speed of nodes 0..N, element_twist and element_torque of elements 1..N).
nlohmann::ordered_json results_to_json(const Scenario& scenario, const std::vector<ControllerSpec>& specs,
                                       const std::vector<RunResult>& runs, bool with_trace, bool with_nodes = false);

/// Serialises JSON with numbers that read back exactly (shortest round-trip form).
std::string dump_json(const nlohmann::ordered_json& j);

/// One row per sample and controller: controller,t_s,omega_r,... (header included);
/// with_nodes appends a string run's omega_0..omega_N, twist_1..twist_N, torque_1..torque_N.
std::string results_to_csv(const std::vector<RunResult>& runs, bool with_nodes = false);

/// Shortest text that reads back as exactly `value` ("nan"/"inf" are not produced: callers
/// pass finite numbers).
std::string format_exact(double value);

}  // namespace stickslip
