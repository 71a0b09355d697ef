#pragma once
// Ctrl-C handling for long encodes: the first SIGINT/SIGTERM asks the work to
// stop cleanly (it polls interrupt_flag(), removes its partial files and the
// program exits with kInterruptedExitCode). A second one exits at once with the
// same code, cleaning up nothing: a hidden ".NAME.partial-PID" file may be left.
#include <atomic>

namespace stickslip::video {

/// Shell convention for "terminated by SIGINT" (128 + 2).
inline constexpr int kInterruptedExitCode = 130;

/// Installs the SIGINT and SIGTERM handlers (SA_RESTART, so blocking I/O goes on).
void install_interrupt_handlers();

/// True once SIGINT or SIGTERM arrived. Pass its address as encode_video's cancel flag.
const std::atomic<bool>& interrupt_flag();

/// Forgets an earlier interrupt (tests; a program that goes on after one).
void clear_interrupt();

}  // namespace stickslip::video
