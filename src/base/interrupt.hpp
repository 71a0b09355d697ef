#pragma once
// SIGINT, SIGTERM and SIGHUP for every command: the program stops within a second, leaves
// no temporary file behind and exits with 128 + the signal (SIGHUP 129, SIGINT 130,
// SIGTERM 143; docs/commands.md).
//
// Two ways to stop:
// - By default a signal ends the program at once: the handler removes the temporary files
//   registered with RemoveOnSignal (a write under way) and calls _exit(128 + signal).
//   Right for work that is short between writes or cannot be cancelled (simulate, frame,
//   tune).
// - While a PolledInterrupts exists, the first signal only sets interrupt_flag(): the work
//   polls it (or hands it on as a cancel flag), removes what it wrote and throws
//   Interrupted, which main() turns into the exit code. A second signal ends the program
//   at once, cleaning up only the registered files (hidden ".NAME.partial-PID" names).
#include <atomic>
#include <stdexcept>
#include <string>

namespace stickslip {

/// Work that stopped because interrupt_flag() was set; nothing was left behind.
struct Interrupted : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Installs the SIGINT, SIGTERM and SIGHUP handlers (SA_RESTART) and ignores SIGXFSZ, so
/// that a file-size limit makes writes fail with EFBIG instead of killing the process.
/// Idempotent; main() calls it before any command runs.
void install_interrupt_handlers();

/// True once one of the signals arrived. Pass its address as a cancel flag.
const std::atomic<bool>& interrupt_flag();

/// The signal that arrived first (SIGINT, SIGTERM, SIGHUP), or 0.
int interrupt_signal();

/// 128 + interrupt_signal(); 130 (SIGINT) when none arrived.
int interrupted_exit_code();

/// Forgets an earlier interrupt (tests; a program that goes on after one).
void clear_interrupt();

/// Sets interrupt_flag() as `signal` arriving would, without ending the program: for a front
/// end that handles the signals itself (Python) and hands them on.
void raise_interrupt(int signal);

/// While alive, the first signal only sets interrupt_flag() (the work polls it); nestable.
class PolledInterrupts {
public:
    PolledInterrupts();
    ~PolledInterrupts();
    PolledInterrupts(const PolledInterrupts&) = delete;
    PolledInterrupts& operator=(const PolledInterrupts&) = delete;
};

/// While alive, a signal that ends the program at once first removes `path` (a temporary
/// file being written). A few may be registered at a time; the path must not change.
class RemoveOnSignal {
public:
    explicit RemoveOnSignal(const std::string& path);
    ~RemoveOnSignal();
    RemoveOnSignal(const RemoveOnSignal&) = delete;
    RemoveOnSignal& operator=(const RemoveOnSignal&) = delete;

private:
    std::string path_;
    int slot_ = -1;
};

}  // namespace stickslip
