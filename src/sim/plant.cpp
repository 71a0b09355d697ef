#include "sim/plant.hpp"

#include <cmath>

namespace stickslip {

double breakaway_torque(const PlantParams& p) { return p.mu_sb * p.W_ob * p.R_b; }

double karnopp_friction(const PlantParams& p, double omega_r, double omega_b, double twist) {
    const double resisted = string_torque(p, omega_r, omega_b, twist) - p.c_b * omega_b;  // T_eb
    const double breakaway = breakaway_torque(p);
    if (std::abs(omega_b) < p.D_v) {
        if (std::abs(resisted) < breakaway) return resisted;
        return std::copysign(breakaway, resisted);
    }
    return std::copysign(kinetic_friction(p, omega_b), omega_b);
}

double steady_torque_for_speed(const PlantParams& p, double speed) {
    return speed * (p.c_r + p.c_b) + kinetic_friction(p, speed);
}

double steady_speed_for_torque(const PlantParams& p, double top_torque) {
    // Eq 21 with the Stribeck term: T(w) = (c_r + c_b) w + mu_b(w) W R. T falls while the
    // Stribeck drop outpaces the viscous rise, then rises; the drilling steady state is the
    // root on the rising branch, found by bisection between the minimum and T_m/(c_r + c_b).
    const double viscous = p.c_r + p.c_b;
    const double stribeck_slope = p.gamma_b / p.v_f * (p.mu_sb - p.mu_cb) * p.W_ob * p.R_b;
    double low = 0.0;
    if (viscous > 0.0 && stribeck_slope > viscous) low = std::log(stribeck_slope / viscous) * p.v_f / p.gamma_b;
    if (!(viscous > 0.0) || steady_torque_for_speed(p, low) >= top_torque) return std::nan("");
    double high = top_torque / viscous;
    for (int i = 0; i < 200 && high - low > 1e-15 * high; ++i) {
        const double mid = 0.5 * (low + high);
        if (steady_torque_for_speed(p, mid) < top_torque) low = mid; else high = mid;
    }
    return 0.5 * (low + high);
}

}  // namespace stickslip
