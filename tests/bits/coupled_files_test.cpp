// The shipped coupled scenarios (scenarios/coupled-*.json) run every controller they name to
// the end, with the bit's axial motion bounded; the autodriller finds the bottom and holds its
// set point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "io/scenario_json.hpp"
#include "sim/bit_state.hpp"
#include "sim/simulate.hpp"

namespace stickslip {
namespace {

Scenario shipped(const std::string& name) { return load_scenario(STICKSLIP_SOURCE_DIR "/scenarios/" + name + ".json"); }

TEST(CoupledFiles, EveryControllerRunsWithTheBitBounded) {
    for (const char* name : {"coupled-reference", "coupled-string", "coupled-autodriller"}) {
        const Scenario s = shipped(name);
        ASSERT_TRUE(s.bit_rock) << name;
        for (const ControllerSpec& c : s.controllers) {
            const RunResult r = simulate(s, c);
            const auto [low, high] = std::minmax_element(r.trace.V_b.begin(), r.trace.V_b.end());
            // A bit creeping off a stick once corrupted the rock surface it read (V of 100s of m/s).
            EXPECT_GT(*low, -1.0) << name << " " << controller_name(c.kind);
            EXPECT_LT(*high, 1.0) << name << " " << controller_name(c.kind);
            EXPECT_LT(*std::max_element(r.trace.W_b.begin(), r.trace.W_b.end()), 1.0e6) << name << " " << controller_name(c.kind);
            EXPECT_NEAR(*r.metrics.W_b_mean_N, 100.0e3, 3.0e3) << name << " " << controller_name(c.kind);
            EXPECT_GT(*r.metrics.rop_m_per_h, 10.0) << name << " " << controller_name(c.kind);
        }
    }
}

TEST(CoupledFiles, TheAutodrillerFindsTheBottom) {
    // Off bottom 0.2 m, set point 0 until 8 s: the block holds; then it lowers the bit, which
    // tags bottom and drills at the set point.
    const Scenario s = shipped("coupled-autodriller");
    const RunResult r = simulate(s, s.controllers.front());
    const Trace& t = r.trace;
    std::size_t tag = t.size();
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t.off_bottom[i] == 0.0) { tag = i; break; }
    ASSERT_LT(tag, t.size());
    EXPECT_GT(t.t_s[tag], 8.0);
    EXPECT_LT(t.t_s[tag], 20.0);
    for (std::size_t i = 0; i < tag; ++i) EXPECT_EQ(t.W_b[i], 0.0);
    EXPECT_GT(t.U_b.back(), 0.2);  // it drilled below where the hole bottom was
}

// The weight ramp of the bit-bounce lesson: the bit sticks at the start and again once the
// weight is high, and drills steadily in between. That spell is drilling, not the slip of a
// cycle (the badge said SLIP under "At 80 kN: steady drilling").
TEST(CoupledFiles, SteadyDrillingBetweenTwoSticksIsNotSlip) {
    const Scenario s = shipped("coupled-wob-ramp");
    const auto soft = std::find_if(s.controllers.begin(), s.controllers.end(),
                                   [](const ControllerSpec& c) { return std::string(controller_name(c.kind)) == "soft-torque"; });
    ASSERT_NE(soft, s.controllers.end());
    const RunResult r = simulate(s, *soft);
    const std::vector<BitState> states = bit_states(s, r);
    std::size_t late_sticks = 0, late_slips = 0;
    for (std::size_t i = 0; i < states.size(); ++i) {
        const double t = r.trace.t_s[i];
        if (t >= 20.0 && t <= 30.0) {
            EXPECT_EQ(states[i], BitState::Drilling) << "t = " << t;
        }
        if (t > 60.0) {
            late_sticks += states[i] == BitState::Stick;
            late_slips += states[i] == BitState::Slip;
        }
    }
    EXPECT_GT(late_sticks, 0u);  // the rule still sees the cycles the weight brings
    EXPECT_GT(late_slips, 0u);
}

}  // namespace
}  // namespace stickslip
