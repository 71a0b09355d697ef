// The paper's claims on the shipped scenarios with the shipped (tuned) gains: the outcomes
// the README reports ("The paper's claims with these gains"). A change in the physics, the
// controllers or the gains that moves any check shows up here; update the README fragment
// together with this test.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "io/scenario_json.hpp"
#include "sim/claims.hpp"

namespace stickslip {
namespace {

namespace fs = std::filesystem;

fs::path scenario_file(const std::string& name) { return fs::path(STICKSLIP_SOURCE_DIR) / "scenarios" / (name + ".json"); }

const ClaimInputs& shipped_results() {
    static const ClaimInputs inputs = [] {
        ClaimInputs in;
        for (const char* name : {"open-loop", "nominal", "low-speed", "high-wob"}) {
            const Scenario s = load_scenario(scenario_file(name));
            SimulateOptions options;
            options.keep_trace = s.drive.open_loop;  // C1 reads the open-loop trace
            for (const auto& spec : s.controllers) in.runs[s.name].push_back(simulate(s, spec, options));
        }
        return in;
    }();
    return inputs;
}

/// check name -> passed, for one claim.
std::map<std::string, bool> outcome(const ClaimResult& c) {
    std::map<std::string, bool> m;
    for (const auto& k : c.checks) m[k.name] = k.passed;
    return m;
}

TEST(ShippedScenarios, OneGainSetServesAllThreeClosedLoopScenarios) {
    const Scenario nominal = load_scenario(scenario_file("nominal"));
    for (const char* other : {"low-speed", "high-wob"}) {
        const Scenario s = load_scenario(scenario_file(other));
        ASSERT_EQ(s.controllers.size(), nominal.controllers.size()) << other;
        for (std::size_t i = 0; i < s.controllers.size(); ++i) {
            const ControllerSpec &a = nominal.controllers[i], &b = s.controllers[i];
            EXPECT_EQ(a.kind, b.kind) << other;
            EXPECT_EQ(a.pid.K_p, b.pid.K_p) << other;
            EXPECT_EQ(a.pid.K_i, b.pid.K_i) << other;
            EXPECT_EQ(a.pid.K_d, b.pid.K_d) << other;
            EXPECT_EQ(a.pid.N, b.pid.N) << other;
            EXPECT_EQ(a.smc.lambda, b.smc.lambda) << other;
            EXPECT_EQ(a.smc.epsilon, b.smc.epsilon) << other;
            EXPECT_EQ(a.smc.eta, b.smc.eta) << other;
            EXPECT_EQ(a.smc.boundary, b.smc.boundary) << other;
        }
    }
}

TEST(ShippedScenarios, ClaimOutcomesAreThoseTheReadmeReports) {
    const auto claims = evaluate_claims(shipped_results());
    ASSERT_EQ(claims.size(), 4u);
    const std::string text = claims_text(claims);

    // C1: the open-loop limit cycle reproduces.
    EXPECT_EQ(claims[0].verdict, Verdict::Holds) << text;
    EXPECT_EQ(outcome(claims[0]), (std::map<std::string, bool>{
                                      {"stick-slip present", true},
                                      {"the bit sticks once per cycle of a periodic limit cycle", true},
                                      {"the bit spins at about twice its mean speed", true},
                                      {"the top-drive speed oscillates", true},
                                      {"the top-drive oscillation is periodic, at the limit-cycle period", true},
                                  }))
        << text;

    // C2: every controller suppresses stick-slip, but the ranking the paper reports does not appear.
    EXPECT_EQ(claims[1].verdict, Verdict::DoesNotHold) << text;
    EXPECT_EQ(outcome(claims[1]), (std::map<std::string, bool>{
                                      {"all four suppress stick-slip", true},
                                      {"SMC, TF-SMC and TF-SMC-PID settle within 20 s", false},
                                      {"PID is clearly worse on bit speed", false},
                                      {"TF-SMC-PID has the lowest bit-speed overshoot", false},
                                      {"TF-SMC-PID has the lowest bit-speed peak-to-peak", false},
                                  }))
        << text;

    // C3: with equally tuned gains, PID and SMC also suppress stick-slip at 5.5 rad/s.
    EXPECT_EQ(claims[2].verdict, Verdict::DoesNotHold) << text;
    EXPECT_EQ(outcome(claims[2]), (std::map<std::string, bool>{
                                      {"TF-SMC and TF-SMC-PID suppress stick-slip", true},
                                      {"SMC and PID do not suppress stick-slip", false},
                                  }))
        << text;

    // C4: PID also suppresses stick-slip at 150 kN.
    EXPECT_EQ(claims[3].verdict, Verdict::DoesNotHold) << text;
    EXPECT_EQ(outcome(claims[3]), (std::map<std::string, bool>{
                                      {"PID does not suppress stick-slip", false},
                                      {"TF-SMC-PID, TF-SMC and SMC suppress stick-slip", true},
                                      {"TF-SMC and TF-SMC-PID respond faster than SMC", true},
                                      {"TF-SMC and TF-SMC-PID have lower peak-to-peak than SMC", true},
                                  }))
        << text;
}

}  // namespace
}  // namespace stickslip
