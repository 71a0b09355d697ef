#include "paper/claims.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "paper/limit_cycle.hpp"

namespace stickslip::paper {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const std::vector<ControllerKind> kFour = {ControllerKind::Pid, ControllerKind::Smc, ControllerKind::TfSmc,
                                           ControllerKind::TfSmcPid};

std::optional<double> finite(double v) { return std::isfinite(v) ? std::optional<double>(v) : std::nullopt; }

Measured of(Quantity q, std::optional<ControllerKind> who, std::optional<double> value, std::string unit = "") {
    if (value && !std::isfinite(*value)) value.reset();
    return {q, who, value, std::move(unit)};
}

Measured scenario_value(Quantity q, std::optional<double> value, std::string unit = "") {
    return of(q, std::nullopt, value, std::move(unit));
}

Measured ssi_of(const RunResult& r) { return of(Quantity::Ssi, r.controller, finite(r.metrics.ssi)); }
Measured stuck_of(const RunResult& r) {
    Measured m = of(Quantity::StuckShare, r.controller, finite(100.0 * r.metrics.stick_fraction));
    m.unit = "%";
    return m;
}

Measured settling_of(const RunResult& r) {
    return of(Quantity::SettlingTime, r.controller, r.metrics.settling_time_s, "s");
}

ClaimResult begin(const std::string& id) {
    ClaimResult c;
    c.id = id;
    c.scenario = claim_scenario(id);
    return c;
}

/// The run of each wanted controller in the claim's scenario; records what is missing in c.gaps.
std::vector<const RunResult*> find_runs(const ClaimInputs& in, ClaimResult& c, const std::vector<ControllerKind>& kinds) {
    std::vector<const RunResult*> found(kinds.size(), nullptr);
    const auto it = in.runs.find(c.scenario);
    if (it == in.runs.end()) {
        c.gaps.push_back({GapKind::NoScenario, std::nullopt, 0});
        return found;
    }
    for (std::size_t k = 0; k < kinds.size(); ++k) {
        int count = 0;
        for (const RunResult& r : it->second)
            if (r.controller == kinds[k]) {
                if (!found[k]) found[k] = &r;
                ++count;
            }
        if (count == 0) c.gaps.push_back({GapKind::NoRun, kinds[k], 0});
        if (count > 1) c.gaps.push_back({GapKind::AmbiguousRuns, kinds[k], count});
    }
    return found;
}

ClaimCheck make_check(Rule rule, std::vector<ControllerKind> subjects, std::vector<ControllerKind> others = {},
                      double threshold = 0.0, std::string unit = "") {
    ClaimCheck k;
    k.rule = rule;
    k.subjects = std::move(subjects);
    k.others = std::move(others);
    k.threshold = threshold;
    k.threshold_unit = std::move(unit);
    return k;
}

std::vector<ControllerKind> kinds_of(const std::vector<const RunResult*>& runs) {
    std::vector<ControllerKind> k;
    for (const RunResult* r : runs) k.push_back(r->controller);
    return k;
}

/// No stick-slip in each run (want = true) or stick-slip in each (want = false), by the rule of
/// the verdicts (sim/metrics.hpp): stick-slip is an SSI of kSuppressedSsi or more with the bit
/// stuck in the window; without sticking it is torsional oscillation, which passes "suppress".
ClaimCheck suppression_check(const std::vector<const RunResult*>& runs, bool want) {
    ClaimCheck c = make_check(want ? Rule::Suppress : Rule::DoNotSuppress, kinds_of(runs), {}, kSuppressedSsi);
    c.passed = true;
    for (const RunResult* r : runs) {
        c.measured.push_back(ssi_of(*r));
        c.measured.push_back(stuck_of(*r));
        const bool stick_slip = vibration_of(r->metrics) == Vibration::StickSlip;
        c.passed = c.passed && stick_slip != want;
    }
    return c;
}

/// Each of `subjects` is below each of `others` on `value` by more than `resolution`;
/// no value (nullopt or NaN) counts as the highest.
template <class Get>
ClaimCheck lower_check(Rule rule, const std::vector<const RunResult*>& subjects,
                       const std::vector<const RunResult*>& others, Get value, Quantity q, const std::string& unit,
                       double resolution) {
    ClaimCheck c = make_check(rule, kinds_of(subjects), kinds_of(others), resolution, unit);
    const auto high = [&](const RunResult* r) {
        const std::optional<double> v = value(r->metrics);
        return v && std::isfinite(*v) ? *v : kInf;
    };
    c.passed = true;
    for (const RunResult* s : subjects) {
        c.measured.push_back(of(q, s->controller, value(s->metrics), unit));
        for (const RunResult* o : others) c.passed = c.passed && high(s) < high(o) - resolution;
    }
    for (const RunResult* o : others) c.measured.push_back(of(q, o->controller, value(o->metrics), unit));
    return c;
}

ClaimCheck settle_within_check(const std::vector<const RunResult*>& runs) {
    ClaimCheck c = make_check(Rule::SettleWithin, kinds_of(runs), {}, rules::settle_within_s, "s");
    c.passed = true;
    for (const RunResult* r : runs) {
        c.measured.push_back(settling_of(*r));
        c.passed = c.passed && r->metrics.settling_time_s && *r->metrics.settling_time_s <= rules::settle_within_s;
    }
    return c;
}

ClaimCheck clearly_worse_check(const RunResult* pid, const std::vector<const RunResult*>& others) {
    ClaimCheck c = make_check(Rule::ClearlyWorseItae, {pid->controller}, kinds_of(others), rules::pid_itae_ratio);
    double worst = -kInf;
    for (const RunResult* o : others) worst = std::max(worst, o->metrics.itae);
    const double itae = pid->metrics.itae;
    const double ratio = worst > 0.0 ? itae / worst : (itae > 0.0 ? kInf : std::nan(""));
    c.measured = {of(Quantity::Itae, pid->controller, itae, "rad s"),
                  scenario_value(Quantity::WorstOtherItae, worst, "rad s"), scenario_value(Quantity::ItaeRatio, ratio)};
    c.passed = ratio >= rules::pid_itae_ratio;
    return c;
}

std::optional<double> overshoot(const Metrics& m) { return m.overshoot_pct; }
std::optional<double> oscillation(const Metrics& m) { return m.oscillation_p2p_rad_s; }
std::optional<double> settling(const Metrics& m) { return m.settling_time_s; }

std::optional<double> percent(const std::optional<double>& share) {
    return share ? std::optional<double>(100.0 * *share) : std::nullopt;
}

}  // namespace

ClaimResult finish(ClaimResult c) {
    if (!c.gaps.empty()) {
        c.verdict = Verdict::NotEvaluated;
        c.checks.clear();
        return c;
    }
    c.verdict = Verdict::Holds;
    for (const auto& check : c.checks)
        if (!check.passed) c.verdict = Verdict::DoesNotHold;
    return c;
}

const char* verdict_name(Verdict v) {
    switch (v) {
        case Verdict::Holds: return "holds";
        case Verdict::DoesNotHold: return "does not hold";
        case Verdict::NotEvaluated: return "not evaluated";
    }
    return "?";
}

const char* quantity_key(Quantity q) {
    switch (q) {
        case Quantity::Ssi: return "ssi";
        case Quantity::StuckShare: return "stuck_share_pct";
        case Quantity::StickEntries: return "stick_entries";
        case Quantity::CyclePeriod: return "cycle_period_s";
        case Quantity::CycleSpread: return "cycle_spread_pct";
        case Quantity::BitPeak: return "bit_peak_rad_s";
        case Quantity::BitMean: return "bit_mean_rad_s";
        case Quantity::PeakToMean: return "bit_peak_to_mean";
        case Quantity::TopMean: return "top_mean_rad_s";
        case Quantity::TopP2p: return "top_p2p_rad_s";
        case Quantity::TopSwing: return "top_swing";
        case Quantity::TopCycles: return "top_cycles";
        case Quantity::TopPeriod: return "top_period_s";
        case Quantity::TopSpread: return "top_spread_pct";
        case Quantity::TopPeriodMismatch: return "top_period_mismatch_pct";
        case Quantity::SettlingTime: return "settling_time_s";
        case Quantity::Itae: return "itae";
        case Quantity::WorstOtherItae: return "worst_other_itae";
        case Quantity::ItaeRatio: return "itae_ratio";
        case Quantity::Overshoot: return "overshoot_pct";
        case Quantity::OscillationP2p: return "oscillation_p2p_rad_s";
        case Quantity::ReachLowOmegaRef: return "reach_low_omega_ref";
        case Quantity::ReachHighWob: return "reach_high_W_ob";
        case Quantity::SuppressedFraction: return "suppressed_fraction";
    }
    return "?";
}

const char* rule_key(Rule r) {
    switch (r) {
        case Rule::StickSlipPresent: return "stick_slip_present";
        case Rule::PeriodicSticking: return "periodic_sticking";
        case Rule::PeakAboutTwiceMean: return "peak_about_twice_mean";
        case Rule::TopDriveOscillates: return "top_drive_oscillates";
        case Rule::TopDrivePeriodic: return "top_drive_periodic";
        case Rule::Suppress: return "suppress";
        case Rule::DoNotSuppress: return "do_not_suppress";
        case Rule::SettleWithin: return "settle_within";
        case Rule::ClearlyWorseItae: return "clearly_worse_itae";
        case Rule::LowestOvershoot: return "lowest_overshoot";
        case Rule::LowestOscillationP2p: return "lowest_oscillation_p2p";
        case Rule::SettleFaster: return "settle_faster";
        case Rule::LowerOscillationP2p: return "lower_oscillation_p2p";
        case Rule::ReachLowerOmegaRef: return "reach_lower_omega_ref";
        case Rule::ReachHigherWob: return "reach_higher_W_ob";
    }
    return "?";
}

std::string claim_scenario(const std::string& claim_id) {
    for (const ClaimScenario& cs : kClaimScenarios)
        if (claim_id == cs.claim) return cs.scenario;
    return "";
}

ClaimResult evaluate_c1(const ClaimInputs& in) {
    ClaimResult c = begin("C1");
    const auto runs = find_runs(in, c, {ControllerKind::OpenLoop});
    if (!c.gaps.empty()) return finish(c);
    const RunResult& r = *runs[0];
    if (r.trace.size() == 0) {
        c.gaps.push_back({GapKind::NoTrace, ControllerKind::OpenLoop, 0});
        return finish(c);
    }
    const LimitCycle lc = analyse_limit_cycle(r.trace);

    ClaimCheck present = make_check(Rule::StickSlipPresent, {r.controller}, {}, kSuppressedSsi);
    present.measured = {ssi_of(r), scenario_value(Quantity::StuckShare, 100 * lc.stick_share, "%")};
    present.passed = !r.metrics.suppressed && lc.stick_share >= rules::min_stick_share;
    c.checks.push_back(present);

    ClaimCheck periodic = make_check(Rule::PeriodicSticking, {r.controller});
    periodic.measured = {scenario_value(Quantity::StickEntries, lc.stick_entries),
                         scenario_value(Quantity::CyclePeriod, lc.period_s, "s"),
                         scenario_value(Quantity::CycleSpread, percent(lc.period_spread), "%")};
    periodic.passed = lc.stick_entries >= rules::min_stick_entries && lc.period_spread &&
                      *lc.period_spread <= rules::period_tolerance;
    c.checks.push_back(periodic);

    ClaimCheck twice = make_check(Rule::PeakAboutTwiceMean, {r.controller});
    const double ratio = lc.bit_mean > 0.0 ? lc.bit_peak / lc.bit_mean : std::nan("");
    twice.measured = {scenario_value(Quantity::BitPeak, lc.bit_peak, "rad/s"),
                      scenario_value(Quantity::BitMean, lc.bit_mean, "rad/s"),
                      scenario_value(Quantity::PeakToMean, ratio)};
    twice.passed = ratio >= rules::peak_to_mean_low && ratio <= rules::peak_to_mean_high;
    c.checks.push_back(twice);

    ClaimCheck top = make_check(Rule::TopDriveOscillates, {r.controller});
    top.measured = {scenario_value(Quantity::TopMean, lc.top_mean, "rad/s"),
                    scenario_value(Quantity::TopP2p, 2.0 * lc.top_swing * lc.top_mean, "rad/s"),
                    scenario_value(Quantity::TopSwing, lc.top_swing)};
    top.passed = lc.top_swing >= rules::top_oscillation_min;
    c.checks.push_back(top);

    ClaimCheck top_periodic = make_check(Rule::TopDrivePeriodic, {r.controller});
    std::optional<double> mismatch;
    if (lc.top_period_s && lc.period_s && *lc.period_s > 0.0)
        mismatch = std::abs(*lc.top_period_s - *lc.period_s) / *lc.period_s;
    top_periodic.measured = {scenario_value(Quantity::TopCycles, lc.top_cycles),
                             scenario_value(Quantity::TopPeriod, lc.top_period_s, "s"),
                             scenario_value(Quantity::TopSpread, percent(lc.top_period_spread), "%"),
                             scenario_value(Quantity::TopPeriodMismatch, percent(mismatch), "%")};
    top_periodic.passed = lc.top_cycles >= rules::min_top_cycles && lc.top_period_spread &&
                          *lc.top_period_spread <= rules::period_tolerance && mismatch &&
                          *mismatch <= rules::period_tolerance;
    c.checks.push_back(top_periodic);
    return finish(c);
}

ClaimResult evaluate_c2(const ClaimInputs& in) {
    ClaimResult c = begin("C2");
    const auto r = find_runs(in, c, kFour);
    if (!c.gaps.empty()) return finish(c);
    const RunResult *pid = r[0], *smc = r[1], *tf = r[2], *tfp = r[3];
    c.checks.push_back(suppression_check(r, true));
    c.checks.push_back(settle_within_check({smc, tf, tfp}));
    c.checks.push_back(clearly_worse_check(pid, {smc, tf, tfp}));
    c.checks.push_back(lower_check(Rule::LowestOvershoot, {tfp}, {pid, smc, tf}, overshoot, Quantity::Overshoot, "%",
                                   rules::overshoot_resolution_pct));
    c.checks.push_back(lower_check(Rule::LowestOscillationP2p, {tfp}, {pid, smc, tf}, oscillation,
                                   Quantity::OscillationP2p, "rad/s", rules::p2p_resolution_rad_s));
    return finish(c);
}

ClaimResult evaluate_c3(const ClaimInputs& in) {
    ClaimResult c = begin("C3");
    const auto r = find_runs(in, c, kFour);
    if (!c.gaps.empty()) return finish(c);
    c.checks.push_back(suppression_check({r[2], r[3]}, true));
    c.checks.push_back(suppression_check({r[1], r[0]}, false));
    return finish(c);
}

ClaimResult evaluate_c4(const ClaimInputs& in) {
    ClaimResult c = begin("C4");
    const auto r = find_runs(in, c, kFour);
    if (!c.gaps.empty()) return finish(c);
    const RunResult *pid = r[0], *smc = r[1], *tf = r[2], *tfp = r[3];
    c.checks.push_back(suppression_check({pid}, false));
    c.checks.push_back(suppression_check({tfp, tf, smc}, true));
    c.checks.push_back(lower_check(Rule::SettleFaster, {tf, tfp}, {smc}, settling, Quantity::SettlingTime, "s",
                                   rules::settling_resolution_s));
    c.checks.push_back(lower_check(Rule::LowerOscillationP2p, {tf, tfp}, {smc}, oscillation, Quantity::OscillationP2p,
                                   "rad/s", rules::p2p_resolution_rad_s));
    return finish(c);
}

std::vector<ClaimResult> evaluate_claims(const ClaimInputs& in) {
    return {evaluate_c1(in), evaluate_c2(in), evaluate_c3(in), evaluate_c4(in)};
}

}  // namespace stickslip::paper
