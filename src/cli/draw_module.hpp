#pragma once
// The drawing modules: stickslip-render.so (the renderer) and stickslip-video.so (renderer,
// encoder, report and check: FFmpeg). The renderer opens its GL back end's libraries (EGL or
// OSMesa, with Mesa's LLVM) only when it draws. The executable parses every command line and
// runs what draws nothing (simulate, tune, map's runs, --help) without ever loading these
// libraries, whose relocation alone took 0.1 s per call (issue 11). `frame`, `gl-info` and
// map's map.png open the render module, `video`, `report` and `check` the video module; a
// process opens at most one of them.
//
// The modules are built with the executable and from the same sources: what they do not
// define themselves (the simulation, io, the runner, maps, the paper's claims) they take
// from the executable, so there is one interrupt flag, one set of temporary files to
// remove on a signal, one type for each exception.
#include <filesystem>
#include <string>
#include <vector>

#include "cli/view_args.hpp"

namespace stickslip::map {
struct MapSpec;
struct RunOutcome;
struct Envelope;
}  // namespace stickslip::map

namespace stickslip {
struct ControllerSpec;
}

namespace stickslip::cli {

struct PreparedView;  // view_options.hpp

struct FrameArgs {
    ViewOptions view;
    double time_s = 0.0;
    std::string out;
    int fps = 30;
    double speed = 1.0;
};

struct VideoArgs {
    ViewOptions view;
    std::string out;
    int fps = 30;
    int crf = 20;
    std::string preset = "medium";
    double speed = 1.0;
    int threads = 0;  ///< x264 threads; 0: video::kDefaultEncoderThreads
};

struct ReportArgs {
    std::string report;
    std::string out;
    std::string preview;
    bool no_videos = false;
    bool strict = false;  ///< exit 1 when a map run failed (the report is written all the same)
    bool check_convergence = false;  ///< every scenario run again at half the step
    bool no_maps = false;  ///< the report file's maps not run (nor their pages drawn)
    int jobs = 0;  ///< videos rendered at once; 0: from the core count
};

struct LessonArgs {
    std::string lesson;
    std::string out;
    std::string size = "1280x720";
    int fps = 25;
    int crf = 20;
    std::string preset = "medium";
    int threads = 0;
    bool check = false;       ///< plan and check only (anchors, reading speed, assertions): no video
    bool no_burn_in = false;  ///< captions in the subtitle track only (flagged default), not in the picture
};

struct CheckArgs {
    std::string check_file;
    std::string baseline;
    std::string out;
    std::string junit;
    bool update = false;
    int threads = 0;
};

/// stickslip-render.so: the renderer alone, for `frame`, `gl-info` and map's map.png. Each
/// entry returns the command's exit code or throws as a command does (main() maps that).
struct RenderModule {
    const char* build;  ///< kDrawModuleBuild of the build that made the module
    int (*frame)(const FrameArgs&);
    /// The still of `view` at args.time_s (args.view.size, fps and speed as `frame` reads them)
    /// into `rgb`, width x height x 3 bytes, top row first (Python's stickslip.frame).
    void (*frame_rgb)(const PreparedView& view, const FrameArgs& args, unsigned char* rgb);
    int (*gl_info)();
    /// Starts the GL back end once (STICKSLIP_GL, STICKSLIP_EGL_DEVICE): InputError for a bad
    /// value, RuntimeFailure-like GlError (exit 1) when it cannot start. map calls it before its runs.
    void (*start_gl)();
    /// The map page (1920x1080 PNG) of `runs` into `file`.
    void (*write_map_png)(const std::filesystem::path& file, const map::MapSpec& spec,
                          const std::vector<map::RunOutcome>& runs);
    /// One controller's envelope in words, as on the map page.
    std::string (*envelope_summary)(const map::MapSpec& spec, const map::Envelope& envelope);
};

/// stickslip-video.so: the renderer and the encoder (FFmpeg), for the commands
/// that make videos or may (report, check).
struct VideoModule {
    const char* build;  ///< kDrawModuleBuild of the build that made the module
    int (*video)(const VideoArgs&);
    int (*report)(const ReportArgs&);
    int (*check)(const CheckArgs&);
    /// `video` of runs made already (args.view only gives the size): Python's stickslip.video.
    int (*video_of)(const PreparedView& view, const VideoArgs& args);
    /// `report` with more controllers on each closed-loop scenario (Python controllers).
    int (*report_with)(const ReportArgs& args, const std::vector<ControllerSpec>& more);
    int (*lesson)(const LessonArgs&);
    /// `stickslip schema KIND` for report, check and lesson (schema/drawn_schemas.hpp).
    std::string (*schema)(const std::string& kind);
};

/// The modules and the executable must come from the same build (the entry points pass C++
/// objects). Bump the number when a module struct or an argument struct changes.
inline constexpr const char* kDrawModuleBuild = "stickslip " STICKSLIP_VERSION " draw modules 6";

/// The modules' file names. Each is found beside the executable (build tree) or in
/// STICKSLIP_DRAW_MODULE_DIR relative to it (installed: ../lib/stickslip, CMakeLists.txt).
inline constexpr const char* kRenderModuleFile = "stickslip-render.so";
inline constexpr const char* kVideoModuleFile = "stickslip-video.so";

/// Looks for the modules in `dir` instead of beside the executable (the Python module: its
/// own folder). Call before the first module is loaded.
void set_draw_module_dir(const std::filesystem::path& dir);

/// Where module `file` is, without loading it; RuntimeFailure naming the places looked in
/// when it is in neither. `map` calls it before its runs so that a missing module fails
/// at once, not after minutes of work.
std::filesystem::path find_draw_module(const char* file);

/// The modules, each loaded on first use and kept to the end of the process. RuntimeFailure
/// (exit 1) when missing, not loadable, or from another build.
const RenderModule& render_module();
const VideoModule& video_module();

// Inside the modules (cmd_frame.cpp, map_picture.cpp, gl_start.cpp; cmd_video.cpp, cmd_report.cpp,
// cmd_check.cpp).
int run_frame(const FrameArgs& args);
void frame_rgb(const PreparedView& view, const FrameArgs& args, unsigned char* rgb);
int run_gl_info();
/// The GL back end the command draws with, started once (and kept for the process) so that
/// a bad request fails before any work: InputError (exit 2) for a bad STICKSLIP_GL or
/// STICKSLIP_EGL_DEVICE, GlError (exit 1, with the reason) when it cannot start.
void start_gl_backend();
int run_video(const VideoArgs& args);
int video_of(const PreparedView& view, const VideoArgs& args);
int run_report(const ReportArgs& args);
int run_report_with(const ReportArgs& args, const std::vector<ControllerSpec>& more);
int run_check(const CheckArgs& args);
int run_lesson(const LessonArgs& args);
void write_map_png(const std::filesystem::path& file, const map::MapSpec& spec, const std::vector<map::RunOutcome>& runs);

}  // namespace stickslip::cli

/// Each module's one exported entry (render_module.cpp, video_module.cpp).
extern "C" const stickslip::cli::RenderModule* stickslip_render_module();
extern "C" const stickslip::cli::VideoModule* stickslip_video_module();
