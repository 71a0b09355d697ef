#pragma once
// The gain-search objective: one number for "how well does this gain set drill" over a set
// of closed-loop scenarios. The same objective scores every controller; it knows nothing
// of the paper's claims. Weights and their reasons: docs/results.md, "Objective".
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario.hpp"
#include "sim/simulate.hpp"

namespace stickslip::tune {

/// Weights of the objective. A term of 1 is "as bad as taking 20 s longer to settle".
struct ObjectiveWeights {
    double stick_slip_present = 10.0;  ///< added when a scenario is not suppressed (ssi >= 0.05), -
    double ssi = 10.0;                 ///< per unit of ssi (ssi capped at ssi_cap), -
    double ssi_cap = 2.0;              ///< ssi above this counts as this (NaN: a bit that never turns), -
    double settling_scale_s = 20.0;    ///< settling time is divided by this; "never" counts as the run length, s
    double overshoot_scale_pct = 100.0;///< overshoot is divided by this, %
    double p2p = 1.0;                  ///< per unit of p2p / omega_ref, -
    double itae_scale_s2 = 200.0;      ///< ITAE is divided by omega_ref times this (20 s of full error), s²
    double torque_limit_Nm = 30000.0;  ///< peak |T_m| above this is penalised (2.5 x the 12 kN m rating), N m
    double torque = 20.0;              ///< per unit of (peak |T_m| / torque_limit - 1) above the limit, -
    double diverged = 1000.0;          ///< a run that blew up scores this for its scenario, -
};

/// The terms of one scenario's score, or their sums over scenarios. Each is >= 0.
struct ObjectiveTerms {
    double stick_slip = 0.0;
    double settling = 0.0;
    double overshoot = 0.0;
    double p2p = 0.0;
    double itae = 0.0;
    double torque = 0.0;
    double diverged = 0.0;

    double total() const { return stick_slip + settling + overshoot + p2p + itae + torque + diverged; }
    ObjectiveTerms& operator+=(const ObjectiveTerms& o);
};

/// One scenario's part of an evaluation.
struct ScenarioScore {
    std::string scenario;           ///< Scenario::name
    std::optional<Metrics> metrics; ///< nullopt when the run diverged
    std::string error;              ///< the divergence message, if any
    ObjectiveTerms terms;
};

struct RobustObjective;  // tune/robust.hpp

/// A gain set scored on the samples of a robust objective (tune/robust.hpp).
struct RobustScore {
    std::vector<double> sample_costs;  ///< per sample: its terms summed over the scenarios, total()
    std::vector<int> suppressed;       ///< per scenario: samples that suppress stick-slip
    std::vector<int> diverged;         ///< per scenario: samples that blew up (or a plugin refused)
    double value = 0.0;                ///< the statistic of sample_costs
};

/// A gain set scored on every scenario.
struct Evaluation {
    ControllerSpec spec;
    ObjectiveTerms terms;               ///< summed over scenarios (the nominal plant)
    std::vector<ScenarioScore> scenarios;
    std::optional<RobustScore> robust;  ///< under a robust objective
    /// The nominal cost: the terms summed over the scenarios.
    double total() const { return terms.total(); }
    /// What the search minimises: the robust value under a robust objective, else total().
    double objective() const { return robust ? robust->value : total(); }
};

/// The terms for one run's metrics on a scenario (not for a diverged run).
ObjectiveTerms score_metrics(const Metrics& m, const Scenario& scenario, const ObjectiveWeights& w = {});

/// The terms for a run that diverged.
ObjectiveTerms score_diverged(const ObjectiveWeights& w = {});

/// Runs the gain set on every scenario (serially, metrics only) and scores it.
Evaluation evaluate(const ControllerSpec& spec, const std::vector<Scenario>& scenarios,
                    const ObjectiveWeights& w = {});

/// Several gain sets on every scenario over `threads` worker threads. Each (gain set,
/// scenario) run is independent and deterministic, so the result does not depend on threads.
/// With `robust`, each gain set also runs every sample's scenarios (the same samples for every
/// gain set); the samples of the built-in laws in SIMD lanes unless `lanes` is false (the
/// same bytes: sim/batch/lanes.hpp), the others one by one.
std::vector<Evaluation> evaluate_all(const std::vector<ControllerSpec>& specs, const std::vector<Scenario>& scenarios,
                                     int threads, const ObjectiveWeights& w = {}, const RobustObjective* robust = nullptr,
                                     bool lanes = true);

/// Multi-line description of the objective (for --help and docs).
std::string describe_objective(const ObjectiveWeights& w = {});

}  // namespace stickslip::tune
