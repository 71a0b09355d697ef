#include "paper/envelope_claims.hpp"

#include <algorithm>
#include <limits>

namespace stickslip::paper {
namespace {

constexpr double kNoFigure = std::numeric_limits<double>::infinity();  // scores as the worst
// Grid values come from a linspace: "one step apart" tolerates the last bits of rounding.
constexpr double kStepTolerance = 1e-9;

/// A claim's two sides: the controllers it says do better, and those they beat.
struct Sides {
    std::vector<ControllerKind> subjects, others;
};
// C3e: the TF variants reach lower speeds than SMC and PID.
const Sides& c3e_sides() {
    static const Sides s{{ControllerKind::TfSmc, ControllerKind::TfSmcPid}, {ControllerKind::Smc, ControllerKind::Pid}};
    return s;
}
// C4e is "PID reaches lower": read as each SMC variant reaching higher than PID.
const Sides& c4e_sides() {
    static const Sides s{{ControllerKind::Smc, ControllerKind::TfSmc, ControllerKind::TfSmcPid}, {ControllerKind::Pid}};
    return s;
}

/// Looks up every controller's envelope; records the missing ones in c.gaps.
std::vector<const ControllerEnvelope*> find(const EnvelopeInputs& in, ClaimResult& c,
                                            const std::vector<ControllerKind>& kinds) {
    std::vector<const ControllerEnvelope*> found;
    for (ControllerKind k : kinds) {
        const auto it = in.controllers.find(k);
        found.push_back(it == in.controllers.end() ? nullptr : &it->second);
        if (it == in.controllers.end()) c.gaps.push_back({GapKind::NoEnvelopeController, k, 0});
    }
    return found;
}

/// One check: each subject's figure beats each other's by at least `step` (lower = true:
/// lower is better, a missing figure counts as +inf; lower = false: the reverse).
ClaimResult reach_claim(const std::string& id, const EnvelopeInputs& in, Rule rule, Quantity q, const char* unit,
                        double step, bool lower, const std::vector<ControllerKind>& subjects,
                        const std::vector<ControllerKind>& others) {
    ClaimResult c;
    c.id = id;
    c.protocol = in.protocol;
    std::vector<ControllerKind> all = subjects;
    all.insert(all.end(), others.begin(), others.end());
    const auto env = find(in, c, all);
    if (!(step > 0.0)) c.gaps.push_back({GapKind::NoGridStep, std::nullopt, 0});
    if (!c.gaps.empty()) return finish(c);

    const auto figure = [&](const ControllerEnvelope* e) {
        return lower ? e->reach_low_omega_ref : e->reach_high_W_ob;
    };
    // As a "lower is better" number: missing reach is the worst.
    const auto score = [&](const ControllerEnvelope* e) {
        const auto v = figure(e);
        if (!v) return kNoFigure;
        return lower ? *v : -*v;
    };
    ClaimCheck k;
    k.rule = rule;
    k.subjects = subjects;
    k.others = others;
    k.threshold = step;
    k.threshold_unit = unit;
    k.passed = true;
    for (std::size_t i = 0; i < all.size(); ++i) k.measured.push_back({q, all[i], figure(env[i]), unit});
    for (std::size_t s = 0; s < subjects.size(); ++s)
        for (std::size_t o = subjects.size(); o < all.size(); ++o)
            // A subject without a reach beats nobody (inf <= inf - step would say it does).
            k.passed = k.passed && score(env[s]) < kNoFigure && score(env[s]) <= score(env[o]) - step * (1.0 - kStepTolerance);
    c.checks.push_back(std::move(k));
    return finish(c);
}

bool in_stick_slip(const RunVerdict& v) { return v && *v == Vibration::StickSlip; }
bool out_of_stick_slip(const RunVerdict& v) { return v && *v != Vibration::StickSlip; }

/// The subjects out of stick-slip and the others in it, for verdicts picked by `of(kind)`.
template <class Of>
bool ranks(const std::vector<ControllerKind>& subjects, const std::vector<ControllerKind>& others, const Of& of) {
    for (ControllerKind k : subjects)
        if (!out_of_stick_slip(of(k))) return false;
    for (ControllerKind k : others)
        if (!in_stick_slip(of(k))) return false;
    return true;
}

}  // namespace

double CellRanking::p() const {
    return samples > 0 ? static_cast<double>(holds) / samples : std::numeric_limits<double>::quiet_NaN();
}

RankingOdds ranking_odds(const RobustInputs& in, const std::vector<ControllerKind>& subjects,
                         const std::vector<ControllerKind>& others) {
    RankingOdds odds;
    odds.subjects = subjects;
    odds.others = others;
    odds.samples = in.samples;
    std::vector<const std::vector<CellVerdicts>*> per;  // subjects then others
    std::size_t cells = std::numeric_limits<std::size_t>::max();
    for (const auto* kinds : {&subjects, &others})
        for (ControllerKind k : *kinds) {
            const auto it = in.cells.find(k);
            if (it == in.cells.end()) return odds;  // a controller the map lacks: no cells
            per.push_back(&it->second);
            cells = std::min(cells, it->second.size());
        }
    if (per.empty()) return odds;
    std::vector<ControllerKind> all = subjects;
    all.insert(all.end(), others.begin(), others.end());
    const auto index = [&](ControllerKind k) { return static_cast<std::size_t>(std::find(all.begin(), all.end(), k) - all.begin()); };
    for (std::size_t cell = 0; cell < cells; ++cell) {
        CellRanking r;
        r.nominal = ranks(subjects, others, [&](ControllerKind k) { return (*per[index(k)])[cell].nominal; });
        std::size_t samples = std::numeric_limits<std::size_t>::max();
        for (const auto* p : per) samples = std::min(samples, (*p)[cell].samples.size());
        for (std::size_t s = 0; s < samples; ++s) {
            // Sample s of every controller met the same plant: the draw depends on (cell, s) alone.
            bool every_verdict = true;
            for (const auto* p : per) every_verdict = every_verdict && (*p)[cell].samples[s].has_value();
            if (!every_verdict) continue;
            ++r.samples;
            r.holds += ranks(subjects, others, [&](ControllerKind k) { return (*per[index(k)])[cell].samples[s]; });
        }
        const bool likely = r.samples > 0 && r.p() >= kRankingLikely;
        odds.cells_likely += likely;
        if (r.nominal) {
            ++odds.nominal_cells;
            odds.nominal_cells_likely += likely;
            const double p = r.samples > 0 ? r.p() : 0.0;  // no sample with verdicts: no evidence it holds
            odds.lowest_nominal = odds.lowest_nominal ? std::min(*odds.lowest_nominal, p) : p;
            odds.highest_nominal = odds.highest_nominal ? std::max(*odds.highest_nominal, p) : p;
        }
        odds.cells.push_back(r);
    }
    return odds;
}

ClaimResult evaluate_robust(const ClaimResult& nominal, const EnvelopeInputs& in) {
    EnvelopeInputs robust = in;
    robust.controllers = in.robust->controllers;
    robust.robust.reset();
    ClaimResult c = nominal.id == "C3e" ? evaluate_c3e(robust) : evaluate_c4e(robust);
    c.robust = true;
    const Sides& sides = nominal.id == "C3e" ? c3e_sides() : c4e_sides();
    if (in.robust->samples < in.robust->samples_needed) {
        c.gaps.push_back({GapKind::TooFewSamples, std::nullopt, in.robust->samples});
        c = finish(c);
    }
    c.ranking = ranking_odds(*in.robust, sides.subjects, sides.others);
    return c;
}

ClaimResult evaluate_c3e(const EnvelopeInputs& in) {
    return reach_claim("C3e", in, Rule::ReachLowerOmegaRef, Quantity::ReachLowOmegaRef, "rad/s",
                       in.omega_ref_step_rad_s, true, c3e_sides().subjects, c3e_sides().others);
}

ClaimResult evaluate_c4e(const EnvelopeInputs& in) {
    return reach_claim("C4e", in, Rule::ReachHigherWob, Quantity::ReachHighWob, "N", in.W_ob_step_N, false,
                       c4e_sides().subjects, c4e_sides().others);
}

std::vector<ClaimResult> evaluate_envelope_claims(const std::vector<EnvelopeInputs>& envelopes) {
    std::vector<ClaimResult> out;
    for (const char* protocol : kProtocols) {
        const EnvelopeInputs* in = nullptr;
        for (const EnvelopeInputs& e : envelopes)
            if (e.protocol == protocol) in = &e;
        for (const char* id : {"C3e", "C4e"}) {
            if (in) {
                out.push_back(std::string(id) == "C3e" ? evaluate_c3e(*in) : evaluate_c4e(*in));
                continue;
            }
            ClaimResult c;
            c.id = id;
            c.protocol = protocol;
            c.gaps.push_back({GapKind::NoEnvelope, std::nullopt, 0});
            out.push_back(finish(c));
        }
    }
    const std::size_t nominal = out.size();
    for (std::size_t i = 0; i < nominal; ++i)
        for (const EnvelopeInputs& e : envelopes)
            if (e.protocol == out[i].protocol && e.robust) out.push_back(evaluate_robust(out[i], e));
    return out;
}

}  // namespace stickslip::paper
