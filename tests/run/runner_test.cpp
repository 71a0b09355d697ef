// The shared runner: job order, thread-count independence, errors, cancel, progress.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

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

}  // namespace
}  // namespace stickslip::run
