// Sampled controllers: the zero-order hold, the sampled PI against the continuous one, the
// rate check, a failing law, and the co-simulation step API.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "discrete_pi.hpp"
#include "base/input_error.hpp"
#include "sim/co_simulation.hpp"
#include "sim/simulate.hpp"
#include "test_scenarios.hpp"

namespace stickslip {
namespace {

using testing::discrete_pi;

// The paper's PID at the joint gains, without its derivative.
constexpr double kKp = 637.0, kKi = 1880.0;

ControllerSpec continuous_pi() {
    ControllerSpec pid = default_spec(ControllerKind::Pid);
    pid.set_gain("K_p", kKp);
    pid.set_gain("K_i", kKi);
    pid.set_gain("K_d", 0.0);
    return pid;
}

TEST(Sampled, TorqueIsHeldBetweenSamples) {
    const Scenario s = testing::closed_loop_scenario();
    const RunResult r = simulate(s, discrete_pi(kKp, kKi, 100.0), {.output_rate_hz = 300.0});
    ASSERT_EQ(r.trace.size(), 18001u);
    int changes = 0;
    for (std::size_t i = 1; i < r.trace.size(); ++i) {
        if (i % 3 != 0) EXPECT_EQ(r.trace.T_m[i], r.trace.T_m[i - 1]) << "t = " << r.trace.t_s[i];
        else changes += r.trace.T_m[i] != r.trace.T_m[i - 1];
    }
    EXPECT_GT(changes, 5000);  // a new torque at (nearly) every sample instant
}

TEST(Sampled, TorqueLimitClipsTheHeldValue) {
    Scenario s = testing::closed_loop_scenario();
    s.torque_limit_Nm = 8000.0;
    const RunResult r = simulate(s, discrete_pi(kKp, kKi, 100.0), {.output_rate_hz = 100.0});
    double peak = 0.0;
    for (double T : r.trace.T_m) peak = std::max(peak, std::abs(T));
    EXPECT_EQ(peak, 8000.0);
}

TEST(Sampled, TorqueLimitedTimeCountsTheClippedSamples) {
    Scenario s = testing::closed_loop_scenario();
    EXPECT_EQ(simulate(s, continuous_pi(), {.keep_trace = false}).metrics.torque_limited_s, 0.0);  // no limit
    s.torque_limit_Nm = 8000.0;
    const RunResult r = simulate(s, continuous_pi(), {.output_rate_hz = 300.0});  // every step in the trace
    int at_limit = 0;
    for (double T : r.trace.T_m) at_limit += std::abs(T) == 8000.0;
    ASSERT_GT(at_limit, 30);  // the start-up asks for more than 8 kN m
    EXPECT_NEAR(r.metrics.torque_limited_s, at_limit / 300.0, 1e-12);
}

TEST(Sampled, PiAtTheStepRateFollowsTheContinuousPi) {
    const Scenario s = testing::closed_loop_scenario();
    const Metrics c = simulate(s, continuous_pi(), {.keep_trace = false}).metrics;
    const Metrics d = simulate(s, discrete_pi(kKp, kKi, 300.0), {.keep_trace = false}).metrics;
    ASSERT_TRUE(c.settling_time_s && d.settling_time_s);
    EXPECT_NEAR(d.overshoot_pct, c.overshoot_pct, 0.01 * c.overshoot_pct);
    EXPECT_NEAR(*d.settling_time_s, *c.settling_time_s, 0.01 * *c.settling_time_s);
    EXPECT_NEAR(d.itae, c.itae, 0.01 * c.itae);
    EXPECT_NEAR(d.p2p_rad_s, c.p2p_rad_s, 0.005);
    EXPECT_TRUE(c.suppressed);
    EXPECT_TRUE(d.suppressed);
}

TEST(Sampled, SlowerSamplingMovesAwayFromTheContinuousPi) {
    // docs/model.md §10's figure: at 100 Hz the bit speed differs from the continuous PI's by up to
    // 0.06 rad/s in the first 10 s, at the step rate by much less.
    const Scenario s = testing::closed_loop_scenario();
    const Trace c = simulate(s, continuous_pi(), {.output_rate_hz = 100.0}).trace;
    const auto gap = [&](double rate) {
        const Trace d = simulate(s, discrete_pi(kKp, kKi, rate), {.output_rate_hz = 100.0}).trace;
        double worst = 0.0;
        for (std::size_t i = 0; i <= 1000; ++i) worst = std::max(worst, std::abs(d.omega_b[i] - c.omega_b[i]));
        return worst;
    };
    const double at_300 = gap(300.0), at_100 = gap(100.0);
    EXPECT_LT(at_300, at_100);
    EXPECT_LT(at_100, 0.2);
    RecordProperty("gap_300_Hz", std::to_string(at_300));
    RecordProperty("gap_100_Hz", std::to_string(at_100));
}

TEST(Sampled, RateThatDoesNotDivideTheStepIsBadInput) {
    const Scenario s = testing::closed_loop_scenario();  // 300 steps/s
    try {
        simulate(s, discrete_pi(kKp, kKi, 120.0));
        FAIL() << "120 Hz accepted at 300 steps/s";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("discrete-pi: sample_rate_hz = 120 Hz"), std::string::npos) << m;
        EXPECT_NE(m.find("(nearest: 150 Hz or 100 Hz)"), std::string::npos) << m;
        EXPECT_NE(m.find("solver.dt_s = 1/600 s"), std::string::npos) << m;
    }
    for (double ok : {300.0, 150.0, 100.0, 75.0}) EXPECT_NO_THROW(simulate(s, discrete_pi(kKp, kKi, ok)));
}

class FailingLaw final : public SampledLaw {
public:
    explicit FailingLaw(double value) : value_(value) {}
    double step(const stickslip_measurement& m) override { return m.t_s < 2.0 ? 100.0 : value_; }

private:
    double value_;
};

class FailingSource final : public SampledSource {
public:
    double sample_rate_hz() const override { return 100.0; }
    std::string origin() const override { return "test"; }
    std::string identity() const override { return "test:failing"; }
    std::vector<std::pair<std::string, std::string>> provenance() const override { return {}; }
    std::unique_ptr<SampledLaw> create(const std::string&, const stickslip_design&, const std::vector<std::string>&,
                                       const std::vector<double>&) const override {
        return std::make_unique<FailingLaw>(std::numeric_limits<double>::quiet_NaN());
    }
};

TEST(Sampled, NonFiniteTorqueStopsTheRunNamingControllerAndTime) {
    const ControllerSpec spec{user_controller("nan-law", {}), {}, {}, std::make_shared<const FailingSource>()};
    try {
        simulate(testing::closed_loop_scenario(), spec);
        FAIL() << "a NaN torque ran on";
    } catch (const ControllerFailure& e) {
        EXPECT_EQ(e.time_s, 2.0);
        EXPECT_STREQ(e.what(), "nan-law: the torque at t = 2.0000 s is not finite (nan); the run stopped");
    }
}

TEST(Sampled, LawsSeeTheMeasurementsNotTheBitSpeed) {
    // What the law reads at t_k is the state at t_k: the top-drive speed, the observer, the
    // torque held over the last period; checked against the trace of the same run.
    struct Recorder final : SampledLaw {
        std::vector<stickslip_measurement>* seen;
        double step(const stickslip_measurement& m) override {
            seen->push_back(m);
            return 5000.0 + 10.0 * m.t_s;
        }
    };
    static std::vector<stickslip_measurement> seen;
    struct Source final : SampledSource {
        double sample_rate_hz() const override { return 100.0; }
        std::string origin() const override { return "test"; }
        std::string identity() const override { return "test:recorder"; }
        std::vector<std::pair<std::string, std::string>> provenance() const override { return {}; }
        std::unique_ptr<SampledLaw> create(const std::string&, const stickslip_design& d, const std::vector<std::string>&,
                                           const std::vector<double>&) const override {
            EXPECT_EQ(d.dt_s, 0.01);
            EXPECT_EQ(d.J_r, 2122.0);
            EXPECT_EQ(d.zeta, 0.0);  // two-mass plant
            EXPECT_TRUE(std::isinf(d.torque_limit_Nm));
            auto r = std::make_unique<Recorder>();
            r->seen = &seen;
            return r;
        }
    };
    seen.clear();
    const Scenario s = testing::closed_loop_scenario();
    const ControllerSpec spec{user_controller("recorder", {}), {}, {}, std::make_shared<const Source>()};
    const Trace t = simulate(s, spec, {.output_rate_hz = 100.0}).trace;
    ASSERT_EQ(seen.size(), t.size());
    for (std::size_t k = 0; k < seen.size(); k += 250) {
        const stickslip_measurement& m = seen[k];
        EXPECT_EQ(m.t_s, t.t_s[k]);
        EXPECT_EQ(m.dt_s, 0.01);
        EXPECT_EQ(m.omega_r, t.omega_r[k]);
        EXPECT_EQ(m.omega_ref, t.omega_ref[k]);
        EXPECT_EQ(m.omega_b_hat, t.omega_b_hat[k]);
        EXPECT_EQ(m.T_f_hat, t.T_f_hat[k]);
        EXPECT_EQ(m.pipe_torque_Nm, t.T_t[k]);
        EXPECT_EQ(m.W_ob_N, s.plant.W_ob);
        EXPECT_EQ(m.top_torque_Nm, k == 0 ? 0.0 : t.T_m[k - 1]);
    }
}

TEST(CoSimulation, HoldingTorquesStepByStepIsTheSampledRun) {
    // A co-simulation driven by the discrete PI from outside gives the run of the same law inside.
    const Scenario s = testing::closed_loop_scenario();
    const Trace inside = simulate(s, discrete_pi(kKp, kKi, 100.0), {.output_rate_hz = 100.0}).trace;
    CoSimulation sim(s, 100.0);
    testing::DiscretePiLaw law(kKp, kKi);
    stickslip_measurement m = sim.measurement();
    for (std::size_t k = 0; k + 1 < inside.size(); ++k) {
        ASSERT_EQ(m.omega_r, inside.omega_r[k]) << "t = " << m.t_s;
        m = sim.step(law.step(m));
    }
    EXPECT_EQ(sim.time_s(), 60.0);
    EXPECT_EQ(sim.state().values[1].second, inside.omega_b.back());
}

TEST(CoSimulation, RefusesAnUnfitRateAndANonFiniteTorque) {
    const Scenario s = testing::closed_loop_scenario();
    EXPECT_THROW(CoSimulation(s, 70.0), InputError);
    CoSimulation sim(s, 100.0);
    EXPECT_THROW(sim.step(std::numeric_limits<double>::infinity()), InputError);
    const PlantState p = sim.state();
    EXPECT_EQ(p.values.front().first, "omega_r");
    EXPECT_TRUE(p.node_speed.empty());
}

TEST(CoSimulation, StringPlantGivesNodes) {
    const Scenario s = testing::with_string(testing::closed_loop_scenario(9.32, 500), testing::five_inch(1991.5, 20));
    CoSimulation sim(s, 100.0);
    for (int i = 0; i < 100; ++i) sim.step(12000.0);
    const PlantState p = sim.state();
    EXPECT_EQ(p.node_speed.size(), 21u);
    EXPECT_EQ(p.element_twist.size(), 20u);
    EXPECT_GT(sim.design().zeta, 290.0);
    EXPECT_GT(sim.design().f_c_Hz, 0.1);
}

}  // namespace
}  // namespace stickslip
