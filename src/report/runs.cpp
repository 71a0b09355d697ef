#include "report/runs.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>

#include "io/input_error.hpp"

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
    if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::min<int>(threads, static_cast<int>(jobs.size()));
    std::vector<std::exception_ptr> errors(jobs.size());
    std::atomic<std::size_t> next{0};
    // Each run is independent and deterministic: threads change only the wall time.
    const auto work = [&] {
        for (std::size_t j; (j = next.fetch_add(1)) < jobs.size();) {
            const Job& job = jobs[j];
            try {
                all[job.scenario].runs[job.run] =
                    simulate(spec.scenarios[job.scenario].scenario, all[job.scenario].specs[job.run]);
            } catch (const std::exception& e) {
                // Name the run: a blow-up is a runtime failure (exit code 1).
                errors[j] = std::make_exception_ptr(RuntimeFailure(
                    spec.scenarios[job.scenario].scenario.name + ", " +
                    controller_name(all[job.scenario].specs[job.run].kind) + ": " + e.what()));
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    for (auto& e : errors)
        if (e) std::rethrow_exception(e);
    return all;
}

int find_scenario(const std::vector<ScenarioRuns>& all, const std::string& name) {
    for (std::size_t i = 0; i < all.size(); ++i)
        if (all[i].scenario().name == name) return static_cast<int>(i);
    return -1;
}

}  // namespace stickslip::report
