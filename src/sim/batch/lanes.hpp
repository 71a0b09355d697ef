#pragma once
// Runs batched across SIMD lanes (issue 31): runs that share the plant type, the control law
// and the step count (the cells of a map, the samples of an ensemble) integrated together,
// one run per lane, with Highway's run-time dispatch: 8 lanes with AVX-512, 4 with AVX2, 2
// with SSE4, 1 without SIMD, from one binary.
//
// Every lane's metrics are bit-identical to `simulate` of the same scenario (metrics only, no
// trace): the kernel (lane_kernel.cpp) does the operations of Dynamics::rates, of the RK4 of
// sim/stepper.hpp and of portable_exp in the same order, stick and slip are masks, and a step
// in which a lane's bit switches between them is that lane's scalar HybridStepper step. The
// kernel keeps each lane's MetricAccumulator sums with add()'s operations; the lane's own
// accumulator finishes them. What is not batched (plugins, Python laws,
// the string and the coupled plants, the other controllers) runs through `simulate` as before.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sim/scenario.hpp"
#include "sim/simulate.hpp"

namespace stickslip::batch {

/// One run: `simulate(*scenario, *controller, {.keep_trace = false})`.
struct LaneRun {
    const Scenario* scenario = nullptr;
    const ControllerSpec* controller = nullptr;
};

/// What `simulate` gave: its metrics, or the SimulationError it threw (time and message).
struct LaneOutcome {
    std::optional<Metrics> metrics;
    std::optional<double> diverged_at_s;  ///< s
    std::string error;
};

/// True when a run can go in a lane: the two-mass plant with the Karnopp bit, a speed drive,
/// a built-in law of the paper (pid, smc, tf-smc, tf-smc-pid) and a trace rate simulate accepts.
bool batchable(const Scenario& scenario, const ControllerSpec& controller);

/// Two batchable runs that may share a batch: the same law (kind and form), step rate, step
/// count and metrics window. Plant, gains, speed and schedules may differ per lane.
bool same_batch(const LaneRun& a, const LaneRun& b);

/// Runs batchable runs of one batch (same_batch pairwise), lane_count() at a time; outcome i
/// is run i's, the bytes `simulate` gives.
std::vector<LaneOutcome> simulate_lanes(std::span<const LaneRun> runs);

/// Lanes per batch on this CPU (the dispatched target's doubles per vector).
std::size_t lane_count();
/// The dispatched target, e.g. "AVX3" (AVX-512), "AVX2", "SSE4", "EMU128" (no SIMD).
const char* lane_target();
/// The targets the kernel was compiled for that this CPU runs (Highway's target bits).
std::vector<std::int64_t> lane_targets();
/// A target's name ("AVX2").
const char* lane_target_name(std::int64_t target);
/// For tests: dispatch to `target` alone (one of lane_targets()); 0 goes back to the best.
void use_lane_target(std::int64_t target);

}  // namespace stickslip::batch
