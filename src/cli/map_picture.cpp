// map.png of `stickslip map` (in the render module; the rest of the command is not).
#include <string>

#include "cli/draw_module.hpp"
#include "render/frame_renderer.hpp"
#include "render/image.hpp"
#include "report/page_map.hpp"

namespace stickslip::cli {

void write_map_png(const std::filesystem::path& file, const map::MapSpec& spec, const std::vector<map::RunOutcome>& runs) {
    constexpr int width = 1920, height = 1080;
    render::Canvas canvas(width, height);
    canvas.set_record_text(false);
    report::draw_map_page_of(canvas, spec, runs);
    render::Image image;
    render::FrameRenderer(width, height).render(canvas, image);
    render::write_png(file.string(), image);
}

}  // namespace stickslip::cli
