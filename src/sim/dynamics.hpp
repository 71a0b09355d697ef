#pragma once
// The closed-loop vector field: plant + observer + controller memory + energy audit,
// for a given bit mode (stuck, or slipping in one direction).
#include <array>
#include <cmath>

#include "sim/controller.hpp"
#include "sim/observer.hpp"

namespace stickslip {

/// Controller-memory slots the fixed-size state holds: the paper's laws use 3, and each slot
/// more costs the two-mass run time (RK4 runs over the whole state). A controller declaring
/// more is refused by Dynamics until the state has a runtime size.
inline constexpr int kStateMemorySlots = 3;

/// Indices into the simulated state vector.
enum StateIndex : int {
    kOmegaR, kOmegaB, kTwist, kPhiR, kPhiB,                   // plant
    kHatOmegaR, kHatOmegaB, kHatTwist, kHatFriction,          // observer
    kControllerMemory,                                        // first of kStateMemorySlots
    kWorkIn = kControllerMemory + kStateMemorySlots, kWorkLost,  // energy audit, J
    kStateSize
};
using State = std::array<double, kStateSize>;

/// Which Karnopp branch the bit is on over a step. While slipping the friction direction is
/// held, so the field is smooth inside a step; the integrator handles the switching.
struct BitMode {
    bool stuck = true;
    double direction = 1.0;  ///< sign of the slip speed
    bool armed = false;      ///< the slip speed has left the Karnopp band once
};

/// Torques at one instant.
struct Torques {
    double top = 0.0;       ///< applied top-drive torque T_m, N m
    double unclamped = 0.0; ///< T_m before the torque limit, N m
    double friction = 0.0;  ///< bit friction T_f, N m
    double resisted = 0.0;  ///< T_eb = T_t - c_b w_b, N m
};

struct Reference {
    double value = 0.0;  ///< rad/s
    double rate = 0.0;   ///< rad/s²
};

class Dynamics {
public:
    Dynamics(const Scenario& scenario, const Controller& controller, const std::array<double, 4>& gains);

    Reference reference(double t) const;
    ControlInput control_input(double t, const State& x) const;
    Torques torques(double t, const State& x, const BitMode& mode) const;
    /// Applied top-drive torque alone (no friction evaluation), N m.
    double top_torque(double t, const State& x) const;
    void rates(double t, const State& x, const BitMode& mode, State& dx) const;
    const PlantParams& plant() const { return plant_; }
    double breakaway() const { return breakaway_; }

private:
    PlantParams plant_;
    StribeckCurve stribeck_;
    double inv_J_r_, inv_J_b_;  // the inner loop multiplies instead of dividing
    const Controller& controller_;
    std::array<double, 4> gains_;
    bool open_loop_;
    double omega_target_, ramp_s_;
    double torque_limit_;  // +inf when none
    double breakaway_;
};

}  // namespace stickslip
