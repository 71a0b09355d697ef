#include "map/map_run.hpp"

#include <cmath>
#include <limits>

#include "base/names.hpp"
#include "io/scenario_json.hpp"
#include "map/map_lanes.hpp"
#include "sim/metrics.hpp"
#include "sim/sampled.hpp"

namespace stickslip::map {

namespace {

/// One run of a scenario: its metrics, or when and why it diverged or failed.
RunOutcome run_scenario(const Scenario& scenario, const ControllerSpec& controller) {
    RunOutcome out;
    try {
        out.metrics = simulate(scenario, controller, {.output_rate_hz = {}, .keep_trace = false}).metrics;
    } catch (const SimulationError& e) {
        out.diverged_at_s = e.time_s;
        out.error = e.what();
    } catch (const ControllerFailure& e) {
        if (e.interrupted) throw;  // Ctrl-C inside a Python law: the map stops
        // A plugin refusing the cell's gains (gain_scale) is that cell's outcome, drawn as a
        // divergence; a law failing mid-run fails the cell alone.
        if (e.refused_to_start) out.diverged_at_s = 0.0;
        else out.failed_at_s = e.time_s;
        out.error = e.what();
    }
    return out;
}

/// The samples of one cell and controller, tallied; one sample's failure fails it alone.
EnsembleCounts run_samples(const MapSpec& spec, std::size_t cell, const ControllerSpec& controller) {
    SampleRuns runs(spec, cell, controller, run_scenario);  // in SIMD lanes where they can be (map_lanes.hpp)
    EnsembleCounts counts;
    counts.samples = spec.uncertainty->samples;
    counts.coupled = spec.base.bit_rock.has_value();
    for (int s = 0; s < counts.samples; ++s) {
        if (interrupt_flag()) throw run::Cancelled();  // a long ensemble stops within a sample
        RunOutcome r;
        try {
            r = runs.outcome(static_cast<std::size_t>(s));
        } catch (const std::exception& e) {  // a sample the loader refuses (keys that clash), a draw that missed
            if (dynamic_cast<const ControllerFailure*>(&e) && static_cast<const ControllerFailure&>(e).interrupted) throw;
            r.failed_at_s = 0.0;
            r.error = e.what();
        }
        if (spec.keep_sample_verdicts)
            counts.sample_verdicts.push_back(r.metrics ? std::optional<Vibration>(vibration_of(*r.metrics)) : std::nullopt);
        if (r.metrics) {
            const Vibration v = vibration_of(*r.metrics);
            counts.stick_slip += v == Vibration::StickSlip;
            counts.torsional += v == Vibration::TorsionalOscillation;
            counts.bit_bounce += counts.coupled && axial_vibration_of(*r.metrics) == AxialVibration::BitBounce;
        }
        counts.diverged += r.diverged_at_s.has_value();
        if (r.failed()) {
            if (counts.failed++ == 0) counts.first_failure = "sample " + std::to_string(s) + ": " + r.error;
        }
    }
    return counts;
}

}  // namespace

double EnsembleCounts::p_stick_slip() const {
    return verdicts() ? static_cast<double>(stick_slip) / verdicts() : std::numeric_limits<double>::quiet_NaN();
}

bool robust(const EnsembleCounts& c) {
    return c.verdicts() > 0 && c.p_stick_slip() <= kRobustShare && wilson_interval(c.stick_slip, c.verdicts()).high < kRobustUpper;
}

int robust_min_samples() {
    int n = 1;
    while (wilson_interval(0, n).high >= kRobustUpper) ++n;
    return n;
}

Scenario sample_scenario(const MapSpec& spec, std::size_t cell, std::size_t sample) {
    std::vector<std::pair<std::string, double>> keys;
    const std::vector<double> at = spec.cell_values(cell);
    for (std::size_t a = 0; a < spec.axes.size(); ++a)
        if (spec.axes[a].key != kGainScale) keys.emplace_back(spec.axes[a].key, at[a]);
    const Uncertainty& u = *spec.uncertainty;
    for (std::size_t p = 0; p < u.parameters.size(); ++p) keys.emplace_back(u.parameters[p].key, draw(u, cell, sample, p));
    Scenario s = parse_scenario(scenario_with_keys(spec.scenario_text, keys), spec.scenario_file.string(),
                                {.warnings = false, .announce_plugins = false});
    s.design = std::make_shared<const Scenario>(spec.cells[cell]);
    return s;
}

RunOutcome run_job(const MapSpec& spec, std::size_t job) {
    const std::size_t n_c = spec.controllers.size(), cell = job / n_c;
    const ControllerSpec controller = scale_gains(spec.controllers[job % n_c], spec.gain_scale(cell));
    RunOutcome out = run_scenario(spec.cells[cell], controller);
    if (spec.uncertainty) out.ensemble = run_samples(spec, cell, controller);
    return out;
}

std::vector<RunOutcome> run_map(const MapSpec& spec, std::size_t first, std::size_t end, const run::Options& options) {
    run::Options o = options;
    if (!runs_concurrently(spec.controllers)) o.threads = 1;
    return run_jobs_in_lanes(spec, first, end, o);  // run_job's bytes, built-in laws in SIMD lanes
}

std::vector<std::string> failed_run_lines(const MapSpec& spec, const std::vector<RunOutcome>& runs, std::size_t first) {
    std::vector<std::string> lines;
    const std::size_t n_c = spec.controllers.size();
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const EnsembleCounts* samples = runs[i].ensemble && runs[i].ensemble->failed ? &*runs[i].ensemble : nullptr;
        if (!runs[i].failed() && !samples) continue;
        const std::vector<double> at = spec.cell_values((first + i) / n_c);
        std::string line;
        for (std::size_t a = 0; a < spec.axes.size(); ++a)
            line += (a ? ", " : "") + spec.axes[a].key + " = " + shortest_number(at[a]);
        if (runs[i].failed()) lines.push_back(line + ": " + runs[i].error);
        if (samples)
            lines.push_back(line + ": " + controller_name(spec.controllers[(first + i) % n_c].kind) + ": " +
                            std::to_string(samples->failed) + " of " + std::to_string(samples->samples) +
                            " samples failed (counted as neither); " + samples->first_failure);
    }
    return lines;
}

std::string failed_runs_report(const std::string& what, const MapSpec& spec, const std::vector<RunOutcome>& runs,
                               std::size_t first, std::size_t max_lines) {
    const std::vector<std::string> lines = failed_run_lines(spec, runs, first);
    if (lines.empty()) return {};
    std::size_t failed = 0, with_failed_samples = 0;
    for (const RunOutcome& r : runs) {
        failed += r.failed();
        with_failed_samples += r.ensemble && r.ensemble->failed;
    }
    std::string out = what + ": " + std::to_string(failed) + " of " + std::to_string(runs.size()) +
                      " runs failed (each recorded with its time and message: failed_at_s and error)";
    if (with_failed_samples)
        out += ", " + std::to_string(with_failed_samples) + " had failed samples (samples_failed and sample_error)";
    out += "; the other runs are complete:\n";
    for (std::size_t i = 0; i < lines.size() && i < max_lines; ++i) out += "  " + lines[i] + "\n";
    if (lines.size() > max_lines) out += "  ... and " + std::to_string(lines.size() - max_lines) + " more\n";
    return out;
}

int find_axis(const MapSpec& spec, const std::string& key) {
    for (std::size_t a = 0; a < spec.axes.size(); ++a)
        if (spec.axes[a].key == key) return static_cast<int>(a);
    return -1;
}

Envelope envelope(const MapSpec& spec, const std::vector<RunOutcome>& runs, std::size_t c) {
    const std::size_t n_c = spec.controllers.size();
    const auto run_at = [&](const std::vector<int>& idx) -> const RunOutcome& {
        std::size_t cell = static_cast<std::size_t>(idx[0]);
        if (spec.axes.size() == 2) cell = cell * spec.axes[1].values.size() + static_cast<std::size_t>(idx[1]);
        return runs[cell * n_c + c];
    };
    Envelope e;
    for (const Axis& a : spec.axes) {
        int best = 0;  // nearest grid point to the base value; ties go to the lower one
        for (int i = 1; i < a.count; ++i)
            if (std::abs(a.values[i] - a.base) < std::abs(a.values[best] - a.base)) best = i;
        e.design.push_back(best);
    }
    // Along each axis through the design cell, how far a rule holds: suppression, or the robust envelope.
    const auto reach_of = [&](const auto& inside) {
        std::vector<AxisReach> reach;
        for (std::size_t a = 0; a < spec.axes.size(); ++a) {
            AxisReach r;
            std::vector<int> idx = e.design;
            if (inside(run_at(idx))) {
                int lo = e.design[a], hi = e.design[a];
                for (idx[a] = lo - 1; idx[a] >= 0 && inside(run_at(idx)); --idx[a]) lo = idx[a];
                for (idx[a] = hi + 1; idx[a] < spec.axes[a].count && inside(run_at(idx)); ++idx[a]) hi = idx[a];
                r.low = spec.axes[a].values[static_cast<std::size_t>(lo)];
                r.high = spec.axes[a].values[static_cast<std::size_t>(hi)];
            }
            reach.push_back(r);
        }
        return reach;
    };
    e.reach = reach_of([](const RunOutcome& r) { return r.suppressed(); });
    if (spec.uncertainty) e.robust_reach = reach_of([](const RunOutcome& r) { return r.ensemble && robust(*r.ensemble); });
    std::size_t suppressed = 0;
    for (std::size_t cell = 0; cell < spec.cell_count(); ++cell) {
        suppressed += runs[cell * n_c + c].suppressed();
        e.failed_runs += runs[cell * n_c + c].failed();
    }
    e.suppressed_fraction = spec.cell_count() ? static_cast<double>(suppressed) / spec.cell_count() : 0.0;
    if (spec.uncertainty) {
        e.robust_cells = 0;
        for (std::size_t cell = 0; cell < spec.cell_count(); ++cell) {
            const RunOutcome& r = runs[cell * n_c + c];
            *e.robust_cells += r.ensemble && robust(*r.ensemble);
        }
    }
    return e;
}

}  // namespace stickslip::map
