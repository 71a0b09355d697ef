#pragma once
// The paper's claims (docs/model.md §5 C1-C4, §7 C3e/C4e) as verdicts computed from results: each
// claim is a list of checks, each with its rule, the controllers it is about, the numbers it
// used (quantities with SI units) and pass/fail. A claim holds iff every check passes; a
// missing scenario, run, trace or envelope makes it "not evaluated", never a pass.
// Pure and wordless: no I/O, no JSON, no sentences -- the report turns results into words.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/metrics.hpp"
#include "sim/simulate.hpp"

namespace stickslip::paper {

/// The thresholds the checks use (one place, so pages can quote them). Suppression is
/// stickslip::kSuppressedSsi (sim/metrics.hpp), the same constant the metrics use.
namespace rules {
inline constexpr double window_s = 20.0;               ///< C1 trace window (docs/model.md §6 W), s
inline constexpr double min_stick_share = 0.01;        ///< C1: the bit is stuck for at least this share of W, -
inline constexpr int min_stick_entries = 3;            ///< C1: stick entries in W (>= 2 whole cycles), -
inline constexpr double period_tolerance = 0.05;       ///< C1: each cycle within +-5 % of the mean period, -
inline constexpr double peak_to_mean_low = 1.5;        ///< C1: "about twice its mean speed", lower bound, -
inline constexpr double peak_to_mean_high = 3.0;       ///< C1: upper bound, -
inline constexpr double top_oscillation_min = 0.05;    ///< C1: (max-min)/(2 mean) of omega_r over W, at least, -
inline constexpr double top_hysteresis = 0.25;         ///< C1: omega_r crossing detector, share of its half-swing, -
inline constexpr int min_top_cycles = 3;               ///< C1: upward crossings of omega_r's mean in W, -
inline constexpr double settle_within_s = 20.0;        ///< C2: "steady state within about 20 s", s
inline constexpr double pid_itae_ratio = 1.5;          ///< C2: "PID clearly worse": its ITAE >= this x the others' worst, -
inline constexpr double overshoot_resolution_pct = 0.1;///< "lower": by more than this (the table's last digit), %
inline constexpr double p2p_resolution_rad_s = 0.001;  ///< "lower": by more than this, rad/s
inline constexpr double settling_resolution_s = 0.01;  ///< "faster": settles earlier by more than this, s
}  // namespace rules

/// The one table naming the scenario each point claim is tested on.
struct ClaimScenario {
    const char* claim;     ///< "C1" .. "C4"
    const char* scenario;  ///< Scenario::name
};
inline constexpr ClaimScenario kClaimScenarios[] = {
    {"C1", "open-loop"}, {"C2", "nominal"}, {"C3", "low-speed"}, {"C4", "high-wob"}};

/// The gain protocols whose envelopes C3e and C4e are read on (docs/model.md §7), in report order.
inline constexpr const char* kProtocols[] = {"joint", "design-point"};

enum class Verdict { Holds, DoesNotHold, NotEvaluated };

/// "holds", "does not hold", "not evaluated" (the tokens data files use).
const char* verdict_name(Verdict verdict);

/// What a measured number is.
enum class Quantity {
    Ssi,                ///< stick-slip severity, -
    StuckShare,         ///< share of the C1 window with the bit stuck, %
    StickEntries,       ///< stick entries in the C1 window, -
    CyclePeriod,        ///< mean interval between stick entries, s
    CycleSpread,        ///< largest deviation of an interval from that mean, %
    BitPeak,            ///< peak bit speed over the window, rad/s
    BitMean,            ///< mean bit speed over the window, rad/s
    PeakToMean,         ///< their ratio, -
    TopMean,            ///< mean top-drive speed over the window, rad/s
    TopP2p,             ///< top-drive peak-to-peak over the window, rad/s
    TopSwing,           ///< (max - min) / (2 mean) of the top-drive speed, -
    TopCycles,          ///< upward crossings of the top-drive mean, -
    TopPeriod,          ///< mean interval between them, s
    TopSpread,          ///< largest deviation of a top-drive cycle, %
    TopPeriodMismatch,  ///< |top-drive period - stick-slip period| / stick-slip period, %
    SettlingTime,       ///< docs/model.md §6 settling time, s (none: never settles)
    Itae,               ///< docs/model.md §6 ITAE, rad s
    WorstOtherItae,     ///< the largest ITAE of the compared controllers, rad s
    ItaeRatio,          ///< the subject's ITAE over that, -
    Overshoot,          ///< docs/model.md §6 overshoot, %
    OscillationP2p,     ///< docs/model.md §6 oscillation_p2p_rad_s (none: never reached ω_ref), rad/s
    ReachLowOmegaRef,   ///< docs/model.md §7 envelope figure (none: design point not suppressed), rad/s
    ReachHighWob,       ///< docs/model.md §7 envelope figure (none: design point not suppressed), N
    SuppressedFraction, ///< docs/model.md §7 share of the map's cells suppressed, -
};

/// A stable token for data files: "ssi", "settling_time_s", "reach_low_omega_ref", ...
const char* quantity_key(Quantity quantity);

/// One number a check used.
struct Measured {
    Quantity quantity = Quantity::Ssi;
    std::optional<ControllerKind> controller;  ///< whose number; nullopt for the scenario's own (C1)
    std::optional<double> value;               ///< nullopt: none (NaN ssi, never settled, ...)
    std::string unit;                          ///< SI unit; "" for dimensionless
};

/// The rule a check applies. Its numbers are in `rules`, kSuppressedSsi or ClaimCheck::threshold.
enum class Rule {
    StickSlipPresent,    ///< C1: ssi >= kSuppressedSsi and stuck >= min_stick_share of the window
    PeriodicSticking,    ///< C1: >= min_stick_entries, every interval within period_tolerance of their mean
    PeakAboutTwiceMean,  ///< C1: peak / mean bit speed in [peak_to_mean_low, peak_to_mean_high]
    TopDriveOscillates,  ///< C1: top-drive swing >= top_oscillation_min
    TopDrivePeriodic,    ///< C1: >= min_top_cycles, within period_tolerance, at the stick-slip period
    Suppress,            ///< no stick-slip for each subject: ssi < threshold (kSuppressedSsi), or never stuck in the window
    DoNotSuppress,       ///< stick-slip for each subject: ssi >= threshold (or NaN) and stuck in the window
    SettleWithin,        ///< settling time <= threshold for each subject
    ClearlyWorseItae,    ///< the subject's ITAE >= threshold x the largest of the others'
    LowestOvershoot,     ///< the subject's overshoot below each other's by more than threshold
    LowestOscillationP2p,///< the subject's oscillation p2p below each other's by more than threshold
    SettleFaster,        ///< each subject settles before each other by more than threshold (never = latest)
    LowerOscillationP2p, ///< each subject's oscillation p2p below each other's by more than threshold
    ReachLowerOmegaRef,  ///< each subject's reach_low_omega_ref <= each other's - threshold (one grid step)
    ReachHigherWob,      ///< each subject's reach_high_W_ob >= each other's + threshold (one grid step)
};

/// A stable token for data files: "suppress", "settle_within", "reach_lower_omega_ref", ...
const char* rule_key(Rule rule);

struct ClaimCheck {
    Rule rule = Rule::Suppress;
    std::vector<ControllerKind> subjects;  ///< the controllers the check is about
    std::vector<ControllerKind> others;    ///< those they are compared with; empty if none
    double threshold = 0.0;                ///< the rule's number (see Rule); 0 for the C1 rules
    std::string threshold_unit;            ///< its SI unit; "" for dimensionless
    std::vector<Measured> measured;
    bool passed = false;
};

/// Why a claim was not evaluated.
enum class GapKind {
    NoScenario,            ///< no results for the claim's scenario
    NoRun,                 ///< no run of `controller` in it
    AmbiguousRuns,         ///< `count` runs of `controller` in it
    NoTrace,               ///< the open-loop run has no trace (C1)
    NoEnvelope,            ///< no envelope map for the protocol
    NoEnvelopeController,  ///< the protocol's envelopes lack `controller`
    NoGridStep,            ///< the map's grid step along the claim's axis is not > 0
    TooFewSamples,         ///< a robust claim: `count` samples per cell, too few for a robust envelope
};

struct Gap {
    GapKind kind = GapKind::NoScenario;
    std::optional<ControllerKind> controller;
    int count = 0;
};

/// How often a claim's ranking holds in one cell: among the samples where every controller of
/// the claim has a verdict, those where each subject is out of stick-slip and each other in it.
struct CellRanking {
    int samples = 0;       ///< samples with a verdict for every controller of the claim
    int holds = 0;         ///< of those, samples where the ranking holds
    bool nominal = false;  ///< the nominal plant's runs rank them so
    double p() const;      ///< holds / samples; NaN without samples
};

/// The share P at which a cell's ranking counts as likely.
inline constexpr double kRankingLikely = 0.95;

/// Where a claim's ranking holds with what probability, over a map's cells.
struct RankingOdds {
    std::vector<ControllerKind> subjects, others;  ///< out of stick-slip, in it
    int samples = 0;                               ///< drawn per cell
    std::vector<CellRanking> cells;                ///< in map order
    int nominal_cells = 0;         ///< cells where the nominal plant ranks them so
    int nominal_cells_likely = 0;  ///< of those, cells with P >= kRankingLikely
    int cells_likely = 0;          ///< cells of the whole map with P >= kRankingLikely
    std::optional<double> lowest_nominal, highest_nominal;  ///< P over the nominal cells; nullopt: none
};

struct ClaimResult {
    std::string id;        ///< "C1" .. "C4", "C3e", "C4e"
    std::string scenario;  ///< scenario tested on (C1-C4); "" for the envelope claims
    std::string protocol;  ///< gain protocol (C3e, C4e: "joint", "design-point"); "" for C1-C4
    bool robust = false;   ///< C3e, C4e read on the robust envelope of an uncertain plant
    Verdict verdict = Verdict::NotEvaluated;
    std::vector<Gap> gaps;  ///< why it was not evaluated; empty otherwise
    std::vector<ClaimCheck> checks;
    /// A robust claim: where its ranking holds with what probability (kept when not evaluated;
    /// a figure beside the verdict, not a check).
    std::optional<RankingOdds> ranking;
};

/// Results per scenario name (the names of kClaimScenarios), each with its controllers' runs.
/// C1 needs the open-loop run's trace.
struct ClaimInputs {
    std::map<std::string, std::vector<RunResult>> runs;
};

/// The scenario a point claim is tested on (kClaimScenarios); "" for another id.
std::string claim_scenario(const std::string& claim_id);

/// Sets the verdict: not evaluated with any gap (its checks dropped), else holds iff every check passed.
ClaimResult finish(ClaimResult c);

ClaimResult evaluate_c1(const ClaimInputs& in);  ///< open loop: stick-slip limit cycle
ClaimResult evaluate_c2(const ClaimInputs& in);  ///< nominal: all suppress; settling; PID worse; TF-SMC-PID best
ClaimResult evaluate_c3(const ClaimInputs& in);  ///< low speed: TF variants suppress, SMC and PID do not
ClaimResult evaluate_c4(const ClaimInputs& in);  ///< high WOB: PID fails, the SMCs suppress, TF faster/lower p2p

/// C1..C4 in order.
std::vector<ClaimResult> evaluate_claims(const ClaimInputs& in);

}  // namespace stickslip::paper
