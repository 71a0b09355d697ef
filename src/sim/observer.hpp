#pragma once
// Proportional-integral observer of (w_r, w_b, twist, T_f) from the measured top-drive
// speed (docs/model.md §2, paper eq 13). Friction is an extended state with dT_f/dt = K4 e.
// Its design in matrix form is in sim/observer_design.hpp, apart: Eigen is costly to compile
// and only the design needs it.
#include <array>

#include "sim/scenario.hpp"
#include "sim/simulate.hpp"

namespace stickslip {

/// Monic damping-optimum target polynomial, coefficients c0..c3.
std::array<double, 4> damping_optimum_polynomial(const ObserverParams& o);

/// Extended-state estimate.
struct ObserverEstimate {
    double omega_r = 0.0;   ///< rad/s
    double omega_b = 0.0;   ///< rad/s
    double twist = 0.0;     ///< rad
    double friction = 0.0;  ///< N m
};

/// Time derivative of the estimate, given the measured top-drive speed and applied torque.
inline ObserverEstimate observer_rates(const PlantParams& p, const std::array<double, 4>& K,
                                       const ObserverEstimate& x, double measured_omega_r,
                                       double top_torque) {
    const double e = measured_omega_r - x.omega_r;
    const double string = p.c * (x.omega_r - x.omega_b) + p.k * x.twist;
    return {
        (top_torque - p.c_r * x.omega_r - string) / p.J_r + K[0] * e,
        (string - p.c_b * x.omega_b - x.friction) / p.J_b + K[1] * e,
        x.omega_r - x.omega_b + K[2] * e,
        K[3] * e,
    };
}

}  // namespace stickslip
