#pragma once
// Controller contract (SPEC §3). A controller is a sum of parts -- torque feedforward,
// sliding mode, PID, constant torque -- each with its memory in the simulated state.
#include <memory>
#include <vector>

#include "sim/observer.hpp"
#include "sim/scenario.hpp"

namespace stickslip {

/// Everything a control law may read at one instant.
struct ControlInput {
    double t = 0.0;               ///< s
    double omega_ref = 0.0;       ///< speed reference, rad/s
    double omega_ref_rate = 0.0;  ///< its time derivative, rad/s²
    double omega_r = 0.0;         ///< measured top-drive speed, rad/s
    ObserverEstimate estimate;    ///< observer state
};

/// Controller memory; each part uses its own fields.
struct ControllerMemory {
    double pid_integral = 0.0;  ///< integral of the speed error, rad
    double pid_filter = 0.0;    ///< derivative-filter state, rad/s
    double smc_sigma = 0.0;     ///< sliding-surface integral, rad
};

/// One additive part of a control law.
class ControlPart {
public:
    virtual ~ControlPart() = default;
    /// Torque contribution, N m.
    virtual double torque(const ControlInput& in, const ControllerMemory& m) const = 0;
    /// Adds this part's memory rates to `rates`. `saturation` is +1/-1 when the torque
    /// limit clips the total upwards/downwards, 0 otherwise (for anti-windup).
    virtual void memory_rates(const ControlInput& in, const ControllerMemory& m, int saturation,
                              ControllerMemory& rates) const = 0;
    /// Memory at t = 0 for the initial input.
    virtual void initialise(const ControlInput&, ControllerMemory&) const {}
};

/// A controller as registered under its scenario name: the sum of its parts, in the fixed
/// order feedforward + sliding mode + PID (+ constant torque for open loop). The parts are
/// held by value so the integrator's inner loop calls them directly (no virtual dispatch).
class Controller {
public:
    Controller(const ControllerSpec& spec, const Scenario& scenario);
    ControllerKind kind() const { return kind_; }
    /// Unclamped sum of the parts, N m.
    double torque(const ControlInput& in, const ControllerMemory& m) const;
    void memory_rates(const ControlInput& in, const ControllerMemory& m, int saturation,
                      ControllerMemory& rates) const;
    ControllerMemory initial_memory(const ControlInput& in) const;

private:
    struct Parts;
    ControllerKind kind_;
    std::shared_ptr<const Parts> parts_;
};

// The parts, exposed for the unit tests of each equation.
std::unique_ptr<ControlPart> make_constant_torque(double torque_Nm);
std::unique_ptr<ControlPart> make_pid(const PidGains& gains);
/// with_model_inverse = false leaves out (c+c_r) ω_r − c ω̂_b + k Δφ̂: the reaching part only.
std::unique_ptr<ControlPart> make_sliding_mode(const PlantParams& plant, const SmcGains& gains,
                                               bool with_model_inverse = true);
std::unique_ptr<ControlPart> make_torque_feedforward(const PlantParams& plant);

}  // namespace stickslip
