#pragma once
// The one parallel runner: a list of independent jobs, run on a pool, results in job
// order. Output never depends on the thread count (DESIGN.md: one shared runner). Used by
// the tuner, the report (runs, maps, pages, videos), the CLI and the maps; a map shard is
// the same list cut by index.
#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <type_traits>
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
    std::function<void(std::size_t, std::size_t)> progress = {};
};

/// The thread count `threads` stands for: itself, or every core for 0.
int resolve_threads(int threads);

/// Runs job(i) for every i in [0, count). If jobs throw, the exception of the lowest failing
/// index is rethrown once all started jobs ended (so which error is reported does not depend
/// on timing); no new job starts after a failure or a cancel. Cancelled if `cancel` was raised.
void for_each_job(std::size_t count, const std::function<void(std::size_t)>& job, const Options& options = {});

/// What one worker thread runs its jobs with.
using WorkerJob = std::function<void(std::size_t)>;

/// for_each_job, where each worker thread calls make_worker() once, on itself, before its
/// first job (a worker that gets no job never calls it), and runs its jobs with what it
/// returned. A throwing make_worker() fails the job the worker was about to start.
void for_each_job_per_worker(std::size_t count, const std::function<WorkerJob()>& make_worker,
                             const Options& options = {});

/// for_each_job with state kept per worker thread: make_state() is called once on each
/// worker thread that gets a job, before its first one, and job(state, i) gets that
/// thread's state: a GL context, buffers, an encoder, made once rather than per job. The
/// state may be neither copyable nor movable (it is built in place from make_state's
/// result); it is destroyed on its thread's exit from the run, after its last job. Errors,
/// cancel, progress and the thread count are for_each_job's; jobs must not depend on which
/// worker runs them if the output is to be independent of the thread count.
template <class MakeState, class Job>
void for_each_job_with_state(std::size_t count, MakeState&& make_state, Job&& job, const Options& options = {}) {
    using State = std::invoke_result_t<MakeState&>;
    static_assert(!std::is_reference_v<State>, "make_state returns the state itself");
    for_each_job_per_worker(
        count,
        [&]() -> WorkerJob {
            // new State(prvalue) builds it in place, with no copy or move.
            std::shared_ptr<State> state(new State(make_state()));
            return [state, &job](std::size_t i) { job(*state, i); };
        },
        options);
}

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
