// The entry point of stickslip-video.so (draw_module.hpp): video, report, check and lesson.
#include "cli/draw_module.hpp"
#include "schema/drawn_schemas.hpp"

extern "C" const stickslip::cli::VideoModule* stickslip_video_module() {
    using namespace stickslip::cli;
    static const VideoModule module{kDrawModuleBuild, run_video, run_report, run_check, video_of, run_report_with, run_lesson,
                                    stickslip::schema::drawn_schema_text};
    return &module;
}
