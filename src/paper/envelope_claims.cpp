#include "paper/envelope_claims.hpp"

#include <limits>

namespace stickslip::paper {
namespace {

constexpr double kNoFigure = std::numeric_limits<double>::infinity();  // scores as the worst
// Grid values come from a linspace: "one step apart" tolerates the last bits of rounding.
constexpr double kStepTolerance = 1e-9;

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

}  // namespace

ClaimResult evaluate_c3e(const EnvelopeInputs& in) {
    return reach_claim("C3e", in, Rule::ReachLowerOmegaRef, Quantity::ReachLowOmegaRef, "rad/s",
                       in.omega_ref_step_rad_s, true, {ControllerKind::TfSmc, ControllerKind::TfSmcPid},
                       {ControllerKind::Smc, ControllerKind::Pid});
}

ClaimResult evaluate_c4e(const EnvelopeInputs& in) {
    // C4e is "PID reaches lower": read as each SMC variant reaching higher than PID.
    return reach_claim("C4e", in, Rule::ReachHigherWob, Quantity::ReachHighWob, "N", in.W_ob_step_N, false,
                       {ControllerKind::Smc, ControllerKind::TfSmc, ControllerKind::TfSmcPid}, {ControllerKind::Pid});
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
    return out;
}

}  // namespace stickslip::paper
