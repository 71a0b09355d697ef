#pragma once
// What the run loop and the co-simulation read of a stepper model (sim/stepper.hpp) besides
// its rates: the recorded sample of a state, the initial state, where the observer and the
// controller memory are. One overload per plant model.
#include <cmath>
#include <cstddef>
#include <cstdio>

#include "sim/controller_registry.hpp"
#include "sim/dynamics.hpp"
#include "sim/simulate.hpp"
#include "sim/string_dynamics.hpp"
#include "sim/trace.hpp"

namespace stickslip {

/// What the trace records of a state besides the torques: the two-mass plant's own slots,
/// or the string's top and bit nodes (and every node into trace.string).
struct Sample {
    double omega_r, omega_b, twist, phi_r, phi_b, T_t, omega_b_hat, T_f_hat;
};

inline Sample sample_of(const Dynamics& d, const State& x) {
    return {x[kOmegaR], x[kOmegaB], x[kTwist], x[kPhiR], x[kPhiB],
            string_torque(d.plant(), x[kOmegaR], x[kOmegaB], x[kTwist]), x[kHatOmegaB], x[kHatFriction]};
}

inline Sample sample_of(const StringDynamics& d, const StringDynamics::State& x) {
    const ObserverEstimate e = estimate_at(x, d.estimate());
    return {x[d.omega(0)], d.bit_speed(x), d.total_twist(x), x[d.phi_top()], x[d.phi_bit()],
            d.element_torque(x, 1), e.omega_b, e.friction};
}

inline void record_nodes(const Dynamics&, const State&, StringTrace&) {}

inline void record_nodes(const StringDynamics& d, const StringDynamics::State& x, StringTrace& s) {
    s.elements = d.elements();
    if (s.node_depth_m.empty()) s.node_depth_m = d.chain().depth_m;
    for (int i = 0; i <= d.elements(); ++i) s.node_speed.push_back(x[d.omega(i)]);
    for (int i = 1; i <= d.elements(); ++i) {
        s.element_twist.push_back(x[d.twist(i)]);
        s.element_torque.push_back(d.element_torque(x, i));
    }
}

inline State initial_state_of(const Dynamics&, const InitialState& initial) {
    State x{};
    x[kOmegaR] = initial.omega_r;
    x[kOmegaB] = initial.omega_b;
    x[kTwist] = initial.twist;
    return x;
}

inline StringDynamics::State initial_state_of(const StringDynamics& d, const InitialState& initial) {
    return d.initial_state(initial);
}

inline std::size_t memory_index(const Dynamics&) { return kControllerMemory; }
inline std::size_t memory_index(const StringDynamics& d) { return d.memory(); }
inline int memory_slots(const Dynamics&) { return kStateMemorySlots; }
inline int memory_slots(const StringDynamics&) { return kControllerMemorySlots; }
inline std::size_t estimate_index(const Dynamics&) { return kHatOmegaR; }
inline std::size_t estimate_index(const StringDynamics& d) { return d.estimate(); }

// A drill string never turns this fast; past it the run has diverged.
inline constexpr double kRunawaySpeed = 1.0e3;   // rad/s
inline constexpr double kRunawayTorque = 1.0e9;  // N m

/// SimulationError (exit code 1) when the state is not finite or runs away.
template <class S>
void check_state(const S& x, double omega_r, double omega_b, double top_torque, double t, ControllerKind kind) {
    const char* what = nullptr;
    double value = 0.0;
    for (const double v : x)
        if (!std::isfinite(v)) { what = "a non-finite state"; value = v; }
    if (!what && std::abs(omega_b) > kRunawaySpeed) { what = "runaway bit speed"; value = omega_b; }
    if (!what && std::abs(omega_r) > kRunawaySpeed) { what = "runaway top-drive speed"; value = omega_r; }
    if (!what && !(std::abs(top_torque) <= kRunawayTorque)) { what = "runaway top-drive torque"; value = top_torque; }
    if (!what) return;
    char message[256];
    std::snprintf(message, sizeof message, "%s: simulation diverged at t = %.4f s (%s, value %g); "
                  "check the gains and the solver step", controller_name(kind), t, what, value);
    throw SimulationError(message, t);
}

}  // namespace stickslip
