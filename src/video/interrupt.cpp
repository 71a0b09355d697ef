#include "video/interrupt.hpp"

#include <csignal>

#include <unistd.h>

namespace stickslip::video {
namespace {

// Touched from a signal handler: must be lock-free, and constant-initialised so
// it exists before any signal can arrive.
constinit std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_interrupt(int) {
    // A second signal means the user does not want to wait for the clean stop.
    if (g_interrupted.exchange(true)) ::_exit(kInterruptedExitCode);
}

}  // namespace

void install_interrupt_handlers() {
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

const std::atomic<bool>& interrupt_flag() { return g_interrupted; }

void clear_interrupt() { g_interrupted.store(false); }

}  // namespace stickslip::video
