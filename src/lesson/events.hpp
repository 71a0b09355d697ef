#pragma once
// Times of the events a lesson anchors to, read off a run: sticks and slips of the bit, the
// first time it reaches the speed reference, its peak speed, and tag bottom.
#include <optional>
#include <vector>

#include "lesson/lesson_spec.hpp"
#include "sim/scenario.hpp"
#include "sim/simulate.hpp"

namespace stickslip::lesson {

/// Every time `event` happens in the run, in order, s (Time: empty). Stick: the samples where
/// the bit becomes stuck (bit_stuck: |ω_b| below the stick band); slip: where a stuck bit moves again; reach_ref: the first sample
/// with ω_b >= ω_ref > 0; peak_bit_speed: the first sample of the highest ω_b; tag_bottom:
/// the first rise of the weight-on-bit schedule from zero.
std::vector<double> event_times(Event event, const Scenario& scenario, const Trace& trace);

/// The time `anchor` stands for in this run (event time plus offset), or nullopt when the
/// run has no such event (fewer sticks than n, never reaches ω_ref, no schedule).
std::optional<double> resolve(const Anchor& anchor, const Scenario& scenario, const Trace& trace);

/// "slip 2", "reach_ref", "stick 1 + 0.5 s": the anchor in words, for messages.
std::string describe(const Anchor& anchor);

}  // namespace stickslip::lesson
