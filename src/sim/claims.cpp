#include "sim/claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace stickslip {
namespace {

namespace rules = claim_rules;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double v, const char* format = "%.4g") {
    if (std::abs(v) < 1e-9) v = 0.0;  // rounding noise such as 1e-14 % reads as 0
    char b[64];
    std::snprintf(b, sizeof b, format, v);
    return b;
}

Measured number(std::string quantity, double value, std::string unit = "") {
    Measured m{std::move(quantity), value, std::move(unit), "none"};
    if (!std::isfinite(value)) m.value.reset();
    return m;
}

Measured ssi_of(const char* controller, const Metrics& m) {
    Measured r{std::string(controller) + " ssi", m.ssi, "", "NaN (the bit never turns)"};
    if (!std::isfinite(m.ssi)) r.value.reset();
    return r;
}

Measured settling_of(const char* controller, const Metrics& m) {
    return {std::string(controller) + " settling time", m.settling_time_s, "s", "never"};
}

/// The first run of each wanted controller in a scenario; fills `missing` with what is not there.
std::vector<const RunResult*> find_runs(const ClaimInputs& in, const std::string& scenario,
                                        const std::vector<ControllerKind>& kinds, std::string& missing) {
    std::vector<const RunResult*> found(kinds.size(), nullptr);
    const auto it = in.runs.find(scenario);
    if (it == in.runs.end()) {
        missing = "no results for scenario '" + scenario + "'";
        return found;
    }
    std::vector<std::string> problems;
    for (std::size_t k = 0; k < kinds.size(); ++k) {
        int count = 0;
        for (const RunResult& r : it->second)
            if (r.controller == kinds[k]) {
                if (!found[k]) found[k] = &r;
                ++count;
            }
        if (count == 0) problems.push_back(std::string("no '") + controller_name(kinds[k]) + "' run");
        if (count > 1)
            problems.push_back(std::to_string(count) + " '" + controller_name(kinds[k]) + "' runs (ambiguous)");
    }
    for (std::size_t i = 0; i < problems.size(); ++i)
        missing += (i ? "; " : "") + problems[i] + (i + 1 == problems.size() ? " in scenario '" + scenario + "'" : "");
    return found;
}

ClaimResult finish(ClaimResult c) {
    c.verdict = Verdict::Holds;
    for (const auto& check : c.checks)
        if (!check.passed) c.verdict = Verdict::DoesNotHold;
    return c;
}

ClaimResult not_evaluated(ClaimResult c, std::string reason) {
    c.verdict = Verdict::NotEvaluated;
    c.reason = std::move(reason);
    c.checks.clear();
    return c;
}

const char* name_of(const RunResult* r) { return controller_name(r->controller); }

/// ssi < 0.05 for each run (want = true) or for none of them (want = false).
ClaimCheck suppression_check(std::string name, const std::vector<const RunResult*>& runs, bool want) {
    ClaimCheck c;
    c.name = std::move(name);
    c.rule = want ? "ssi < " + fmt(rules::suppressed_ssi) + " for each"
                  : "ssi >= " + fmt(rules::suppressed_ssi) + " (or NaN) for each";
    c.passed = true;
    for (const RunResult* r : runs) {
        c.measured.push_back(ssi_of(name_of(r), r->metrics));
        c.passed = c.passed && r->metrics.suppressed == want;
    }
    return c;
}

/// `subject` is lower than each of `others` on `value` by more than `resolution`.
template <class Get>
ClaimCheck lowest_check(std::string name, const RunResult* subject, const std::vector<const RunResult*>& others,
                        Get value, const std::string& what, const std::string& unit, double resolution) {
    ClaimCheck c;
    c.name = std::move(name);
    c.rule = std::string(name_of(subject)) + " " + what + " below each other's by more than " + fmt(resolution) +
             (unit.empty() ? "" : " " + unit);
    const double v = value(subject->metrics);
    c.measured.push_back(number(std::string(name_of(subject)) + " " + what, v, unit));
    c.passed = std::isfinite(v);
    for (const RunResult* r : others) {
        const double o = value(r->metrics);
        c.measured.push_back(number(std::string(name_of(r)) + " " + what, o, unit));
        c.passed = c.passed && v < o - resolution;
    }
    return c;
}

/// Each of `fast` settles earlier than `slow` by more than the resolution ("never" is latest).
ClaimCheck faster_check(std::string name, const std::vector<const RunResult*>& fast, const RunResult* slow) {
    ClaimCheck c;
    c.name = std::move(name);
    c.rule = "settling time of each below " + std::string(name_of(slow)) + "'s by more than " +
             fmt(rules::settling_resolution_s) + " s (never settling counts as latest)";
    const double s = slow->metrics.settling_time_s.value_or(kInf);
    c.passed = true;
    for (const RunResult* r : fast) {
        c.measured.push_back(settling_of(name_of(r), r->metrics));
        const auto f = r->metrics.settling_time_s;
        c.passed = c.passed && f && *f < s - rules::settling_resolution_s;
    }
    c.measured.push_back(settling_of(name_of(slow), slow->metrics));
    return c;
}

/// mean interval and max relative deviation of the intervals between event times.
void intervals(const std::vector<double>& t, std::optional<double>& period, std::optional<double>& spread) {
    if (t.size() < 2) return;
    const double mean = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    period = mean;
    if (t.size() < 3 || !(mean > 0.0)) return;
    double worst = 0.0;
    for (std::size_t i = 1; i < t.size(); ++i) worst = std::max(worst, std::abs((t[i] - t[i - 1]) - mean) / mean);
    spread = worst;
}

}  // namespace

const char* verdict_name(Verdict v) {
    switch (v) {
        case Verdict::Holds: return "holds";
        case Verdict::DoesNotHold: return "does not hold";
        case Verdict::NotEvaluated: return "not evaluated";
    }
    return "?";
}

LimitCycle analyse_limit_cycle(const Trace& trace, double window_s) {
    LimitCycle lc;
    const std::size_t n = std::min({trace.t_s.size(), trace.omega_b.size(), trace.omega_r.size()});
    if (n == 0) return lc;
    const double start = trace.t_s[n - 1] - window_s;
    std::size_t first = 0;
    while (first + 1 < n && trace.t_s[first] < start - 1e-9) ++first;
    lc.window_s = trace.t_s[n - 1] - trace.t_s[first];
    const bool have_stuck = trace.stuck.size() >= n;

    double b_sum = 0.0, r_sum = 0.0, r_low = kInf, r_high = -kInf;
    lc.bit_peak = -kInf;
    std::size_t stuck = 0;
    std::vector<double> entries;
    for (std::size_t i = first; i < n; ++i) {
        b_sum += trace.omega_b[i];
        r_sum += trace.omega_r[i];
        lc.bit_peak = std::max(lc.bit_peak, trace.omega_b[i]);
        r_low = std::min(r_low, trace.omega_r[i]);
        r_high = std::max(r_high, trace.omega_r[i]);
        if (have_stuck && trace.stuck[i]) {
            ++stuck;
            if (i > first && !trace.stuck[i - 1]) entries.push_back(trace.t_s[i]);
        }
    }
    const double count = static_cast<double>(n - first);
    lc.bit_mean = b_sum / count;
    lc.top_mean = r_sum / count;
    lc.stick_share = stuck / count;
    lc.stick_entries = static_cast<int>(entries.size());
    intervals(entries, lc.period_s, lc.period_spread);
    lc.top_swing = lc.top_mean > 0.0 ? (r_high - r_low) / (2.0 * lc.top_mean) : 0.0;

    // Upward crossings of omega_r through its mean, with hysteresis against ripple.
    const double half = 0.5 * (r_high - r_low);
    if (half > 0.0) {
        const double up = lc.top_mean + rules::top_hysteresis * half;
        const double down = lc.top_mean - rules::top_hysteresis * half;
        int state = 0;  // -1 below `down`, +1 above `up`, 0 not yet known
        std::vector<double> rises;
        for (std::size_t i = first; i < n; ++i) {
            const double w = trace.omega_r[i];
            if (w > up) {
                if (state == -1) rises.push_back(trace.t_s[i]);
                state = 1;
            } else if (w < down) {
                state = -1;
            }
        }
        lc.top_cycles = static_cast<int>(rises.size());
        intervals(rises, lc.top_period_s, lc.top_period_spread);
    }
    return lc;
}

ClaimResult evaluate_c1(const ClaimInputs& in) {
    ClaimResult c;
    c.id = "C1";
    c.scenario = "open-loop";
    c.statement = "Open loop: a stick-slip limit cycle - the bit alternately stops and spins at about twice its "
                  "mean speed; the top-drive speed oscillates periodically.";
    std::string missing;
    const auto runs = find_runs(in, c.scenario, {ControllerKind::OpenLoop}, missing);
    if (!missing.empty()) return not_evaluated(c, missing);
    const RunResult& r = *runs[0];
    if (r.trace.size() == 0) return not_evaluated(c, "the open-loop run has no trace (run it with keep_trace)");
    const LimitCycle lc = analyse_limit_cycle(r.trace);

    ClaimCheck present;
    present.name = "stick-slip present";
    present.rule = "ssi >= " + fmt(rules::suppressed_ssi) + " and the bit stuck for >= " +
                   fmt(100 * rules::min_stick_share) + " % of the last " + fmt(rules::window_s) + " s";
    present.measured = {ssi_of("open-loop", r.metrics), number("share of the window stuck", 100 * lc.stick_share, "%")};
    present.passed = !r.metrics.suppressed && lc.stick_share >= rules::min_stick_share;
    c.checks.push_back(present);

    ClaimCheck periodic;
    periodic.name = "the bit sticks once per cycle of a periodic limit cycle";
    periodic.rule = ">= " + std::to_string(rules::min_stick_entries) + " stick entries in the window, every interval "
                    "between them within +-" + fmt(100 * rules::period_tolerance) + " % of their mean";
    periodic.measured = {number("stick entries in the window", lc.stick_entries),
                         {"limit-cycle period", lc.period_s, "s", "none"},
                         {"largest deviation of a cycle from the period",
                          lc.period_spread ? std::optional<double>(100 * *lc.period_spread) : std::nullopt, "%", "none"}};
    periodic.passed = lc.stick_entries >= rules::min_stick_entries && lc.period_spread &&
                      *lc.period_spread <= rules::period_tolerance;
    c.checks.push_back(periodic);

    ClaimCheck twice;
    twice.name = "the bit spins at about twice its mean speed";
    twice.rule = "peak / mean bit speed over the window in [" + fmt(rules::peak_to_mean_low) + ", " +
                 fmt(rules::peak_to_mean_high) + "]";
    const double ratio = lc.bit_mean > 0.0 ? lc.bit_peak / lc.bit_mean : std::nan("");
    twice.measured = {number("peak bit speed", lc.bit_peak, "rad/s"), number("mean bit speed", lc.bit_mean, "rad/s"),
                      number("peak / mean", ratio)};
    twice.passed = ratio >= rules::peak_to_mean_low && ratio <= rules::peak_to_mean_high;
    c.checks.push_back(twice);

    ClaimCheck top;
    top.name = "the top-drive speed oscillates";
    top.rule = "(max - min) / (2 mean) of omega_r over the window >= " + fmt(rules::top_oscillation_min);
    top.measured = {number("top-drive mean speed", lc.top_mean, "rad/s"),
                    number("top-drive peak-to-peak", 2.0 * lc.top_swing * lc.top_mean, "rad/s"),
                    number("top-drive swing", lc.top_swing)};
    top.passed = lc.top_swing >= rules::top_oscillation_min;
    c.checks.push_back(top);

    ClaimCheck top_periodic;
    top_periodic.name = "the top-drive oscillation is periodic, at the limit-cycle period";
    top_periodic.rule = ">= 3 upward crossings of its mean in the window, every interval within +-" +
                        fmt(100 * rules::period_tolerance) + " % of their mean, which is within +-" +
                        fmt(100 * rules::period_tolerance) + " % of the stick-slip period";
    std::optional<double> match;
    if (lc.top_period_s && lc.period_s && *lc.period_s > 0.0)
        match = 100.0 * std::abs(*lc.top_period_s - *lc.period_s) / *lc.period_s;
    top_periodic.measured = {number("top-drive cycles in the window", lc.top_cycles),
                             {"top-drive period", lc.top_period_s, "s", "none"},
                             {"largest deviation of a top-drive cycle",
                              lc.top_period_spread ? std::optional<double>(100 * *lc.top_period_spread) : std::nullopt,
                              "%", "none"},
                             {"top-drive period vs stick-slip period", match, "%", "none"}};
    top_periodic.passed = lc.top_cycles >= 3 && lc.top_period_spread &&
                          *lc.top_period_spread <= rules::period_tolerance && match &&
                          *match <= 100.0 * rules::period_tolerance;
    c.checks.push_back(top_periodic);
    return finish(c);
}

ClaimResult evaluate_c2(const ClaimInputs& in) {
    ClaimResult c;
    c.id = "C2";
    c.scenario = "nominal";
    c.statement = "Nominal: all four controllers remove stick-slip; SMC, TF-SMC and TF-SMC-PID bring the bit speed "
                  "to steady state within about 20 s; PID is clearly worse on bit speed; TF-SMC-PID has the lowest "
                  "bit-speed overshoot and peak-to-peak oscillation.";
    std::string missing;
    const auto r = find_runs(in, c.scenario, {ControllerKind::Pid, ControllerKind::Smc, ControllerKind::TfSmc,
                                              ControllerKind::TfSmcPid}, missing);
    if (!missing.empty()) return not_evaluated(c, missing);
    const RunResult *pid = r[0], *smc = r[1], *tf = r[2], *tfp = r[3];

    c.checks.push_back(suppression_check("all four suppress stick-slip", r, true));

    ClaimCheck settle;
    settle.name = "SMC, TF-SMC and TF-SMC-PID settle within 20 s";
    settle.rule = "settling time (5 % band, SPEC §6) <= " + fmt(rules::settle_within_s) + " s for each";
    settle.passed = true;
    for (const RunResult* x : {smc, tf, tfp}) {
        settle.measured.push_back(settling_of(name_of(x), x->metrics));
        settle.passed = settle.passed && x->metrics.settling_time_s && *x->metrics.settling_time_s <= rules::settle_within_s;
    }
    c.checks.push_back(settle);

    ClaimCheck worse;
    worse.name = "PID is clearly worse on bit speed";
    worse.rule = "pid ITAE >= " + fmt(rules::pid_itae_ratio) + " x the largest ITAE of smc, tf-smc, tf-smc-pid";
    const double others = std::max({smc->metrics.itae, tf->metrics.itae, tfp->metrics.itae});
    const double ratio = others > 0.0 ? pid->metrics.itae / others : (pid->metrics.itae > 0.0 ? kInf : std::nan(""));
    worse.measured = {number("pid ITAE", pid->metrics.itae, "rad s"), number("largest other ITAE", others, "rad s"),
                      number("ratio", ratio)};
    worse.passed = ratio >= rules::pid_itae_ratio;
    c.checks.push_back(worse);

    c.checks.push_back(lowest_check("TF-SMC-PID has the lowest bit-speed overshoot", tfp, {pid, smc, tf},
                                    [](const Metrics& m) { return m.overshoot_pct; }, "overshoot", "%",
                                    rules::overshoot_resolution_pct));
    c.checks.push_back(lowest_check("TF-SMC-PID has the lowest bit-speed peak-to-peak", tfp, {pid, smc, tf},
                                    [](const Metrics& m) { return m.p2p_rad_s; }, "p2p", "rad/s",
                                    rules::p2p_resolution_rad_s));
    return finish(c);
}

ClaimResult evaluate_c3(const ClaimInputs& in) {
    ClaimResult c;
    c.id = "C3";
    c.scenario = "low-speed";
    c.statement = "Low speed: TF-SMC and TF-SMC-PID still suppress stick-slip; SMC and PID do not.";
    std::string missing;
    const auto r = find_runs(in, c.scenario, {ControllerKind::Pid, ControllerKind::Smc, ControllerKind::TfSmc,
                                              ControllerKind::TfSmcPid}, missing);
    if (!missing.empty()) return not_evaluated(c, missing);
    c.checks.push_back(suppression_check("TF-SMC and TF-SMC-PID suppress stick-slip", {r[2], r[3]}, true));
    c.checks.push_back(suppression_check("SMC and PID do not suppress stick-slip", {r[1], r[0]}, false));
    return finish(c);
}

ClaimResult evaluate_c4(const ClaimInputs& in) {
    ClaimResult c;
    c.id = "C4";
    c.scenario = "high-wob";
    c.statement = "High WOB: PID no longer suppresses stick-slip; TF-SMC-PID, TF-SMC and SMC do; the two TF variants "
                  "respond faster with lower peak-to-peak than SMC.";
    std::string missing;
    const auto r = find_runs(in, c.scenario, {ControllerKind::Pid, ControllerKind::Smc, ControllerKind::TfSmc,
                                              ControllerKind::TfSmcPid}, missing);
    if (!missing.empty()) return not_evaluated(c, missing);
    const RunResult *pid = r[0], *smc = r[1], *tf = r[2], *tfp = r[3];
    c.checks.push_back(suppression_check("PID does not suppress stick-slip", {pid}, false));
    c.checks.push_back(suppression_check("TF-SMC-PID, TF-SMC and SMC suppress stick-slip", {tfp, tf, smc}, true));
    c.checks.push_back(faster_check("TF-SMC and TF-SMC-PID respond faster than SMC", {tf, tfp}, smc));
    ClaimCheck p2p;
    p2p.name = "TF-SMC and TF-SMC-PID have lower peak-to-peak than SMC";
    p2p.rule = "p2p of each below smc's by more than " + fmt(rules::p2p_resolution_rad_s) + " rad/s";
    p2p.passed = true;
    for (const RunResult* x : {tf, tfp}) {
        p2p.measured.push_back(number(std::string(name_of(x)) + " p2p", x->metrics.p2p_rad_s, "rad/s"));
        p2p.passed = p2p.passed && x->metrics.p2p_rad_s < smc->metrics.p2p_rad_s - rules::p2p_resolution_rad_s;
    }
    p2p.measured.push_back(number("smc p2p", smc->metrics.p2p_rad_s, "rad/s"));
    c.checks.push_back(p2p);
    return finish(c);
}

std::vector<ClaimResult> evaluate_claims(const ClaimInputs& in) {
    return {evaluate_c1(in), evaluate_c2(in), evaluate_c3(in), evaluate_c4(in)};
}

std::string claims_text(const std::vector<ClaimResult>& claims) {
    std::string out;
    for (const ClaimResult& c : claims) {
        out += c.id + " (" + c.scenario + "): " + verdict_name(c.verdict) + "\n  " + c.statement + "\n";
        if (!c.reason.empty()) out += "  reason: " + c.reason + "\n";
        for (const ClaimCheck& k : c.checks) {
            out += std::string("  [") + (k.passed ? "pass" : "FAIL") + "] " + k.name + " -- " + k.rule + "\n     ";
            for (std::size_t i = 0; i < k.measured.size(); ++i) {
                const Measured& m = k.measured[i];
                out += (i ? "; " : "") + m.quantity + " = " +
                       (m.value ? fmt(*m.value) + (m.unit.empty() ? "" : " " + m.unit) : m.absent);
            }
            out += "\n";
        }
    }
    return out;
}

}  // namespace stickslip
