#pragma once
// The one parallel runner: a list of independent jobs, run on a pool, results in job
// order. Output never depends on the thread count (DESIGN.md: one shared runner). Used by
// the tuner, the report, the CLI and the maps; a map shard is the same list cut by index.
#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <vector>

#include "base/interrupt.hpp"

namespace stickslip::run {

/// The work stopped because the cancel flag was raised (a signal): nothing was finished.
/// An Interrupted, so main() exits with 128 + the signal.
struct Cancelled : Interrupted {
    Cancelled() : Interrupted("interrupted") {}
};

struct Options {
    int threads = 0;                            ///< 0: every core
    const std::atomic<bool>* cancel = nullptr;  ///< polled between jobs; long jobs poll it too
    /// Called after each finished job with (done, total), one call at a time.
    std::function<void(std::size_t, std::size_t)> progress;
};

/// The thread count `threads` stands for: itself, or every core for 0.
int resolve_threads(int threads);

/// Runs job(i) for every i in [0, count). If jobs throw, the exception of the lowest failing
/// index is rethrown once all started jobs ended (so which error is reported does not depend
/// on timing); no new job starts after a failure or a cancel. Cancelled if `cancel` was raised.
void for_each_job(std::size_t count, const std::function<void(std::size_t)>& job, const Options& options = {});

/// job(i) for every i, results in index order.
template <class Result, class Job>
std::vector<Result> map_jobs(std::size_t count, Job&& job, const Options& options = {}) {
    std::vector<std::optional<Result>> slots(count);
    for_each_job(count, [&](std::size_t i) { slots[i].emplace(job(i)); }, options);
    std::vector<Result> results;
    results.reserve(count);
    for (auto& slot : slots) results.push_back(std::move(*slot));
    return results;
}

}  // namespace stickslip::run
