#pragma once
// Deterministic synthetic runs for renderer tests and benchmarks: a small explicit integration
// of the two-mass pendulum with Karnopp friction under simple made-up controllers. Only the
// look of the data matters here (stick-slip, convergence); it is not the simulator.
#include <cmath>
#include <vector>

#include "sim/scenario.hpp"
#include "sim/simulate.hpp"

namespace stickslip::test {

inline Scenario synthetic_scenario(double duration_s = 30.0) {
    Scenario s;
    s.name = "synthetic";
    s.title = "Nominal drilling (synthetic test data)";
    s.duration_s = duration_s;
    s.drive.omega_ref = 9.32;
    s.output_rate_hz = 100.0;
    return s;
}

struct SyntheticGains {
    double feedforward_Nm;  ///< constant torque added
    double K_p;             ///< on top-drive speed error, N m s/rad
    double K_i;             ///< on its integral, N m/rad
    double K_b;             ///< on bit speed error, N m s/rad
};

inline SyntheticGains synthetic_gains(ControllerKind kind) {
    if (kind == ControllerKind::OpenLoop) return {12000.0, 0.0, 0.0, 0.0};
    // Made up to give the four tiles different stories: persistent stick-slip, slow,
    // faster and fastest convergence.
    if (kind == ControllerKind::Pid) return {0.0, 5000.0, 2000.0, 0.0};
    if (kind == ControllerKind::Smc) return {0.0, 900.0, 500.0, 0.0};
    if (kind == ControllerKind::TfSmc) return {0.0, 3000.0, 1500.0, 0.0};
    if (kind == ControllerKind::TfSmcPid) return {8000.0, 2000.0, 1000.0, 0.0};
    return {};
}

inline RunResult synthetic_run(const Scenario& sc, ControllerKind kind) {
    const PlantParams& p = sc.plant;
    const SyntheticGains g = synthetic_gains(kind);
    const int steps_per_sample = 10;
    const double dt = 1.0 / (sc.output_rate_hz * steps_per_sample);
    const double T_sb = p.mu_sb * p.W_ob * p.R_b;
    const int samples = static_cast<int>(std::lround(sc.duration_s * sc.output_rate_hz)) + 1;
    RunResult run;
    run.controller = kind;
    Trace& tr = run.trace;
    tr.rate_hz = sc.output_rate_hz;
    double wr = 0, wb = 0, phr = 0, phb = 0, integral = 0, wb_hat = 0, tf_hat = 0;
    const double ref = kind == ControllerKind::OpenLoop ? 0.0 : sc.drive.omega_ref;
    for (int n = 0; n < samples; ++n) {
        const double tw = phr - phb;
        const double T_t = p.c * (wr - wb) + p.k * tw;
        const double T_m = g.feedforward_Nm + g.K_p * (ref - wr) + g.K_i * integral + g.K_b * (ref - wb);
        double T_f;
        bool stuck = false;
        const double T_eb = T_t - p.c_b * wb;
        if (std::abs(wb) < p.D_v) {
            stuck = std::abs(T_eb) < T_sb;
            T_f = stuck ? T_eb : T_sb * (T_eb > 0 ? 1 : -1);
        } else {
            const double mu = p.mu_cb + (p.mu_sb - p.mu_cb) * std::exp(-p.gamma_b * std::abs(wb) / p.v_f);
            T_f = mu * p.W_ob * p.R_b * (wb > 0 ? 1 : -1);
        }
        tr.t_s.push_back(n / sc.output_rate_hz);
        tr.omega_r.push_back(wr);
        tr.omega_b.push_back(wb);
        tr.twist.push_back(tw);
        tr.phi_r.push_back(phr);
        tr.phi_b.push_back(phb);
        tr.T_m.push_back(T_m);
        tr.T_f.push_back(T_f);
        tr.omega_b_hat.push_back(wb_hat);
        tr.T_f_hat.push_back(tf_hat);
        tr.omega_ref.push_back(ref);
        tr.T_t.push_back(string_torque(p, wr, wb, tw));
        tr.stuck.push_back(stuck ? 1 : 0);
        for (int s = 0; s < steps_per_sample; ++s) {
            const double twist = phr - phb;
            const double Tt = p.c * (wr - wb) + p.k * twist;
            const double Tm = g.feedforward_Nm + g.K_p * (ref - wr) + g.K_i * integral + g.K_b * (ref - wb);
            const double Teb = Tt - p.c_b * wb;
            double Tf;
            if (std::abs(wb) < p.D_v && std::abs(Teb) < T_sb) {
                Tf = Teb;
            } else if (std::abs(wb) < p.D_v) {
                Tf = T_sb * (Teb > 0 ? 1 : -1);
            } else {
                const double mu = p.mu_cb + (p.mu_sb - p.mu_cb) * std::exp(-p.gamma_b * std::abs(wb) / p.v_f);
                Tf = mu * p.W_ob * p.R_b * (wb > 0 ? 1 : -1);
            }
            const double dwr = (Tm - p.c_r * wr - Tt) / p.J_r;
            const double dwb = (Tt - p.c_b * wb - Tf) / p.J_b;
            wr += dwr * dt;
            const double wb_new = wb + dwb * dt;
            // A sign change inside the step ends stuck, never chattering through zero.
            wb = (wb > 0 && wb_new < 0) || (wb < 0 && wb_new > 0) ? 0.0 : wb_new;
            if (std::abs(wb) < p.D_v && std::abs(Teb) < T_sb) wb = 0.0;
            phr += wr * dt;
            phb += wb * dt;
            integral += (ref - wr) * dt;
            // Stand-in observer: a first-order lag of the true values.
            wb_hat += (wb - wb_hat) * dt / 0.25;
            tf_hat += (Tf - tf_hat) * dt / 0.25;
        }
    }
    return run;
}

/// The four closed-loop controllers on the same scenario, in the paper's order.
inline std::vector<RunResult> synthetic_quad(const Scenario& sc) {
    std::vector<RunResult> runs;
    for (ControllerKind k : {ControllerKind::Pid, ControllerKind::Smc, ControllerKind::TfSmc, ControllerKind::TfSmcPid}) {
        runs.push_back(synthetic_run(sc, k));
    }
    return runs;
}

}  // namespace stickslip::test
