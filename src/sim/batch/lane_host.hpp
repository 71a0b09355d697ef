#pragma once
// Between the lane kernel (lane_kernel.cpp, one copy per SIMD target) and the scalar side
// (lanes.cpp): the lanes' constants and state as arrays of one element per lane, and the
// per-lane scalar work: the initial state and the finished metrics (here), and what the kernel
// asks for (the values of a schedule at an instant, the divergence check's message, a step in
// which the bit switches between stick and slip).
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "sim/batch/lanes.hpp"
#include "sim/dynamics.hpp"

namespace stickslip::batch {

inline constexpr std::size_t kMaxLanes = 8;  // doubles in an AVX-512 vector, the widest target

/// The per-lane constants the kernel loads, one row each.
enum Constant : int {
    // the simulated plant (Dynamics::plant_ and its folded constants)
    kPlantC, kPlantK, kPlantCr, kPlantCb, kPlantInvJr, kPlantInvJb,
    kCoulomb, kDrop, kDecay, kBreakaway, kStickBand,  // the Stribeck curve at a constant W_ob
    // the observer's design model and its gains K1..K4
    kObsC, kObsK, kObsCr, kObsCb, kObsJr, kObsJb, kGain1, kGain2, kGain3, kGain4,
    // the top drive: torque limit (+inf for none), a constant reference
    kLimit, kRef, kRefRate,
    // the law's parts on the design plant: feedforward, sliding mode, PID
    kViscous, kSmcJr, kSmcC, kSmcK, kSmcCPlusCr, kLambda, kEpsilon, kEta, kBoundary,
    kKp, kKi, kKd, kN,
    kConstantCount
};

/// MetricAccumulator::Sums of each lane as doubles (counts and sample indices are whole
/// numbers, exact in a double; -1 for an index that is none yet), and what they are of.
enum Sum : int {
    // read only: the first sample of the window, the tracking's reference, band and span
    kWindowFirst, kTrackRef, kTrackBand, kTrackSpan,
    kWindowLow, kWindowHigh, kWindowSum, kWindowStuck, kPeak, kWasStuck, kStickEvents,
    kTorqueSq, kTorquePeak, kErrorSq, kLimited,
    kLastOutside, kReached, kStartsBelow, kItae, kTrackLow, kTrackHigh,
    kSumCount
};

/// Which parts the law adds, in PartSum's order (sim/controllers/parts.hpp).
struct LaneLaw {
    bool feedforward = false;    ///< TorqueFeedforward
    bool sliding = false;        ///< SlidingMode
    bool model_inverse = false;  ///< SlidingMode with the model inverse (form "paper"; smc always)
    bool pid = false;            ///< Pid
};

/// What varies with time per lane (a reference ramp or schedule, a W_ob schedule).
struct TimeValues {
    alignas(64) double ref[kMaxLanes], ref_rate[kMaxLanes];
    alignas(64) double coulomb[kMaxLanes], drop[kMaxLanes], breakaway[kMaxLanes];
};

struct LaneScalar;  // lanes.cpp: a lane's scenario objects

/// One batch: up to kMaxLanes runs of one law, step rate and step count.
class LaneHost {
public:
    /// The runs (1 to `width`, each batchable, of one batch); the lanes past them repeat the
    /// first run and are not reported.
    LaneHost(std::span<const LaneRun> runs, std::size_t width);
    ~LaneHost();

    alignas(64) double constants[kConstantCount][kMaxLanes];
    /// The state: the initial state before the run; where a lane's state goes when the
    /// kernel hands it to the scalar side.
    alignas(64) double state[kStateSize][kMaxLanes];
    /// The bit's mode (BitMode) per lane: stuck and armed 1 or 0, direction +1 or -1.
    alignas(64) double stuck[kMaxLanes], direction[kMaxLanes], armed[kMaxLanes];
    /// The lanes' metric sums: the initial ones before the run, the last ones after it.
    alignas(64) double sums[kSumCount][kMaxLanes];
    /// 1 while the lane's run goes on, 0 once it diverged (and for padding lanes).
    alignas(64) double live[kMaxLanes];

    LaneLaw law;
    long steps = 0;
    int steps_per_second = 0;
    bool timed = false;  ///< some lane's reference or friction varies with time: call time_values

    /// TimeValues at t for every lane (only when `timed`).
    void time_values(double t, TimeValues& out) const;
    /// The scalar check_state of lane `lane` (its state in `state`) at t with this torque;
    /// when it throws, the lane's outcome is the divergence and it is no longer live.
    void check(std::size_t lane, double t, double top);
    /// The scalar HybridStepper's step of lane `lane` from t by h: its state and mode in the
    /// arrays, updated there.
    void scalar_step(std::size_t lane, double t, double h);

    /// Each reported lane's outcome (after the kernel ran, its sums in `sums`).
    std::vector<LaneOutcome> outcomes();

private:
    std::size_t runs_;
    std::vector<std::unique_ptr<LaneScalar>> lanes_;
};

}  // namespace stickslip::batch
