#include "map/map_lanes.hpp"

#include <algorithm>

#include "sim/batch/lanes.hpp"

namespace stickslip::map {

namespace {

RunOutcome outcome_of(batch::LaneOutcome&& lane) {
    RunOutcome out;
    out.metrics = std::move(lane.metrics);
    out.diverged_at_s = lane.diverged_at_s;
    out.error = std::move(lane.error);
    return out;
}

/// Jobs [first, end): the batchable runs of each controller in lanes, the others by run_job.
std::vector<RunOutcome> run_block(const MapSpec& spec, std::size_t first, std::size_t end) {
    const std::size_t n_c = spec.controllers.size();
    std::vector<std::optional<RunOutcome>> out(end - first);
    std::vector<ControllerSpec> scaled(end - first);
    for (std::size_t c = 0; c < n_c; ++c) {
        std::vector<batch::LaneRun> runs;
        std::vector<std::size_t> slots;
        for (std::size_t job = first; job < end; ++job) {
            if (job % n_c != c || spec.uncertainty) continue;
            const std::size_t cell = job / n_c, i = job - first;
            scaled[i] = scale_gains(spec.controllers[c], spec.gain_scale(cell));
            const batch::LaneRun run{&spec.cells[cell], &scaled[i]};
            if (!batch::batchable(*run.scenario, *run.controller) || (!runs.empty() && !batch::same_batch(runs[0], run)))
                continue;
            runs.push_back(run);
            slots.push_back(i);
        }
        if (runs.empty()) continue;
        std::vector<batch::LaneOutcome> lanes = batch::simulate_lanes(runs);
        for (std::size_t k = 0; k < slots.size(); ++k) out[slots[k]] = outcome_of(std::move(lanes[k]));
    }
    std::vector<RunOutcome> results;
    results.reserve(out.size());
    for (std::size_t i = 0; i < out.size(); ++i) results.push_back(out[i] ? std::move(*out[i]) : run_job(spec, first + i));
    return results;
}

}  // namespace

std::vector<RunOutcome> run_jobs_in_lanes(const MapSpec& spec, std::size_t first, std::size_t end,
                                          const run::Options& options) {
    const std::size_t count = end - first, per_block = batch::lane_count() * spec.controllers.size();
    const std::size_t blocks = (count + per_block - 1) / per_block;
    run::Options o = options;
    if (options.progress)
        o.progress = [&](std::size_t done, std::size_t total) {
            options.progress(done == total ? count : std::min(done * per_block, count), count);
        };
    const std::vector<std::vector<RunOutcome>> done = run::map_jobs<std::vector<RunOutcome>>(
        blocks,
        [&](std::size_t b) {
            const std::size_t from = first + b * per_block;
            return run_block(spec, from, std::min(end, from + per_block));
        },
        o);
    std::vector<RunOutcome> results;
    results.reserve(count);
    for (const std::vector<RunOutcome>& block : done)
        for (const RunOutcome& r : block) results.push_back(r);
    return results;
}

SampleRuns::SampleRuns(const MapSpec& spec, std::size_t cell, const ControllerSpec& controller, RunOne run_one)
    : spec_(spec), cell_(cell), controller_(controller), run_one_(run_one) {}

void SampleRuns::run_block(std::size_t first) {
    const std::size_t samples = static_cast<std::size_t>(spec_.uncertainty->samples);
    const std::size_t n = std::min(batch::lane_count(), samples - std::min(first, samples));
    first_ = first;
    scenarios_.assign(n, std::nullopt);
    errors_.assign(n, nullptr);
    lanes_.assign(n, std::nullopt);
    std::vector<batch::LaneRun> runs;
    std::vector<std::size_t> slots;
    for (std::size_t i = 0; i < n; ++i) {
        try {
            scenarios_[i].emplace(sample_scenario(spec_, cell_, first + i));
        } catch (...) {
            errors_[i] = std::current_exception();
            continue;
        }
        const batch::LaneRun run{&*scenarios_[i], &controller_};
        if (!batch::batchable(*run.scenario, controller_) || (!runs.empty() && !batch::same_batch(runs[0], run))) continue;
        runs.push_back(run);
        slots.push_back(i);
    }
    if (runs.empty()) return;
    std::vector<batch::LaneOutcome> out = batch::simulate_lanes(runs);
    for (std::size_t k = 0; k < slots.size(); ++k) lanes_[slots[k]] = outcome_of(std::move(out[k]));
}

RunOutcome SampleRuns::outcome(std::size_t s) {
    if (s < first_ || s >= first_ + scenarios_.size()) run_block(s);
    const std::size_t i = s - first_;
    if (errors_[i]) std::rethrow_exception(errors_[i]);
    if (lanes_[i]) return std::move(*lanes_[i]);
    return run_one_(*scenarios_[i], controller_);
}

}  // namespace stickslip::map
