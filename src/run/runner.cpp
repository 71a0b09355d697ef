#include "run/runner.hpp"

#include <algorithm>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

namespace stickslip::run {

int resolve_threads(int threads) {
    return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void for_each_job(std::size_t count, const std::function<void(std::size_t)>& job, const Options& options) {
    for_each_job_per_worker(count, [&] { return WorkerJob(std::ref(job)); }, options);
}

void for_each_job_per_worker(std::size_t count, const std::function<WorkerJob()>& make_worker,
                             const Options& options) {
    const auto cancelled = [&] { return options.cancel && options.cancel->load(std::memory_order_relaxed); };
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::mutex mutex;  // guards first_error, done and the progress callback
    std::size_t done = 0;
    std::size_t failed_index = count;
    std::exception_ptr first_error;

    const auto work = [&] {
        WorkerJob job;  // this thread's, made at its first job
        while (!stop.load(std::memory_order_relaxed)) {
            if (cancelled()) {
                stop = true;
                break;
            }
            const std::size_t i = next.fetch_add(1);
            if (i >= count) break;
            try {
                if (!job) job = make_worker();
                job(i);
            } catch (...) {
                std::lock_guard lock(mutex);
                if (i < failed_index) {
                    failed_index = i;
                    first_error = std::current_exception();
                }
                stop = true;
                continue;
            }
            if (options.progress) {
                std::lock_guard lock(mutex);
                options.progress(++done, count);
            }
        }
    };
    const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(resolve_threads(options.threads)),
                                                      std::max<std::size_t>(count, 1));
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < threads; ++t) {
        try {
            pool.emplace_back(work);
        } catch (const std::system_error&) {  // no more threads to be had: fewer do the same work
            break;
        }
    }
    work();  // the calling thread works too
    for (auto& t : pool) t.join();
    if (first_error) std::rethrow_exception(first_error);
    if (cancelled()) throw Cancelled();
}

}  // namespace stickslip::run
