// Drilling schedules: interpolation, off bottom (no bit friction, energy balance), a
// time-varying break-away threshold while stuck, and tagging bottom on the two-mass plant
// (docs/model.md §11: above omega*, stick-slip is hard-excited).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/controller.hpp"
#include "sim/dynamics.hpp"
#include "sim/schedule.hpp"
#include "sim/simulate.hpp"
#include "sim/stepper.hpp"
#include "test_scenarios.hpp"

namespace stickslip {
namespace {

TEST(Schedule, InterpolatesAndHoldsTheLastValue) {
    const Schedule s({{0, 0}, {10, 0}, {20, 100}, {30, 50}});
    EXPECT_EQ(s.at(0), 0);
    EXPECT_EQ(s.at(10), 0);
    EXPECT_EQ(s.at(15), 50);
    EXPECT_EQ(s.at(20), 100);
    EXPECT_EQ(s.at(25), 75);
    EXPECT_EQ(s.at(30), 50);
    EXPECT_EQ(s.at(1e6), 50);
    EXPECT_EQ(s.slope(5), 0);
    EXPECT_EQ(s.slope(12), 10);
    EXPECT_EQ(s.slope(20), -5);  // at a point: the segment that starts there
    EXPECT_EQ(s.slope(31), 0);
    EXPECT_EQ(s.final_value(), 50);
    EXPECT_EQ(s.first_rise_from_zero(), 10);
    EXPECT_EQ(s.scaled(2).at(25), 150);
    EXPECT_EQ(Schedule({{0, 5}}).at(3), 5);
}

TEST(Schedule, RampShorthandGivesTheSameBytes) {
    // drive.ramp_s = 2 and the schedule [[0, 0], [2, 9.32]] are one reference, bit for bit.
    Scenario ramp = testing::closed_loop_scenario();
    ramp.drive.ramp_s = 2.0;
    Scenario scheduled = testing::closed_loop_scenario();
    scheduled.drive.omega_ref_schedule = Schedule({{0, 0}, {2, 9.32}});
    for (const ControllerSpec& c : ramp.controllers) {
        const Trace a = simulate(ramp, c).trace, b = simulate(scheduled, c).trace;
        for (const TraceColumn& col : kTraceColumns) ASSERT_EQ(a.*col.values, b.*col.values) << col.name;
    }
}

Scenario off_bottom(double torque_Nm) {
    Scenario s = testing::open_loop_scenario();
    s.drive.torque_Nm = torque_Nm;
    s.plant.W_ob = 0.0;
    return s;
}

TEST(OffBottom, NoBitFrictionAndTheSteadySpeedOfViscousDampingAlone) {
    Scenario s = off_bottom(5000.0);
    s.duration_s = 120.0;
    const RunResult r = simulate(s, ControllerSpec{});
    for (double f : r.trace.T_f) ASSERT_EQ(f, 0.0);
    // T_m = (c_r + c_b) w at steady state with no friction (the string rings lightly about it).
    const double mean = r.metrics.reference_rad_s;  // open loop: the window's mean bit speed
    EXPECT_NEAR(mean, 5000.0 / (s.plant.c_r + s.plant.c_b), 1e-3);
    EXPECT_EQ(r.metrics.stick_fraction, 0.0);
}

TEST(OffBottom, EnergyBalanceHolds) {
    const Scenario s = off_bottom(8000.0);
    const ObserverDesign design = design_observer(s.plant, s.observer);
    const Controller controller(ControllerSpec{}, s);
    const Dynamics dynamics(s, controller, design.gains);
    const HybridStepper stepper(dynamics);
    State x{};
    BitMode mode = stepper.initial_mode(0.0, x);
    for (long k = 0; k < 18000; ++k) stepper.step(k / 300.0, 1.0 / 300.0, x, mode);
    const PlantParams& p = s.plant;
    const double stored = 0.5 * p.J_r * x[kOmegaR] * x[kOmegaR] + 0.5 * p.J_b * x[kOmegaB] * x[kOmegaB] +
                          0.5 * p.k * x[kTwist] * x[kTwist];
    EXPECT_GT(x[kWorkIn], 1e6);
    EXPECT_NEAR((x[kWorkIn] - x[kWorkLost] - stored) / x[kWorkIn], 0.0, 1e-7);
}

TEST(BreakawayFollowsWeight, HandMadeNumbers) {
    // A stuck bit whose string torque is held at 10 kN m: T_sb = 0.8 W_ob 0.156 m reaches it when
    // W_ob falls to 10000 / (0.8 * 0.156) = 80128.2 N. With W_ob ramping from 97533 N at 1 s down
    // to 70000 N at 2 s, that is at t = 1 + (97533 - 80128.2) / 27533 = 1.6321 s.
    Scenario s = testing::open_loop_scenario();
    s.drive.torque_Nm = 10000.0;
    s.W_ob_schedule = Schedule({{0, 97533}, {1, 97533}, {2, 70000}});
    s.plant.W_ob = 70000;
    s.initial.twist = 10000.0 / s.plant.k;  // the string already wound to 10 kN m
    s.plant.J_r = 1e9;                       // a top drive that does not move: the torque stays
    s.duration_s = 3.0;
    const Trace t = simulate(s, ControllerSpec{}, {.output_rate_hz = 300.0}).trace;
    double freed = -1.0;
    for (std::size_t i = 0; i < t.size() && freed < 0; ++i)
        if (!t.stuck[i]) freed = t.t_s[i];
    const double expected = 1.0 + (97533.0 - 10000.0 / (0.8 * 0.156)) / 27533.0;
    EXPECT_GT(freed, expected - 1.0 / 300.0);
    EXPECT_LE(freed, expected + 1.0 / 300.0);
    EXPECT_TRUE(t.stuck[static_cast<std::size_t>(std::floor(expected * 300.0)) - 1]);
}

double steady_slip_speed(const PlantParams& p, double torque) { return steady_speed_for_torque(p, torque); }

TEST(TagBottom, AboveOmegaStarTheTurningBitSettlesWithoutSticking) {
    // docs/model.md §11: open loop at 12 kN m, off bottom until 10 s, W_ob built to 97.5 kN by 20 s.
    Scenario s = testing::open_loop_scenario();
    s.W_ob_schedule = Schedule({{0, 0}, {10, 0}, {20, 97533}});
    s.duration_s = 120.0;
    const RunResult tag = simulate(s, ControllerSpec{});
    EXPECT_EQ(tag.metrics.stick_events, 0);
    const double expected = steady_slip_speed(s.plant, 12000.0);  // T_m = T_f(w) + (c_r + c_b) w
    EXPECT_NEAR(expected, 9.25, 0.01);
    EXPECT_NEAR(tag.metrics.reference_rad_s, expected, 0.01);  // the window's mean bit speed
    EXPECT_LT(tag.metrics.p2p_rad_s, 0.05);                    // lightly damped, settling
    // The same torque from rest on bottom: the limit cycle.
    const RunResult rest = simulate(testing::open_loop_scenario(), ControllerSpec{});
    EXPECT_GT(rest.metrics.stick_events, 5);
    EXPECT_GT(rest.metrics.stick_fraction, 0.1);
}

TEST(TagBottom, BelowOmegaStarTheBitSlowsDownAndStaysStuck) {
    // At 9.4 kN m the steady slip speeds (about 1.7 and 3.3 rad/s) lie below omega* = 4.9 rad/s.
    Scenario s = testing::open_loop_scenario();
    s.drive.torque_Nm = 9400.0;
    s.W_ob_schedule = Schedule({{0, 0}, {10, 0}, {20, 97533}});
    s.duration_s = 120.0;  // it slows down for about 40 s after tagging bottom, then sticks
    const RunResult r = simulate(s, ControllerSpec{});
    EXPECT_GE(r.metrics.stick_events, 1);
    EXPECT_EQ(r.trace.omega_b.back(), 0.0);
    EXPECT_EQ(r.metrics.stick_fraction, 1.0);
}

}  // namespace
}  // namespace stickslip

namespace stickslip {
namespace {

// The integrator's reader keeps the last segment; forward, backward, at the points and past
// the last one it gives Schedule's values bit for bit.
TEST(ScheduleReader, SameValuesAsTheScheduleInAnyOrder) {
    const Schedule s({{0, 0}, {10, 0}, {20, 97533}, {25, 100000}});
    const ScheduleReader r(s);
    const double times[] = {0, 3, 10, 10.5, 19.999, 20, 24, 25, 40, 0, 12, 11, 25, 2, 20, 21.25};
    for (const double t : times) {
        EXPECT_EQ(r.at(t), s.at(t)) << "t = " << t;
        EXPECT_EQ(r.slope(t), s.slope(t)) << "t = " << t;
    }
    for (int k = 0; k <= 9000; ++k) {  // an integrator's steps over 30 s
        const double t = k / 300.0;
        ASSERT_EQ(r.at(t), s.at(t)) << "t = " << t;
    }
}

}  // namespace
}  // namespace stickslip
