#include "tune/objective.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "run/runner.hpp"
#include "sim/batch/lanes.hpp"
#include "sim/sampled.hpp"
#include "tune/robust.hpp"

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

/// Samples [first, end) of scenario k for one gain set: those that can go in a lane in one
/// batch (simulate's bytes), the others, or all without lanes, by run_one.
std::vector<ScenarioScore> run_samples(const ControllerSpec& spec, const RobustObjective& robust, std::size_t k,
                                       std::size_t first, std::size_t end, const ObjectiveWeights& w, bool lanes) {
    std::vector<std::optional<ScenarioScore>> done(end - first);
    std::vector<batch::LaneRun> runs;
    std::vector<std::size_t> slots;
    for (std::size_t s = first; lanes && s < end; ++s) {
        const batch::LaneRun run{&robust.samples[s][k], &spec};
        if (!batch::batchable(*run.scenario, spec) || (!runs.empty() && !batch::same_batch(runs[0], run))) continue;
        runs.push_back(run);
        slots.push_back(s - first);
    }
    if (!runs.empty()) {
        std::vector<batch::LaneOutcome> outcomes = batch::simulate_lanes(runs);
        for (std::size_t i = 0; i < slots.size(); ++i) {
            const Scenario& scenario = *runs[i].scenario;
            ScenarioScore& part = done[slots[i]].emplace();
            part.scenario = scenario.name;
            if (outcomes[i].metrics) {
                part.metrics = std::move(outcomes[i].metrics);
                part.terms = score_metrics(*part.metrics, scenario, w);
            } else {  // as run_one scores a SimulationError
                part.error = std::move(outcomes[i].error);
                part.terms = score_diverged(w);
            }
        }
    }
    std::vector<ScenarioScore> out;
    out.reserve(done.size());
    for (std::size_t i = 0; i < done.size(); ++i)
        out.push_back(done[i] ? std::move(*done[i]) : run_one(spec, robust.samples[first + i][k], w));
    return out;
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
                                     int threads, const ObjectiveWeights& w, const RobustObjective* robust, bool lanes) {
    const std::size_t n_s = scenarios.size();
    const std::size_t n_samples = robust ? robust->samples.size() : 0;
    const std::size_t block = lanes ? batch::lane_count() : 1;
    const std::size_t n_b = (n_samples + block - 1) / block;  // sample blocks per scenario
    const std::size_t per_spec = n_s * (1 + n_b);
    // Job j of a gain set: the nominal scenario j (j < n_s), then the sample blocks of each
    // scenario. Each is independent and deterministic: threads change only the wall time.
    const std::vector<std::vector<ScenarioScore>> parts = run::map_jobs<std::vector<ScenarioScore>>(
        specs.size() * per_spec,
        [&](std::size_t i) {
            const ControllerSpec& spec = specs[i / per_spec];
            const std::size_t j = i % per_spec;
            if (j < n_s) return std::vector<ScenarioScore>{run_one(spec, scenarios[j], w)};
            const std::size_t k = (j - n_s) / n_b, first = (j - n_s) % n_b * block;
            return run_samples(spec, *robust, k, first, std::min(n_samples, first + block), w, lanes);
        },
        {.threads = threads});
    std::vector<Evaluation> out;
    out.reserve(specs.size());
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const auto at = [&](std::size_t j) -> const std::vector<ScenarioScore>& { return parts[i * per_spec + j]; };
        std::vector<ScenarioScore> nominal;
        for (std::size_t j = 0; j < n_s; ++j) nominal.push_back(at(j).front());
        out.push_back(assemble(specs[i], std::move(nominal)));
        if (!robust) continue;
        // sample s of scenario k: block k * n_b + s / block, its (s % block)-th score
        const auto score = [&](std::size_t k, std::size_t s) -> const ScenarioScore& {
            return at(n_s + k * n_b + s / block)[s % block];
        };
        RobustScore r;
        r.suppressed.assign(n_s, 0);
        r.diverged.assign(n_s, 0);
        for (std::size_t s = 0; s < n_samples; ++s) {
            ObjectiveTerms t;  // summed as assemble sums: the cost evaluate() gives that sample's scenarios
            for (std::size_t k = 0; k < n_s; ++k) {
                const ScenarioScore& part = score(k, s);
                t += part.terms;
                r.suppressed[k] += part.metrics && part.metrics->suppressed;
                r.diverged[k] += !part.metrics;
            }
            r.sample_costs.push_back(t.total());
        }
        r.value = statistic_value(robust->statistic, r.sample_costs);
        out.back().robust = std::move(r);
    }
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
