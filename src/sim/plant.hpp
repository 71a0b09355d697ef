#pragma once
// Two-mass torsional pendulum with Karnopp/Stribeck bit friction (docs/model.md §1).

#include <cmath>

#include "sim/portable_exp.hpp"

namespace stickslip {

/// Drill-string parameters, SI units, defaults from the paper's Table 1.
struct PlantParams {
    double J_r = 2122.0;     ///< top-drive (rotary table) inertia, kg m²
    double J_b = 374.0;      ///< equivalent bit/BHA inertia, kg m²
    double c = 23.2;         ///< string damping, N m s/rad
    double k = 473.0;        ///< string torsional stiffness, N m/rad
    double c_r = 425.0;      ///< top-drive viscous damping, N m s/rad
    double c_b = 50.0;       ///< bit viscous damping, N m s/rad
    double W_ob = 97533.0;   ///< weight on bit, N
    double R_b = 0.156;      ///< bit radius, m
    double mu_cb = 0.5;      ///< Coulomb (kinetic) friction coefficient, -
    double mu_sb = 0.8;      ///< static friction coefficient, -
    double gamma_b = 0.9;    ///< Stribeck decay constant, -
    double v_f = 1.0;        ///< Stribeck velocity scale, rad/s
    double D_v = 0.001;      ///< Karnopp stick band on bit speed, rad/s
};

/// Static break-away torque T_sb = mu_sb W_ob R_b, N m.
double breakaway_torque(const PlantParams& p);

/// The Stribeck curve with its constants folded, for the integrator's inner loop.
struct StribeckCurve {
    explicit StribeckCurve(const PlantParams& p) : StribeckCurve(p, p.W_ob) {}
    /// The same at weight on bit W_ob, N.
    StribeckCurve(const PlantParams& p, double W_ob) : StribeckCurve(p, W_ob, p.gamma_b / p.v_f) {}
    /// The same with the decay gamma_b / v_f already divided out (a weight-on-bit schedule
    /// builds a curve at every step).
    StribeckCurve(const PlantParams& p, double W_ob, double decay)
        : coulomb(p.mu_cb * W_ob * p.R_b), drop((p.mu_sb - p.mu_cb) * W_ob * p.R_b), decay(decay) {}
    /// Kinetic friction torque magnitude mu_b(|w|) W_ob R_b, N m.
    double operator()(double bit_speed) const {
        return coulomb + drop * portable_exp_nonpositive(-decay * std::abs(bit_speed));
    }
    double coulomb;  ///< mu_cb W_ob R_b, N m
    double drop;     ///< (mu_sb - mu_cb) W_ob R_b, N m
    double decay;    ///< gamma_b / v_f, s/rad
};

/// Kinetic friction torque magnitude mu_b(|w|) W_ob R_b on the Stribeck curve, N m.
inline double kinetic_friction(const PlantParams& p, double bit_speed) { return StribeckCurve(p)(bit_speed); }

/// Torque carried by the string, T_t = c (w_r - w_b) + k twist, N m.
inline double string_torque(const PlantParams& p, double omega_r, double omega_b, double twist) {
    return p.c * (omega_r - omega_b) + p.k * twist;
}

/// Karnopp friction torque on the bit for the state as given (docs/model.md §1 eq 6), N m.
double karnopp_friction(const PlantParams& p, double omega_r, double omega_b, double twist);

/// Top-drive speed of the steady state for a constant top-drive torque (eq 21 with the
/// Stribeck term, solved on the rising branch), rad/s; NaN if the torque cannot hold any
/// steady slip.
double steady_speed_for_torque(const PlantParams& p, double top_torque);

/// Top-drive torque that holds a steady speed (the inverse of eq 21), N m.
double steady_torque_for_speed(const PlantParams& p, double speed);

}  // namespace stickslip
