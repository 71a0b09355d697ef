#pragma once
// A map's jobs with their nominal runs batched across SIMD lanes (sim/batch/lanes.hpp): the
// jobs in blocks of lane_count() cells, each controller's runs of a block in one batch. The
// bytes are run_job's (the lanes give simulate's), for any thread count and shard.
#include <cstddef>
#include <exception>
#include <optional>
#include <vector>

#include "map/map_run.hpp"

namespace stickslip::map {

/// run_job for every job of [first, end), in job order, on the shared runner (blocks of jobs
/// are its jobs; progress counts the jobs of the blocks done). Jobs whose run cannot go in a
/// lane (a plugin, a Python law, another plant or bit law, the other controllers) and jobs
/// under an uncertain plant run through run_job as they are (their samples: SampleRuns).
std::vector<RunOutcome> run_jobs_in_lanes(const MapSpec& spec, std::size_t first, std::size_t end,
                                          const run::Options& options);

/// The samples of one cell and controller under an uncertain plant, those that can go in a
/// lane run lane_count() at a time, as they are asked for (in order: a block is kept).
class SampleRuns {
public:
    using RunOne = RunOutcome (*)(const Scenario&, const ControllerSpec&);
    /// `run_one`: how a sample that cannot go in a lane runs (the map's one run).
    SampleRuns(const MapSpec& spec, std::size_t cell, const ControllerSpec& controller, RunOne run_one);
    /// Sample s: run_one(sample_scenario(spec, cell, s), controller)'s outcome, or what either throws.
    RunOutcome outcome(std::size_t s);

private:
    void run_block(std::size_t first);

    const MapSpec& spec_;
    std::size_t cell_;
    const ControllerSpec& controller_;
    RunOne run_one_;
    std::size_t first_ = 0;  // the block kept: samples [first_, first_ + scenarios_.size())
    std::vector<std::optional<Scenario>> scenarios_;
    std::vector<std::exception_ptr> errors_;  // sample_scenario's
    std::vector<std::optional<RunOutcome>> lanes_;
};

}  // namespace stickslip::map
