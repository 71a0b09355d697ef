#include "tune/objective.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "run/runner.hpp"
#include "sim/sampled.hpp"

namespace stickslip::tune {

ObjectiveTerms& ObjectiveTerms::operator+=(const ObjectiveTerms& o) {
    stick_slip += o.stick_slip;
    settling += o.settling;
    overshoot += o.overshoot;
    p2p += o.p2p;
    itae += o.itae;
    torque += o.torque;
    diverged += o.diverged;
    return *this;
}

ObjectiveTerms score_metrics(const Metrics& m, const Scenario& scenario, const ObjectiveWeights& w) {
    ObjectiveTerms t;
    const double ref = scenario.drive.omega_ref;
    // NaN ssi (a bit that never turns) is the worst case, not a free pass.
    const double ssi = std::isfinite(m.ssi) ? std::min(m.ssi, w.ssi_cap) : w.ssi_cap;
    t.stick_slip = (m.suppressed ? 0.0 : w.stick_slip_present) + w.ssi * ssi;
    t.settling = m.settling_time_s.value_or(scenario.duration_s) / w.settling_scale_s;
    t.overshoot = m.overshoot_pct / w.overshoot_scale_pct;
    t.p2p = w.p2p * m.p2p_rad_s / ref;
    t.itae = m.itae / (ref * w.itae_scale_s2);
    t.torque = w.torque * std::max(0.0, m.torque_max_Nm / w.torque_limit_Nm - 1.0);
    return t;
}

ObjectiveTerms score_diverged(const ObjectiveWeights& w) {
    ObjectiveTerms t;
    t.diverged = w.diverged;
    return t;
}

namespace {

ScenarioScore run_one(const ControllerSpec& spec, const Scenario& scenario, const ObjectiveWeights& w) {
    ScenarioScore s;
    s.scenario = scenario.name;
    try {
        const RunResult r = simulate(scenario, spec, SimulateOptions{.output_rate_hz = {}, .keep_trace = false});
        s.metrics = r.metrics;
        s.terms = score_metrics(r.metrics, scenario, w);
    } catch (const SimulationError& e) {
        s.error = e.what();
        s.terms = score_diverged(w);
    } catch (const ControllerFailure& e) {
        if (!e.refused_to_start) throw;  // a plugin refusing these gains: outside its range, scored as failed
        s.error = e.what();
        s.terms = score_diverged(w);
    }
    return s;
}

Evaluation assemble(const ControllerSpec& spec, std::vector<ScenarioScore> parts) {
    Evaluation e;
    e.spec = spec;
    for (const auto& p : parts) e.terms += p.terms;  // fixed order: the sum is reproducible
    e.scenarios = std::move(parts);
    return e;
}

}  // namespace

Evaluation evaluate(const ControllerSpec& spec, const std::vector<Scenario>& scenarios, const ObjectiveWeights& w) {
    std::vector<ScenarioScore> parts;
    for (const auto& s : scenarios) parts.push_back(run_one(spec, s, w));
    return assemble(spec, std::move(parts));
}

std::vector<Evaluation> evaluate_all(const std::vector<ControllerSpec>& specs, const std::vector<Scenario>& scenarios,
                                     int threads, const ObjectiveWeights& w) {
    const std::size_t n_s = scenarios.size();
    // Each (gain set, scenario) run is independent and deterministic: threads change only the wall time.
    const std::vector<ScenarioScore> parts = run::map_jobs<ScenarioScore>(
        specs.size() * n_s, [&](std::size_t i) { return run_one(specs[i / n_s], scenarios[i % n_s], w); },
        {.threads = threads});
    std::vector<Evaluation> out;
    out.reserve(specs.size());
    for (std::size_t i = 0; i < specs.size(); ++i)
        out.push_back(assemble(specs[i], {parts.begin() + static_cast<long>(i * n_s),
                                          parts.begin() + static_cast<long>((i + 1) * n_s)}));
    return out;
}

std::string describe_objective(const ObjectiveWeights& w) {
    char b[2048];
    std::snprintf(b, sizeof b,
                  "Objective (lower is better), summed over the scenarios given; the same for every controller:\n"
                  "  stick-slip  %g if not suppressed (ssi >= 0.05) + %g x ssi (ssi capped at %g; a bit that never turns counts as %g)\n"
                  "  settling    settling time / %g s (never settled: the run length)\n"
                  "  overshoot   bit-speed overshoot / %g %%\n"
                  "  p2p         %g x bit-speed peak-to-peak over the window / omega_ref\n"
                  "  itae        ITAE / (omega_ref x %g s^2)  (= 1 for a full-size error held for 20 s)\n"
                  "  torque      %g x (peak |T_m| / %g N m - 1) when the peak exceeds %g N m (2.5 x the 12 kN m rating)\n"
                  "  diverged    %g for a run that blew up\n"
                  "A term of 1 weighs as much as settling 20 s later; stick-slip outweighs everything else.",
                  w.stick_slip_present, w.ssi, w.ssi_cap, w.ssi_cap, w.settling_scale_s, w.overshoot_scale_pct, w.p2p,
                  w.itae_scale_s2, w.torque, w.torque_limit_Nm, w.torque_limit_Nm, w.diverged);
    return b;
}

}  // namespace stickslip::tune
