// The entry point of stickslip-render.so (draw_module.hpp): frame, gl-info and map.png.
#include "cli/draw_module.hpp"

#include "report/page_map.hpp"

extern "C" const stickslip::cli::RenderModule* stickslip_render_module() {
    using namespace stickslip;
    static const cli::RenderModule module{cli::kDrawModuleBuild, cli::run_frame,     cli::frame_rgb,
                                          cli::run_gl_info,      cli::start_gl_backend, cli::write_map_png,
                                          report::envelope_summary};
    return &module;
}
