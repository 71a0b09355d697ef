#include "sim/stepper.hpp"

#include <cmath>

namespace stickslip {
namespace {
constexpr int kMaxSwitchesPerStep = 8;
constexpr int kBisections = 44;  // locates a switch to ~1e-13 of a step
}  // namespace

State HybridStepper::rk4(double t, double h, const State& x, const BitMode& mode) const {
    State k1, k2, k3, k4, y;
    dyn_.rates(t, x, mode, k1);
    for (int i = 0; i < kStateSize; ++i) y[i] = x[i] + 0.5 * h * k1[i];
    dyn_.rates(t + 0.5 * h, y, mode, k2);
    for (int i = 0; i < kStateSize; ++i) y[i] = x[i] + 0.5 * h * k2[i];
    dyn_.rates(t + 0.5 * h, y, mode, k3);
    for (int i = 0; i < kStateSize; ++i) y[i] = x[i] + h * k3[i];
    dyn_.rates(t + h, y, mode, k4);
    for (int i = 0; i < kStateSize; ++i) y[i] = x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    return y;
}

bool HybridStepper::switches(const State& x, const BitMode& mode) const {
    const PlantParams& p = dyn_.plant();
    if (mode.stuck) {
        const double resisted = string_torque(p, x[kOmegaR], x[kOmegaB], x[kTwist]) - p.c_b * x[kOmegaB];
        return std::abs(resisted) >= dyn_.breakaway();
    }
    // Slipping: the switch is reaching the Karnopp band (or, just after break-away, before
    // the speed has left the band, falling back through zero).
    const double speed = mode.direction * x[kOmegaB];
    return mode.armed ? speed < p.D_v : speed < 0.0;
}

int HybridStepper::switch_mode(double, State& x, BitMode& mode) const {
    const PlantParams& p = dyn_.plant();
    if (!mode.stuck) {
        // Inside the band Karnopp holds the bit still: the speed left (< D_v) goes to zero.
        x[kWorkLost] += 0.5 * p.J_b * x[kOmegaB] * x[kOmegaB];
        x[kOmegaB] = 0.0;
    }
    const double resisted = string_torque(p, x[kOmegaR], 0.0, x[kTwist]);
    if (std::abs(resisted) < dyn_.breakaway()) {
        const bool entered = !mode.stuck;
        mode = {true, 1.0, false};
        return entered ? 1 : 0;
    }
    mode = {false, resisted >= 0.0 ? 1.0 : -1.0, false};  // break away in the torque's direction
    return 0;
}

BitMode HybridStepper::initial_mode(double t, State& x) const {
    const PlantParams& p = dyn_.plant();
    if (std::abs(x[kOmegaB]) >= p.D_v) return {false, x[kOmegaB] > 0.0 ? 1.0 : -1.0, true};
    BitMode mode{false, 1.0, true};
    switch_mode(t, x, mode);
    return mode;
}

int HybridStepper::step(double t, double h, State& x, BitMode& mode) const {
    int entries = 0;
    double done = 0.0;
    for (int switches_left = kMaxSwitchesPerStep;; --switches_left) {
        const double rest = h - done;
        State end = rk4(t + done, rest, x, mode);
        if (switches_left == 0 || !switches(end, mode)) {
            x = end;
            if (!mode.stuck && !mode.armed && mode.direction * x[kOmegaB] >= dyn_.plant().D_v) mode.armed = true;
            return entries;
        }
        // Bisect for the first instant the switching condition holds.
        double lo = 0.0, hi = rest;
        for (int i = 0; i < kBisections; ++i) {
            const double mid = 0.5 * (lo + hi);
            State probe = rk4(t + done, mid, x, mode);
            if (switches(probe, mode)) { hi = mid; end = probe; } else lo = mid;
        }
        x = end;
        done += hi;
        entries += switch_mode(t + done, x, mode);
        if (done >= h) return entries;
    }
}

}  // namespace stickslip
