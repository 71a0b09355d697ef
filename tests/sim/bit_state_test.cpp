// The bit's state as the lesson badge shows it: one rule with the metrics' stick-slip verdict.
#include <gtest/gtest.h>

#include <algorithm>

#include "sim/bit_state.hpp"
#include "sim/metrics.hpp"
#include "sim/simulate.hpp"
#include "test_scenarios.hpp"

namespace stickslip {
namespace {

std::size_t count(const std::vector<BitState>& s, BitState which) { return std::size_t(std::count(s.begin(), s.end(), which)); }

TEST(BitState, OpenLoopStickSlipIsStickAndSlipOnly) {
    const Scenario sc = testing::open_loop_scenario();
    const RunResult run = simulate(sc, sc.controllers[0]);
    ASSERT_EQ(vibration_of(run.metrics), Vibration::StickSlip);
    const std::vector<BitState> s = bit_states(sc, run);
    ASSERT_EQ(s.size(), run.trace.size());
    // Stuck exactly where the metrics count the bit stuck (the same band); moving is slipping.
    std::size_t window_stuck = 0, window = 0;
    const double window_from = run.trace.t_s.back() - sc.metrics_window_s;
    for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_EQ(s[i] == BitState::Stick, bit_stuck(run.trace.omega_b[i], sc.plant.D_v)) << i;
        if (s[i] != BitState::Stick) {
            EXPECT_EQ(s[i], BitState::Slip) << "t = " << run.trace.t_s[i];
        }
        if (run.trace.t_s[i] > window_from + 1e-9) {
            ++window;
            window_stuck += s[i] == BitState::Stick;
        }
    }
    EXPECT_NEAR(double(window_stuck) / double(window), run.metrics.stick_fraction, 0.01);
    EXPECT_GT(count(s, BitState::Slip), s.size() / 2);
}

TEST(BitState, ABitThatBreaksAwayOnceAndNeverSticksAgainIsDrillingNotSlipping) {
    Scenario sc = testing::closed_loop_scenario(9.32);
    sc.controllers = {testing::example_controller(ControllerKind::Pid)};
    const RunResult run = simulate(sc, sc.controllers[0]);
    ASSERT_NE(vibration_of(run.metrics), Vibration::StickSlip);
    const std::vector<BitState> s = bit_states(sc, run);
    EXPECT_EQ(s.front(), BitState::Stick);  // at rest at the start
    EXPECT_EQ(count(s, BitState::Slip), 0u);
    EXPECT_EQ(s.back(), BitState::Drilling);
    EXPECT_GT(count(s, BitState::Drilling), s.size() * 9 / 10);
}

TEST(BitState, ABreakAwayFromRestIsNotSlipEvenWhenTheWindowSeesTheStart) {
    // A run so short that the metrics' window holds the start at rest: the verdict is
    // stick-slip (stuck time in the window), yet the bit stuck once, at rest, and then turned.
    Scenario sc = testing::closed_loop_scenario(9.32);
    sc.controllers = {testing::example_controller(ControllerKind::Pid)};
    sc.duration_s = 12;
    sc.metrics_window_s = 12;
    const RunResult run = simulate(sc, sc.controllers[0]);
    ASSERT_EQ(vibration_of(run.metrics), Vibration::StickSlip);
    const std::vector<BitState> s = bit_states(sc, run);
    EXPECT_EQ(count(s, BitState::Slip), 0u);
    EXPECT_EQ(s.back(), BitState::Drilling);
}

TEST(BitState, NoWeightOnTheBitIsOffBottomUntilTagBottom) {
    Scenario sc = testing::closed_loop_scenario(9.32);
    sc.controllers = {testing::example_controller(ControllerKind::Pid)};
    sc.duration_s = 30;
    sc.W_ob_schedule = Schedule({{0, 0}, {10, 0}, {20, sc.plant.W_ob}});
    const RunResult run = simulate(sc, sc.controllers[0]);
    const std::vector<BitState> s = bit_states(sc, run);
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double t = run.trace.t_s[i];
        if (t <= 10.0) {
            EXPECT_EQ(s[i], BitState::OffBottom) << "t = " << t;
        } else {
            EXPECT_NE(s[i], BitState::OffBottom) << "t = " << t;
        }
    }
    EXPECT_STREQ(bit_state_label(BitState::OffBottom), "OFF BOTTOM");
    EXPECT_STREQ(bit_state_label(BitState::Drilling), "DRILLING");
}

}  // namespace
}  // namespace stickslip
