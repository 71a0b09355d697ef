// Plant model: Karnopp branches and the steady state of eq 21.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/controller.hpp"
#include "sim/dynamics.hpp"
#include "sim/plant.hpp"
#include "sim/simulate.hpp"
#include "test_scenarios.hpp"

namespace stickslip {
namespace {

TEST(Plant, BreakawayTorqueIsStaticFrictionTimesWobTimesRadius) {
    const PlantParams p;
    EXPECT_DOUBLE_EQ(breakaway_torque(p), 0.8 * 97533.0 * 0.156);
}

TEST(Plant, StribeckCurveFallsFromStaticToCoulomb) {
    const PlantParams p;
    EXPECT_DOUBLE_EQ(kinetic_friction(p, 0.0), breakaway_torque(p));
    EXPECT_NEAR(kinetic_friction(p, 100.0), 0.5 * p.W_ob * p.R_b, 1e-9);
    // mu_b(1 rad/s) = 0.5 + 0.3 e^-0.9
    EXPECT_NEAR(kinetic_friction(p, -1.0), (0.5 + 0.3 * std::exp(-0.9)) * p.W_ob * p.R_b, 1e-9);
}

TEST(Plant, KarnoppBranches) {
    const PlantParams p;
    const double tsb = breakaway_torque(p);
    // Stuck: friction balances the torque the string applies (T_f = T_eb).
    EXPECT_DOUBLE_EQ(karnopp_friction(p, 0.0, 0.0, 10.0), p.k * 10.0);
    // Break-away: the torque exceeds T_sb, friction saturates at T_sb in its direction.
    EXPECT_DOUBLE_EQ(karnopp_friction(p, 0.0, 0.0, -2.0 * tsb / p.k), -tsb);
    // Slip: Stribeck friction opposes the motion.
    EXPECT_DOUBLE_EQ(karnopp_friction(p, 0.0, -3.0, 0.0), -kinetic_friction(p, 3.0));
    // Inside the band |w_b| < D_v the bit still counts as stuck.
    EXPECT_DOUBLE_EQ(karnopp_friction(p, 0.0, 0.5 * p.D_v, 1.0), p.k - p.c * 0.5 * p.D_v - p.c_b * 0.5 * p.D_v);
}

TEST(SteadyState, Eq21WithTable1GivesTheCorrected925RadPerSecond) {
    // 9.2449 rad/s; docs/model.md rounds it to 9.25.
    EXPECT_NEAR(steady_speed_for_torque(PlantParams{}, 12000.0), 9.245, 0.001);
}

TEST(SteadyState, Eq21WithNavarroLopezParametersGivesThePapers932RadPerSecond) {
    PlantParams p;
    p.W_ob = 97347.0;
    p.R_b = 0.155575;
    EXPECT_NEAR(steady_speed_for_torque(p, 12000.0), 9.32, 0.005);
}

TEST(SteadyState, SpeedAndTorqueAreInverse) {
    const PlantParams p;
    const double w = steady_speed_for_torque(p, 15000.0);
    EXPECT_NEAR(steady_torque_for_speed(p, w), 15000.0, 1e-6);
}

TEST(SteadyState, TooLittleTorqueHasNoSteadySlip) {
    EXPECT_TRUE(std::isnan(steady_speed_for_torque(PlantParams{}, 3000.0)));
}

TEST(SteadyState, Eq21StateIsAnEquilibriumOfThePlant) {
    // At w_r = w_b = w*, twist = (c_b w* + T_f)/k, every plant rate vanishes.
    Scenario s = testing::open_loop_scenario();
    const PlantParams& p = s.plant;
    const double w = steady_speed_for_torque(p, s.drive.torque_Nm);
    const Controller controller(s.controllers[0], s);
    const Dynamics dynamics(s, controller, {0, 0, 0, 0});
    State x{};
    x[kOmegaR] = x[kOmegaB] = w;
    x[kTwist] = (p.c_b * w + kinetic_friction(p, w)) / p.k;
    State dx{};
    dynamics.rates(0.0, x, BitMode{false, 1.0, true}, dx);
    EXPECT_NEAR(dx[kOmegaR], 0.0, 1e-12);
    EXPECT_NEAR(dx[kOmegaB], 0.0, 1e-12);
    EXPECT_NEAR(dx[kTwist], 0.0, 1e-12);
}

TEST(SteadyState, ClosedLoopRunSettlesOnTheReference) {
    Scenario s = testing::closed_loop_scenario(9.32);
    const RunResult r = simulate(s, testing::example_controller(ControllerKind::TfSmcPid));
    EXPECT_NEAR(r.trace.omega_b.back(), 9.32, 1e-3);
    EXPECT_NEAR(r.trace.omega_r.back(), 9.32, 1e-3);
    // The steady top-drive torque is eq 21 inverted at the reference.
    EXPECT_NEAR(r.trace.T_m.back(), steady_torque_for_speed(s.plant, 9.32), 1.0);
}

}  // namespace
}  // namespace stickslip

namespace stickslip {
namespace {
TEST(PortableExp, MatchesLibmWithinTwoUlp) {
    double worst = 0.0;
    for (int i = 0; i <= 200000; ++i) {
        const double x = -40.0 * i / 200000.0;
        const double reference = std::exp(x);
        worst = std::max(worst, std::abs(portable_exp_nonpositive(x) - reference) / reference);
    }
    EXPECT_LT(worst, 4.5e-16);
    EXPECT_EQ(portable_exp_nonpositive(0.0), 1.0);
    EXPECT_EQ(portable_exp_nonpositive(-1000.0), 0.0);
}
}  // namespace
}  // namespace stickslip
