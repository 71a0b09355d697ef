// Each control law on a hand-computed case (SPEC §3).
#include <gtest/gtest.h>

#include "sim/controller.hpp"
#include "test_scenarios.hpp"

namespace stickslip {
namespace {

// w_r = 5, w_b_hat = 4, twist_hat = 20 rad, T_f_hat = 8000 N m, ref = 6 rad/s rising 0.1 rad/s².
ControlInput example_input() {
    ControlInput in;
    in.omega_ref = 6.0;
    in.omega_ref_rate = 0.1;
    in.omega_r = 5.0;
    in.estimate = {5.5, 4.0, 20.0, 8000.0};
    return in;
}
const ControllerMemory kMemory{0.4, 0.6, 0.3};  // PID integral, PID filter, sigma

TEST(Controller, SlidingMode) {
    const auto smc = make_sliding_mode(PlantParams{}, SmcGains{0.5, 1.0, 2.0, 1.0});
    // s = (5 - 6) + 0.5 * 0.3 = -0.85, sat(s) = -0.85
    // u = 448.2*5 - 23.2*4 + 473*20 + 2122 * (0.1 - 0.5*(10 - 4 - 6) + 0.85 + 1.7)
    EXPECT_NEAR(smc->torque(example_input(), kMemory), 2241.0 - 92.8 + 9460.0 + 2122.0 * 2.65, 1e-9);
    ControllerMemory rates;
    smc->memory_rates(example_input(), kMemory, 0, rates);
    EXPECT_DOUBLE_EQ(rates.smc_sigma, (5.0 - 6.0) + (5.0 - 4.0));
}

TEST(Controller, SlidingModeSaturatesOutsideTheBoundaryLayer) {
    const auto smc = make_sliding_mode(PlantParams{}, SmcGains{0.0, 3.0, 0.0, 0.5});
    ControlInput in = example_input();
    in.omega_ref_rate = 0.0;
    // s = -1, s / 0.5 = -2 -> sat = -1: the switching term gives +J_r epsilon.
    const double base = 2241.0 - 92.8 + 9460.0;
    EXPECT_NEAR(smc->torque(in, kMemory), base + 2122.0 * 3.0, 1e-9);
}

TEST(Controller, TorqueFeedforwardIsEq18) {
    const auto ff = make_torque_feedforward(PlantParams{});
    EXPECT_DOUBLE_EQ(ff->torque(example_input(), kMemory), 6.0 * (425.0 + 50.0) + 8000.0);
}

TEST(Controller, PidWithFilteredDerivative) {
    const auto pid = make_pid(PidGains{2000.0, 500.0, 100.0, 20.0});
    // e = 1: 2000*1 + 500*0.4 + 100*20*(1 - 0.6)
    EXPECT_DOUBLE_EQ(pid->torque(example_input(), kMemory), 2000.0 + 200.0 + 800.0);
    ControllerMemory rates;
    pid->memory_rates(example_input(), kMemory, 0, rates);
    EXPECT_DOUBLE_EQ(rates.pid_integral, 1.0);
    EXPECT_DOUBLE_EQ(rates.pid_filter, 20.0 * (1.0 - 0.6));
}

TEST(Controller, PidAntiWindupHoldsTheIntegralOnlyWhenPushingIntoTheLimit) {
    const auto pid = make_pid(PidGains{2000.0, 500.0, 0.0, 20.0});
    ControllerMemory rates;
    pid->memory_rates(example_input(), kMemory, +1, rates);  // e = +1 into the upper limit
    EXPECT_EQ(rates.pid_integral, 0.0);
    rates = {};
    pid->memory_rates(example_input(), kMemory, -1, rates);  // e = +1 leaves the lower limit
    EXPECT_EQ(rates.pid_integral, 1.0);
}

TEST(Controller, CompositesAreSumsOfTheirParts) {
    const Scenario s = testing::closed_loop_scenario();
    const ControlInput in = example_input();
    const double smc = make_sliding_mode(s.plant, SmcGains{0.5, 1.0, 2.0, 1.0})->torque(in, kMemory);
    const double ff = make_torque_feedforward(s.plant)->torque(in, kMemory);
    const double pid = make_pid(PidGains{2000.0, 500.0, 100.0, 20.0})->torque(in, kMemory);
    auto total = [&](ControllerKind kind) { return Controller(testing::example_controller(kind), s).torque(in, kMemory); };
    EXPECT_DOUBLE_EQ(total(ControllerKind::Smc), smc);
    EXPECT_DOUBLE_EQ(total(ControllerKind::TfSmc), ff + smc);
    EXPECT_DOUBLE_EQ(total(ControllerKind::TfSmcPid), ff + smc + pid);
    EXPECT_DOUBLE_EQ(total(ControllerKind::Pid), pid);
    EXPECT_NEAR(total(ControllerKind::TfSmcPid), 10850.0 + 17231.5 + 3000.0, 1e-9);
}

TEST(Controller, NamesRoundTrip) {
    for (const auto& name : controller_names()) EXPECT_EQ(controller_name(*controller_from_name(name)), name);
    EXPECT_FALSE(controller_from_name("tf_smc").has_value());
}

}  // namespace
}  // namespace stickslip
