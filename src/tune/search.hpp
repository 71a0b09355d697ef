#pragma once
// Deterministic gain search with the same budget for every controller:
//   1. global: a Halton sequence over the log-scaled box of the controller's gains;
//   2. local: compass (coordinate pattern) search in log space from the best few
//      well-separated global points, halving the step on failure.
// Every gain is snapped to 3 significant digits before it is run, so the winner is exactly
// the number written to the scenario file. No randomness; threads change only the wall time.
// Under a robust objective (tune/robust.hpp) the same search minimises Evaluation::objective().
#include <functional>
#include <string>
#include <vector>

#include "tune/objective.hpp"

namespace stickslip::tune {

/// One searched gain, on a log10 scale between low and high (both > 0).
struct Parameter {
    std::string name;  ///< key in the scenario "controllers" block
    double low = 0.0;
    double high = 0.0;
    std::string unit;
};

/// The gains searched for a controller: those its registry entry gives a tune range, in schema
/// order. The others stay at their defaults (PID's N 20 1/s, the SMC boundary layer Phi 1 rad/s).
/// std::invalid_argument for a kind with none (open-loop).
std::vector<Parameter> search_space(ControllerKind kind);
/// The same from a base spec: a user controller's gains without a box of their own are
/// searched a decade either side of the base's value when it is > 0, and held otherwise.
std::vector<Parameter> search_space(const ControllerSpec& base);

/// The controller with these gains (one value per search_space entry), other fields default.
ControllerSpec make_spec(ControllerKind kind, const std::vector<double>& values);
/// The base spec (its law, its held gains) with these searched gains.
ControllerSpec make_spec(const ControllerSpec& base, const std::vector<double>& values);

/// The searched gains of a spec, in search_space order.
std::vector<double> spec_values(const ControllerSpec& spec);

/// v rounded to 3 significant digits (the nearest double to that decimal); v > 0.
double snap3(double v);

/// Radical inverse of index in base (the Halton coordinate), in [0, 1).
double radical_inverse(unsigned long index, unsigned base);

struct Progress {
    ControllerKind kind;
    int evaluations = 0;  ///< distinct gain sets scored so far
    int budget = 0;
    double best = 0.0;    ///< best objective so far (the robust one under a robust objective)
    const char* phase = "";
};

struct SearchOptions {
    int budget = 2400;            ///< distinct gain sets scored per controller (each runs every scenario)
    double global_share = 0.5;    ///< share of the budget for the Halton phase
    int starts = 3;               ///< local refinements, from the best well-separated global points
    double min_separation = 0.15; ///< between starts: Chebyshev distance in log space / range
    double initial_step = 0.125;  ///< local step, as a share of each log10 range
    double min_step_decades = 0.01; ///< local search stops below this step, decades
    int threads = 2;
    ObjectiveWeights weights;
    /// The robust objective (tune/robust.hpp): each gain set also runs its samples and the search
    /// minimises their statistic; nullptr: the nominal objective.
    const RobustObjective* robust = nullptr;
    std::function<void(const Progress&)> progress;  ///< called after each batch
};

struct SearchResult {
    ControllerKind kind = ControllerKind::Pid;
    std::vector<Parameter> space;
    std::vector<double> best_values;  ///< in space order
    Evaluation best;
    int evaluations = 0;         ///< distinct gain sets scored
    int global_evaluations = 0;
    int local_evaluations = 0;
    /// How forgiving the controller is to tune: of the global (Halton) samples, how many
    /// suppress stick-slip in each scenario (in scenario order) and in all of them at once.
    std::vector<int> global_suppressed;
    int global_suppressed_all = 0;
};

/// Searches the gains of one controller on the scenarios (all closed loop).
SearchResult search_gains(ControllerKind kind, const std::vector<Scenario>& scenarios, const SearchOptions& options);
/// The same from a base spec (a user controller: its law and the gains it holds).
SearchResult search_gains(const ControllerSpec& base, const std::vector<Scenario>& scenarios,
                          const SearchOptions& options);

}  // namespace stickslip::tune
