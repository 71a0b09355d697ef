// The lane kernel: the two-mass plant with the Karnopp bit, its observer and a paper law,
// integrated by RK4 one run per SIMD lane. Compiled once per target (Highway's
// foreach_target re-includes this file), the best the CPU has chosen at run time.
//
// Bit-identical to the scalar run (sim/batch/lanes.hpp): every expression below is the scalar
// one's, operand for operand and in its order (sim/dynamics.hpp chain_rates, observer.hpp,
// controllers/parts.hpp, stepper.hpp's rk4 and switches, portable_exp.hpp), with both sides
// of a branch computed and one selected per lane; no multiply-add is fused (the build's
// -ffp-contract=off, and no MulAdd here). Divisions are IEEE divisions in both.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "sim/batch/lane_kernel.cpp"
// SSSE3 adds nothing for doubles over the baseline's SSE2 (EMU128 here) and SSE4.
#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS HWY_SSSE3
#endif
#include <hwy/foreach_target.h>  // before highway.h
#include <hwy/highway.h>

#include "sim/batch/lane_kernel.hpp"
#include "sim/controllers/parts.hpp"
#include "sim/model_access.hpp"
#include "sim/portable_exp.hpp"

HWY_BEFORE_NAMESPACE();
namespace stickslip::batch::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
using D = hn::ScalableTag<double>;
using V = hn::Vec<D>;
using M = hn::Mask<D>;

/// The batch's constants and what varies with time, as vectors.
class Lanes {
public:
    explicit Lanes(const LaneHost& host) : host_(host) {}
    HWY_INLINE V at(Constant c) const { return hn::Load(D(), host_.constants[c]); }
    const LaneLaw& law() const { return host_.law; }

    /// The values of one instant: read from `times` when the batch is timed, else the constants.
    struct Instant {
        V ref, ref_rate, coulomb, drop, breakaway;
    };
    HWY_INLINE Instant instant(double t, TimeValues& times) const {
        const D d;
        if (!host_.timed) return {at(kRef), at(kRefRate), at(kCoulomb), at(kDrop), at(kBreakaway)};
        host_.time_values(t, times);
        return {hn::Load(d, times.ref), hn::Load(d, times.ref_rate), hn::Load(d, times.coulomb), hn::Load(d, times.drop),
                hn::Load(d, times.breakaway)};
    }

private:
    const LaneHost& host_;
};

using Vs = V[kStateSize];

/// std::clamp(v, lo, hi): lo when v < lo, else hi when hi < v, else v (NaN stays NaN).
HWY_INLINE V clamp(V v, V lo, V hi) { return hn::IfThenElse(v < lo, lo, hn::IfThenElse(hi < v, hi, v)); }

/// portable_exp_nonpositive, lane by lane.
HWY_INLINE V exp_nonpositive(V x) {
    using namespace portable_exp_detail;
    const D d;
    const hn::RebindToSigned<D> di;
    const V rounded = x * hn::Set(d, kInvLn2) + hn::Set(d, kRound);
    const V n = rounded - hn::Set(d, kRound);
    const V r = (x - n * hn::Set(d, kLn2Hi)) - n * hn::Set(d, kLn2Lo);
    const V r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    const auto pair = [&](int i) { return hn::Set(d, kTaylor[i]) + hn::Set(d, kTaylor[i + 1]) * r; };
    const V a0 = pair(0), a1 = pair(2), a2 = pair(4), a3 = pair(6), a4 = pair(8), a5 = pair(10), a6 = pair(12);
    const V b0 = a0 + a1 * r2, b1 = a2 + a3 * r2, b2 = a4 + a5 * r2;
    const V p = (b0 + b1 * r4) + (b2 + a6 * r4) * r8;
    // 2^n from its exponent bits. n, an integer of magnitude < 2^51, is in the low bits of
    // `rounded` (1.5 * 2^52 + n, of ulp 1): its bits minus kRound's are the scalar's
    // static_cast<int64_t>(n), without a conversion AVX2 lacks.
    const auto int_n = hn::BitCast(di, rounded) - hn::BitCast(di, hn::Set(d, kRound));
    const V scale = hn::BitCast(d, hn::ShiftLeft<52>(int_n + hn::Set(di, 1023)));
    return hn::IfThenZeroElse(x < hn::Set(d, kLowest), p * scale);
}

/// The law's unclamped torque (PartSum of its parts from 0.0) for the control input of x.
HWY_INLINE V law_torque(const Lanes& l, const Vs& x, const Lanes::Instant& in) {
    const D d;
    const LaneLaw& law = l.law();
    const V w_r = x[kOmegaR], hat_b = x[kHatOmegaB];
    V sum = hn::Zero(d);
    if (law.feedforward) sum = sum + (in.ref * l.at(kViscous) + x[kHatFriction]);
    if (law.sliding) {
        const V lambda = l.at(kLambda);
        const V s = (w_r - in.ref) + lambda * x[kControllerMemory + kSmcSigmaSlot];
        const V sat = clamp(s / l.at(kBoundary), hn::Set(d, -1.0), hn::Set(d, 1.0));
        const V reaching = l.at(kSmcJr) * (((in.ref_rate - lambda * ((hn::Set(d, 2.0) * w_r - hat_b) - in.ref)) -
                                             l.at(kEpsilon) * sat) - l.at(kEta) * s);
        if (law.model_inverse)
            sum = sum + (((l.at(kSmcCPlusCr) * w_r - l.at(kSmcC) * hat_b) + l.at(kSmcK) * x[kHatTwist]) + reaching);
        else
            sum = sum + reaching;
    }
    if (law.pid) {
        const V e = in.ref - w_r;
        sum = sum + ((l.at(kKp) * e + l.at(kKi) * x[kControllerMemory + kPidIntegralSlot]) +
                     l.at(kKd) * l.at(kN) * (e - x[kControllerMemory + kPidFilterSlot]));
    }
    return sum;
}

/// Dynamics::rates: chain_rates with the Karnopp friction of each lane's mode. `torque`: the
/// law's torque at (t, x) when known already.
HWY_INLINE void rates(const Lanes& l, const Lanes::Instant& in, const Vs& x, M stuck, V direction, Vs& dx,
                      const V* torque = nullptr) {
    const D d;
    const V zero = hn::Zero(d);
    const V unclamped = torque ? *torque : law_torque(l, x, in);
    const V limit = l.at(kLimit), low = hn::Neg(limit);
    const V top = clamp(unclamped, low, limit);
    const M clips_up = unclamped > limit;
    const M clips_down = hn::AndNot(clips_up, unclamped < low);

    const V w_r = x[kOmegaR], w_b = x[kOmegaB];
    const V c_r = l.at(kPlantCr), c_b = l.at(kPlantCb), c = l.at(kPlantC);
    const V carried = c * (w_r - w_b) + l.at(kPlantK) * x[kTwist];
    const V kinetic = in.coulomb + in.drop * exp_nonpositive(hn::Neg(l.at(kDecay)) * hn::Abs(w_b));
    const V friction = hn::IfThenElse(stuck, carried - c_b * w_b, direction * kinetic);

    dx[kOmegaR] = ((top - c_r * w_r) - carried) * l.at(kPlantInvJr);
    dx[kOmegaB] = hn::IfThenZeroElse(stuck, ((carried - c_b * w_b) - friction) * l.at(kPlantInvJb));
    dx[kTwist] = w_r - w_b;
    dx[kPhiR] = w_r;
    dx[kPhiB] = w_b;

    // observer_rates on the design model
    const V h_r = x[kHatOmegaR], h_b = x[kHatOmegaB], h_twist = x[kHatTwist], h_f = x[kHatFriction];
    const V e = w_r - h_r;
    const V string = l.at(kObsC) * (h_r - h_b) + l.at(kObsK) * h_twist;
    dx[kHatOmegaR] = ((top - l.at(kObsCr) * h_r) - string) / l.at(kObsJr) + l.at(kGain1) * e;
    dx[kHatOmegaB] = ((string - l.at(kObsCb) * h_b) - h_f) / l.at(kObsJb) + l.at(kGain2) * e;
    dx[kHatTwist] = (h_r - h_b) + l.at(kGain3) * e;
    dx[kHatFriction] = l.at(kGain4) * e;

    // memory_rates: every slot from 0.0, each part adding its own
    for (int i = 0; i < kStateMemorySlots; ++i) dx[kControllerMemory + i] = zero;
    const LaneLaw& law = l.law();
    if (law.sliding)
        dx[kControllerMemory + kSmcSigmaSlot] = zero + ((w_r - in.ref) + (w_r - h_b));
    if (law.pid) {
        const V error = in.ref - w_r;
        const M winding_up = hn::Or(hn::And(clips_up, error > zero), hn::And(clips_down, error < zero));
        dx[kControllerMemory + kPidIntegralSlot] = zero + hn::IfThenZeroElse(winding_up, error);
        dx[kControllerMemory + kPidFilterSlot] = zero + l.at(kN) * (error - x[kControllerMemory + kPidFilterSlot]);
    }

    const V relative = w_r - w_b;
    dx[kWorkIn] = top * w_r;
    dx[kWorkLost] = ((c_r * w_r * w_r + c_b * w_b * w_b) + c * relative * relative) + friction * w_b;
}

/// stepper_detail::rk4 in a fixed mode from t by h; `start` is the instant t and `torque` the
/// law's torque at (t, x), known already.
HWY_INLINE void rk4(const Lanes& l, TimeValues& times, double t, double h, const Vs& x, M stuck, V direction, Vs& out,
                    const Lanes::Instant& start, V torque, Lanes::Instant& end_instant) {
    const D d;
    Vs k1, k2, k3, k4, y;
    const V half_h = hn::Set(d, 0.5 * h), full_h = hn::Set(d, h), sixth_h = hn::Set(d, h / 6.0), two = hn::Set(d, 2.0);
    rates(l, start, x, stuck, direction, k1, &torque);
    for (int i = 0; i < kStateSize; ++i) y[i] = x[i] + half_h * k1[i];
    const Lanes::Instant mid = l.instant(t + 0.5 * h, times);
    rates(l, mid, y, stuck, direction, k2);
    for (int i = 0; i < kStateSize; ++i) y[i] = x[i] + half_h * k2[i];
    rates(l, mid, y, stuck, direction, k3);
    for (int i = 0; i < kStateSize; ++i) y[i] = x[i] + full_h * k3[i];
    end_instant = l.instant(t + h, times);
    rates(l, end_instant, y, stuck, direction, k4);
    for (int i = 0; i < kStateSize; ++i) out[i] = x[i] + sixth_h * (((k1[i] + two * k2[i]) + two * k3[i]) + k4[i]);
}

void store_state(const Vs& x, LaneHost& host) {
    for (int i = 0; i < kStateSize; ++i) hn::Store(x[i], D(), host.state[i]);
}
void load_state(const LaneHost& host, Vs& x) {
    for (int i = 0; i < kStateSize; ++i) x[i] = hn::Load(D(), host.state[i]);
}

/// The lanes of `m`, lowest first.
template <class F>
void for_each_lane(M m, F f) {
    alignas(64) double bits[kMaxLanes];
    const D d;
    hn::Store(hn::IfThenElseZero(m, hn::Set(d, 1.0)), d, bits);
    for (std::size_t lane = 0; lane < hn::Lanes(d); ++lane)
        if (bits[lane] != 0.0) f(lane);
}

/// MetricAccumulator::add on every lane: its sums (LaneHost::sums), the same operations.
/// std::min(a, b) is (b < a) ? b : a and std::max(a, b) is (a < b) ? b : a, NaN included.
class LaneMetrics {
public:
    explicit LaneMetrics(const LaneHost& host) {
        for (int k = 0; k < kSumCount; ++k) v_[k] = hn::Load(D(), host.sums[k]);
    }
    void store(LaneHost& host) const {
        for (int k = 0; k < kSumCount; ++k) hn::Store(v_[k], D(), host.sums[k]);
    }
    /// Sample i (= step k) of the lanes: bit speed w, applied torque, observer's bit speed.
    HWY_INLINE void add(long i, double dt, V w, V top, V hat, M limited, V stick_band) {
        const D d;
        const V zero = hn::Zero(d), one = hn::Set(d, 1.0), index = hn::Set(d, static_cast<double>(i));
        V* s = v_;
        s[kLimited] = s[kLimited] + hn::IfThenElseZero(limited, one);
        const M in_window = index >= s[kWindowFirst];
        s[kWindowLow] = hn::IfThenElse(hn::And(in_window, w < s[kWindowLow]), w, s[kWindowLow]);
        s[kWindowHigh] = hn::IfThenElse(hn::And(in_window, s[kWindowHigh] < w), w, s[kWindowHigh]);
        s[kWindowSum] = hn::IfThenElse(in_window, s[kWindowSum] + w, s[kWindowSum]);
        const M is_stuck = hn::Abs(w) < stick_band;
        s[kWindowStuck] = s[kWindowStuck] + hn::IfThenElseZero(hn::And(in_window, is_stuck), one);
        s[kPeak] = hn::IfThenElse(s[kPeak] < w, w, s[kPeak]);
        if (i == 0) s[kWasStuck] = hn::IfThenElseZero(is_stuck, one);
        s[kStickEvents] = s[kStickEvents] + hn::IfThenElseZero(hn::AndNot(s[kWasStuck] != zero, is_stuck), one);
        s[kWasStuck] = hn::IfThenElseZero(is_stuck, one);
        s[kTorqueSq] = s[kTorqueSq] + top * top;
        const V abs_top = hn::Abs(top);
        s[kTorquePeak] = hn::IfThenElse(s[kTorquePeak] < abs_top, abs_top, s[kTorquePeak]);
        const V e = hat - w;
        s[kErrorSq] = s[kErrorSq] + e * e;
        // Tracking::add
        const V ref = s[kTrackRef];
        s[kLastOutside] = hn::IfThenElse(hn::Abs(w - ref) > s[kTrackBand], index, s[kLastOutside]);
        if (i > 0) s[kItae] = s[kItae] + hn::Set(d, static_cast<double>(i) * dt) * hn::Abs(ref - w) * hn::Set(d, dt);
        if (i == 0) s[kStartsBelow] = hn::IfThenElseZero(w < ref, one);
        const M reached = s[kReached] >= zero;
        const M reaches = hn::AndNot(reached, hn::Or(s[kStartsBelow] == zero, w >= ref));
        s[kReached] = hn::IfThenElse(reaches, index, s[kReached]);
        const M in_span = hn::And(s[kReached] >= zero, index <= s[kReached] + s[kTrackSpan]);
        s[kTrackLow] = hn::IfThenElse(hn::And(in_span, w < s[kTrackLow]), w, s[kTrackLow]);
        s[kTrackHigh] = hn::IfThenElse(hn::And(in_span, s[kTrackHigh] < w), w, s[kTrackHigh]);
    }

private:
    V v_[kSumCount];
};

void RunLanes(LaneHost& host) {
    const D d;
    static_assert(hn::MaxLanes(D()) <= kMaxLanes);
    const Lanes l(host);
    const V zero = hn::Zero(d), one = hn::Set(d, 1.0);
    Vs x, end;
    load_state(host, x);
    M stuck = hn::Load(d, host.stuck) != zero, armed = hn::Load(d, host.armed) != zero;
    V direction = hn::Load(d, host.direction);
    M live = hn::Load(d, host.live) != zero;
    const int steps_per_second = host.steps_per_second;
    const double dt = 1.0 / steps_per_second;
    const V runaway_speed = hn::Set(d, kRunawaySpeed), runaway_torque = hn::Set(d, kRunawayTorque);
    TimeValues times;
    alignas(64) double top[kMaxLanes];
    LaneMetrics metrics(host);
    const V stick_band = l.at(kStickBand);

    for (long k = 0;; ++k) {
        const double t = static_cast<double>(k) / steps_per_second;  // run_loop's integer time
        const Lanes::Instant now = l.instant(t, times);
        const V unclamped = law_torque(l, x, now);
        const V limit = l.at(kLimit);
        const V top_v = clamp(unclamped, hn::Neg(limit), limit);
        // check_state's conditions; the scalar check of a lane that meets one gives its message.
        M bad = hn::Or(hn::Abs(x[kOmegaB]) > runaway_speed, hn::Abs(x[kOmegaR]) > runaway_speed);
        bad = hn::Or(bad, hn::Not(hn::Abs(top_v) <= runaway_torque));
        for (int i = 0; i < kStateSize; ++i) bad = hn::Or(bad, hn::Not(hn::IsFinite(x[i])));
        bad = hn::And(bad, live);
        if (!hn::AllFalse(d, bad)) {
            store_state(x, host);
            hn::Store(top_v, d, top);
            for_each_lane(bad, [&](std::size_t lane) { host.check(lane, t, top[lane]); });
            live = hn::Load(d, host.live) != zero;
            if (hn::AllFalse(d, live)) break;
        }
        metrics.add(k, dt, x[kOmegaB], top_v, x[kHatOmegaB], top_v != unclamped, stick_band);
        if (k == host.steps) break;

        // BasicHybridStepper::step: a step in the lane's mode, kept where no switch happens in it.
        Lanes::Instant at_end;
        rk4(l, times, t, dt, x, stuck, direction, end, now, unclamped, at_end);
        const V resisted = (l.at(kPlantC) * (end[kOmegaR] - end[kOmegaB]) + l.at(kPlantK) * end[kTwist]) -
                           l.at(kPlantCb) * end[kOmegaB];
        const V speed = direction * end[kOmegaB];
        const M slip_switch = hn::Or(hn::And(armed, speed < l.at(kStickBand)), hn::AndNot(armed, speed < zero));
        const M stuck_switch = hn::Abs(resisted) >= at_end.breakaway;
        const M switches = hn::And(live, hn::Or(hn::And(stuck, stuck_switch), hn::AndNot(stuck, slip_switch)));
        for (int i = 0; i < kStateSize; ++i) x[i] = hn::IfThenElse(switches, x[i], end[i]);
        const M arms = hn::AndNot(switches, hn::AndNot(stuck, hn::AndNot(armed, speed >= l.at(kStickBand))));
        armed = hn::Or(armed, arms);
        if (!hn::AllFalse(d, switches)) {
            // The switching lanes' whole steps on the scalar stepper, from their state before the step.
            store_state(x, host);
            hn::Store(hn::IfThenElseZero(stuck, one), d, host.stuck);
            hn::Store(hn::IfThenElseZero(armed, one), d, host.armed);
            hn::Store(direction, d, host.direction);
            for_each_lane(switches, [&](std::size_t lane) { host.scalar_step(lane, t, dt); });
            load_state(host, x);
            stuck = hn::Load(d, host.stuck) != zero;
            armed = hn::Load(d, host.armed) != zero;
            direction = hn::Load(d, host.direction);
        }
    }
    metrics.store(host);
}

std::size_t LaneCount() { return hn::Lanes(D()); }
const char* TargetName() { return hwy::TargetName(HWY_TARGET); }

}  // namespace stickslip::batch::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace stickslip::batch {
HWY_EXPORT(RunLanes);
HWY_EXPORT(LaneCount);
HWY_EXPORT(TargetName);

void run_lanes(LaneHost& host) { HWY_DYNAMIC_DISPATCH(RunLanes)(host); }
std::size_t lane_count() { return HWY_DYNAMIC_DISPATCH(LaneCount)(); }
const char* lane_target() { return HWY_DYNAMIC_DISPATCH(TargetName)(); }
std::vector<std::int64_t> lane_targets() { return hwy::SupportedAndGeneratedTargets(); }
const char* lane_target_name(std::int64_t target) { return hwy::TargetName(target); }
void use_lane_target(std::int64_t target) {
    hwy::SetSupportedTargetsForTest(target);
    hwy::GetChosenTarget().Update(hwy::SupportedTargets());
}
}  // namespace stickslip::batch
#endif
