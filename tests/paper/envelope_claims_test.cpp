// C3e and C4e (docs/model.md §7) on hand-made envelopes: pass, fail, ties within one grid step, a
// design point that is not suppressed, a missing controller or protocol -> not evaluated.
#include <gtest/gtest.h>

#include "paper/claims_dump.hpp"
#include "paper/envelope_claims.hpp"

namespace stickslip::paper {
namespace {

using K = ControllerKind;

ControllerEnvelope env(std::optional<double> low, std::optional<double> high, double fraction = 0.5) {
    return {low, high, fraction};
}

/// The paper's reading: the TF variants reach lower speeds, PID gives up at a lower WOB.
/// Grid: omega_ref 2..16 in 0.5 rad/s, W_ob 50..250 kN in 5 kN (the default map).
EnvelopeInputs as_claimed() {
    EnvelopeInputs in;
    in.protocol = "design-point";
    in.omega_ref_step_rad_s = 0.5;
    in.W_ob_step_N = 5000.0;
    in.controllers[K::Pid] = env(6.0, 120000.0);
    in.controllers[K::Smc] = env(5.5, 150000.0);
    in.controllers[K::TfSmc] = env(4.0, 200000.0);
    in.controllers[K::TfSmcPid] = env(4.5, 180000.0);
    return in;
}

TEST(ClaimC3e, HoldsWhenBothTfVariantsReachLowerByAtLeastOneStep) {
    const ClaimResult c = evaluate_c3e(as_claimed());
    EXPECT_EQ(c.verdict, Verdict::Holds) << claims_dump({c});
    EXPECT_EQ(c.id, "C3e");
    EXPECT_EQ(c.protocol, "design-point");
    EXPECT_TRUE(c.scenario.empty());
    ASSERT_EQ(c.checks.size(), 1u);
    const ClaimCheck& k = c.checks[0];
    EXPECT_EQ(k.rule, Rule::ReachLowerOmegaRef);
    EXPECT_EQ(k.subjects, (std::vector<K>{K::TfSmc, K::TfSmcPid}));
    EXPECT_EQ(k.others, (std::vector<K>{K::Smc, K::Pid}));
    EXPECT_DOUBLE_EQ(k.threshold, 0.5);
    EXPECT_EQ(k.threshold_unit, "rad/s");
    ASSERT_EQ(k.measured.size(), 4u);
    EXPECT_EQ(k.measured[0].quantity, Quantity::ReachLowOmegaRef);
    EXPECT_EQ(k.measured[0].controller, K::TfSmc);
    EXPECT_DOUBLE_EQ(*k.measured[0].value, 4.0);
}

TEST(ClaimC3e, ExactlyOneGridStepIsEnoughEvenWithRounding) {
    EnvelopeInputs in = as_claimed();
    in.controllers[K::TfSmcPid] = env(5.0, 180000.0);  // smc 5.5: one step lower
    EXPECT_EQ(evaluate_c3e(in).verdict, Verdict::Holds);
    // Grid values from a linspace carry rounding: one step less a few ulps is still one step.
    in.controllers[K::TfSmcPid].reach_low_omega_ref = 5.5 - 0.5 * (1 - 1e-12);
    EXPECT_EQ(evaluate_c3e(in).verdict, Verdict::Holds);
}

TEST(ClaimC3e, ATieOrLessThanOneStepFails) {
    EnvelopeInputs in = as_claimed();
    in.controllers[K::TfSmc] = env(5.5, 200000.0);  // ties SMC
    ClaimResult c = evaluate_c3e(in);
    EXPECT_EQ(c.verdict, Verdict::DoesNotHold) << claims_dump({c});
    EXPECT_FALSE(c.checks[0].passed);
    in = as_claimed();
    in.omega_ref_step_rad_s = 2.0;  // a coarser grid: 4.5 vs 5.5 is less than one step
    EXPECT_EQ(evaluate_c3e(in).verdict, Verdict::DoesNotHold);
    in = as_claimed();
    in.controllers[K::Pid] = env(4.0, 120000.0);  // PID reaches as low as TF-SMC
    EXPECT_EQ(evaluate_c3e(in).verdict, Verdict::DoesNotHold);
}

TEST(ClaimC3e, NoReachCountsAsTheHighest) {
    EnvelopeInputs in = as_claimed();
    in.controllers[K::Smc] = env(std::nullopt, std::nullopt);  // SMC fails at the design point
    in.controllers[K::Pid] = env(std::nullopt, std::nullopt);
    EXPECT_EQ(evaluate_c3e(in).verdict, Verdict::Holds);
    in.controllers[K::TfSmc] = env(std::nullopt, std::nullopt);  // so does TF-SMC: not lower than anyone
    const ClaimResult c = evaluate_c3e(in);
    EXPECT_EQ(c.verdict, Verdict::DoesNotHold);
    EXPECT_FALSE(c.checks[0].measured[0].value);
}

TEST(ClaimC4e, HoldsWhenPidStopsAtALowerWobByAtLeastOneStep) {
    const ClaimResult c = evaluate_c4e(as_claimed());
    EXPECT_EQ(c.verdict, Verdict::Holds) << claims_dump({c});
    ASSERT_EQ(c.checks.size(), 1u);
    EXPECT_EQ(c.checks[0].rule, Rule::ReachHigherWob);
    EXPECT_EQ(c.checks[0].others, std::vector<K>{K::Pid});
    EXPECT_EQ(c.checks[0].threshold_unit, "N");
}

TEST(ClaimC4e, TiesWithinOneStepFail) {
    EnvelopeInputs in = as_claimed();
    in.controllers[K::Smc] = env(5.5, 125000.0);  // exactly one step above PID's 120 kN
    EXPECT_EQ(evaluate_c4e(in).verdict, Verdict::Holds);
    in.controllers[K::Smc] = env(5.5, 124999.0);  // less than one step
    EXPECT_EQ(evaluate_c4e(in).verdict, Verdict::DoesNotHold);
    in.controllers[K::Smc] = env(5.5, 120000.0);  // a tie
    EXPECT_EQ(evaluate_c4e(in).verdict, Verdict::DoesNotHold);
}

TEST(ClaimC4e, NoReachCountsAsTheLowest) {
    EnvelopeInputs in = as_claimed();
    in.controllers[K::Pid] = env(std::nullopt, std::nullopt);  // PID fails at the design point
    EXPECT_EQ(evaluate_c4e(in).verdict, Verdict::Holds);
    in.controllers[K::TfSmcPid] = env(std::nullopt, std::nullopt);  // so does TF-SMC-PID: not higher
    EXPECT_EQ(evaluate_c4e(in).verdict, Verdict::DoesNotHold);
}

TEST(EnvelopeClaims, AMissingControllerOrGridStepIsNotEvaluated) {
    EnvelopeInputs in = as_claimed();
    in.controllers.erase(K::Smc);
    for (const ClaimResult& c : {evaluate_c3e(in), evaluate_c4e(in)}) {
        EXPECT_EQ(c.verdict, Verdict::NotEvaluated) << claims_dump({c});
        EXPECT_TRUE(c.checks.empty());
        ASSERT_EQ(c.gaps.size(), 1u);
        EXPECT_EQ(c.gaps[0].kind, GapKind::NoEnvelopeController);
        EXPECT_EQ(c.gaps[0].controller, K::Smc);
    }
    in = as_claimed();
    in.W_ob_step_N = 0.0;
    EXPECT_EQ(evaluate_c4e(in).verdict, Verdict::NotEvaluated);
    EXPECT_EQ(evaluate_c3e(in).verdict, Verdict::Holds);  // C3e does not need the W_ob step
}

TEST(EnvelopeClaims, EveryProtocolInOrderAndAMissingOneIsNotEvaluated) {
    const auto none = evaluate_envelope_claims({});
    ASSERT_EQ(none.size(), 4u);
    const std::vector<std::pair<std::string, std::string>> order = {
        {"C3e", "joint"}, {"C4e", "joint"}, {"C3e", "design-point"}, {"C4e", "design-point"}};
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(none[i].id, order[i].first);
        EXPECT_EQ(none[i].protocol, order[i].second);
        EXPECT_EQ(none[i].verdict, Verdict::NotEvaluated);
        ASSERT_EQ(none[i].gaps.size(), 1u);
        EXPECT_EQ(none[i].gaps[0].kind, GapKind::NoEnvelope);
    }
    const auto some = evaluate_envelope_claims({as_claimed()});  // design-point only
    EXPECT_EQ(some[0].verdict, Verdict::NotEvaluated);
    EXPECT_EQ(some[1].verdict, Verdict::NotEvaluated);
    EXPECT_EQ(some[2].verdict, Verdict::Holds);
    EXPECT_EQ(some[3].verdict, Verdict::Holds);
}

}  // namespace
}  // namespace stickslip::paper
