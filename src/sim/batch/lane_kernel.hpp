#pragma once
// The lane kernel's entry points, dispatched at run time to the best SIMD target the CPU has.
#include "sim/batch/lane_host.hpp"

namespace stickslip::batch {

/// Integrates the batch's lanes over its steps (lane_kernel.cpp), asking the host for the
/// per-lane scalar work.
void run_lanes(LaneHost& host);

}  // namespace stickslip::batch
