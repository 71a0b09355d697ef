#include "sim/dynamics.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace stickslip {

Dynamics::Dynamics(const Scenario& s, const Controller& controller, const std::array<double, 4>& gains)
    : plant_(s.plant),
      inv_J_r_(1.0 / s.plant.J_r),
      inv_J_b_(1.0 / s.plant.J_b),
      controller_(controller),
      gains_(gains),
      drive_(s),
      bit_(s) {
    if (controller.memory_slots() > kStateMemorySlots)
        throw std::invalid_argument(std::string("controller ") + controller_name(controller.kind()) + " uses " +
                                    std::to_string(controller.memory_slots()) + " memory slots, the state holds " +
                                    std::to_string(kStateMemorySlots) + " (raise kStateMemorySlots in sim/dynamics.hpp)");
}

TopDrive::TopDrive(const Scenario& s)
    : open_loop_(s.drive.open_loop),
      omega_target_(s.drive.open_loop ? 0.0 : s.drive.omega_ref),
      ramp_s_(s.drive.ramp_s),
      schedule_(s.drive.omega_ref_schedule),
      torque_limit_(s.torque_limit_Nm.value_or(std::numeric_limits<double>::infinity())) {}

BitContact::BitContact(const Scenario& s)
    : plant_(s.plant), stribeck_(s.plant), breakaway_(breakaway_torque(s.plant)), schedule_(s.W_ob_schedule) {}

Reference Dynamics::reference(double t) const { return drive_.reference(t); }

ControlInput Dynamics::control_input(double t, const State& x) const {
    const Reference ref = reference(t);
    return {t, ref.value, ref.rate, x[kOmegaR],
            {x[kHatOmegaR], x[kHatOmegaB], x[kHatTwist], x[kHatFriction]},
            string_torque(plant_, x[kOmegaR], x[kOmegaB], x[kTwist])};
}

static ControllerMemory memory_of(const State& x) {
    ControllerMemory m;
    for (int i = 0; i < kStateMemorySlots; ++i) m.slot[i] = x[kControllerMemory + i];
    return m;
}

Torques Dynamics::torques(double t, const State& x, const BitMode& mode) const {
    const PlantParams& p = plant_;
    Torques q;
    q.unclamped = controller_.torque(control_input(t, x), memory_of(x));
    q.top = drive_.clamp(q.unclamped);
    q.resisted = string_torque(p, x[kOmegaR], x[kOmegaB], x[kTwist]) - p.c_b * x[kOmegaB];
    q.friction = mode.stuck ? q.resisted : mode.direction * bit_.kinetic_friction(t, x[kOmegaB]);
    return q;
}

double Dynamics::unclamped_top_torque(double t, const State& x) const {
    return controller_.torque(control_input(t, x), memory_of(x));
}

void Dynamics::rates(double t, const State& x, const BitMode& mode, State& dx) const {
    const PlantParams& p = plant_;
    ControlInput in = control_input(t, x);
    const ControllerMemory memory = memory_of(x);
    const double unclamped = controller_.torque(in, memory);
    const double top = drive_.clamp(unclamped);
    const int saturation = drive_.saturation(unclamped);
    in.top_torque = top;

    const double w_r = x[kOmegaR], w_b = x[kOmegaB];
    const double carried = string_torque(p, w_r, w_b, x[kTwist]);
    const double friction = mode.stuck ? carried - p.c_b * w_b : mode.direction * bit_.kinetic_friction(t, w_b);

    dx[kOmegaR] = (top - p.c_r * w_r - carried) * inv_J_r_;
    dx[kOmegaB] = mode.stuck ? 0.0 : (carried - p.c_b * w_b - friction) * inv_J_b_;
    dx[kTwist] = w_r - w_b;
    dx[kPhiR] = w_r;
    dx[kPhiB] = w_b;

    const ObserverEstimate d = observer_rates(p, gains_, in.estimate, w_r, top);
    dx[kHatOmegaR] = d.omega_r;
    dx[kHatOmegaB] = d.omega_b;
    dx[kHatTwist] = d.twist;
    dx[kHatFriction] = d.friction;

    ControllerMemory dm;
    controller_.memory_rates(in, memory, saturation, dm);
    for (int i = 0; i < kStateMemorySlots; ++i) dx[kControllerMemory + i] = dm.slot[i];

    const double relative = w_r - w_b;
    dx[kWorkIn] = top * w_r;
    dx[kWorkLost] = p.c_r * w_r * w_r + p.c_b * w_b * w_b + p.c * relative * relative + friction * w_b;
}

}  // namespace stickslip
