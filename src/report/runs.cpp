#include "report/runs.hpp"


#include <algorithm>
#include <atomic>
#include <exception>

#include "base/input_error.hpp"
#include "sim/sampled.hpp"
#include "run/runner.hpp"

namespace stickslip::report {

const RunResult* ScenarioRuns::find(ControllerKind kind) const {
    for (const RunResult& r : runs)
        if (r.controller == kind) return &r;
    return nullptr;
}

std::vector<ControllerSpec> report_controllers(const ReportSpec& spec, const Scenario& scenario) {
    if (scenario.drive.open_loop) return {ControllerSpec{ControllerKind::OpenLoop, {}, {}}};
    std::vector<ControllerSpec> out;
    for (ControllerKind kind : spec.controllers)
        for (const ControllerSpec& c : scenario.controllers)
            if (c.kind == kind) out.push_back(c);
    return out;
}

std::vector<ScenarioRuns> simulate_report(const ReportSpec& spec, int threads) {
    std::vector<ScenarioRuns> all(spec.scenarios.size());
    struct Job {
        std::size_t scenario, run;
    };
    std::vector<Job> jobs;
    for (std::size_t i = 0; i < spec.scenarios.size(); ++i) {
        all[i].entry = &spec.scenarios[i];
        all[i].specs = report_controllers(spec, spec.scenarios[i].scenario);
        all[i].runs.resize(all[i].specs.size());
        for (std::size_t r = 0; r < all[i].specs.size(); ++r) jobs.push_back({i, r});
    }
    // Each run is independent and deterministic: threads change only the wall time.
    for (const ScenarioRuns& r : all)
        if (!runs_concurrently(r.specs)) threads = 1;
    run::for_each_job(
        jobs.size(),
        [&](std::size_t j) {
            const Job& job = jobs[j];
            try {
                all[job.scenario].runs[job.run] =
                    simulate(spec.scenarios[job.scenario].scenario, all[job.scenario].specs[job.run]);
            } catch (const ControllerFailure&) {
                throw;  // names the controller and the time already (and keeps a Python error)
            } catch (const std::exception& e) {
                // Name the run: a blow-up is a runtime failure (exit code 1).
                throw RuntimeFailure(spec.scenarios[job.scenario].scenario.name + ", " +
                                     controller_name(all[job.scenario].specs[job.run].kind) + ": " + e.what());
            }
        },
        {.threads = threads, .cancel = nullptr, .progress = {}});
    return all;
}

std::vector<ConvergenceVerdict> check_report_convergence(const std::vector<ScenarioRuns>& runs) {
    struct Job {
        std::size_t scenario, run;
    };
    std::vector<Job> jobs;
    bool concurrent = true;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        concurrent = concurrent && runs_concurrently(runs[i].specs);
        for (std::size_t r = 0; r < runs[i].runs.size(); ++r) jobs.push_back({i, r});
    }
    return run::map_jobs<ConvergenceVerdict>(
        jobs.size(),
        [&](std::size_t j) {
            const ScenarioRuns& s = runs[jobs[j].scenario];
            const ControllerSpec& spec = s.specs[jobs[j].run];
            return check_and_judge(std::string(controller_name(spec.kind)) + " on " + s.scenario().name, s.scenario(),
                                   spec, s.runs[jobs[j].run].metrics);
        },
        {.threads = concurrent ? 0 : 1, .cancel = nullptr, .progress = {}});
}

std::vector<MapRuns> run_report_maps(const ReportSpec& spec, const run::Options& options) {
    std::size_t total = 0, before = 0;
    for (const MapEntry& m : spec.maps) total += m.spec.run_count();
    std::vector<MapRuns> all;
    for (const MapEntry& m : spec.maps) {
        run::Options o = options;
        if (options.progress)
            o.progress = [&, before](std::size_t done, std::size_t) { options.progress(before + done, total); };
        all.push_back({&m, map::run_map(m.spec, 0, m.spec.run_count(), o)});
        before += m.spec.run_count();
    }
    return all;
}

namespace {

/// The robust envelope's figures and every run's verdict, per controller and cell.
paper::RobustInputs robust_inputs(const map::MapSpec& spec, const std::vector<map::RunOutcome>& runs, int omega, int wob) {
    paper::RobustInputs in;
    in.samples = spec.uncertainty->samples;
    in.samples_needed = map::robust_min_samples();
    const std::size_t n_c = spec.controllers.size();
    for (std::size_t c = 0; c < n_c; ++c) {
        const map::Envelope e = map::envelope(spec, runs, c);
        const double robust_share = static_cast<double>(e.robust_cells.value_or(0)) / std::max<std::size_t>(1, spec.cell_count());
        in.controllers[spec.controllers[c].kind] = {e.robust_reach[omega].low, e.robust_reach[wob].high, robust_share};
        std::vector<paper::CellVerdicts>& cells = in.cells[spec.controllers[c].kind];
        for (std::size_t cell = 0; cell < spec.cell_count(); ++cell) {
            const map::RunOutcome& r = runs[cell * n_c + c];
            paper::CellVerdicts v;
            if (r.metrics) v.nominal = vibration_of(*r.metrics);
            if (r.ensemble) v.samples = r.ensemble->sample_verdicts;  // the loader asked for them (keep_sample_verdicts)
            cells.push_back(std::move(v));
        }
    }
    return in;
}

}  // namespace

std::vector<paper::EnvelopeInputs> envelope_inputs(const std::vector<MapRuns>& maps) {
    std::vector<paper::EnvelopeInputs> all;
    for (const MapRuns& m : maps) {
        if (m.entry->protocol.empty()) continue;
        const map::MapSpec& spec = m.entry->spec;
        // The report file loader made sure both axes are there and linear.
        const int omega = map::find_axis(spec, "drive.omega_ref"), wob = map::find_axis(spec, "plant.W_ob");
        const auto step = [&](int a) { return spec.axes[a].values[1] - spec.axes[a].values[0]; };
        paper::EnvelopeInputs in;
        in.protocol = m.entry->protocol;
        in.omega_ref_step_rad_s = step(omega);
        in.W_ob_step_N = step(wob);
        for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
            const map::Envelope e = map::envelope(spec, m.runs, c);
            in.controllers[spec.controllers[c].kind] = {e.reach[omega].low, e.reach[wob].high, e.suppressed_fraction};
        }
        if (spec.uncertainty) in.robust = robust_inputs(spec, m.runs, omega, wob);
        all.push_back(std::move(in));
    }
    return all;
}

int find_scenario(const std::vector<ScenarioRuns>& all, const std::string& name) {
    for (std::size_t i = 0; i < all.size(); ++i)
        if (all[i].scenario().name == name) return static_cast<int>(i);
    return -1;
}

}  // namespace stickslip::report
