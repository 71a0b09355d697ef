#pragma once
// The additive parts the paper's controllers are built from (docs/model.md §3): torque feedforward,
// sliding mode, PID, constant torque -- and PartSum, a law that adds parts in a fixed order.
// Also the gain schemas the paper's entries share.
#include <algorithm>
#include <memory>
#include <tuple>
#include <vector>

#include "sim/controller.hpp"
#include "sim/controller_registry.hpp"

namespace stickslip {

struct PidGains {
    double K_p = 0.0;   ///< proportional gain, N m s/rad
    double K_i = 0.0;   ///< integral gain, N m/rad
    double K_d = 0.0;   ///< derivative gain, N m s²/rad
    double N = 20.0;    ///< derivative filter bandwidth, 1/s
};

struct SmcGains {
    double lambda = 0.0;    ///< sliding-surface integral weight, 1/s
    double epsilon = 0.0;   ///< switching gain, rad/s²
    double eta = 0.0;       ///< proportional reaching gain, 1/s
    double boundary = 1.0;  ///< boundary-layer width Phi of sat(s/Phi), rad/s
};

/// The paper's controllers share one memory layout, so the PID integral is in the same slot
/// in pid and tf-smc-pid.
inline constexpr int kPidIntegralSlot = 0;  ///< ∫ speed error, rad
inline constexpr int kPidFilterSlot = 1;    ///< derivative-filter state, rad/s
inline constexpr int kSmcSigmaSlot = 2;     ///< sliding-surface integral, rad

/// One additive part of a control law.
class ControlPart {
public:
    virtual ~ControlPart() = default;
    /// Torque contribution, N m.
    virtual double torque(const ControlInput& in, const ControllerMemory& m) const = 0;
    /// Adds this part's memory rates to `rates` (see ControlLaw::memory_rates).
    virtual void memory_rates(const ControlInput& in, const ControllerMemory& m, int saturation,
                              ControllerMemory& rates) const = 0;
    /// Memory at t = 0 for the initial input.
    virtual void initialise(const ControlInput&, ControllerMemory&) const {}
};

class ConstantTorque final : public ControlPart {
public:
    explicit ConstantTorque(double torque) : torque_(torque) {}
    double torque(const ControlInput&, const ControllerMemory&) const override { return torque_; }
    void memory_rates(const ControlInput&, const ControllerMemory&, int, ControllerMemory&) const override {}

private:
    double torque_;
};

// Top-drive speed feedback only: u = K_p e + K_i ∫e + K_d de/dt filtered with bandwidth N.
class Pid final : public ControlPart {
public:
    explicit Pid(const PidGains& g) : g_(g) {}
    double torque(const ControlInput& in, const ControllerMemory& m) const override {
        const double e = in.omega_ref - in.omega_r;
        return g_.K_p * e + g_.K_i * m.slot[kPidIntegralSlot] + g_.K_d * g_.N * (e - m.slot[kPidFilterSlot]);
    }
    void memory_rates(const ControlInput& in, const ControllerMemory& m, int saturation,
                      ControllerMemory& rates) const override {
        const double e = in.omega_ref - in.omega_r;
        // Conditional integration: hold the integral while the limit clips in e's direction.
        const bool winding_up = (saturation > 0 && e > 0.0) || (saturation < 0 && e < 0.0);
        rates.slot[kPidIntegralSlot] += winding_up ? 0.0 : e;
        rates.slot[kPidFilterSlot] += g_.N * (e - m.slot[kPidFilterSlot]);
    }
    // The filter starts at the initial error, so a step reference gives no derivative kick.
    void initialise(const ControlInput& in, ControllerMemory& m) const override {
        m.slot[kPidFilterSlot] = in.omega_ref - in.omega_r;
    }

private:
    PidGains g_;
};

// Integral sliding mode on the observer estimates (paper eqs 19-20, docs/model.md §3).
class SlidingMode final : public ControlPart {
public:
    SlidingMode(const PlantParams& p, const SmcGains& g, bool with_model_inverse)
        : p_(p), g_(g), model_inverse_(with_model_inverse) {}
    double torque(const ControlInput& in, const ControllerMemory& m) const override {
        const double w_r = in.omega_r, w_b = in.estimate.omega_b;
        const double s = (w_r - in.omega_ref) + g_.lambda * m.slot[kSmcSigmaSlot];
        const double sat = std::clamp(s / g_.boundary, -1.0, 1.0);
        const double reaching = p_.J_r * (in.omega_ref_rate - g_.lambda * (2.0 * w_r - w_b - in.omega_ref) -
                                          g_.epsilon * sat - g_.eta * s);
        if (!model_inverse_) return reaching;
        // Same order of additions as eq 20 is written, so the paper form keeps its bytes.
        return (p_.c + p_.c_r) * w_r - p_.c * w_b + p_.k * in.estimate.twist + reaching;
    }
    void memory_rates(const ControlInput& in, const ControllerMemory&, int,
                      ControllerMemory& rates) const override {
        rates.slot[kSmcSigmaSlot] += (in.omega_r - in.omega_ref) + (in.omega_r - in.estimate.omega_b);
    }

private:
    PlantParams p_;
    SmcGains g_;
    bool model_inverse_;
};

// Steady-state torque for the reference with the estimated friction (paper eq 18).
class TorqueFeedforward final : public ControlPart {
public:
    explicit TorqueFeedforward(const PlantParams& p) : viscous_(p.c_r + p.c_b) {}
    double torque(const ControlInput& in, const ControllerMemory&) const override {
        return in.omega_ref * viscous_ + in.estimate.friction;
    }
    void memory_rates(const ControlInput&, const ControllerMemory&, int, ControllerMemory&) const override {}

private:
    double viscous_;
};

/// A law that is the sum of its parts, added in the order given (the paper's laws:
/// feedforward + sliding mode + PID, starting from 0.0, so each keeps its bytes). The parts
/// are final classes held by value: no virtual dispatch inside.
template <class... Parts>
class PartSum final : public ControlLaw {
public:
    explicit PartSum(Parts... parts) : parts_(std::move(parts)...) {}
    double torque(const ControlInput& in, const ControllerMemory& m) const override {
        double sum = 0.0;
        std::apply([&](const Parts&... p) { ((sum += p.torque(in, m)), ...); }, parts_);
        return sum;
    }
    void memory_rates(const ControlInput& in, const ControllerMemory& m, int saturation,
                      ControllerMemory& rates) const override {
        rates = {};
        std::apply([&](const Parts&... p) { (p.memory_rates(in, m, saturation, rates), ...); }, parts_);
    }
    ControllerMemory initial_memory(const ControlInput& in) const override {
        ControllerMemory m;
        std::apply([&](const Parts&... p) { (p.initialise(in, m), ...); }, parts_);
        return m;
    }

private:
    std::tuple<Parts...> parts_;
};

template <class... Parts>
std::shared_ptr<const ControlLaw> sum_of(Parts... parts) {
    return std::make_shared<const PartSum<Parts...>>(std::move(parts)...);
}

// The parts behind the interface, for the unit tests of each equation.
std::unique_ptr<ControlPart> make_constant_torque(double torque_Nm);
std::unique_ptr<ControlPart> make_pid(const PidGains& gains);
/// with_model_inverse = false leaves out (c+c_r) ω_r − c ω̂_b + k Δφ̂: the reaching part only.
std::unique_ptr<ControlPart> make_sliding_mode(const PlantParams& plant, const SmcGains& gains,
                                               bool with_model_inverse = true);
std::unique_ptr<ControlPart> make_torque_feedforward(const PlantParams& plant);

// Shared schema pieces of the paper's entries.
/// lambda, epsilon, eta, boundary (cover line 0).
std::vector<GainSpec> smc_gain_specs();
/// K_p, K_i, K_d, N (cover line 1).
std::vector<GainSpec> pid_gain_specs();
/// tf-smc's and tf-smc-pid's "form": "paper" (default) or "reaching" (docs/model.md §3).
ChoiceSpec tf_form_choice();
/// Memory layouts: the PID's two slots, the sliding surface's one.
std::vector<MemorySlot> pid_memory();
std::vector<MemorySlot> smc_memory();
PidGains pid_gains_of(const ControllerSpec& spec);
SmcGains smc_gains_of(const ControllerSpec& spec);

}  // namespace stickslip
