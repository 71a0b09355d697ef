#pragma once
// What the run loop and the co-simulation read of a string state (the two-mass model's
// overloads are in sim/model_access.hpp): its recorded sample, every node into the trace,
// its initial state, where the observer and the controller memory are.
#include <cstddef>

#include "plants/string/string_dynamics.hpp"
#include "sim/model_access.hpp"

namespace stickslip {

inline Sample sample_of(const StringDynamics& d, const StringDynamics::State& x) {
    const ObserverEstimate e = estimate_at(x, d.estimate());
    return {x[d.omega(0)], d.bit_speed(x), d.total_twist(x), x[d.phi_top()], x[d.phi_bit()],
            d.element_torque(x, 1), e.omega_b, e.friction};
}

inline void record_nodes(const StringDynamics& d, const StringDynamics::State& x, StringTrace& s) {
    s.elements = d.elements();
    if (s.node_depth_m.empty()) s.node_depth_m = d.chain().depth_m;
    for (int i = 0; i <= d.elements(); ++i) s.node_speed.push_back(x[d.omega(i)]);
    for (int i = 1; i <= d.elements(); ++i) {
        s.element_twist.push_back(x[d.twist(i)]);
        s.element_torque.push_back(d.element_torque(x, i));
    }
}

inline StringDynamics::State initial_state_of(const StringDynamics& d, const InitialState& initial) {
    return d.initial_state(initial);
}

inline std::size_t memory_index(const StringDynamics& d) { return d.memory(); }
inline int memory_slots(const StringDynamics&) { return kControllerMemorySlots; }
inline std::size_t estimate_index(const StringDynamics& d) { return d.estimate(); }

}  // namespace stickslip
