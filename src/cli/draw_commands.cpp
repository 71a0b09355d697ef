// The command lines of the commands that draw (frame, video, lesson, report, check, gl-info). They are
// parsed here, so that --help and a bad flag need no renderer; the work runs in the
// drawing modules (draw_module.hpp), opened only once the command line is good.
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/draw_module.hpp"
#include "cli/view_args.hpp"
#include "video/mp4_writer.hpp"  // the encoder's limits, for the help texts (header-only)

namespace stickslip::cli {

void add_frame_command(CLI::App& app, std::function<int()>& action) {
    auto a = std::make_shared<FrameArgs>();
    CLI::App* cmd = app.add_subcommand("frame", "Render one still (PNG): the frame the video shows at time T");
    add_view_options(*cmd, a->view, SizeFor::Image);
    cmd->add_option("--time", a->time_s, "Simulated time of the still, s")->required();
    cmd->add_option("--out", a->out, "Output image file (.png)")->required();
    cmd->add_option("--fps", a->fps, "Frame rate of the video this still matches, 1 to " + std::to_string(video::kMaxFps) + " (default 30)");
    cmd->add_option("--speed", a->speed, "Speed of the video this still matches (default 1)");
    auto gl = std::make_shared<std::string>();
    add_gl_option(*cmd, *gl);
    cmd->callback([a, gl, &action] { action = [a, gl] { use_gl_flag(*gl); return render_module().frame(*a); }; });
}

void add_video_command(CLI::App& app, std::function<int()>& action) {
    auto a = std::make_shared<VideoArgs>();
    CLI::App* cmd = app.add_subcommand("video", "Render a scenario's runs as an H.264 MP4 video (rig, live plots)");
    add_view_options(*cmd, a->view, SizeFor::Video);
    cmd->add_option("--out", a->out, "Output video file (.mp4)")->required();
    cmd->add_option("--fps", a->fps, "Frames per second, 1 to " + std::to_string(video::kMaxFps) + " (default 30)");
    cmd->add_option("--crf", a->crf, "x264 constant rate factor, 0-51, lower is better (default 20)");
    cmd->add_option("--preset", a->preset, preset_help());
    cmd->add_option("--speed", a->speed, "Simulated seconds per video second (default 1: real time)");
    cmd->add_option("--jobs,--threads", a->threads,
                    "x264 threads, 1-64 (default 0: 2, on any machine). The frames are the same for every value; "
                    "the encoded bytes differ from one value to another, and are the same for the same value (--threads: the same, its former name)")
        ->check(CLI::Range(0, 64));
    auto gl = std::make_shared<std::string>();
    add_gl_option(*cmd, *gl);
    cmd->callback([a, gl, &action] { action = [a, gl] { use_gl_flag(*gl); return video_module().video(*a); }; });
}

void add_lesson_command(CLI::App& app, std::function<int()>& action) {
    auto a = std::make_shared<LessonArgs>();
    CLI::App* cmd = app.add_subcommand(
        "lesson", "Render a training lesson (shots, captions, slow motion, callouts) as one MP4 with chapters and captions");
    cmd->add_option("lesson", a->lesson, "Lesson file (JSON)")->required();
    cmd->add_option("--out", a->out,
                    "Output video (.mp4); its captions go beside it as .vtt and its poster frame as .png (required "
                    "but with --check)");
    cmd->add_flag("--check", a->check,
                  "Check the lesson only: run its scenarios (and maps), plan every frame, check anchors, reading speed, "
                  "caption assertions and the layout of captions and callouts at --size; print each caption's reading "
                  "speed; write nothing");
    cmd->add_flag("--no-burn-in", a->no_burn_in,
                  "Leave the captions out of the picture: the subtitle track (flagged default) and the .vtt carry them");
    cmd->add_option("--size", a->size, size_help(SizeFor::Video));
    cmd->add_option("--fps", a->fps, "Frames per second, 1 to " + std::to_string(video::kMaxFps) + " (default 25)");
    cmd->add_option("--crf", a->crf, "x264 constant rate factor, 0-51, lower is better (default 20)");
    cmd->add_option("--preset", a->preset, preset_help());
    cmd->add_option("--jobs,--threads", a->threads, "x264 threads, 1-64 (default 0: 2, on any machine) (--threads: the same, its former name)")
        ->check(CLI::Range(0, 64));
    cmd->footer("Exit codes: 0 written (or, with --check, every check passed); 1 a runtime failure; 2 bad input "
                "(the lesson file and JSON path named, nothing written): also a caption too fast to read or an "
                "assertion the run does not bear out; 130/143/129 interrupted (nothing written).");
    auto gl = std::make_shared<std::string>();
    add_gl_option(*cmd, *gl);
    cmd->callback([a, gl, &action] { action = [a, gl] { use_gl_flag(*gl); return video_module().lesson(*a); }; });
}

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
    cmd->add_flag("--strict", args->strict,
                  "Exit 1 when a map run failed (after writing the report; without it: 0, the failed runs named on "
                  "stderr and drawn on the map pages)");
    cmd->add_flag("--check-convergence", args->check_convergence,
                  "Run every scenario run again at half the step and say whether the metrics agree (docs/model.md §8)");
    cmd->add_flag("--no-maps", args->no_maps,
                  "Leave the report file's maps out: none run, no map pages; the envelope claims C3e and C4e are "
                  "then not evaluated (the paper's six maps are 14 664 runs)");
    cmd->add_option("--jobs", args->jobs,
                    "Videos rendered at once, each on its own pipeline (renderer and x264 at the report's video.threads) "
                    "(default 0: one per 2 cores); the bytes do not depend on it")
        ->check(CLI::Range(0, 64));
    auto gl = std::make_shared<std::string>();
    add_gl_option(*cmd, *gl);
    cmd->callback([args, gl, &action] { action = [args, gl] { use_gl_flag(*gl); return video_module().report(*args); }; });
}

void add_check_command(CLI::App& app, std::function<int()>& action) {
    auto a = std::make_shared<CheckArgs>();
    CLI::App* cmd = app.add_subcommand(
        "check", "Check frames, report pages and metrics against committed baselines (golden images, for CI)");
    cmd->add_option("check", a->check_file, "Check file (JSON): scenarios, their frames, pages and metric tolerances")
        ->required();
    cmd->add_option("--baseline", a->baseline, "Baseline folder (written by --update)")->required();
    auto* update = cmd->add_flag("--update", a->update,
                                 "Write the actual results as the new baselines (atomically; items within tolerance keep their files)");
    auto* out = cmd->add_option("--out", a->out, "Folder for the actual, expected and diff images of failing items (default: DIR-diff beside the baseline folder)");
    update->excludes(out);
    cmd->add_option("--junit", a->junit, "Also write the results as JUnit XML (GitLab, GitHub Actions, Jenkins)");
    cmd->add_option("--jobs,--threads", a->threads,
                    "Worker threads (default 0: every core; the results do not depend on it) (--threads: the same, its former name)")
        ->check(CLI::Range(0, 256));
    auto gl = std::make_shared<std::string>();
    add_gl_option(*cmd, *gl);
    cmd->callback([a, gl, &action] { action = [a, gl] { use_gl_flag(*gl); return video_module().check(*a); }; });
}

void add_gl_info_command(CLI::App& app, std::function<int()>& action) {
    CLI::App* cmd = app.add_subcommand(
        "gl-info", "Show the GL back end the drawing commands use: its GL_RENDERER and GL_VERSION, and EGL's devices");
    cmd->footer("STICKSLIP_GL=auto|egl|osmesa (or --gl) chooses the back end, STICKSLIP_EGL_DEVICE=N an EGL device "
                "by its number here. Exit 1 when the back end cannot start (the reason is given).");
    auto gl = std::make_shared<std::string>();
    add_gl_option(*cmd, *gl);
    cmd->callback([gl, &action] { action = [gl] { use_gl_flag(*gl); return render_module().gl_info(); }; });
}

}  // namespace stickslip::cli
