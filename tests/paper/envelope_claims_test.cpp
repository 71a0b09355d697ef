// C3e and C4e (docs/model.md §7) on hand-made envelopes: pass, fail, ties within one grid step, a
// design point that is not suppressed, a missing controller or protocol -> not evaluated. Their
// robust forms (docs/maps.md) on hand-made ensemble outcomes: the verdict on the robust
// envelope's figures, too few samples, and the ranking's share per cell.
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

// ---- robust envelope claims ----

constexpr Vibration kSs = Vibration::StickSlip, kOk = Vibration::Suppressed, kTo = Vibration::TorsionalOscillation;

/// An ensemble outcome of one cell for every controller: each controller's sample verdicts.
void add_cell(RobustInputs& r, const std::map<K, std::pair<RunVerdict, std::vector<RunVerdict>>>& cell) {
    for (const auto& [kind, v] : cell) r.cells[kind].push_back({v.first, v.second});
}

/// The nominal reading holds (as_claimed); the robust one reads its own, narrower figures.
EnvelopeInputs uncertain(int samples = 36) {
    EnvelopeInputs in = as_claimed();
    RobustInputs r;
    r.samples = samples;
    r.samples_needed = 35;
    r.controllers[K::Pid] = env(7.0, 100000.0);
    r.controllers[K::Smc] = env(6.5, 140000.0);
    r.controllers[K::TfSmc] = env(6.5, 190000.0);  // ties SMC: C3e fails on the robust envelope
    r.controllers[K::TfSmcPid] = env(5.0, 170000.0);
    in.robust = r;
    return in;
}

TEST(RobustClaims, ReadOnTheRobustEnvelopesFigures) {
    const std::vector<ClaimResult> all = evaluate_envelope_claims({uncertain()});
    ASSERT_EQ(all.size(), 6u) << claims_dump(all);  // the four nominal ones, then design-point's two robust
    for (std::size_t i = 0; i < 4; ++i) EXPECT_FALSE(all[i].robust) << i;
    const ClaimResult& c3 = all[4];
    const ClaimResult& c4 = all[5];
    EXPECT_TRUE(c3.robust && c4.robust);
    EXPECT_EQ(c3.id, "C3e");
    EXPECT_EQ(c4.id, "C4e");
    EXPECT_EQ(c3.protocol, "design-point");
    EXPECT_EQ(all[2].verdict, Verdict::Holds);         // nominal C3e
    EXPECT_EQ(c3.verdict, Verdict::DoesNotHold) << claims_dump({c3});  // TF-SMC ties SMC at 6.5
    EXPECT_DOUBLE_EQ(*c3.checks.at(0).measured.at(0).value, 6.5);
    EXPECT_EQ(c4.verdict, Verdict::Holds) << claims_dump({c4});  // PID 100 kN below 140, 190, 170
    EXPECT_DOUBLE_EQ(*c4.checks.at(0).measured.back().value, 100000.0);
    // A robust reach that ties makes the robust C4e fail while the nominal one holds.
    EnvelopeInputs in = uncertain();
    in.robust->controllers[K::Smc] = env(6.5, 100000.0);
    EXPECT_EQ(evaluate_envelope_claims({in})[5].verdict, Verdict::DoesNotHold);
    EXPECT_EQ(evaluate_envelope_claims({in})[3].verdict, Verdict::Holds);
}

TEST(RobustClaims, TooFewSamplesIsNotEvaluatedButKeepsTheRanking) {
    EnvelopeInputs in = uncertain(34);
    add_cell(*in.robust, {{K::TfSmc, {kOk, {kOk}}}, {K::TfSmcPid, {kOk, {kOk}}}, {K::Smc, {kSs, {kSs}}}, {K::Pid, {kSs, {kSs}}}});
    const ClaimResult c = evaluate_robust(evaluate_c3e(in), in);
    EXPECT_EQ(c.verdict, Verdict::NotEvaluated);
    ASSERT_EQ(c.gaps.size(), 1u);
    EXPECT_EQ(c.gaps[0].kind, GapKind::TooFewSamples);
    EXPECT_EQ(c.gaps[0].count, 34);
    ASSERT_TRUE(c.ranking);
    EXPECT_EQ(c.ranking->cells.size(), 1u);
    EXPECT_EQ(c.ranking->cells[0].holds, 1);
    EXPECT_EQ(evaluate_robust(evaluate_c3e(uncertain(35)), uncertain(35)).verdict, Verdict::DoesNotHold);  // evaluated
}

// Three cells by hand. Cell 0: the nominal plant ranks them so (TF variants out, SMC and PID
// in); of 4 samples, 3 rank them so, one has SMC out of stick-slip. Cell 1: every controller
// out (no ranking, nominal or sampled). Cell 2: a sample where PID diverged (no verdict: left
// out), a torsional oscillation counting as out of stick-slip, 2 of 2 ranked.
RobustInputs three_cells() {
    RobustInputs r;
    r.samples = 4;
    r.samples_needed = 35;
    add_cell(r, {{K::TfSmc, {kOk, {kOk, kOk, kOk, kOk}}},
                 {K::TfSmcPid, {kOk, {kOk, kOk, kOk, kOk}}},
                 {K::Smc, {kSs, {kSs, kOk, kSs, kSs}}},
                 {K::Pid, {kSs, {kSs, kSs, kSs, kSs}}}});
    add_cell(r, {{K::TfSmc, {kOk, {kOk, kOk, kOk, kOk}}},
                 {K::TfSmcPid, {kOk, {kOk, kOk, kOk, kOk}}},
                 {K::Smc, {kOk, {kOk, kOk, kOk, kOk}}},
                 {K::Pid, {kOk, {kOk, kOk, kOk, kOk}}}});
    add_cell(r, {{K::TfSmc, {kSs, {kOk, kTo, kSs, kOk}}},
                 {K::TfSmcPid, {kOk, {kOk, kOk, kOk, kOk}}},
                 {K::Smc, {kSs, {kSs, kSs, kSs, kSs}}},
                 {K::Pid, {kSs, {std::nullopt, kSs, kSs, kSs}}}});
    return r;
}

TEST(RankingOdds, ShareOfMatchedSamplesPerCell) {
    const RankingOdds o = ranking_odds(three_cells(), {K::TfSmc, K::TfSmcPid}, {K::Smc, K::Pid});
    ASSERT_EQ(o.cells.size(), 3u);
    EXPECT_TRUE(o.cells[0].nominal);
    EXPECT_EQ(o.cells[0].samples, 4);
    EXPECT_EQ(o.cells[0].holds, 3);  // the sample with SMC out of stick-slip breaks it
    EXPECT_DOUBLE_EQ(o.cells[0].p(), 0.75);
    EXPECT_FALSE(o.cells[1].nominal);
    EXPECT_EQ(o.cells[1].holds, 0);  // nobody in stick-slip: the claim ranks nothing here
    EXPECT_FALSE(o.cells[2].nominal);  // the nominal TF-SMC is in stick-slip
    EXPECT_EQ(o.cells[2].samples, 3);  // sample 0 has no PID verdict
    EXPECT_EQ(o.cells[2].holds, 2);    // samples 1 (torsional: out of stick-slip) and 3
    EXPECT_EQ(o.nominal_cells, 1);
    EXPECT_EQ(o.nominal_cells_likely, 0);  // 75 % < 95 %
    EXPECT_EQ(o.cells_likely, 0);
    EXPECT_DOUBLE_EQ(*o.lowest_nominal, 0.75);
}

TEST(RankingOdds, LikelyFromNinetyFivePercentOnAndC4eSides) {
    RobustInputs r;
    std::vector<RunVerdict> pid(20, kSs), smc(20, kOk);
    smc[7] = kSs;  // 19 of 20 = 95 %: likely
    add_cell(r, {{K::Smc, {kOk, smc}}, {K::TfSmc, {kOk, std::vector<RunVerdict>(20, kOk)}},
                 {K::TfSmcPid, {kOk, std::vector<RunVerdict>(20, kOk)}}, {K::Pid, {kSs, pid}}});
    smc[8] = kSs;  // 18 of 20: not
    add_cell(r, {{K::Smc, {kOk, smc}}, {K::TfSmc, {kOk, std::vector<RunVerdict>(20, kOk)}},
                 {K::TfSmcPid, {kOk, std::vector<RunVerdict>(20, kOk)}}, {K::Pid, {kSs, pid}}});
    const RankingOdds o = ranking_odds(r, {K::Smc, K::TfSmc, K::TfSmcPid}, {K::Pid});
    EXPECT_EQ(o.cells[0].holds, 19);
    EXPECT_EQ(o.cells[1].holds, 18);
    EXPECT_EQ(o.nominal_cells, 2);
    EXPECT_EQ(o.nominal_cells_likely, 1);
    EXPECT_EQ(o.cells_likely, 1);
    EXPECT_DOUBLE_EQ(*o.lowest_nominal, 0.9);
    // The robust claim carries these odds for C4e's sides.
    EnvelopeInputs in = uncertain();
    in.robust->cells = r.cells;
    const ClaimResult c = evaluate_robust(evaluate_c4e(in), in);
    ASSERT_TRUE(c.ranking);
    EXPECT_EQ(c.ranking->subjects, (std::vector<K>{K::Smc, K::TfSmc, K::TfSmcPid}));
    EXPECT_EQ(c.ranking->nominal_cells_likely, 1);
}

TEST(RankingOdds, AControllerTheMapLacksGivesNoCells) {
    RobustInputs r = three_cells();
    r.cells.erase(K::Pid);
    const RankingOdds o = ranking_odds(r, {K::TfSmc, K::TfSmcPid}, {K::Smc, K::Pid});
    EXPECT_TRUE(o.cells.empty());
    EXPECT_EQ(o.nominal_cells, 0);
    EXPECT_FALSE(o.lowest_nominal);
}

}  // namespace
}  // namespace stickslip::paper
