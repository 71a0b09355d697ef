// stickslip report [REPORT.json] --out DIR [--preview DIR] [--no-videos] [--jobs N]
#include <cstdio>
#include <memory>
#include <string>

#include "cli/common.hpp"
#include "cli/draw_module.hpp"
#include "report/report.hpp"
#include "report/report_spec.hpp"
#include "io/interrupt.hpp"
#include "video/pipeline.hpp"

namespace stickslip::cli {

int run_report(const ReportArgs& a) {
    const PolledInterrupts polled;  // the build removes its temporary folder itself
    const std::filesystem::path file = a.report.empty() ? report::default_report_path() : std::filesystem::path(a.report);
    // Everything is read and checked before anything is run or written.
    const report::ReportSpec spec = report::load_report(file);
    report::check_output_dir(a.out);
    start_gl_backend();  // the pages record its renderer

    report::BuildOptions options;
    options.cancel = &interrupt_flag();
    options.videos = !a.no_videos;
    options.video_jobs = a.jobs;
    if (!a.preview.empty()) options.preview_dir = a.preview;
    if (stderr_is_terminal()) {
        options.progress = [](const std::string& line, bool final) {
            std::fprintf(stderr, "\r\033[K%s%s", line.c_str(), final ? "\n" : "");
            std::fflush(stderr);
        };
    }
    try {
        report::build_report(spec, a.out, options);
    } catch (const Interrupted&) {
        if (stderr_is_terminal()) std::fputs("\r\033[K", stderr);  // clear the progress line
        throw;
    }
    return 0;
}

}  // namespace stickslip::cli
