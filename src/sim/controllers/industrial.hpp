#pragma once
// The industrial top-drive speed loops of docs/model.md §9 (stiff PI, SoftTorque, Z-Torque): one PI
// block on the (optionally low-passed) top-drive speed, with optional impedance feedback of
// the band-passed pipe torque at the top.
#include <memory>

#include "sim/controller.hpp"
#include "sim/controller_registry.hpp"

namespace stickslip {

/// Where Z-Torque takes the pipe torque at the top from.
enum class PipeTorqueSource {
    Measured,   ///< the top element's torque (a torque sub or the drive's strain gauge)
    Estimated,  ///< T_m − c_r ω_r − J_r ω̇_r from the drive's own model (no sensor)
};

struct IndustrialGains {
    double K_p = 0.0;    ///< proportional gain, N m s/rad
    double K_i = 0.0;    ///< integral gain, N m/rad
    double Z = 0.0;      ///< impedance feedback of the band-passed pipe torque, rad/(N m s); 0: none
    double T_lp = 1e-3;  ///< pipe-torque low-pass, s
    double T_hp = 10.0;  ///< high-pass (slow average removed from the low-passed torque), s
    double T_enc = 0.0;  ///< encoder low-pass on the top-drive speed, s; 0: none
    PipeTorqueSource source = PipeTorqueSource::Measured;
};

/// Memory layout of the industrial loops.
inline constexpr int kPiIntegralSlot = 0;   ///< ∫ e dt, rad
inline constexpr int kEncoderSlot = 1;      ///< low-passed top-drive speed, rad/s
inline constexpr int kTorqueLowPassSlot = 2;///< LP(τ_0); estimated: LP(τ̂_0) + J_r ω_r / T_lp, N m
inline constexpr int kTorqueSlowSlot = 3;   ///< LP(LP(τ_0), T_hp), N m

/// The law, for tests; the registry entries build it from a spec.
std::shared_ptr<const ControlLaw> make_industrial_pi(const IndustrialGains& gains, const PlantParams& design);

/// docs/model.md §9's torsional reflection coefficient at the top,
/// |(K_p + K_i/s + J_r s − ζ) / (K_p + K_i/s + J_r s + ζ)| with s = 2π i f.
double reflection_coefficient(double K_p, double K_i, double J_r, double zeta, double f_Hz);

}  // namespace stickslip
