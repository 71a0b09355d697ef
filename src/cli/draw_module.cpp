// The drawing module's one entry point (draw_module.hpp).
#include "cli/draw_module.hpp"

#include "report/page_map.hpp"

extern "C" const stickslip::cli::DrawModule* stickslip_draw_module() {
    using namespace stickslip;
    static const cli::DrawModule module{
        cli::kDrawModuleBuild, cli::run_frame,     cli::run_video,           cli::run_report,
        cli::run_check,        cli::write_map_png, report::envelope_summary,
    };
    return &module;
}
