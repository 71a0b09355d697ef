// The shared runner: job order, thread-count independence, errors, cancel, progress, state
// per worker.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "run/runner.hpp"

namespace stickslip::run {
namespace {

TEST(Runner, ResultsComeInJobOrderForAnyThreadCount) {
    for (int threads : {1, 2, 3, 8}) {
        // Jobs of uneven length finish out of order; results must not.
        const auto r = map_jobs<std::size_t>(
            50,
            [](std::size_t i) {
                std::this_thread::sleep_for(std::chrono::microseconds((i * 37) % 300));
                return i * i;
            },
            {.threads = threads});
        ASSERT_EQ(r.size(), 50u);
        for (std::size_t i = 0; i < r.size(); ++i) EXPECT_EQ(r[i], i * i) << "threads " << threads;
    }
}

TEST(Runner, NoJobsIsFine) { EXPECT_TRUE(map_jobs<int>(0, [](std::size_t) { return 1; }).empty()); }

TEST(Runner, RethrowsTheLowestFailingIndex) {
    for (int threads : {1, 2, 4}) {
        try {
            for_each_job(
                40,
                [](std::size_t i) {
                    if (i == 7 || i == 30) throw std::runtime_error("job " + std::to_string(i));
                },
                {.threads = threads});
            FAIL() << "no exception";
        } catch (const std::runtime_error& e) {
            EXPECT_STREQ(e.what(), "job 7") << "threads " << threads;
        }
    }
}

TEST(Runner, StopsStartingJobsAfterAFailure) {
    std::atomic<int> ran{0};
    EXPECT_THROW(for_each_job(
                     10000,
                     [&](std::size_t i) {
                         ++ran;
                         if (i == 3) throw std::runtime_error("x");
                         // Jobs take a while, so that the other worker cannot finish them all
                         // while the failing one waits for the CPU (a loaded machine).
                         std::this_thread::sleep_for(std::chrono::milliseconds(1));
                     },
                     {.threads = 2}),
                 std::runtime_error);
    EXPECT_LT(ran.load(), 100);
}

TEST(Runner, CancelStopsBetweenJobsAndThrowsCancelled) {
    std::atomic<bool> cancel{false};
    std::atomic<int> ran{0};
    EXPECT_THROW(for_each_job(
                     100000,
                     [&](std::size_t i) {
                         ++ran;
                         if (i == 10) cancel = true;
                         std::this_thread::sleep_for(std::chrono::milliseconds(1));
                     },
                     {.threads = 2, .cancel = &cancel}),
                 Cancelled);
    EXPECT_LT(ran.load(), 1000);
}

TEST(Runner, ProgressCountsEveryJobOnce) {
    std::size_t calls = 0, last = 0;
    for_each_job(
        25, [](std::size_t) {},
        {.threads = 3, .progress = [&](std::size_t done, std::size_t total) {
             ++calls;
             EXPECT_EQ(total, 25u);
             EXPECT_EQ(done, last + 1);
             last = done;
         }});
    EXPECT_EQ(calls, 25u);
}

// A worker's state: which thread made it, and how many jobs it ran. Neither copyable nor
// movable, as a GL context is.
struct WorkerState {
    explicit WorkerState(std::thread::id id) : made_on(id) {}
    WorkerState(const WorkerState&) = delete;
    WorkerState& operator=(const WorkerState&) = delete;
    std::thread::id made_on;
    int jobs = 0;
};

TEST(RunnerWithState, StateIsMadeOncePerWorkerOnItsOwnThread) {
    for (int threads : {1, 2, 4}) {
        std::atomic<int> made{0};
        std::mutex mutex;
        std::set<std::thread::id> workers;
        std::vector<int> ran(60, 0);
        for_each_job_with_state(
            ran.size(),
            [&] {
                ++made;
                return WorkerState(std::this_thread::get_id());
            },
            [&](WorkerState& state, std::size_t i) {
                EXPECT_EQ(state.made_on, std::this_thread::get_id()) << "job " << i;
                ++state.jobs;
                ++ran[i];
                std::lock_guard lock(mutex);
                workers.insert(state.made_on);
                std::this_thread::sleep_for(std::chrono::microseconds((i * 37) % 300));
            },
            {.threads = threads});
        for (std::size_t i = 0; i < ran.size(); ++i) EXPECT_EQ(ran[i], 1) << "job " << i;
        // Once per worker that ran jobs, not per job.
        EXPECT_EQ(made.load(), static_cast<int>(workers.size())) << "threads " << threads;
        EXPECT_LE(made.load(), threads);
    }
}

TEST(RunnerWithState, AWorkerWithoutJobsMakesNoState) {
    std::atomic<int> made{0};
    for_each_job_with_state(
        0, [&] { return ++made; }, [](int&, std::size_t) {}, {.threads = 4});
    EXPECT_EQ(made.load(), 0);
    for_each_job_with_state(
        1, [&] { return ++made; }, [](int&, std::size_t) {}, {.threads = 4});
    EXPECT_EQ(made.load(), 1);
}

TEST(RunnerWithState, RethrowsTheLowestFailingIndex) {
    for (int threads : {1, 2, 4}) {
        try {
            for_each_job_with_state(
                40, [] { return 0; },
                [](int&, std::size_t i) {
                    // The later failure comes first in time.
                    if (i == 7) std::this_thread::sleep_for(std::chrono::milliseconds(20));
                    if (i == 7 || i == 9) throw std::runtime_error("job " + std::to_string(i));
                },
                {.threads = threads});
            FAIL() << "no exception";
        } catch (const std::runtime_error& e) {
            EXPECT_STREQ(e.what(), "job 7") << "threads " << threads;
        }
    }
}

TEST(RunnerWithState, AFailingStateFailsTheJobItWasMadeFor) {
    try {
        for_each_job_with_state(
            10, []() -> int { throw std::runtime_error("no state"); }, [](int&, std::size_t) {}, {.threads = 1});
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "no state");
    }
}

TEST(RunnerWithState, CancelAndProgressAreForEachJobs) {
    std::atomic<bool> cancel{false};
    std::size_t last = 0;
    EXPECT_THROW(for_each_job_with_state(
                     100000, [] { return 0; },
                     [&](int&, std::size_t i) {
                         if (i == 10) cancel = true;
                         std::this_thread::sleep_for(std::chrono::milliseconds(1));
                     },
                     {.threads = 2, .cancel = &cancel, .progress = [&](std::size_t done, std::size_t) { last = done; }}),
                 Cancelled);
    EXPECT_GE(last, 10u);
    EXPECT_LT(last, 1000u);
}

}  // namespace
}  // namespace stickslip::run
