// Claims C1-C4 (docs/model.md §5) on hand-made results: every check passes and fails where its rule
// says, a missing scenario, run or trace is "not evaluated", never a pass. C2's and C4's
// peak-to-peak checks read oscillation_p2p_rad_s, not the residual p2p_rad_s.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "paper/claims.hpp"
#include "paper/claims_dump.hpp"
#include "paper/limit_cycle.hpp"

namespace stickslip::paper {
namespace {

RunResult run(ControllerKind kind, const Metrics& m) {
    RunResult r;
    r.controller = kind;
    r.metrics = m;
    return r;
}

/// `oscillation` is oscillation_p2p_rad_s; the residual p2p_rad_s is set far off it so a
/// check reading the wrong one shows.
Metrics metrics(double ssi, std::optional<double> settling, double overshoot, double oscillation, double itae) {
    Metrics m;
    m.ssi = ssi;
    m.suppressed = ssi < kSuppressedSsi;
    m.stick_fraction = m.suppressed ? 0.0 : 0.3;  // not suppressed here means stick-slip: the bit sticks
    m.settling_time_s = settling;
    m.overshoot_pct = overshoot;
    m.oscillation_p2p_rad_s = oscillation;
    m.p2p_rad_s = 100.0 - oscillation;
    m.itae = itae;
    return m;
}

std::string text(const ClaimResult& c) { return claims_dump({c}); }

const ClaimCheck& check(const ClaimResult& c, Rule rule) {
    for (const auto& k : c.checks)
        if (k.rule == rule) return k;
    ADD_FAILURE() << c.id << " has no check '" << rule_key(rule) << "'";
    static const ClaimCheck none;
    return none;
}

/// The rules of the failing checks of one claim.
std::vector<Rule> failing(const ClaimResult& c) {
    std::vector<Rule> rules;
    for (const auto& k : c.checks)
        if (!k.passed) rules.push_back(k.rule);
    return rules;
}

bool has_gap(const ClaimResult& c, GapKind kind, std::optional<ControllerKind> who = std::nullopt, int count = 0) {
    for (const Gap& g : c.gaps)
        if (g.kind == kind && (!who || g.controller == who) && g.count == count) return true;
    return false;
}

// ---- C1: a synthetic open-loop limit cycle --------------------------------------------

struct CycleShape {
    double period_s = 5.0;        ///< stick-slip period (the last 20 s hold 4 whole cycles)
    double stuck_s = 1.5;         ///< stuck part of each cycle
    double spin_peak = 18.0;      ///< peak of the half-sine slip phase, rad/s
    double jitter_s = 0.0;        ///< alternate cycles are this much longer / shorter
    double top_mean = 8.0, top_amplitude = 2.0;  ///< omega_r = mean + amplitude sin(2 pi t / top_period)
    double top_period_s = 5.0;
};

/// 60 s at 100 Hz of a stick / half-sine-slip bit and a sinusoidal top drive.
Trace limit_cycle_trace(const CycleShape& s) {
    Trace t;
    t.rate_hz = 100.0;
    double cycle_start = 0.0;
    int cycle = 0;
    double length = s.period_s;
    for (int i = 0; i <= 6000; ++i) {
        const double time = i / 100.0;
        while (time >= cycle_start + length) {
            cycle_start += length;
            ++cycle;
            length = s.period_s + ((cycle % 2) ? s.jitter_s : -s.jitter_s);
        }
        const double phase = time - cycle_start;
        const double slip = length - s.stuck_s;
        const bool stuck = phase < s.stuck_s;
        const double w_b = stuck ? 0.0 : s.spin_peak * std::sin(std::numbers::pi * (phase - s.stuck_s) / slip);
        t.t_s.push_back(time);
        t.omega_b.push_back(w_b);
        t.omega_r.push_back(s.top_mean + s.top_amplitude * std::sin(2.0 * std::numbers::pi * time / s.top_period_s));
        t.stuck.push_back(stuck ? 1 : 0);
    }
    return t;
}

ClaimInputs open_loop(const Trace& trace, double ssi = 1.3) {
    RunResult r = run(ControllerKind::OpenLoop, metrics(ssi, std::nullopt, 160.0, 18.0, 10000.0));
    r.trace = trace;
    ClaimInputs in;
    in.runs["open-loop"] = {r};
    return in;
}

TEST(LimitCycle, MeasuresPeriodPeakAndTopDriveOfASyntheticCycle) {
    const LimitCycle lc = analyse_limit_cycle(limit_cycle_trace({}));
    EXPECT_NEAR(lc.window_s, 20.0, 1e-9);
    EXPECT_GE(lc.stick_entries, 3);
    ASSERT_TRUE(lc.period_s);
    EXPECT_NEAR(*lc.period_s, 5.0, 0.011);
    ASSERT_TRUE(lc.period_spread);
    EXPECT_LT(*lc.period_spread, 0.01);
    EXPECT_NEAR(lc.stick_share, 1.5 / 5.0, 0.001);
    EXPECT_NEAR(lc.bit_peak, 18.0, 0.01);
    // Mean of a half-sine over 3.5 s of every 5 s: peak x (2/pi) x (3.5/5).
    EXPECT_NEAR(lc.bit_mean, 18.0 * 2.0 / std::numbers::pi * 3.5 / 5.0, 0.01);
    EXPECT_NEAR(lc.top_mean, 8.0, 0.1);
    EXPECT_NEAR(lc.top_swing, 0.25, 0.005);
    ASSERT_TRUE(lc.top_period_s);
    EXPECT_NEAR(*lc.top_period_s, 5.0, 0.02);
}

TEST(LimitCycle, EmptyTraceGivesNothing) {
    const LimitCycle lc = analyse_limit_cycle(Trace{});
    EXPECT_EQ(lc.stick_entries, 0);
    EXPECT_FALSE(lc.period_s);
    EXPECT_EQ(lc.top_cycles, 0);
}

TEST(ClaimC1, HoldsForARegularStickSlipCycle) {
    const ClaimResult c = evaluate_c1(open_loop(limit_cycle_trace({})));
    EXPECT_EQ(c.verdict, Verdict::Holds) << text(c);
    EXPECT_EQ(c.checks.size(), 5u);
    EXPECT_TRUE(c.gaps.empty());
    EXPECT_EQ(c.scenario, "open-loop");
    EXPECT_TRUE(c.protocol.empty());
}

TEST(ClaimC1, FailsWithoutStickSlip) {
    CycleShape s;
    s.stuck_s = 0.0;  // never stops
    const ClaimResult c = evaluate_c1(open_loop(limit_cycle_trace(s), 0.01));
    EXPECT_EQ(c.verdict, Verdict::DoesNotHold);
    EXPECT_FALSE(check(c, Rule::StickSlipPresent).passed);
    EXPECT_FALSE(check(c, Rule::PeriodicSticking).passed);
}

TEST(ClaimC1, FailsForIrregularCycles) {
    CycleShape s;
    s.jitter_s = 0.6;  // cycles of 4.4 and 5.6 s: 12 % off their mean
    const ClaimResult c = evaluate_c1(open_loop(limit_cycle_trace(s)));
    EXPECT_EQ(c.verdict, Verdict::DoesNotHold);
    EXPECT_EQ(failing(c), std::vector<Rule>{Rule::PeriodicSticking})
        << text(c);
}

TEST(ClaimC1, FailsWhenThePeakIsFarAboveTwiceTheMean) {
    CycleShape s;
    s.stuck_s = 4.7;  // short bursts: peak / mean = pi/2 x 5/0.3, about 26
    const ClaimResult c = evaluate_c1(open_loop(limit_cycle_trace(s)));
    EXPECT_EQ(failing(c), std::vector<Rule>{Rule::PeakAboutTwiceMean}) << text(c);
}

TEST(ClaimC1, FailsWhenThePeakIsBarelyAboveTheMean) {
    CycleShape s;
    s.stuck_s = 0.3;  // peak / mean = pi/2 x 5/4.7, about 1.67: still "about twice"
    EXPECT_TRUE(check(evaluate_c1(open_loop(limit_cycle_trace(s))), Rule::PeakAboutTwiceMean).passed);
    // Brief stops, and a slip speed that stays in a narrow band: peak / mean about 1.16.
    Trace t = limit_cycle_trace(s);
    for (std::size_t i = 0; i < t.size(); ++i) t.omega_b[i] = t.stuck[i] ? 0.0 : 5.0 + 0.5 * std::sin(t.t_s[i]);
    const ClaimResult c = evaluate_c1(open_loop(t));
    const ClaimCheck& twice = check(c, Rule::PeakAboutTwiceMean);
    EXPECT_FALSE(twice.passed);
    ASSERT_EQ(twice.measured.size(), 3u);
    ASSERT_TRUE(twice.measured[2].value);
    EXPECT_LT(*twice.measured[2].value, 1.5);
}

TEST(ClaimC1, FailsWhenTheTopDriveIsSteady) {
    CycleShape s;
    s.top_amplitude = 0.2;  // swing 0.025 < 0.05
    const ClaimResult c = evaluate_c1(open_loop(limit_cycle_trace(s)));
    EXPECT_FALSE(check(c, Rule::TopDriveOscillates).passed);
    EXPECT_TRUE(check(c, Rule::TopDrivePeriodic).passed);
    EXPECT_EQ(c.verdict, Verdict::DoesNotHold);
}

TEST(ClaimC1, FailsWhenTheTopDriveOscillatesAtAnotherPeriod) {
    CycleShape s;
    s.top_period_s = 3.0;
    const ClaimResult c = evaluate_c1(open_loop(limit_cycle_trace(s)));
    EXPECT_EQ(failing(c), std::vector<Rule>{Rule::TopDrivePeriodic})
        << text(c);
}

TEST(ClaimC1, NotEvaluatedWithoutTraceOrRun) {
    ClaimInputs in = open_loop(Trace{});
    ClaimResult c = evaluate_c1(in);
    EXPECT_EQ(c.verdict, Verdict::NotEvaluated);
    EXPECT_TRUE(has_gap(c, GapKind::NoTrace, ControllerKind::OpenLoop));
    EXPECT_TRUE(c.checks.empty());

    c = evaluate_c1(ClaimInputs{});
    EXPECT_EQ(c.verdict, Verdict::NotEvaluated);
    EXPECT_TRUE(has_gap(c, GapKind::NoScenario));

    in.runs["open-loop"].clear();
    c = evaluate_c1(in);
    EXPECT_EQ(c.verdict, Verdict::NotEvaluated);
    EXPECT_TRUE(has_gap(c, GapKind::NoRun, ControllerKind::OpenLoop)) << text(c);
}

// ---- C2: nominal ----------------------------------------------------------------------

struct Four {
    Metrics pid = metrics(0.01, 30.0, 60.0, 0.05, 1000.0);
    Metrics smc = metrics(0.002, 15.0, 50.0, 0.04, 300.0);
    Metrics tf = metrics(0.002, 12.0, 40.0, 0.03, 250.0);
    Metrics tfp = metrics(0.001, 10.0, 30.0, 0.01, 200.0);
    std::vector<RunResult> runs() const {
        return {run(ControllerKind::Pid, pid), run(ControllerKind::Smc, smc), run(ControllerKind::TfSmc, tf),
                run(ControllerKind::TfSmcPid, tfp)};
    }
};

ClaimInputs inputs(const std::string& scenario, const Four& f) {
    ClaimInputs in;
    in.runs[scenario] = f.runs();
    return in;
}

TEST(ClaimC2, HoldsWhenTheNumbersSaySo) {
    const ClaimResult c = evaluate_c2(inputs("nominal", Four{}));
    EXPECT_EQ(c.verdict, Verdict::Holds) << text(c);
    EXPECT_EQ(c.checks.size(), 5u);
}

TEST(ClaimC2, FailsWhenOneControllerLeavesStickSlip) {
    Four f;
    f.pid.ssi = 0.05;  // exactly at the threshold: not suppressed
    f.pid.suppressed = false;
    f.pid.stick_fraction = 0.01;
    EXPECT_EQ(failing(evaluate_c2(inputs("nominal", f))), std::vector<Rule>{Rule::Suppress});
}

TEST(ClaimC2, TorsionalOscillationWithoutStickingIsNotStickSlip) {
    // SSI far above the threshold but the bit never stuck in the window: ringing, which does
    // not fail "removes stick-slip"; the check shows both numbers.
    Four f;
    f.pid.ssi = 0.4;
    f.pid.suppressed = false;
    f.pid.stick_fraction = 0.0;
    const ClaimResult c = evaluate_c2(inputs("nominal", f));
    EXPECT_TRUE(check(c, Rule::Suppress).passed) << text(c);
    EXPECT_EQ(check(c, Rule::Suppress).measured.size(), 8u);  // SSI and stuck share of each of the four
}

TEST(ClaimC2, SettlingWithin20sIncludesExactly20AndExcludesNever) {
    Four f;
    f.smc.settling_time_s = 20.0;
    EXPECT_TRUE(check(evaluate_c2(inputs("nominal", f)), Rule::SettleWithin).passed);
    f.smc.settling_time_s = 20.5;
    EXPECT_FALSE(check(evaluate_c2(inputs("nominal", f)), Rule::SettleWithin).passed);
    f.smc.settling_time_s = 15.0;
    f.tfp.settling_time_s = std::nullopt;
    const ClaimResult c = evaluate_c2(inputs("nominal", f));
    const ClaimCheck& k = check(c, Rule::SettleWithin);
    EXPECT_FALSE(k.passed);
    ASSERT_EQ(k.measured.size(), 3u);
    EXPECT_EQ(k.measured[2].quantity, Quantity::SettlingTime);
    EXPECT_EQ(k.measured[2].controller, ControllerKind::TfSmcPid);
    EXPECT_FALSE(k.measured[2].value) << text(c);
    // PID's settling time is not part of this check.
    f.tfp.settling_time_s = 10.0;
    f.pid.settling_time_s = std::nullopt;
    EXPECT_TRUE(check(evaluate_c2(inputs("nominal", f)), Rule::SettleWithin).passed);
}

TEST(ClaimC2, PidClearlyWorseNeedsOneAndAHalfTimesTheWorstOtherItae) {
    Four f;
    f.pid.itae = 1.5 * 300.0;  // smc's 300 is the worst of the other three
    EXPECT_TRUE(check(evaluate_c2(inputs("nominal", f)), Rule::ClearlyWorseItae).passed);
    f.pid.itae = 1.49 * 300.0;
    const ClaimResult c = evaluate_c2(inputs("nominal", f));
    EXPECT_EQ(failing(c), std::vector<Rule>{Rule::ClearlyWorseItae});
    const ClaimCheck& k = check(c, Rule::ClearlyWorseItae);
    ASSERT_EQ(k.measured.size(), 3u);
    EXPECT_NEAR(*k.measured[2].value, 1.49, 1e-12);
}

TEST(ClaimC2, LowestOvershootAndPeakToPeakMustBeLowerByMoreThanTheResolution) {
    Four f;
    f.tf.overshoot_pct = 30.05;  // a tie at the table's resolution is not "lowest"
    EXPECT_EQ(failing(evaluate_c2(inputs("nominal", f))),
              std::vector<Rule>{Rule::LowestOvershoot});
    f = Four{};
    f.pid.overshoot_pct = 20.0;
    EXPECT_FALSE(check(evaluate_c2(inputs("nominal", f)), Rule::LowestOvershoot).passed);

    f = Four{};  // the same oscillation everywhere: nobody's is lower
    f.pid.oscillation_p2p_rad_s = f.smc.oscillation_p2p_rad_s = f.tf.oscillation_p2p_rad_s =
        f.tfp.oscillation_p2p_rad_s = 2.0;
    EXPECT_EQ(failing(evaluate_c2(inputs("nominal", f))), std::vector<Rule>{Rule::LowestOscillationP2p});
    f.tfp.oscillation_p2p_rad_s = 1.9995;  // lower by less than the 0.001 rad/s resolution: a tie
    EXPECT_FALSE(check(evaluate_c2(inputs("nominal", f)), Rule::LowestOscillationP2p).passed);
    f.tfp.oscillation_p2p_rad_s = 1.998;
    EXPECT_TRUE(check(evaluate_c2(inputs("nominal", f)), Rule::LowestOscillationP2p).passed);
}

TEST(ClaimC2, PeakToPeakIsTheOscillationNotTheResidual) {
    Four f;
    f.tfp.p2p_rad_s = 50.0;  // a large residual does not matter
    const ClaimResult c = evaluate_c2(inputs("nominal", f));
    const ClaimCheck& k = check(c, Rule::LowestOscillationP2p);
    EXPECT_TRUE(k.passed) << text(c);
    ASSERT_EQ(k.measured.size(), 4u);
    EXPECT_EQ(k.measured[0].quantity, Quantity::OscillationP2p);
    EXPECT_EQ(k.measured[0].unit, "rad/s");
    EXPECT_DOUBLE_EQ(*k.measured[0].value, 0.01);
    EXPECT_DOUBLE_EQ(k.threshold, rules::p2p_resolution_rad_s);
    // A controller whose bit never reaches the reference has no oscillation figure: it is not lowest.
    f.tfp.oscillation_p2p_rad_s = std::nullopt;
    EXPECT_FALSE(check(evaluate_c2(inputs("nominal", f)), Rule::LowestOscillationP2p).passed);
    // ...and the others are lower than it.
    f = Four{};
    f.pid.oscillation_p2p_rad_s = std::nullopt;
    EXPECT_TRUE(check(evaluate_c2(inputs("nominal", f)), Rule::LowestOscillationP2p).passed);
}

TEST(ClaimC2, NotEvaluatedWhenAControllerIsMissingOrTwice) {
    ClaimInputs in = inputs("nominal", Four{});
    in.runs["nominal"].pop_back();
    ClaimResult c = evaluate_c2(in);
    EXPECT_EQ(c.verdict, Verdict::NotEvaluated);
    EXPECT_TRUE(has_gap(c, GapKind::NoRun, ControllerKind::TfSmcPid)) << text(c);

    in = inputs("nominal", Four{});
    in.runs["nominal"].push_back(in.runs["nominal"][0]);
    c = evaluate_c2(in);
    EXPECT_EQ(c.verdict, Verdict::NotEvaluated);
    EXPECT_TRUE(has_gap(c, GapKind::AmbiguousRuns, ControllerKind::Pid, 2)) << text(c);

    c = evaluate_c2(inputs("low-speed", Four{}));  // results under another scenario's name
    EXPECT_EQ(c.verdict, Verdict::NotEvaluated);
    EXPECT_TRUE(has_gap(c, GapKind::NoScenario));
    EXPECT_EQ(c.scenario, "nominal");
}

// ---- C3: low speed --------------------------------------------------------------------

Four low_speed_as_claimed() {
    Four f;
    f.pid = metrics(1.2, std::nullopt, 170.0, 15.0, 9000.0);
    f.smc = metrics(1.1, std::nullopt, 165.0, 14.0, 8800.0);
    return f;
}

TEST(ClaimC3, HoldsWhenOnlyTheTfVariantsSuppress) {
    const ClaimResult c = evaluate_c3(inputs("low-speed", low_speed_as_claimed()));
    EXPECT_EQ(c.verdict, Verdict::Holds) << text(c);
    EXPECT_EQ(c.checks.size(), 2u);
}

TEST(ClaimC3, FailsWhenPidOrSmcSuppressesOrATfVariantDoesNot) {
    Four f = low_speed_as_claimed();
    f.pid = metrics(0.004, 24.0, 160.0, 0.04, 500.0);
    EXPECT_EQ(failing(evaluate_c3(inputs("low-speed", f))),
              std::vector<Rule>{Rule::DoNotSuppress});
    f = low_speed_as_claimed();
    f.tf = metrics(0.9, std::nullopt, 160.0, 10.0, 8000.0);
    EXPECT_EQ(failing(evaluate_c3(inputs("low-speed", f))),
              std::vector<Rule>{Rule::Suppress});
}

TEST(ClaimC3, ABitThatNeverTurnsIsNotSuppressed) {
    Four f = low_speed_as_claimed();
    f.smc = metrics(std::nan(""), std::nullopt, 0.0, 0.0, 9000.0);
    const ClaimResult c = evaluate_c3(inputs("low-speed", f));
    EXPECT_EQ(c.verdict, Verdict::Holds);
    const ClaimCheck& k = check(c, Rule::DoNotSuppress);
    ASSERT_EQ(k.measured.size(), 4u);  // SSI and stuck share of SMC and of PID
    EXPECT_EQ(k.measured[0].controller, ControllerKind::Smc);
    EXPECT_FALSE(k.measured[0].value) << text(c);  // NaN is no value
}

TEST(ClaimC3, NotEvaluatedWithoutTheScenario) {
    const ClaimResult c = evaluate_c3(inputs("nominal", low_speed_as_claimed()));
    EXPECT_EQ(c.verdict, Verdict::NotEvaluated);
    EXPECT_TRUE(has_gap(c, GapKind::NoScenario));
    EXPECT_EQ(c.scenario, "low-speed");
}

// ---- C4: high WOB ---------------------------------------------------------------------

Four high_wob_as_claimed() {
    Four f;
    f.pid = metrics(1.3, std::nullopt, 150.0, 23.0, 14000.0);
    f.smc = metrics(0.003, 20.0, 145.0, 0.02, 800.0);
    f.tf = metrics(0.001, 18.0, 140.0, 0.005, 700.0);
    f.tfp = metrics(0.001, 17.0, 140.0, 0.004, 650.0);
    return f;
}

TEST(ClaimC4, HoldsWhenTheNumbersSaySo) {
    const ClaimResult c = evaluate_c4(inputs("high-wob", high_wob_as_claimed()));
    EXPECT_EQ(c.verdict, Verdict::Holds) << text(c);
    EXPECT_EQ(c.checks.size(), 4u);
}

TEST(ClaimC4, FailsWhenPidStillSuppresses) {
    Four f = high_wob_as_claimed();
    f.pid = metrics(0.003, 22.0, 140.0, 0.05, 600.0);
    EXPECT_EQ(failing(evaluate_c4(inputs("high-wob", f))), std::vector<Rule>{Rule::DoNotSuppress});
}

TEST(ClaimC4, FailsWhenSmcLeavesStickSlip) {
    Four f = high_wob_as_claimed();
    f.smc = metrics(1.2, std::nullopt, 150.0, 20.0, 12000.0);
    const ClaimResult c = evaluate_c4(inputs("high-wob", f));
    // SMC never settling and a large p2p make the TF variants "faster" and "lower" by default.
    EXPECT_EQ(failing(c), std::vector<Rule>{Rule::Suppress});
}

TEST(ClaimC4, FasterMeansSettlingEarlierByMoreThanTheResolution) {
    Four f = high_wob_as_claimed();
    f.tf.settling_time_s = 19.995;  // within 0.01 s of smc's 20 s: not faster
    EXPECT_EQ(failing(evaluate_c4(inputs("high-wob", f))),
              std::vector<Rule>{Rule::SettleFaster});
    f.tf.settling_time_s = std::nullopt;  // never settles: not faster
    EXPECT_FALSE(check(evaluate_c4(inputs("high-wob", f)), Rule::SettleFaster).passed);
    f.tf.settling_time_s = 25.0;
    f.smc.settling_time_s = std::nullopt;  // SMC never settles: any settling TF is faster
    EXPECT_TRUE(check(evaluate_c4(inputs("high-wob", f)), Rule::SettleFaster).passed);
}

TEST(ClaimC4, LowerPeakToPeakMustBeLowerByMoreThanTheResolution) {
    Four f = high_wob_as_claimed();
    f.tfp.oscillation_p2p_rad_s = 0.0195;  // smc 0.02: within 0.001 rad/s
    EXPECT_EQ(failing(evaluate_c4(inputs("high-wob", f))), std::vector<Rule>{Rule::LowerOscillationP2p});
    f = high_wob_as_claimed();
    f.smc.p2p_rad_s = 0.0;  // the residual of SMC is not what the check compares
    EXPECT_TRUE(check(evaluate_c4(inputs("high-wob", f)), Rule::LowerOscillationP2p).passed);
}

// ---- all four -------------------------------------------------------------------------

TEST(Claims, EvaluatesAllFourInOrderAndNeverPassesWithoutData) {
    const auto none = evaluate_claims(ClaimInputs{});
    ASSERT_EQ(none.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(none[i].id, "C" + std::to_string(i + 1));
        EXPECT_EQ(none[i].verdict, Verdict::NotEvaluated);
        EXPECT_FALSE(none[i].gaps.empty());
        EXPECT_EQ(none[i].scenario, claim_scenario(none[i].id));
        EXPECT_FALSE(none[i].scenario.empty());
    }

    ClaimInputs all = open_loop(limit_cycle_trace({}));
    all.runs["nominal"] = Four{}.runs();
    all.runs["low-speed"] = low_speed_as_claimed().runs();
    all.runs["high-wob"] = high_wob_as_claimed().runs();
    const auto claims = evaluate_claims(all);
    for (const auto& c : claims) EXPECT_EQ(c.verdict, Verdict::Holds) << text(c);
    EXPECT_NE(claims_dump(claims).find("C4 high-wob: holds"), std::string::npos) << claims_dump(claims);
    EXPECT_STREQ(verdict_name(Verdict::DoesNotHold), "does not hold");
    EXPECT_STREQ(verdict_name(Verdict::NotEvaluated), "not evaluated");
}

}  // namespace
}  // namespace stickslip::paper
