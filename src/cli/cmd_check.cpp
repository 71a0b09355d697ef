// stickslip check CHECK.json --baseline DIR [--update] [--junit FILE] [--out DIR2]
#include <cstdio>
#include <memory>
#include <string>

#include "check/baseline.hpp"
#include "check/check_run.hpp"
#include "check/check_spec.hpp"
#include "check/junit.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/draw_module.hpp"
#include "io/atomic_file.hpp"
#include "base/interrupt.hpp"
#include "run/runner.hpp"

namespace stickslip::cli {
namespace {

const char* verdict(const check::ItemResult& r, bool update) {
    if (update) return r.passed ? (r.update_note == "kept" ? "KEEP " : "WRITE") : "FAIL ";
    return r.passed ? "PASS " : (r.missing ? "MISS " : "FAIL ");
}
}  // namespace

int run_check(const CheckArgs& a) {
    const PolledInterrupts polled;  // the runner polls the flag
    // Everything is read and checked before anything is run or written.
    const check::CheckSpec spec = check::load_check(a.check_file);
    if (!a.junit.empty()) {
        check_output_path(a.junit, "--junit");
        check::check_outside_baseline(a.junit, a.baseline, "--junit");
    }
    check::CheckOptions options;
    options.baseline = a.baseline;
    options.out = a.out.empty() ? check::default_out_dir(a.baseline) : std::filesystem::path(a.out);
    // Bad folders (exit 2) before a GL back end that cannot start (exit 1); metrics alone need no GL.
    check::check_baseline_dir(options.baseline, a.update);
    if (!a.update) check::check_out_dir(options.out, options.baseline);
    if (check::draws_images(spec)) start_gl_backend();
    options.update = a.update;
    options.threads = a.threads;
    options.cancel = &interrupt_flag();
    const bool terminal = stderr_is_terminal();
    if (terminal)
        options.progress = [](const std::string& line) {
            std::fprintf(stderr, "\r\033[Kcheck: %s", line.c_str());
            std::fflush(stderr);
        };
    check::CheckSummary summary;
    try {
        summary = check::run_check(spec, options);
    } catch (const run::Cancelled&) {
        if (terminal) std::fputs("\r\033[K", stderr);
        if (a.update) std::fputs("stickslip: the baselines were not changed\n", stderr);
        throw;  // main(): "interrupted (SIGNAL)", exit 128 + signal
    }
    if (terminal) std::fputs("\r\033[K", stderr);
    for (const check::ItemResult& r : summary.items) {
        std::string line = std::string(verdict(r, a.update)) + " " + r.id() + "  " + r.figures;
        if (!r.diff_file.empty()) line += "; diff " + r.diff_file;
        else if (!r.files.empty()) line += "; actual " + r.files.front();
        std::printf("%s\n", line.c_str());
    }
    if (!summary.renderer_note.empty()) std::printf("NOTE  %s\n", summary.renderer_note.c_str());
    const std::size_t total = summary.items.size();
    const int failed = summary.failed;
    if (a.update) {
        if (failed == 0)
            std::printf("check: %zu items, baselines in %s updated (%.1f s)\n", total, a.baseline.c_str(), summary.seconds);
        else
            std::printf("check: %d of %zu items could not be produced; the baselines in %s were not changed (%.1f s)\n",
                        failed, total, a.baseline.c_str(), summary.seconds);
    } else {
        std::printf("check: %zu items, %zu passed, %d failed (%.1f s)%s\n", total, total - failed, failed, summary.seconds,
                    failed ? ("; failure files in " + options.out.string()).c_str() : "");
    }
    std::fflush(stdout);
    if (!a.junit.empty()) write_file_atomically(a.junit, check::junit_xml(spec, summary));
    return failed ? kExitFailure : 0;
}

}  // namespace stickslip::cli
