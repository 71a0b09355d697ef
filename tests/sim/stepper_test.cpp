// The hybrid stepper: power balance, the stick condition, convergence, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "sim/controller.hpp"
#include "sim/dynamics.hpp"
#include "sim/stepper.hpp"
#include "plants/string/string_dynamics.hpp"
#include "test_scenarios.hpp"

namespace stickslip {
namespace {

struct Rig {
    explicit Rig(const Scenario& s, const ControllerSpec& spec)
        : scenario(s), design(design_observer(s.plant, s.observer)), controller(spec, scenario),
          dynamics(scenario, controller, design.gains), stepper(dynamics) {}
    Scenario scenario;
    ObserverDesign design;
    Controller controller;
    Dynamics dynamics;
    HybridStepper stepper;
};

double stored_energy(const PlantParams& p, const State& x) {
    return 0.5 * p.J_r * x[kOmegaR] * x[kOmegaR] + 0.5 * p.J_b * x[kOmegaB] * x[kOmegaB] +
           0.5 * p.k * x[kTwist] * x[kTwist];
}

void expect_two_mass_power_balance(const Scenario& s, const ControllerSpec& spec) {
    Rig rig(s, spec);
    State x{};
    BitMode mode = rig.stepper.initial_mode(0.0, x);
    const long steps = std::lround(s.duration_s * s.steps_per_second);
    for (long k = 0; k < steps; ++k) rig.stepper.step(double(k) / s.steps_per_second, 1.0 / s.steps_per_second, x, mode);
    // Input work = dissipated work + change of stored (kinetic + elastic) energy.
    const double balance = x[kWorkIn] - x[kWorkLost] - stored_energy(s.plant, x);
    EXPECT_GT(x[kWorkIn], 1e6);
    EXPECT_NEAR(balance / x[kWorkIn], 0.0, 1e-7) << "input " << x[kWorkIn] << " J, lost " << x[kWorkLost] << " J";
}

TEST(PowerBalance, OpenLoopStickSlipConservesEnergy) {
    expect_two_mass_power_balance(testing::open_loop_scenario(), ControllerSpec{});
}

TEST(PowerBalance, ClosedLoopConservesEnergy) {
    expect_two_mass_power_balance(testing::closed_loop_scenario(), testing::example_controller(ControllerKind::TfSmcPid));
}

TEST(StickCondition, StuckBitHasZeroSpeedAndFrictionBelowBreakaway) {
    const Scenario s = testing::open_loop_scenario();
    const RunResult r = simulate(s, ControllerSpec{}, {.output_rate_hz = 300.0});
    const double tsb = breakaway_torque(s.plant);
    int stuck_samples = 0;
    for (std::size_t i = 0; i < r.trace.size(); ++i) {
        if (!r.trace.stuck[i]) continue;
        ++stuck_samples;
        EXPECT_EQ(r.trace.omega_b[i], 0.0);
        EXPECT_LT(std::abs(r.trace.T_f[i]), tsb);
    }
    EXPECT_GT(stuck_samples, 1000);
}

// A bit decelerating through zero inside one step must stick, not reverse and chatter:
// even at a coarse 0.1 s step the open-loop bit speed never goes negative.
TEST(StickCondition, CoarseStepStillSticksWithoutChatter) {
    for (int steps_per_second : {10, 30, 300}) {
        const Scenario s = testing::open_loop_scenario(steps_per_second);
        const RunResult r = simulate(s, ControllerSpec{}, {.output_rate_hz = double(steps_per_second)});
        const double lowest = *std::min_element(r.trace.omega_b.begin(), r.trace.omega_b.end());
        EXPECT_GE(lowest, 0.0) << steps_per_second << " steps/s";
        EXPECT_GE(r.metrics.stick_events, 9) << steps_per_second << " steps/s";
        EXPECT_LE(r.metrics.stick_events, 11) << steps_per_second << " steps/s";
    }
}

TEST(StickCondition, ReversesWhenTheTorqueExceedsBreakaway) {
    // A bit spinning backwards against a strongly twisted string reverses through zero.
    Scenario s = testing::open_loop_scenario();
    s.drive.torque_Nm = 30000.0;
    s.initial.omega_b = -2.0;
    s.duration_s = 3.0;
    const RunResult r = simulate(s, ControllerSpec{}, {.output_rate_hz = 300.0});
    EXPECT_LT(r.trace.omega_b.front(), 0.0);
    EXPECT_GT(r.trace.omega_b.back(), 0.0);
}

struct LimitCycle {
    double period_s;
    double peak_rad_s;
};

LimitCycle measure_limit_cycle(int steps_per_second) {
    const Scenario s = testing::open_loop_scenario(steps_per_second);
    const RunResult r = simulate(s, ControllerSpec{}, {.output_rate_hz = double(steps_per_second)});
    const auto& t = r.trace.t_s;
    const auto& w = r.trace.omega_b;
    // Period from upward crossings of 5 rad/s, interpolated linearly, after the transient.
    std::vector<double> crossings;
    double peak = 0.0;
    for (std::size_t i = 1; i < w.size(); ++i) {
        if (t[i] < 20.0) continue;
        peak = std::max(peak, w[i]);
        if (w[i - 1] < 5.0 && w[i] >= 5.0)
            crossings.push_back(t[i - 1] + (5.0 - w[i - 1]) / (w[i] - w[i - 1]) * (t[i] - t[i - 1]));
    }
    return {(crossings.back() - crossings.front()) / double(crossings.size() - 1), peak};
}

TEST(Convergence, DefaultStepMatchesA16TimesSmallerStepWithin0p1Percent) {
    const int default_rate = Scenario{}.steps_per_second;
    const LimitCycle coarse = measure_limit_cycle(default_rate);
    const LimitCycle fine = measure_limit_cycle(16 * default_rate);
    EXPECT_NEAR(coarse.period_s / fine.period_s, 1.0, 1e-3) << coarse.period_s << " vs " << fine.period_s << " s";
    EXPECT_NEAR(coarse.peak_rad_s / fine.peak_rad_s, 1.0, 1e-3) << coarse.peak_rad_s << " vs " << fine.peak_rad_s;
    // The paper's fig 3: a limit cycle of a few seconds, peaks well above the mean speed.
    EXPECT_GT(fine.period_s, 3.0);
    EXPECT_LT(fine.period_s, 8.0);
}

TEST(Convergence, FourthOrderOnASmoothClosedLoopRun) {
    // Slipping all the way (no switching): halving the step cuts the error ~16x.
    auto final_state = [](int steps_per_second) {
        Scenario s = testing::closed_loop_scenario(9.32, steps_per_second);
        s.initial = {9.0, 9.0, 16.0};
        s.duration_s = 2.0;
        const RunResult r = simulate(s, testing::example_controller(ControllerKind::TfSmcPid),
                                     {.output_rate_hz = double(steps_per_second)});
        EXPECT_EQ(r.metrics.stick_events, 0);
        return r.trace.omega_b.back();
    };
    const double reference = final_state(4800);
    const double e1 = std::abs(final_state(20) - reference);
    const double e2 = std::abs(final_state(40) - reference);
    EXPECT_GT(e1 / e2, 11.0) << e1 << " " << e2;
}

std::uint64_t trace_hash(const Trace& t) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the bytes of every sample
    auto mix = [&h](const std::vector<double>& v) {
        for (double x : v) {
            unsigned char b[sizeof x];
            std::memcpy(b, &x, sizeof x);
            for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
        }
    };
    // Every column the result files have (kTraceColumns, T_t too), the stick flags and a
    // string run's per-node samples.
    for (const TraceColumn& c : kTraceColumns) mix(t.*c.values);
    for (unsigned char stuck : t.stuck) h = (h ^ stuck) * 1099511628211ull;
    for (const auto* v : {&t.string.node_speed, &t.string.element_twist, &t.string.element_torque}) mix(*v);
    return h;
}

TEST(Determinism, TraceHashIsPinned) {
    // Pinned bit for bit: a change here means the numbers changed. If that was intended,
    // update the value (and say why in the commit). Re-pinned when the hash took in T_t, the
    // stick flags and the string samples (the runs did not change).
    const RunResult open = simulate(testing::open_loop_scenario(), ControllerSpec{});
    const RunResult closed = simulate(testing::closed_loop_scenario(5.5), testing::example_controller(ControllerKind::TfSmcPid));
    EXPECT_EQ(trace_hash(open.trace), 0xfbcea8d3ab7e1295ull) << std::hex << trace_hash(open.trace);
    EXPECT_EQ(trace_hash(closed.trace), 0x027d90f5c0191b8aull) << std::hex << trace_hash(closed.trace);
}

TEST(Determinism, IndustrialTraceHashesArePinned) {
    // The three industrial loops (docs/model.md §9) at their textbook gains on the paper-equivalent
    // string, 10 s from rest: a golden of each law's trace, bit for bit.
    Scenario s = testing::with_string(testing::closed_loop_scenario(9.32, 500), testing::five_inch(1991.5, 20));
    s.duration_s = 10.0;
    const std::pair<const char*, std::uint64_t> pinned[] = {
        {"stiff-pi", 0xc8cc54d8e87b0ad9ull}, {"soft-torque", 0xa0b31fcfbd49b129ull}, {"z-torque", 0x6c03f5b8ca33bfd8ull}};
    for (const auto& [name, hash] : pinned) {
        // Gains to 6 digits: f_c comes from an eigenvalue solve, whose last bit may differ by build.
        ControllerSpec spec = testing::textbook_controller(*controller_from_name(name), s);
        for (double& g : spec.gains) {
            char text[32];
            std::snprintf(text, sizeof text, "%.6g", g);
            g = std::strtod(text, nullptr);
        }
        const RunResult r = simulate(s, spec);
        EXPECT_EQ(trace_hash(r.trace), hash) << name << " 0x" << std::hex << trace_hash(r.trace);
    }
}

// Two string rigs stepped in turn on one thread stay bit-identical: no state is shared
// between runs (the chain's scratch torques, the controller, the bit's schedules).
TEST(Determinism, LockstepStringRunsAreBitIdentical) {
    Scenario s = testing::with_string(testing::closed_loop_scenario(5.5, 500), testing::five_inch(1991.5, 20));
    s.duration_s = 20.0;
    for (auto kind : {ControllerKind::Pid, ControllerKind::TfSmcPid}) {
        const ObserverDesign design = design_observer(s.plant, s.observer);
        const Controller ca(testing::example_controller(kind), s), cb(testing::example_controller(kind), s);
        const StringDynamics da(s, ca, design.gains), db(s, cb, design.gains);
        StringStepper a(da), b(db);
        StringDynamics::State xa = da.initial_state(s.initial), xb = db.initial_state(s.initial);
        BitMode ma = a.initial_mode(0.0, xa), mb = b.initial_mode(0.0, xb);
        for (long k = 0; k < long(s.duration_s * s.steps_per_second); ++k) {
            const double t = double(k) / s.steps_per_second;
            a.step(t, 1.0 / s.steps_per_second, xa, ma);
            b.step(t, 1.0 / s.steps_per_second, xb, mb);
            ASSERT_EQ(std::memcmp(xa.data(), xb.data(), xa.size() * sizeof(double)), 0) << "diverged at step " << k;
            ASSERT_EQ(ma.stuck, mb.stuck);
        }
    }
}

TEST(Determinism, LockstepRunsAreBitIdentical) {
    for (auto kind : {ControllerKind::Pid, ControllerKind::Smc, ControllerKind::TfSmc, ControllerKind::TfSmcPid}) {
        const Scenario s = testing::closed_loop_scenario(5.5);
        Rig a(s, testing::example_controller(kind)), b(s, testing::example_controller(kind));
        State xa{}, xb{};
        BitMode ma = a.stepper.initial_mode(0.0, xa), mb = b.stepper.initial_mode(0.0, xb);
        for (long k = 0; k < 60L * s.steps_per_second; ++k) {
            const double t = double(k) / s.steps_per_second;
            a.stepper.step(t, 1.0 / s.steps_per_second, xa, ma);
            b.stepper.step(t, 1.0 / s.steps_per_second, xb, mb);
            ASSERT_EQ(std::memcmp(xa.data(), xb.data(), sizeof xa), 0) << "diverged at step " << k;
            ASSERT_EQ(ma.stuck, mb.stuck);
        }
    }
}

}  // namespace
}  // namespace stickslip
