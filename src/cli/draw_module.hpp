#pragma once
// The drawing module, stickslip-draw.so: the renderer, the video encoder, the report and
// the check, with OSMesa (LLVM) and FFmpeg behind them. The executable parses every
// command line and runs what draws nothing (simulate, tune, map's runs, --help) without
// ever loading these libraries, whose relocation alone took 0.1 s per call (issue 11);
// `frame`, `video`, `report`, `check` and map's map.png open the module on first use.
//
// The module is built with the executable and from the same sources: what it does not
// define itself (the simulation, io, the runner, maps, the paper's claims) it takes from
// the executable, so there is one interrupt flag, one set of temporary files to remove on
// a signal, one type for each exception.
#include <filesystem>
#include <string>
#include <vector>

#include "cli/view_args.hpp"

namespace stickslip::map {
struct MapSpec;
struct RunOutcome;
struct Envelope;
}  // namespace stickslip::map

namespace stickslip::cli {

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
};

struct ReportArgs {
    std::string report;
    std::string out;
    std::string preview;
    bool no_videos = false;
};

struct CheckArgs {
    std::string check_file;
    std::string baseline;
    std::string out;
    std::string junit;
    bool update = false;
    int threads = 0;
};

/// The module's entry points. Each returns the command's exit code or throws as a command
/// does (main() maps the exceptions).
struct DrawModule {
    const char* build;  ///< kDrawModuleBuild of the build that made the module
    int (*frame)(const FrameArgs&);
    int (*video)(const VideoArgs&);
    int (*report)(const ReportArgs&);
    int (*check)(const CheckArgs&);
    /// The map page (1920x1080 PNG) of `runs` into `file`.
    void (*write_map_png)(const std::filesystem::path& file, const map::MapSpec& spec,
                          const std::vector<map::RunOutcome>& runs);
    /// One controller's envelope in words, as on the map page.
    std::string (*envelope_summary)(const map::MapSpec& spec, const map::Envelope& envelope);
};

/// The module and the executable must come from the same build (the entry points pass C++
/// objects). Bump the number when DrawModule or an argument struct changes.
inline constexpr const char* kDrawModuleBuild = "stickslip " STICKSLIP_VERSION " draw module 1";

/// The module's file name, found beside the executable (build tree) or in
/// STICKSLIP_DRAW_MODULE_DIR relative to it (installed: ../lib/stickslip, CMakeLists.txt).
inline constexpr const char* kDrawModuleFile = "stickslip-draw.so";

/// Where the module is, without loading it; RuntimeFailure naming the places looked in
/// when it is in neither. `map` calls it before its runs so that a missing module fails
/// at once, not after minutes of work.
std::filesystem::path find_draw_module();

/// The module, loaded on first use and kept to the end of the process. RuntimeFailure
/// (exit 1) when it is missing, cannot be loaded, or comes from another build.
const DrawModule& draw_module();

// Inside the module (cmd_frame.cpp, cmd_video.cpp, cmd_report.cpp, cmd_check.cpp, map_picture.cpp).
int run_frame(const FrameArgs& args);
int run_video(const VideoArgs& args);
int run_report(const ReportArgs& args);
int run_check(const CheckArgs& args);
void write_map_png(const std::filesystem::path& file, const map::MapSpec& spec, const std::vector<map::RunOutcome>& runs);

}  // namespace stickslip::cli

/// The module's one exported entry (dlsym name "stickslip_draw_module").
extern "C" const stickslip::cli::DrawModule* stickslip_draw_module();
