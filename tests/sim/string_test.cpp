// The N-element string (docs/model.md §8): the two-mass limit, wave travel, energy, convergence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/controller.hpp"
#include "plants/string/drill_string.hpp"
#include "sim/simulate.hpp"
#include "sim/stepper.hpp"
#include "plants/string/string_dynamics.hpp"
#include "test_scenarios.hpp"
#include "plants/string/string_plant.hpp"

namespace stickslip {
namespace {

using testing::five_inch;
using testing::with_string;
using testing::kFiveInchId;
using testing::kFiveInchOd;

TEST(DrillString, PaperEquivalentStringMatchesTable1) {
    const StringParams s = five_inch(1991.5, 20);
    const PlantParams p = equivalent_two_mass(s, PlantParams{});
    EXPECT_NEAR(p.k, 473.0, 0.01);
    EXPECT_NEAR(p.J_b, 374.0, 0.01);
    EXPECT_EQ(p.c, 23.2);
    EXPECT_NEAR(polar_moment(s.sections[0]), 1.1879e-5, 1e-9);
    EXPECT_NEAR(wave_speed(s.material), 3178.4, 0.1);
    EXPECT_NEAR(impedance(s.sections[0], s.material), 296.4, 0.05);
}

TEST(DrillString, ChainSplitsInertiaAndKeepsSeriesStiffnessAndDamping) {
    StringParams s = five_inch(1000.0, 7);
    s.sections.push_back({500.0, 0.1397, 0.1186});  // a 5.5" section below
    const TorsionalChain c = build_chain(s, PlantParams{});
    ASSERT_EQ(c.elements(), 7);
    EXPECT_EQ(elements_per_section(s), (std::vector<int>{5, 2}));
    double compliance = 0.0, damping_compliance = 0.0, inertia = 0.0;
    for (int i = 0; i < c.elements(); ++i) {
        compliance += 1.0 / c.stiffness[i];
        damping_compliance += 1.0 / c.damping[i];
    }
    for (double j : c.inertia) inertia += j;
    EXPECT_NEAR(1.0 / compliance, equivalent_two_mass(s, PlantParams{}).k, 1e-9);
    EXPECT_NEAR(1.0 / damping_compliance, s.c_string, 1e-12);
    const double pipe = s.material.rho_kg_m3 * (polar_moment(s.sections[0]) * 1000.0 + polar_moment(s.sections[1]) * 500.0);
    EXPECT_NEAR(inertia, PlantParams{}.J_r + s.J_bha + pipe, 1e-9);
    EXPECT_DOUBLE_EQ(c.depth_m.back(), 1500.0);
}

// One element, no pipe mass, J_BHA = J_b and k, c as Table 1: the two-mass model exactly.
TEST(StringPlant, OneMasslessElementReproducesTheTwoMassTrace) {
    StringParams s;
    s.material.rho_kg_m3 = 0.0;
    const PipeSection pipe{1.0, kFiveInchOd, kFiveInchId};
    s.sections = {{s.material.G_Pa * polar_moment(pipe) / 473.0, kFiveInchOd, kFiveInchId}};
    s.elements = 1;
    s.J_bha = 374.0;
    s.c_string = 23.2;
    for (const Scenario& base : {testing::open_loop_scenario(), testing::closed_loop_scenario(5.5)}) {
        Scenario string = base;
        string.model = std::make_shared<StringPlant>(s);  // the same design model: k = 473
        ASSERT_NEAR(equivalent_two_mass(s, base.plant).k, 473.0, 1e-9);
        for (const ControllerSpec& spec : base.controllers) {
            const RunResult a = simulate(base, spec), b = simulate(string, spec);
            EXPECT_EQ(a.metrics.stick_events, b.metrics.stick_events);
            for (const TraceColumn& c : kTraceColumns) {
                const auto &x = a.trace.*c.values, &y = b.trace.*c.values;
                ASSERT_EQ(x.size(), y.size()) << c.name;
                double scale = 0.0, worst = 0.0;
                for (std::size_t i = 0; i < x.size(); ++i) {
                    scale = std::max(scale, std::abs(x[i]));
                    worst = std::max(worst, std::abs(x[i] - y[i]));
                }
                EXPECT_LE(worst, 1e-10 * std::max(scale, 1e-300)) << c.name << " (" << controller_name(spec.kind) << ")";
            }
            EXPECT_EQ(a.trace.stuck, b.trace.stuck);
            EXPECT_EQ(b.trace.string.elements, 1);
        }
    }
}

// A torque step at the top of a string clamped at the bottom reaches the bottom after L/c:
// the bottom torque doubles there (reflection at a fixed end), so it crosses the step's
// torque at the arrival.
TEST(StringPlant, TorqueWaveArrivesAfterLengthOverWaveSpeed) {
    const double length = 3000.0, step_torque = 1000.0;
    StringParams s = five_inch(length, 300);
    s.c_string = 0.0;  // no damping: a clean front
    Scenario sc = testing::open_loop_scenario(4000);
    sc.plant.J_r = 0.01;  // a light top drive passes the step on at once (J_r/ζ = 34 µs)
    sc.plant.c_r = 0.0;
    sc.plant.W_ob = 1e9;  // the bit never breaks away: a clamped bottom
    sc.drive.torque_Nm = step_torque;
    sc.duration_s = 1.5;
    sc = with_string(sc, s);
    const RunResult r = simulate(sc, sc.controllers[0], {.output_rate_hz = 4000.0});
    const auto& st = r.trace.string;
    const int n = st.elements;
    double arrival = -1.0;
    for (std::size_t k = 0; k < r.trace.size(); ++k)
        if (st.element_torque[k * n + (n - 1)] >= step_torque) { arrival = r.trace.t_s[k]; break; }
    const double expected = length / wave_speed(s.material);
    EXPECT_NEAR(expected, 0.944, 0.001);
    EXPECT_NEAR(arrival / expected, 1.0, 0.02) << arrival << " s vs L/c = " << expected << " s";
    // Nothing reaches the bottom before the front: at 0.9 L/c it still carries < 5 %.
    const std::size_t early = static_cast<std::size_t>(0.9 * expected * 4000.0);
    EXPECT_LT(std::abs(st.element_torque[early * n + (n - 1)]), 0.05 * step_torque);
}

void expect_string_power_balance(const Scenario& sc, const ControllerSpec& spec) {
    const ObserverDesign design = design_observer(sc.plant, sc.observer);
    const Controller controller(spec, sc);
    const StringDynamics dyn(sc, controller, design.gains);
    const StringStepper stepper(dyn);
    StringDynamics::State x = dyn.initial_state(sc.initial);
    BitMode mode = stepper.initial_mode(0.0, x);
    const long steps = std::lround(sc.duration_s * sc.steps_per_second);
    int entries = 0;
    for (long k = 0; k < steps; ++k)
        entries += stepper.step(double(k) / sc.steps_per_second, 1.0 / sc.steps_per_second, x, mode);
    const double in = x[dyn.work_in()], lost = x[dyn.work_lost()];
    EXPECT_GT(in, 1e6);
    EXPECT_GT(entries, 0) << "the run should stick-slip, so the switching is audited too";
    EXPECT_NEAR((in - lost - dyn.stored_energy(x)) / in, 0.0, 1e-7) << "input " << in << " J, lost " << lost << " J";
}

// The trace carries the simulated chain's node depths, once per run, for the renderer; a
// two-mass trace has none. (Not in the pinned trace hash: they are not samples.)
TEST(StringPlant, TraceCarriesTheChainsNodeDepths) {
    Scenario sc = with_string(testing::open_loop_scenario(), five_inch(1991.5, 20));
    sc.duration_s = 0.5;
    const RunResult r = simulate(sc, sc.controllers[0]);
    EXPECT_EQ(r.trace.string.node_depth_m, sc.model->chain(sc).depth_m);
    ASSERT_EQ(r.trace.string.node_depth_m.size(), 21u);
    EXPECT_EQ(r.trace.string.node_depth_m.back(), 1991.5);  // exactly the length
    EXPECT_TRUE(simulate(testing::open_loop_scenario(), ControllerSpec{}).trace.string.node_depth_m.empty());
}

TEST(StringPlant, OpenLoopStickSlipConservesEnergy) {
    StringParams s = five_inch(1991.5, 20);
    s.c_mud_per_m = 0.05;
    Scenario sc = with_string(testing::open_loop_scenario(), s);
    expect_string_power_balance(sc, sc.controllers[0]);
}

TEST(StringPlant, ClosedLoopConservesEnergy) {
    const Scenario sc = with_string(testing::closed_loop_scenario(5.5), five_inch(1991.5, 20));
    expect_string_power_balance(sc, testing::example_controller(ControllerKind::Pid));
}

/// Bit speed at the end of a smooth (slipping) open-loop run of the paper-equivalent string.
double smooth_bit_speed(int elements, int steps_per_second) {
    Scenario sc = testing::open_loop_scenario(steps_per_second);
    sc.drive.torque_Nm = 20000.0;
    const double w = steady_speed_for_torque(sc.plant, sc.drive.torque_Nm);
    sc.initial = {w, w, 0.0};  // from an untwisted string: waves, but the bit never sticks
    sc.duration_s = 3.0;
    sc = with_string(sc, five_inch(1991.5, elements));
    const RunResult r = simulate(sc, sc.controllers[0], {.output_rate_hz = double(steps_per_second)});
    EXPECT_EQ(r.metrics.stick_events, 0);
    return r.trace.omega_b.back();
}

TEST(StringPlant, ConvergesInTheStep) {
    const double reference = smooth_bit_speed(20, 9600);
    const double e1 = std::abs(smooth_bit_speed(20, 300) - reference);
    const double e2 = std::abs(smooth_bit_speed(20, 600) - reference);
    EXPECT_GT(e1 / e2, 11.0) << e1 << " " << e2;  // fourth order: ~16x per halving
}

TEST(StringPlant, ConvergesInTheElementCount) {
    // d_i = N c_string makes the highest mode's damping grow as N²: 80 elements need a
    // step of 1/4800 s.
    const double reference = smooth_bit_speed(80, 4800);
    double previous = INFINITY;
    for (int n : {5, 10, 20, 40}) {
        const double e = std::abs(smooth_bit_speed(n, 4800) - reference);
        EXPECT_LT(e, previous) << n << " elements";
        previous = e;
    }
    EXPECT_LT(previous, 1e-2);
}

}  // namespace
}  // namespace stickslip
