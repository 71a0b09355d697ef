#include "plugin/crash_guard.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstring>
#include <mutex>
#include <vector>

namespace stickslip::plugin {
namespace {

constexpr int kFaults[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
struct sigaction previous_actions[sizeof kFaults / sizeof kFaults[0]];
thread_local const CallSite* current = nullptr;

// Async-signal-safe output: write(2) and hand-made number formatting only.
void put(const char* text) {
    const std::size_t n = std::strlen(text);
    if (n > 0 && ::write(STDERR_FILENO, text, n) < 0) return;  // nothing more to be done
}

void put_time(double t) {
    if (!(t >= 0.0 && t < 1e9)) return put("?");
    const long scaled = static_cast<long>(t * 10000.0 + 0.5);
    char buf[32];
    int i = sizeof buf - 1;
    buf[i] = '\0';
    long v = scaled;
    for (int digit = 0; digit < 5 || v > 0; ++digit) {
        if (digit == 4) buf[--i] = '.';
        buf[--i] = static_cast<char>('0' + v % 10);
        v /= 10;
    }
    put(buf + i);
}

const char* fault_name(int sig) {
    switch (sig) {
        case SIGSEGV: return "SIGSEGV, invalid memory access";
        case SIGBUS: return "SIGBUS, bad memory access";
        case SIGFPE: return "SIGFPE, arithmetic fault";
        case SIGABRT: return "SIGABRT, it called abort()";
        default: return "SIGILL, illegal instruction";
    }
}

void on_fault(int sig, siginfo_t* info, void*) {
    const CallSite* site = current;
    if (!site) {
        // Not plugin code: the handler from before, on the same fault (the instruction runs again).
        for (std::size_t i = 0; i < std::size(kFaults); ++i)
            if (kFaults[i] == sig) ::sigaction(sig, &previous_actions[i], nullptr);
        if (info && info->si_code <= 0) ::raise(sig);  // sent, not a fault: deliver it again
        return;
    }
    put("stickslip: error: ");
    if (site->controller) {
        put("controller ");
        put(site->controller->c_str());
        put(": ");
    }
    put("plugin ");
    put(site->path ? site->path->c_str() : "?");
    put(" crashed (");
    put(fault_name(sig));
    put(") in its ");
    put(site->function);
    put(" at t = ");
    put_time(site->t_s);
    put(" s; the fault is in the plugin's code\n");
    ::_exit(1);
}

}  // namespace

void install_crash_guard() {
    static std::once_flag once;
    std::call_once(once, [] {
        struct sigaction action {};
        action.sa_sigaction = on_fault;
        action.sa_flags = SA_SIGINFO | SA_ONSTACK;
        sigemptyset(&action.sa_mask);
        for (std::size_t i = 0; i < std::size(kFaults); ++i) ::sigaction(kFaults[i], &action, &previous_actions[i]);
    });
}

namespace {

/// An alternate signal stack for this thread, so that a plugin that overflows its stack still
/// gets its message. A stack the thread has already (Python's faulthandler) is kept.
void ensure_signal_stack() {
    thread_local bool ready = false;
    if (ready) return;
    ready = true;
    stack_t old{};
    if (::sigaltstack(nullptr, &old) == 0 && !(old.ss_flags & SS_DISABLE)) return;
    thread_local std::vector<char> memory(64 * 1024);
    stack_t alt{};
    alt.ss_sp = memory.data();
    alt.ss_size = memory.size();
    ::sigaltstack(&alt, nullptr);
}

}  // namespace

namespace detail {
const CallSite* enter(const CallSite* site) {
    ensure_signal_stack();
    const CallSite* previous = current;
    current = site;
    return previous;
}
void leave(const CallSite* previous) { current = previous; }
}  // namespace detail

}  // namespace stickslip::plugin
