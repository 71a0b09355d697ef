#pragma once
// A deterministic synthetic string run (docs/model.md §8) for renderer tests and goldens: a small
// explicit integration of the lumped chain (top drive, N pipe elements, bit with Karnopp
// friction) under the synthetic speed controller. It starts from rest, so the top drive's
// first torque runs down the pipe as a wave, reflects at the stuck bit and comes back; later
// the bit sticks and slips. Only the look of the data matters; it is not the simulator.
#include <algorithm>
#include <cmath>

#include "plants/string/drill_string.hpp"
#include "synthetic_trace.hpp"
#include "plants/string/string_plant.hpp"

namespace stickslip::test {

/// The paper-equivalent string (1991.5 m of 5" pipe, BHA 312.1 kg m², docs/model.md §8) in N elements;
/// the scenario's plant is its equivalent two-mass model, as the loader makes it.
inline Scenario synthetic_string_scenario(double duration_s = 30.0, int elements = 20) {
    Scenario s = synthetic_scenario(duration_s);
    s.name = "synthetic-string";
    s.title = "Paper-equivalent string (synthetic test data)";
    StringParams sp;
    sp.sections = {PipeSection{1991.5}};
    sp.elements = elements;
    use_string_plant(s, sp);
    return s;
}

inline RunResult synthetic_string_run(const Scenario& sc, ControllerKind kind) {
    const PlantParams& p = sc.plant;
    const TorsionalChain chain = sc.model->chain(sc);
    const int N = chain.elements();
    const auto n1 = static_cast<std::size_t>(N) + 1;
    const SyntheticGains g = synthetic_gains(kind);
    // Explicit steps must resolve the stiffest element damping, d / J, which grows as N².
    const int steps_per_sample = std::max(20, N * N / 50);
    const double dt = 1.0 / (sc.output_rate_hz * steps_per_sample);
    const double T_sb = p.mu_sb * p.W_ob * p.R_b;
    const int samples = static_cast<int>(std::lround(sc.duration_s * sc.output_rate_hz)) + 1;
    const double ref = kind == ControllerKind::OpenLoop ? 0.0 : sc.drive.omega_ref;
    std::vector<double> th(n1, 0.0), w(n1, 0.0), T(static_cast<std::size_t>(N), 0.0);
    double integral = 0.0, T_f = 0.0;
    bool stuck = true;
    const auto torques = [&] {
        for (int i = 0; i < N; ++i) {
            const auto e = static_cast<std::size_t>(i);
            T[e] = chain.stiffness[e] * (th[e] - th[e + 1]) + chain.damping[e] * (w[e] - w[e + 1]);
        }
    };
    const auto friction = [&] {
        const double wb = w[n1 - 1];
        const double T_eb = T.back() - chain.drag.back() * wb;
        if (std::abs(wb) < p.D_v) {
            stuck = std::abs(T_eb) < T_sb;
            T_f = stuck ? T_eb : T_sb * (T_eb > 0 ? 1 : -1);
        } else {
            stuck = false;
            const double mu = p.mu_cb + (p.mu_sb - p.mu_cb) * std::exp(-p.gamma_b * std::abs(wb) / p.v_f);
            T_f = mu * p.W_ob * p.R_b * (wb > 0 ? 1 : -1);
        }
    };
    RunResult run;
    run.controller = kind;
    Trace& tr = run.trace;
    tr.rate_hz = sc.output_rate_hz;
    tr.string.elements = N;
    tr.string.node_depth_m = chain.depth_m;
    for (int n = 0; n < samples; ++n) {
        torques();
        friction();
        const double T_m = g.feedforward_Nm + g.K_p * (ref - w[0]) + g.K_i * integral;
        tr.t_s.push_back(n / sc.output_rate_hz);
        tr.omega_r.push_back(w[0]);
        tr.omega_b.push_back(w[n1 - 1]);
        tr.twist.push_back(th[0] - th[n1 - 1]);
        tr.phi_r.push_back(th[0]);
        tr.phi_b.push_back(th[n1 - 1]);
        tr.T_m.push_back(T_m);
        tr.T_f.push_back(T_f);
        tr.omega_b_hat.push_back(w[n1 - 1]);
        tr.T_f_hat.push_back(T_f);
        tr.omega_ref.push_back(ref);
        tr.T_t.push_back(T[0]);
        tr.stuck.push_back(stuck ? 1 : 0);
        for (std::size_t i = 0; i < n1; ++i) tr.string.node_speed.push_back(w[i]);
        for (std::size_t e = 0; e < T.size(); ++e) {
            tr.string.element_twist.push_back(th[e] - th[e + 1]);
            tr.string.element_torque.push_back(T[e]);
        }
        for (int s = 0; s < steps_per_sample; ++s) {
            torques();
            friction();
            const double Tm = g.feedforward_Nm + g.K_p * (ref - w[0]) + g.K_i * integral;
            // Semi-implicit Euler: speeds from the torques, then angles from the new speeds.
            const double wb_old = w[n1 - 1];
            for (std::size_t i = 0; i < n1; ++i) {
                const double in = i == 0 ? Tm : T[i - 1];
                const double out = i + 1 < n1 ? T[i] : T_f;
                w[i] += (in - out - chain.drag[i] * w[i]) / chain.inertia[i] * dt;
            }
            // Stuck holds the bit; a sign change inside the step ends at rest, never chattering.
            double& wb = w[n1 - 1];
            if (stuck || (wb_old > 0 && wb < 0) || (wb_old < 0 && wb > 0)) wb = 0.0;
            for (std::size_t i = 0; i < n1; ++i) th[i] += w[i] * dt;
            integral += (ref - w[0]) * dt;
        }
    }
    return run;
}

}  // namespace stickslip::test
