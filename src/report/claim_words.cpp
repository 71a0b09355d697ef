#include "report/claim_words.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include "map/map_run.hpp"
#include "render/frame.hpp"
#include "sim/metrics.hpp"
#include "report/page_kit.hpp"

namespace stickslip::report {
namespace {

using paper::GapKind;
using paper::Quantity;
using paper::Rule;
namespace rules = paper::rules;

const char* name(ControllerKind k) { return render::controller_display_name(k); }

/// The pages' three significant figures, trailing zeros dropped (thresholds read "0.05", not
/// "0.0500"); "0" for rounding noise such as 8e-14.
std::string num(double v) {
    if (std::abs(v) < 1e-9) return "0";
    return sig_trimmed(v);
}

/// "A", "A and B", "A, B and C".
std::string list(const std::vector<ControllerKind>& kinds, const char* suffix = "") {
    std::string out;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        if (i > 0) out += i + 1 == kinds.size() ? " and " : ", ";
        out += std::string(name(kinds[i])) + suffix;
    }
    return out;
}

/// The subjects with a verb agreeing in number: ("suppresses", "suppress").
std::string subjects_verb(const ClaimCheck& k, const char* one, const char* many) {
    if (k.subjects.size() == 4 && k.others.empty()) return std::string("All four ") + many;
    return list(k.subjects) + " " + (k.subjects.size() == 1 ? one : many);
}

std::string with_unit(double v, const std::string& unit) {
    if (unit == "N" && std::abs(v) >= 1000) return num(v / 1000) + " kN";
    return unit.empty() ? num(v) : num(v) + " " + unit;
}

const char* kGe = "\xE2\x89\xA5";
const char* kLe = "\xE2\x89\xA4";
const char* kPm = "\xC2\xB1";
const char* kTimes = "\xC3\x97";
const char* kMinus = "\xE2\x88\x92";

}  // namespace

std::string claim_statement(const ClaimResult& c) {
    if (c.id == "C1")
        return "A stick-slip limit cycle: the bit alternately stops and spins at about twice its mean speed; the "
               "top-drive speed oscillates periodically.";
    if (c.id == "C2")
        return "All four controllers remove stick-slip; SMC, TF-SMC and TF-SMC-PID bring the bit speed to steady "
               "state within about 20 s; PID is clearly worse on bit speed; TF-SMC-PID has the lowest bit-speed "
               "overshoot and peak-to-peak oscillation.";
    if (c.id == "C3") return "At low speed TF-SMC and TF-SMC-PID still suppress stick-slip; SMC and PID do not.";
    if (c.id == "C4")
        return "At high WOB PID no longer suppresses stick-slip; TF-SMC-PID, TF-SMC and SMC do; the two TF variants "
               "respond faster with lower peak-to-peak than SMC.";
    if (c.robust && c.id == "C3e")
        return "C3 as a robust envelope: with the plant uncertain, TF-SMC and TF-SMC-PID keep P(stick-slip) " +
               std::string(kLe) + " 5 % down to a lower \xCF\x89_{ref} than SMC and PID (controllers designed on the nominal plant).";
    if (c.robust && c.id == "C4e")
        return "C4 as a robust envelope: with the plant uncertain, PID loses P(stick-slip) " + std::string(kLe) +
               " 5 % at a lower W_{ob} than SMC, TF-SMC and TF-SMC-PID (controllers designed on the nominal plant).";
    if (c.id == "C3e")
        return "C3 as an envelope: at fixed gains, TF-SMC and TF-SMC-PID keep the bit out of stick-slip down to a "
               "lower \xCF\x89_{ref} than SMC and PID.";
    if (c.id == "C4e")
        return "C4 as an envelope: at fixed gains, PID loses stick-slip suppression at a lower W_{ob} than SMC, "
               "TF-SMC and TF-SMC-PID.";
    return c.id;
}

std::string claim_context(const ClaimResult& c) {
    if (!c.protocol.empty()) return "map, " + c.protocol + " gains" + (c.robust ? ", robust" : "");
    return "on " + c.scenario;
}

std::string claim_reason(const ClaimResult& c) {
    std::string out;
    for (const paper::Gap& g : c.gaps) {
        if (!out.empty()) out += "; ";
        const std::string who = g.controller ? std::string("'") + controller_name(*g.controller) + "'" : "";
        switch (g.kind) {
            case GapKind::NoScenario: out += "no results for scenario '" + c.scenario + "'"; break;
            case GapKind::NoRun: out += "no " + who + " run in scenario '" + c.scenario + "'"; break;
            case GapKind::AmbiguousRuns:
                out += std::to_string(g.count) + " " + who + " runs in scenario '" + c.scenario + "' (ambiguous)";
                break;
            case GapKind::NoTrace: out += "the open-loop run has no trace"; break;
            case GapKind::NoEnvelope:
                out += "no envelope map with the " + c.protocol + " gains in this report (stickslip map)";
                break;
            case GapKind::NoEnvelopeController: out += "the " + c.protocol + " envelope map has no " + who + " runs"; break;
            case GapKind::NoGridStep: out += "the envelope map has no grid step along the claim's axis"; break;
            case GapKind::TooFewSamples:
                out += std::to_string(g.count) + " samples per cell: a robust envelope needs " + std::to_string(map::robust_min_samples()) +
                       " (none in stick-slip has its 95 % upper end below 10 % only from there on)";
                break;
        }
    }
    return out;
}

std::string claims_summary(const std::vector<ClaimResult>& claims) {
    int held = 0, evaluated = 0, count = 0, robust = 0, robust_held = 0;
    bool only_missing_inputs = true;  // every gap is a missing scenario or envelope map
    for (const ClaimResult& c : claims) {
        if (c.robust) {  // stated beside their nominal twins
            ++robust;
            robust_held += c.verdict == Verdict::Holds;
            continue;
        }
        ++count;
        held += c.verdict == Verdict::Holds;
        evaluated += c.verdict != Verdict::NotEvaluated;
        for (const paper::Gap& g : c.gaps)
            only_missing_inputs = only_missing_inputs && (g.kind == GapKind::NoScenario || g.kind == GapKind::NoEnvelope);
    }
    if (evaluated == 0 && only_missing_inputs) {
        std::string names;
        for (const paper::ClaimScenario& s : paper::kClaimScenarios) names += (names.empty() ? "" : ", ") + std::string(s.scenario);
        return "Not evaluated: this report has none of the paper's scenarios (" + names + ")";
    }
    std::string out = std::to_string(held) + " of " + std::to_string(count) + " claims reproduced (" +
                      std::to_string(evaluated) + " evaluated)";
    if (robust) out += "; robust: " + std::to_string(robust_held) + " of " + std::to_string(robust) + " hold";
    return out;
}

std::string check_title(const ClaimCheck& k) {
    switch (k.rule) {
        case Rule::StickSlipPresent: return "Stick-slip present";
        case Rule::PeriodicSticking: return "The bit sticks once per cycle of a periodic limit cycle";
        case Rule::PeakAboutTwiceMean: return "The bit spins at about twice its mean speed";
        case Rule::TopDriveOscillates: return "The top-drive speed oscillates";
        case Rule::TopDrivePeriodic: return "The top-drive oscillation is periodic, at the limit-cycle period";
        case Rule::Suppress: return subjects_verb(k, "suppresses", "suppress") + " stick-slip";
        case Rule::DoNotSuppress: return subjects_verb(k, "does not suppress", "do not suppress") + " stick-slip";
        case Rule::SettleWithin: return subjects_verb(k, "settles", "settle") + " within " + num(k.threshold) + " s";
        case Rule::ClearlyWorseItae: return subjects_verb(k, "is", "are") + " clearly worse on bit speed";
        case Rule::LowestOvershoot: return subjects_verb(k, "has", "have") + " the lowest bit-speed overshoot";
        case Rule::LowestOscillationP2p: return subjects_verb(k, "has", "have") + " the lowest oscillation peak-to-peak";
        case Rule::SettleFaster: return subjects_verb(k, "responds", "respond") + " faster than " + list(k.others);
        case Rule::LowerOscillationP2p:
            return subjects_verb(k, "has", "have") + " lower oscillation peak-to-peak than " + list(k.others);
        case Rule::ReachLowerOmegaRef:
            return subjects_verb(k, "suppresses", "suppress") + " down to a lower \xCF\x89_{ref} than " + list(k.others);
        case Rule::ReachHigherWob:
            return list(k.others) + " stops suppressing at a lower W_{ob} than " + list(k.subjects);
    }
    return paper::rule_key(k.rule);
}

std::string check_rule(const ClaimCheck& k, bool robust) {
    // A robust claim reads the same figures on the robust envelope instead of the suppressed cells.
    if (robust && (k.rule == Rule::ReachLowerOmegaRef || k.rule == Rule::ReachHigherWob))
        return "the same, on the robust envelope: cells with P(stick-slip) " + std::string(kLe) +
               " 5 % and its 95 % upper end < 10 %";
    const std::string inside = "suppressed";
    const std::string tol = num(100 * rules::period_tolerance) + " %";
    switch (k.rule) {
        case Rule::StickSlipPresent:
            return std::string("SSI ") + kGe + " " + num(k.threshold) + " and the bit stuck for " + kGe + " " +
                   num(100 * rules::min_stick_share) + " % of the last " + num(rules::window_s) + " s";
        case Rule::PeriodicSticking:
            return std::string(kGe) + " " + std::to_string(rules::min_stick_entries) +
                   " stick entries in the window, every interval between them within " + kPm + tol + " of their mean";
        case Rule::PeakAboutTwiceMean:
            return "peak / mean bit speed over the window in [" + num(rules::peak_to_mean_low) + ", " +
                   num(rules::peak_to_mean_high) + "]";
        case Rule::TopDriveOscillates:
            return std::string("(max ") + kMinus + " min) / (2 mean) of \xCF\x89_r over the window " + kGe + " " +
                   num(rules::top_oscillation_min);
        case Rule::TopDrivePeriodic:
            return std::string(kGe) + " " + std::to_string(rules::min_top_cycles) +
                   " upward crossings of its mean in the window, every interval within " + kPm + tol +
                   " of their mean, which is within " + kPm + tol + " of the stick-slip period";
        case Rule::Suppress:
            return "no stick-slip" + std::string(k.subjects.size() > 1 ? " for each" : "") + ": SSI < " + num(k.threshold) +
                   ", or no stuck time in the window (torsional oscillation, not stick-slip)";
        case Rule::DoNotSuppress:
            return "stick-slip" + std::string(k.subjects.size() > 1 ? " for each" : "") + ": SSI " + kGe + " " +
                   num(k.threshold) + " (or NaN) with the bit stuck in the window";
        case Rule::SettleWithin:
            return "settling time (" + num(100 * kSettlingBand) + " % band, docs/model.md section 6) " + kLe + " " + num(k.threshold) + " s for each";
        case Rule::ClearlyWorseItae:
            return list(k.subjects) + " ITAE " + kGe + " " + num(k.threshold) + " " + kTimes + " the largest ITAE of " +
                   list(k.others);
        case Rule::LowestOvershoot:
            return list(k.subjects) + " overshoot below each other's by more than " + with_unit(k.threshold, "%");
        case Rule::LowestOscillationP2p:
        case Rule::LowerOscillationP2p:
            return std::string("oscillation p2p: max ") + kMinus + " min of \xCF\x89_b over the " +
                   num(kOscillationSpan_s) + " s after it first reaches \xCF\x89_{ref}; " + (k.subjects.size() > 1 ? "each" : list(k.subjects)) + " below " +
                   (k.others.size() == 1 ? list(k.others, "'s") : "each other's") + " by more than " +
                   with_unit(k.threshold, k.threshold_unit);
        case Rule::SettleFaster:
            return "settling time of each below " + list(k.others, "'s") + " by more than " +
                   with_unit(k.threshold, "s") + " (never settling counts as latest)";
        case Rule::ReachLowerOmegaRef:
            return std::string("lowest \xCF\x89_{ref} ") + inside + " all the way up to the design point: each " + kLe +
                   " each other's " + kMinus + " " + with_unit(k.threshold, k.threshold_unit) +
                   " (one grid step); stick-slip at the design point counts as the highest";
        case Rule::ReachHigherWob:
            return std::string("highest W_{ob} ") + inside + " all the way from the design point: each " + kGe + " " +
                   list(k.others, "'s") + " + " + with_unit(k.threshold, k.threshold_unit) +
                   " (one grid step); stick-slip at the design point counts as the lowest";
    }
    return "";
}

std::string measured_label(const Measured& m) {
    const std::string who = m.controller ? std::string(name(*m.controller)) + " " : "";
    switch (m.quantity) {
        case Quantity::Ssi: return who + "SSI";
        case Quantity::StuckShare: return who + "share of the window stuck";
        case Quantity::StickEntries: return "stick entries in the window";
        case Quantity::CyclePeriod: return "limit-cycle period";
        case Quantity::CycleSpread: return "largest deviation of a cycle from the period";
        case Quantity::BitPeak: return "peak bit speed";
        case Quantity::BitMean: return "mean bit speed";
        case Quantity::PeakToMean: return "peak / mean";
        case Quantity::TopMean: return "top-drive mean speed";
        case Quantity::TopP2p: return "top-drive peak-to-peak";
        case Quantity::TopSwing: return "top-drive swing";
        case Quantity::TopCycles: return "top-drive cycles in the window";
        case Quantity::TopPeriod: return "top-drive period";
        case Quantity::TopSpread: return "largest deviation of a top-drive cycle";
        case Quantity::TopPeriodMismatch: return "top-drive period vs stick-slip period";
        case Quantity::SettlingTime: return who + "settling time";
        case Quantity::Itae: return who + "ITAE";
        case Quantity::WorstOtherItae: return "largest other ITAE";
        case Quantity::ItaeRatio: return "ratio";
        case Quantity::Overshoot: return who + "overshoot";
        case Quantity::OscillationP2p: return who + "oscillation p2p";
        case Quantity::ReachLowOmegaRef: return who + "down to";
        case Quantity::ReachHighWob: return who + "up to";
        case Quantity::SuppressedFraction: return who + "suppressed share";
    }
    return paper::quantity_key(m.quantity);
}

std::string measured_value(const Measured& m, bool robust) {
    if (m.value) return with_unit(*m.value, m.unit);
    if (robust && (m.quantity == Quantity::ReachLowOmegaRef || m.quantity == Quantity::ReachHighWob))
        return "none (the design point not robust)";
    switch (m.quantity) {
        case Quantity::Ssi: return "NaN (the bit never turns)";
        case Quantity::SettlingTime: return "never";
        case Quantity::OscillationP2p: return "none (never reaches \xCF\x89_{ref})";
        case Quantity::ReachLowOmegaRef:
        case Quantity::ReachHighWob: return "none (stick-slip at the design point)";
        default: return "none";
    }
}

std::string ranking_title(const paper::RankingOdds& r) {
    const auto pct = [](double p) { return sig_trimmed(100 * p, 2); };
    std::string out = "Ranking holds with P " + std::string(kGe) + " " + pct(paper::kRankingLikely) + " % on " +
                      std::to_string(r.nominal_cells_likely) + " of the " + std::to_string(r.nominal_cells) +
                      " cells where the nominal plant ranks them so";
    if (r.lowest_nominal && r.highest_nominal)
        out += *r.lowest_nominal == *r.highest_nominal ? " (P there " + pct(*r.lowest_nominal) + " %)"
                                                       : " (P there " + pct(*r.lowest_nominal) + "\xE2\x80\x93" +
                                                             pct(*r.highest_nominal) + " %)";
    return out + "; on " + std::to_string(r.cells_likely) + " of the map's " + std::to_string(r.cells.size()) + " in all";
}

std::string ranking_rule(const paper::RankingOdds& r) {
    return "ranking in a sample: " + list(r.subjects) + " out of stick-slip, " + list(r.others) +
           " in it, on the same drawn plant";
}

}  // namespace stickslip::report
