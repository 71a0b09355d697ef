// The industrial speed loops of docs/model.md §9: their textbook gains, the reflection coefficient
// they are tuned by, anti-windup, and the property they exist for -- Z-Torque absorbs a
// torsional wave that the stiff PI reflects.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/controllers/industrial.hpp"
#include "sim/simulate.hpp"
#include "test_scenarios.hpp"
#include "plants/string/string_plant.hpp"

namespace stickslip {
namespace {

using testing::five_inch;
using testing::textbook_controller;
using testing::with_string;

const ControllerKind kStiffPi = *controller_from_name("stiff-pi");
const ControllerKind kSoftTorque = *controller_from_name("soft-torque");
const ControllerKind kZTorque = *controller_from_name("z-torque");

/// The paper-equivalent string: 1991.5 m of 5" pipe, 20 elements.
Scenario paper_string(double omega_ref = 9.32) {
    Scenario s = with_string(testing::closed_loop_scenario(omega_ref, 600), five_inch(1991.5, 20));
    return s;
}

TEST(Industrial, TextbookGainsFollowFromThePipeAndTheTopDrive) {
    const Scenario s = paper_string();
    const DesignContext d = design_context(s);
    // ζ = π/32 (OD⁴ − ID⁴) √(G ρ) for 5" pipe; f_c = the top-clamped first mode of a pipe
    // with the BHA at its end: β tan β = J_pipe / J_BHA, f = β c / (2π L).
    ASSERT_TRUE(d.zeta && d.f_c_Hz);
    EXPECT_NEAR(*d.zeta, 296.4, 0.5);
    const double c = std::sqrt(79.3e9 / 7850.0), L = 1991.5;
    const double ratio = 7850.0 * polar_moment(string_params(s)->sections[0]) * L / 312.1;
    double lo = 0.0, hi = std::numbers::pi / 2;
    for (int i = 0; i < 100; ++i) ((lo + hi) / 2 * std::tan((lo + hi) / 2) < ratio ? lo : hi) = (lo + hi) / 2;
    EXPECT_NEAR(*d.f_c_Hz, lo * c / (2.0 * std::numbers::pi * L), 0.01 * *d.f_c_Hz);
    const ControllerSpec stiff = textbook_controller(kStiffPi, s);
    EXPECT_DOUBLE_EQ(stiff.gain("K_p"), 100.0 * *d.zeta);
    EXPECT_DOUBLE_EQ(stiff.gain("K_i"), 5.0 * s.plant.J_r);
    const ControllerSpec soft = textbook_controller(kSoftTorque, s);
    EXPECT_DOUBLE_EQ(soft.gain("K_p"), 4.0 * *d.zeta);
    EXPECT_DOUBLE_EQ(soft.gain("K_i"), std::pow(2.0 * std::numbers::pi * *d.f_c_Hz, 2) * s.plant.J_r);
    const ControllerSpec z = textbook_controller(kZTorque, s);
    EXPECT_DOUBLE_EQ(z.gain("Z"), 1.0 / *d.zeta);
    EXPECT_DOUBLE_EQ(z.gain("T_lp"), 1e-3);
    EXPECT_DOUBLE_EQ(z.gain("T_hp"), 10.0);
}

TEST(Industrial, SoftTorqueReflectsLeastAtTheFirstModeWith0_6) {
    const Scenario s = paper_string();
    const DesignContext d = design_context(s);
    const ControllerSpec soft = textbook_controller(kSoftTorque, s);
    auto r = [&](double f) { return reflection_coefficient(soft.gain("K_p"), soft.gain("K_i"), s.plant.J_r, *d.zeta, f); };
    double best_f = 0.0, best_r = 2.0;
    for (int i = 1; i <= 20000; ++i) {
        const double f = 1e-4 * i;  // 0.1 mHz .. 2 Hz
        if (r(f) < best_r) best_r = r(f), best_f = f;
    }
    EXPECT_NEAR(best_f, *d.f_c_Hz, 0.01 * *d.f_c_Hz);
    EXPECT_NEAR(r(*d.f_c_Hz), 0.6, 1e-12);
    EXPECT_GT(r(0.5 * *d.f_c_Hz), 0.7);  // a minimum, not a plateau
    EXPECT_GT(r(2.0 * *d.f_c_Hz), 0.7);
}

TEST(Industrial, StiffPiReflectsAbout0_98) {
    const Scenario s = paper_string();
    const DesignContext d = design_context(s);
    const ControllerSpec stiff = textbook_controller(kStiffPi, s);
    for (double f = 0.05; f <= 2.0; f += 0.01) {
        const double r = reflection_coefficient(stiff.gain("K_p"), stiff.gain("K_i"), s.plant.J_r, *d.zeta, f);
        EXPECT_GE(r, 99.0 / 101.0 - 1e-12) << f;  // |C − ζ|/|C + ζ| >= (K_p − ζ)/(K_p + ζ)
        EXPECT_LT(r, 0.995) << f;  // nearer 1 at low f, where K_i/s takes over
    }
    EXPECT_NEAR(reflection_coefficient(stiff.gain("K_p"), stiff.gain("K_i"), s.plant.J_r, *d.zeta, *d.f_c_Hz), 0.98,
                0.005);
}

TEST(Industrial, IntegratorFreezesAtTheTorqueLimit) {
    IndustrialGains g;
    g.K_p = 1000.0;
    g.K_i = 200.0;
    const auto law = make_industrial_pi(g, PlantParams{});
    ControlInput in;
    in.omega_ref = 9.0;
    in.omega_r = 4.0;
    ControllerMemory m, rates;
    m.slot[kPiIntegralSlot] = 3.0;
    EXPECT_DOUBLE_EQ(law->torque(in, m), 1000.0 * 5.0 + 200.0 * 3.0);
    law->memory_rates(in, m, 0, rates);
    EXPECT_DOUBLE_EQ(rates.slot[kPiIntegralSlot], 5.0);
    for (int saturation : {1, -1}) {
        law->memory_rates(in, m, saturation, rates);
        EXPECT_EQ(rates.slot[kPiIntegralSlot], 0.0) << saturation;
    }
}

TEST(Industrial, EncoderLowPassDelaysTheMeasuredSpeed) {
    IndustrialGains g;
    g.K_p = 1000.0;
    g.T_enc = 0.05;
    const auto law = make_industrial_pi(g, PlantParams{});
    ControlInput in;
    in.omega_ref = 9.0;
    in.omega_r = 4.0;
    ControllerMemory m = law->initial_memory(in);
    EXPECT_DOUBLE_EQ(law->torque(in, m), 5000.0);  // starts settled on the measurement
    in.omega_r = 6.0;
    EXPECT_DOUBLE_EQ(law->torque(in, m), 5000.0);  // the step is not seen yet
    ControllerMemory rates;
    law->memory_rates(in, m, 0, rates);
    EXPECT_DOUBLE_EQ(rates.slot[kEncoderSlot], 2.0 / 0.05);
}

/// Peak-to-peak bit speed over [from, to) s, rad/s.
double bit_swing(const RunResult& r, double from, double to) {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < r.trace.t_s.size(); ++i)
        if (r.trace.t_s[i] >= from && r.trace.t_s[i] < to)
            lo = std::min(lo, r.trace.omega_b[i]), hi = std::max(hi, r.trace.omega_b[i]);
    return hi - lo;
}

// DrillPyze's off-bottom spin-up (tests/test_dynamics.py): the top drive steps to 60 rpm
// with the bit off bottom (W_ob 1 N), so the only thing that moves the bit is the torsional
// wave the step sends down. The stiff PI holds the top still and the wave reflects there
// (r = 0.98), ringing for tens of seconds; Z-Torque makes the top a matched impedance and the
// wave leaves the string on its first return. Measured: 3.63 rad/s against 0.002 rad/s.
TEST(Industrial, ZTorqueAbsorbsTheWaveStiffPiReflects) {
    Scenario s = paper_string(2.0 * std::numbers::pi);
    s.plant.W_ob = 1.0;
    s.duration_s = 15.0;
    s.metrics_window_s = 5.0;
    const RunResult stiff = simulate(s, textbook_controller(kStiffPi, s));
    ControllerSpec z = textbook_controller(kZTorque, s);
    const RunResult measured = simulate(s, z);
    z.set_choice("pipe_torque", "estimated");
    const RunResult estimated = simulate(s, z);
    const double ringing = bit_swing(stiff, 10.0, 15.0);
    EXPECT_GT(ringing, 2.0);
    EXPECT_GT(ringing, 100.0 * bit_swing(measured, 10.0, 15.0)) << bit_swing(measured, 10.0, 15.0);
    EXPECT_GT(ringing, 100.0 * bit_swing(estimated, 10.0, 15.0)) << bit_swing(estimated, 10.0, 15.0);
}

}  // namespace
}  // namespace stickslip
