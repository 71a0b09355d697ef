// Each control law on a hand-computed case (docs/model.md §3).
#include <gtest/gtest.h>

#include "sim/controller.hpp"
#include "sim/controllers/parts.hpp"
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
const ControllerMemory kMemory{{0.4, 0.6, 0.3}};  // PID integral, PID filter, sigma (the paper layout)

TEST(Controller, SlidingMode) {
    const auto smc = make_sliding_mode(PlantParams{}, SmcGains{0.5, 1.0, 2.0, 1.0});
    // s = (5 - 6) + 0.5 * 0.3 = -0.85, sat(s) = -0.85
    // u = 448.2*5 - 23.2*4 + 473*20 + 2122 * (0.1 - 0.5*(10 - 4 - 6) + 0.85 + 1.7)
    EXPECT_NEAR(smc->torque(example_input(), kMemory), 2241.0 - 92.8 + 9460.0 + 2122.0 * 2.65, 1e-9);
    ControllerMemory rates;
    smc->memory_rates(example_input(), kMemory, 0, rates);
    EXPECT_DOUBLE_EQ(rates.slot[kSmcSigmaSlot], (5.0 - 6.0) + (5.0 - 4.0));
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
    EXPECT_DOUBLE_EQ(rates.slot[kPidIntegralSlot], 1.0);
    EXPECT_DOUBLE_EQ(rates.slot[kPidFilterSlot], 20.0 * (1.0 - 0.6));
}

TEST(Controller, PidAntiWindupHoldsTheIntegralOnlyWhenPushingIntoTheLimit) {
    const auto pid = make_pid(PidGains{2000.0, 500.0, 0.0, 20.0});
    ControllerMemory rates;
    pid->memory_rates(example_input(), kMemory, +1, rates);  // e = +1 into the upper limit
    EXPECT_EQ(rates.slot[kPidIntegralSlot], 0.0);
    rates = {};
    pid->memory_rates(example_input(), kMemory, -1, rates);  // e = +1 leaves the lower limit
    EXPECT_EQ(rates.slot[kPidIntegralSlot], 1.0);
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

TEST(Controller, ReachingFormKeepsTheFeedforwardAndOnlyTheReachingPart) {
    // docs/model.md §3: T_m = T_mf + J_r [w_ref' - lambda (2 w_r - w_b_hat - w_ref) - eps sat(s/Phi) - eta s] (+ u_pid).
    const Scenario s = testing::closed_loop_scenario();
    const ControlInput in = example_input();
    // T_mf = 6 * (425 + 50) + 8000; reaching = 2122 * (0.1 - 0.5 * 0 + 0.85 + 2 * 0.85); u_pid = 3000.
    const double t_mf = 10850.0, reaching = 2122.0 * 2.65, u_pid = 3000.0;
    EXPECT_NEAR(make_sliding_mode(s.plant, SmcGains{0.5, 1.0, 2.0, 1.0}, false)->torque(in, kMemory), reaching, 1e-9);
    auto total = [&](ControllerKind kind, const char* form) {
        ControllerSpec spec = testing::example_controller(kind);
        spec.set_choice("form", form);
        return Controller(spec, s).torque(in, kMemory);
    };
    EXPECT_NEAR(total(ControllerKind::TfSmc, "reaching"), t_mf + reaching, 1e-9);
    EXPECT_NEAR(total(ControllerKind::TfSmcPid, "reaching"), t_mf + reaching + u_pid, 1e-9);
    // The paper form (the default) adds u_smc's model inverse 448.2*5 - 23.2*4 + 473*20 on top.
    EXPECT_NEAR(total(ControllerKind::TfSmc, "paper"), t_mf + 11608.2 + reaching, 1e-9);
    EXPECT_EQ(testing::example_controller(ControllerKind::TfSmc).choice("form"), "paper");
    // The sliding surface integrates the same in both forms.
    ControllerSpec reach = testing::example_controller(ControllerKind::TfSmc);
    reach.set_choice("form", "reaching");
    ControllerMemory paper_rates, reaching_rates;
    Controller(testing::example_controller(ControllerKind::TfSmc), s).memory_rates(in, kMemory, 0, paper_rates);
    Controller(reach, s).memory_rates(in, kMemory, 0, reaching_rates);
    EXPECT_EQ(paper_rates.slot[kSmcSigmaSlot], reaching_rates.slot[kSmcSigmaSlot]);
}

TEST(Controller, NamesRoundTrip) {
    for (const auto& name : controller_names()) EXPECT_EQ(controller_name(*controller_from_name(name)), name);
    EXPECT_FALSE(controller_from_name("tf_smc").has_value());
}

}  // namespace
}  // namespace stickslip
