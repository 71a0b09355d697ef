#include "base/interrupt.hpp"

#include <array>
#include <csignal>

#include <unistd.h>

namespace stickslip {
namespace {

// Touched from a signal handler: lock-free, and constant-initialised so that they exist
// before any signal can arrive.
constinit std::atomic<bool> g_interrupted{false};
constinit std::atomic<int> g_signal{0};
constinit std::atomic<int> g_polled{0};
constinit std::array<std::atomic<const char*>, 8> g_remove_on_signal{};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free &&
              std::atomic<const char*>::is_always_lock_free);

[[noreturn]] void remove_registered_and_exit(int signal) {
    for (auto& slot : g_remove_on_signal)
        if (const char* path = slot.load()) ::unlink(path);  // async-signal-safe
    // One line, as main() prints for a polled stop; write(2) is async-signal-safe.
    const char* line = signal == SIGTERM  ? "stickslip: interrupted (SIGTERM); stopped at once\n"
                       : signal == SIGHUP ? "stickslip: interrupted (SIGHUP); stopped at once\n"
                                          : "stickslip: interrupted (SIGINT); stopped at once\n";
    std::size_t n = 0;
    while (line[n] != '\0') ++n;
    [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, line, n);
    ::_exit(128 + signal);
}

extern "C" void on_interrupt(int signal) {
    int none = 0;
    g_signal.compare_exchange_strong(none, signal);
    // A second signal means the user does not want to wait for the clean stop.
    const bool again = g_interrupted.exchange(true);
    if (again || g_polled.load() == 0) remove_registered_and_exit(g_signal.load());
}

}  // namespace

void install_interrupt_handlers() {
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    for (const int signal : {SIGINT, SIGTERM, SIGHUP}) sigaction(signal, &action, nullptr);
    std::signal(SIGXFSZ, SIG_IGN);
}

const std::atomic<bool>& interrupt_flag() { return g_interrupted; }

int interrupt_signal() { return g_signal.load(); }

int interrupted_exit_code() {
    const int signal = g_signal.load();
    return 128 + (signal != 0 ? signal : SIGINT);
}

void raise_interrupt(int signal) {
    int none = 0;
    g_signal.compare_exchange_strong(none, signal);
    g_interrupted.store(true);
}

void clear_interrupt() {
    g_interrupted.store(false);
    g_signal.store(0);
}

PolledInterrupts::PolledInterrupts() { ++g_polled; }
PolledInterrupts::~PolledInterrupts() { --g_polled; }

RemoveOnSignal::RemoveOnSignal(const std::string& path) : path_(path) {
    for (int i = 0; i < static_cast<int>(g_remove_on_signal.size()); ++i) {
        const char* expected = nullptr;
        if (g_remove_on_signal[i].compare_exchange_strong(expected, path_.c_str())) {
            slot_ = i;
            return;
        }
    }
    // All slots taken (more concurrent writes than expected): this file goes unregistered.
}

RemoveOnSignal::~RemoveOnSignal() {
    if (slot_ >= 0) g_remove_on_signal[slot_].store(nullptr);
}

}  // namespace stickslip
