// stickslip report [REPORT.json] --out DIR [--preview DIR] [--no-videos]
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "report/report.hpp"
#include "report/report_spec.hpp"
#include "io/interrupt.hpp"
#include "video/pipeline.hpp"

namespace stickslip::cli {
namespace {

struct ReportArgs {
    std::string report;
    std::string out;
    std::string preview;
    bool no_videos = false;
};

int run_report(const ReportArgs& a) {
    const PolledInterrupts polled;  // the build removes its temporary folder itself
    const std::filesystem::path file = a.report.empty() ? report::default_report_path() : std::filesystem::path(a.report);
    // Everything is read and checked before anything is run or written.
    const report::ReportSpec spec = report::load_report(file);
    report::check_output_dir(a.out);

    report::BuildOptions options;
    options.cancel = &interrupt_flag();
    options.videos = !a.no_videos;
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

}  // namespace

void add_report_command(CLI::App& app, std::function<int()>& action) {
    auto args = std::make_shared<ReportArgs>();
    CLI::App* cmd = app.add_subcommand(
        "report", "Build the controller comparison report: pages (PNG), videos (MP4), data and index.html");
    cmd->add_option("report", args->report,
                    "Report file (JSON; default: reports/paper.json of the source tree, the paper's report)");
    cmd->add_option("--out", args->out, "Output folder (created, or an earlier report there replaced)")->required();
    cmd->add_option("--preview", args->preview,
                    "Also write the README stills (quad-video.png, report-page.png; 960x540) into this folder");
    cmd->add_flag("--no-videos", args->no_videos, "Leave the videos out (pages, data and index.html only)");
    cmd->callback([args, &action] { action = [args] { return run_report(*args); }; });
}

}  // namespace stickslip::cli
