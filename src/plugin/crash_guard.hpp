#pragma once
// A plugin is user code running in our process. If it faults (SIGSEGV, SIGBUS, SIGFPE,
// SIGILL), the process cannot go on safely, but it can say what happened: one line naming
// the plugin, the function and the time, then exit code 1. A fault outside plugin code goes
// to whichever handler was there before (the default, ASan's, Python's faulthandler).
#include <string>

namespace stickslip::plugin {

/// Installs the fault handlers once per process (later calls do nothing).
void install_crash_guard();

/// Where plugin code is running, for the fault message.
struct CallSite {
    const char* function;            ///< "create", "step", "destroy", "stickslip_controller_v1_entry"
    const std::string* controller;   ///< the scenario's name for it; may be null
    const std::string* path;         ///< the plugin file
    double t_s;                      ///< simulated time, s
};

namespace detail {
const CallSite* enter(const CallSite* site);  // returns the site it replaces
void leave(const CallSite* previous);
}  // namespace detail

/// Runs fn() with `site` as the current plugin call of this thread.
template <class Fn>
auto guarded(const CallSite& site, Fn&& fn) {
    struct Scope {
        const CallSite* previous;
        ~Scope() { detail::leave(previous); }
    } scope{detail::enter(&site)};
    return fn();
}

/// guarded() for a call outside a run (loading), with no controller name.
template <class Fn>
auto guarded_call(const char* function, const std::string& path, double t_s, Fn&& fn) {
    const CallSite site{function, nullptr, &path, t_s};
    return guarded(site, fn);
}

}  // namespace stickslip::plugin
