// The paper's claims on the shipped scenarios with the shipped (joint) gains, under both
// TF-SMC forms: the outcomes docs/results.md reports. A change in the physics, the controllers or
// the gains that moves any check shows up here; update docs/results.md with this test.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "io/scenario_json.hpp"
#include "paper/claims.hpp"
#include "paper/claims_dump.hpp"

namespace stickslip {
namespace {

using namespace paper;

namespace fs = std::filesystem;

fs::path scenario_file(const std::string& name) { return fs::path(STICKSLIP_SOURCE_DIR) / "scenarios" / (name + ".json"); }

/// Every run of the shipped scenarios, with TF-SMC and TF-SMC-PID in the given form.
ClaimInputs shipped_results(const std::string& form) {
    ClaimInputs in;
    for (const char* name : {"open-loop", "nominal", "low-speed", "high-wob"}) {
        const Scenario s = load_scenario(scenario_file(name));
        SimulateOptions options;
        options.keep_trace = s.drive.open_loop;  // C1 reads the open-loop trace
        for (ControllerSpec spec : s.controllers) {
            if (spec.kind == ControllerKind::TfSmc || spec.kind == ControllerKind::TfSmcPid) spec.set_choice("form", form);
            in.runs[s.name].push_back(simulate(s, spec, options));
        }
    }
    return in;
}

/// check rule -> passed, for one claim.
std::map<std::string, bool> outcome(const ClaimResult& c) {
    std::map<std::string, bool> m;
    for (const auto& k : c.checks) m[rule_key(k.rule)] = k.passed;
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
            EXPECT_EQ(a.gains, b.gains) << other;
            EXPECT_EQ(a.choices, b.choices) << other;
        }
    }
}

using Outcome = std::map<std::string, bool>;

TEST(ShippedScenarios, ClaimOutcomesAreThoseTheReadmeReports) {
    const auto claims = evaluate_claims(shipped_results("paper"));
    ASSERT_EQ(claims.size(), 4u);
    const std::string text = claims_dump(claims);

    // C1: the open-loop limit cycle reproduces.
    EXPECT_EQ(claims[0].verdict, Verdict::Holds) << text;
    EXPECT_EQ(outcome(claims[0]), (Outcome{{"stick_slip_present", true},
                                           {"periodic_sticking", true},
                                           {"peak_about_twice_mean", true},
                                           {"top_drive_oscillates", true},
                                           {"top_drive_periodic", true}}))
        << text;

    // C2: every controller suppresses stick-slip, but the ranking the paper reports does not
    // appear; on oscillation p2p SMC (11.6 rad/s) is lowest, TF-SMC-PID (13.3) second.
    EXPECT_EQ(claims[1].verdict, Verdict::DoesNotHold) << text;
    EXPECT_EQ(outcome(claims[1]), (Outcome{{"suppress", true},
                                           {"settle_within", false},
                                           {"clearly_worse_itae", false},
                                           {"lowest_overshoot", false},
                                           {"lowest_oscillation_p2p", false}}))
        << text;

    // C3: with equally tuned gains, PID and SMC also suppress stick-slip at 5.5 rad/s.
    EXPECT_EQ(claims[2].verdict, Verdict::DoesNotHold) << text;
    EXPECT_EQ(outcome(claims[2]), (Outcome{{"suppress", true}, {"do_not_suppress", false}})) << text;

    // C4: PID also suppresses stick-slip at 150 kN; the TF variants settle faster but their
    // oscillation p2p (23.8, 19.4 rad/s) is above SMC's (17.9).
    EXPECT_EQ(claims[3].verdict, Verdict::DoesNotHold) << text;
    EXPECT_EQ(outcome(claims[3]), (Outcome{{"do_not_suppress", false},
                                           {"suppress", true},
                                           {"settle_faster", true},
                                           {"lower_oscillation_p2p", false}}))
        << text;
}

TEST(ShippedScenarios, ClaimOutcomesUnderTheReachingForm) {
    // The same (joint) gains with TF-SMC and TF-SMC-PID in the reaching form of docs/model.md §3.
    const auto claims = evaluate_claims(shipped_results("reaching"));
    ASSERT_EQ(claims.size(), 4u);
    const std::string text = claims_dump(claims);
    EXPECT_EQ(claims[0].verdict, Verdict::Holds) << text;  // open loop: no controller involved
    // C2: TF-SMC-PID now has the lowest oscillation p2p (11.0 rad/s), still not the lowest overshoot.
    EXPECT_EQ(claims[1].verdict, Verdict::DoesNotHold) << text;
    EXPECT_EQ(outcome(claims[1]), (Outcome{{"suppress", true},
                                           {"settle_within", false},
                                           {"clearly_worse_itae", false},
                                           {"lowest_overshoot", false},
                                           {"lowest_oscillation_p2p", true}}))
        << text;
    EXPECT_EQ(claims[2].verdict, Verdict::DoesNotHold) << text;
    EXPECT_EQ(outcome(claims[2]), (Outcome{{"suppress", true}, {"do_not_suppress", false}})) << text;
    // C4: everything but "PID no longer suppresses" holds.
    EXPECT_EQ(claims[3].verdict, Verdict::DoesNotHold) << text;
    EXPECT_EQ(outcome(claims[3]), (Outcome{{"do_not_suppress", false},
                                           {"suppress", true},
                                           {"settle_faster", true},
                                           {"lower_oscillation_p2p", true}}))
        << text;
}

}  // namespace
}  // namespace stickslip
