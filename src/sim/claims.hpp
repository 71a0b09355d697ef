#pragma once
// The paper's claims (SPEC §5, C1-C4) as verdicts computed from run results: each claim is
// a list of named checks, each with the numbers it used, its rule and pass/fail. A claim
// holds iff every check passes; a missing scenario, run or trace makes it "not evaluated",
// never a pass. Pure: no I/O, no JSON. Rules and their reasons: README "The paper's claims
// with these gains".
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/simulate.hpp"

namespace stickslip {

/// The thresholds the checks use (one place, so pages can quote them).
namespace claim_rules {
inline constexpr double suppressed_ssi = 0.05;         ///< SPEC §6: suppressed iff ssi < this, -
inline constexpr double window_s = 20.0;               ///< C1 trace window (SPEC §6 W), s
inline constexpr double min_stick_share = 0.01;        ///< C1: the bit is stuck for at least this share of W, -
inline constexpr int min_stick_entries = 3;            ///< C1: stick entries in W (>= 2 whole cycles), -
inline constexpr double period_tolerance = 0.05;       ///< C1: each cycle within +-5 % of the mean period, -
inline constexpr double peak_to_mean_low = 1.5;        ///< C1: "about twice its mean speed", lower bound, -
inline constexpr double peak_to_mean_high = 3.0;       ///< C1: upper bound, -
inline constexpr double top_oscillation_min = 0.05;    ///< C1: (max-min)/(2 mean) of omega_r over W, at least, -
inline constexpr double top_hysteresis = 0.25;         ///< C1: omega_r crossing detector, share of its half-swing, -
inline constexpr double settle_within_s = 20.0;        ///< C2: "steady state within about 20 s", s
inline constexpr double pid_itae_ratio = 1.5;          ///< C2: "PID clearly worse": its ITAE >= this x the others' worst, -
inline constexpr double overshoot_resolution_pct = 0.1;///< "lower": by more than this (the table's last digit), %
inline constexpr double p2p_resolution_rad_s = 0.001;  ///< "lower": by more than this, rad/s
inline constexpr double settling_resolution_s = 0.01;  ///< "faster": settles earlier by more than this, s
}  // namespace claim_rules

enum class Verdict { Holds, DoesNotHold, NotEvaluated };

/// "holds", "does not hold", "not evaluated".
const char* verdict_name(Verdict verdict);

/// One number a check used.
struct Measured {
    std::string quantity;         ///< what it is, e.g. "pid ssi", "open-loop peak / mean bit speed"
    std::optional<double> value;  ///< nullopt: no value (see `absent`)
    std::string unit;             ///< SI unit; "" for dimensionless
    std::string absent;           ///< how to show a missing value: "never", "NaN (bit never turns)", ...
};

struct ClaimCheck {
    std::string name;               ///< e.g. "all four suppress stick-slip"
    std::string rule;               ///< the threshold in words, e.g. "ssi < 0.05 for each"
    std::vector<Measured> measured;
    bool passed = false;
};

struct ClaimResult {
    std::string id;         ///< "C1" .. "C4"
    std::string scenario;   ///< scenario name it is tested on
    std::string statement;  ///< the paper's claim, short
    Verdict verdict = Verdict::NotEvaluated;
    std::string reason;     ///< why it was not evaluated; empty otherwise
    std::vector<ClaimCheck> checks;
};

/// Results per scenario name: "open-loop" (needs its trace, for C1), "nominal" (C2),
/// "low-speed" (C3), "high-wob" (C4), each with the runs of its controllers.
struct ClaimInputs {
    std::map<std::string, std::vector<RunResult>> runs;
};

/// The stick-slip limit cycle in the last window_s of a trace (C1's measurements).
struct LimitCycle {
    double window_s = 0.0;                 ///< span actually analysed, s
    int stick_entries = 0;                 ///< slip -> stick transitions inside the window
    std::optional<double> period_s;        ///< mean interval between stick entries (>= 2 entries)
    std::optional<double> period_spread;   ///< max |interval - mean| / mean (>= 3 entries)
    double stick_share = 0.0;              ///< share of window samples with the bit stuck
    double bit_mean = 0.0, bit_peak = 0.0; ///< omega_b over the window, rad/s
    double top_mean = 0.0;                 ///< omega_r mean over the window, rad/s
    double top_swing = 0.0;                ///< (max - min) / (2 mean) of omega_r, -
    int top_cycles = 0;                    ///< upward crossings of omega_r (with hysteresis)
    std::optional<double> top_period_s;    ///< mean interval between them (>= 2 crossings)
    std::optional<double> top_period_spread;  ///< max |interval - mean| / mean (>= 3 crossings)
};

/// Measures the limit cycle in the trace's last window_s (all of a shorter trace).
/// An empty trace gives a zero LimitCycle.
LimitCycle analyse_limit_cycle(const Trace& trace, double window_s = claim_rules::window_s);

ClaimResult evaluate_c1(const ClaimInputs& in);  ///< open loop: stick-slip limit cycle
ClaimResult evaluate_c2(const ClaimInputs& in);  ///< nominal: all suppress; settling; PID worse; TF-SMC-PID best
ClaimResult evaluate_c3(const ClaimInputs& in);  ///< low speed: TF variants suppress, SMC and PID do not
ClaimResult evaluate_c4(const ClaimInputs& in);  ///< high WOB: PID fails, the SMCs suppress, TF faster/lower p2p

/// C1..C4 in order.
std::vector<ClaimResult> evaluate_claims(const ClaimInputs& in);

/// Plain-text rendering: one block per claim, one line per check with its numbers.
std::string claims_text(const std::vector<ClaimResult>& claims);

}  // namespace stickslip
