#include "plants/string/string_dynamics.hpp"

namespace stickslip {

StringDynamics::StringDynamics(const Scenario& s, const Controller& controller, const std::array<double, 4>& gains)
    : plant_(s.plant),
      chain_(s.model->chain(s)),
      n_(chain_.elements()),
      controller_(controller),
      gains_(gains),
      drive_(s),
      bit_(s),
      torque_(static_cast<std::size_t>(n_) + 2, 0.0) {
    for (double j : chain_.inertia) inv_inertia_.push_back(1.0 / j);
}

StringDynamics::State StringDynamics::initial_state(const InitialState& initial) const {
    State x(state_size(), 0.0);
    const double depth = chain_.depth_m.back();
    double compliance = 0.0;
    for (double k : chain_.stiffness) compliance += 1.0 / k;
    for (int i = 0; i <= n_; ++i) {
        const double share = chain_.depth_m[static_cast<std::size_t>(i)] / depth;
        x[omega(i)] = initial.omega_r + share * (initial.omega_b - initial.omega_r);
    }
    for (int i = 1; i <= n_; ++i) x[twist(i)] = initial.twist / chain_.stiffness[static_cast<std::size_t>(i - 1)] / compliance;
    x[phi_bit()] = -initial.twist;
    return x;
}

ControlInput StringDynamics::control_input(double t, const State& x) const {
    const Reference ref = reference(t);
    return {t, ref.value, ref.rate, x[omega(0)], estimate_at(x, estimate()), element_torque(x, 1)};
}

Torques StringDynamics::torques(double t, const State& x, const BitMode& mode) const {
    Torques q;
    q.unclamped = controller_.torque(control_input(t, x), memory_at(x, memory(), kControllerMemorySlots));
    q.top = drive_.clamp(q.unclamped);
    q.resisted = resisted(x);
    q.friction = mode.stuck ? q.resisted : mode.direction * bit_.kinetic_friction(t, bit_speed(x));
    return q;
}

double StringDynamics::unclamped_top_torque(double t, const State& x) const {
    return controller_.torque(control_input(t, x), memory_at(x, memory(), kControllerMemorySlots));
}

double StringDynamics::total_twist(const State& x) const {
    double sum = 0.0;
    for (int i = 1; i <= n_; ++i) sum += x[twist(i)];
    return sum;
}

double StringDynamics::stored_energy(const State& x) const {
    double e = 0.0;
    for (int i = 0; i <= n_; ++i) e += 0.5 * chain_.inertia[static_cast<std::size_t>(i)] * x[omega(i)] * x[omega(i)];
    for (int i = 1; i <= n_; ++i) e += 0.5 * chain_.stiffness[static_cast<std::size_t>(i - 1)] * x[twist(i)] * x[twist(i)];
    return e;
}

void StringDynamics::rates(double t, const State& x, const BitMode& mode, State& dx) const {
    ControlInput in = control_input(t, x);
    const ControllerMemory memory = memory_at(x, this->memory(), kControllerMemorySlots);
    const double unclamped = controller_.torque(in, memory);
    const double top = drive_.clamp(unclamped);
    in.top_torque = top;

    // torque_[i] is T_i for i = 1..N; T_{N+1} = 0 below the bit.
    std::vector<double>& T = torque_;
    double lost = 0.0;
    for (int i = 1; i <= n_; ++i) {
        T[static_cast<std::size_t>(i)] = element_torque(x, i);
        const double slip = x[omega(i - 1)] - x[omega(i)];
        lost += chain_.damping[static_cast<std::size_t>(i - 1)] * slip * slip;
        dx[twist(i)] = slip;
    }
    T[static_cast<std::size_t>(n_) + 1] = 0.0;
    for (int i = 0; i < n_; ++i) {
        const double w = x[omega(i)], drag = chain_.drag[static_cast<std::size_t>(i)];
        const double above = i == 0 ? top : T[static_cast<std::size_t>(i)];
        dx[omega(i)] = (above - drag * w - T[static_cast<std::size_t>(i) + 1]) * inv_inertia_[static_cast<std::size_t>(i)];
        lost += drag * w * w;
    }
    const double w_b = bit_speed(x), bit_drag = chain_.drag.back();
    const double friction =
        mode.stuck ? T[static_cast<std::size_t>(n_)] - bit_drag * w_b : mode.direction * bit_.kinetic_friction(t, w_b);
    dx[omega(n_)] = mode.stuck ? 0.0 : (T[static_cast<std::size_t>(n_)] - bit_drag * w_b - friction) * inv_inertia_.back();
    lost += bit_drag * w_b * w_b + friction * w_b;
    dx[phi_top()] = x[omega(0)];
    dx[phi_bit()] = w_b;

    store_estimate(observer_rates(plant_, gains_, in.estimate, x[omega(0)], top), dx, estimate());
    ControllerMemory dm;
    controller_.memory_rates(in, memory, drive_.saturation(unclamped), dm);
    store_memory(dm, dx, this->memory(), kControllerMemorySlots);
    dx[work_in()] = top * x[omega(0)];
    dx[work_lost()] = lost;
}

}  // namespace stickslip
