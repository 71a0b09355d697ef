#include "sim/stepper.hpp"

#include <cmath>

namespace stickslip {
namespace {
constexpr int kMaxSwitchesPerStep = 8;
constexpr int kBisections = 44;  // locates a switch to ~1e-13 of a step

/// Sizes a vector state; an array state has its size already.
template <class S>
void fit(S& s, std::size_t n) {
    if constexpr (requires { s.resize(n); }) s.resize(n);
}
}  // namespace

template <class Model>
void BasicHybridStepper<Model>::rk4(double t, double h, const State& x, const BitMode& mode, State& out) const {
    State &k1 = k1_, &k2 = k2_, &k3 = k3_, &k4 = k4_, &y = y_;
    const std::size_t n = x.size();
    for (State* s : {&k1, &k2, &k3, &k4, &y, &out}) fit(*s, n);
    dyn_.rates(t, x, mode, k1);
    for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + 0.5 * h * k1[i];
    dyn_.rates(t + 0.5 * h, y, mode, k2);
    for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + 0.5 * h * k2[i];
    dyn_.rates(t + 0.5 * h, y, mode, k3);
    for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + h * k3[i];
    dyn_.rates(t + h, y, mode, k4);
    for (std::size_t i = 0; i < n; ++i) out[i] = x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

template <class Model>
bool BasicHybridStepper<Model>::switches(double t, const State& x, const BitMode& mode) const {
    if (mode.stuck) return std::abs(dyn_.resisted(x)) >= dyn_.breakaway(t);
    // Slipping: the switch is reaching the Karnopp band (or, just after break-away, before
    // the speed has left the band, falling back through zero).
    const double speed = mode.direction * dyn_.bit_speed(x);
    return mode.armed ? speed < dyn_.stick_band() : speed < 0.0;
}

template <class Model>
int BasicHybridStepper<Model>::switch_mode(double t, State& x, BitMode& mode) const {
    // Inside the band Karnopp holds the bit still: the speed left (< D_v) goes to zero.
    if (!mode.stuck) dyn_.stop_bit(x);
    const double resisted = dyn_.resisted(x);
    if (std::abs(resisted) < dyn_.breakaway(t)) {
        const bool entered = !mode.stuck;
        mode = {true, 1.0, false};
        return entered ? 1 : 0;
    }
    mode = {false, resisted >= 0.0 ? 1.0 : -1.0, false};  // break away in the torque's direction
    return 0;
}

template <class Model>
BitMode BasicHybridStepper<Model>::initial_mode(double t, State& x) const {
    const double w = dyn_.bit_speed(x);
    if (std::abs(w) >= dyn_.stick_band()) return {false, w > 0.0 ? 1.0 : -1.0, true};
    BitMode mode{false, 1.0, true};
    switch_mode(t, x, mode);
    return mode;
}

template <class Model>
int BasicHybridStepper<Model>::step(double t, double h, State& x, BitMode& mode) const {
    int entries = 0;
    double done = 0.0;
    State &end = end_, &probe = probe_;
    for (int switches_left = kMaxSwitchesPerStep;; --switches_left) {
        const double rest = h - done;
        rk4(t + done, rest, x, mode, end);
        if (switches_left == 0 || !switches(t + h, end, mode)) {
            x = end;
            if (!mode.stuck && !mode.armed && mode.direction * dyn_.bit_speed(x) >= dyn_.stick_band()) mode.armed = true;
            return entries;
        }
        // Bisect for the first instant the switching condition holds.
        double lo = 0.0, hi = rest;
        for (int i = 0; i < kBisections; ++i) {
            const double mid = 0.5 * (lo + hi);
            rk4(t + done, mid, x, mode, probe);
            if (switches(t + done + mid, probe, mode)) { hi = mid; end = probe; } else lo = mid;
        }
        x = end;
        done += hi;
        entries += switch_mode(t + done, x, mode);
        if (done >= h) return entries;
    }
}

template class BasicHybridStepper<Dynamics>;
template class BasicHybridStepper<StringDynamics>;

}  // namespace stickslip
