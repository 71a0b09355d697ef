// base/interrupt: which signal arrived, the exit code 128 + signal, files registered with
// RemoveOnSignal removed by a signal that ends the program at once, and the polled mode.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "base/interrupt.hpp"

namespace stickslip {
namespace {
namespace fs = std::filesystem;

TEST(InterruptDeathTest, SigtermEndsAtOnceWith143AndRemovesRegisteredFiles) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const fs::path file = fs::path(STICKSLIP_BINARY_DIR) / (".interrupt-test.partial-" + std::to_string(::getpid()));
    EXPECT_EXIT(
        {
            install_interrupt_handlers();
            std::ofstream(file) << "half";
            const RemoveOnSignal remove(file.string());
            std::raise(SIGTERM);
            std::exit(0);  // not reached
        },
        ::testing::ExitedWithCode(143), "interrupted \\(SIGTERM\\)");
    EXPECT_FALSE(fs::exists(file));
}

TEST(InterruptDeathTest, SighupEndsAtOnceWith129) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(
        {
            install_interrupt_handlers();
            std::raise(SIGHUP);
            std::exit(0);
        },
        ::testing::ExitedWithCode(129), "SIGHUP");
}

TEST(Interrupt, PolledModeOnlyRecordsTheSignal) {
    install_interrupt_handlers();
    clear_interrupt();
    {
        const PolledInterrupts polled;
        std::raise(SIGTERM);
        EXPECT_TRUE(interrupt_flag().load());
        EXPECT_EQ(interrupt_signal(), SIGTERM);
        EXPECT_EQ(interrupted_exit_code(), 143);
    }
    clear_interrupt();
    EXPECT_FALSE(interrupt_flag().load());
    EXPECT_EQ(interrupted_exit_code(), 130);  // none arrived: Ctrl-C's code
}

}  // namespace
}  // namespace stickslip
