// map.png of `stickslip map` (in the render module; the rest of the command is not).
#include <string>

#include "cli/draw_module.hpp"
#include "io/json_reader.hpp"
#include "map/map_files.hpp"
#include "render/frame_renderer.hpp"
#include "render/image.hpp"
#include "report/page_kit.hpp"
#include "report/page_map.hpp"

namespace stickslip::cli {

void write_map_png(const std::filesystem::path& file, const map::MapSpec& spec, const std::vector<map::RunOutcome>& runs) {
    constexpr int width = 1920, height = 1080;
    render::Canvas canvas(width, height);
    canvas.set_record_text(false);
    report::PageHeader header;
    header.title = spec.title;
    header.title_subscripts = true;
    header.subtitle = "Each cell: one " + json::format_number(spec.base.duration_s) + " s run " +
                      report::run_start_words(spec.base) + ", at fixed gains (" + spec.base.name + "); SSI over the last " +
                      json::format_number(spec.base.metrics_window_s) + " s";
    header.report_title = "stickslip map " + spec.name;
    header.footer = spec.file.filename().string() + " \xC2\xB7 spec " + map::hash_text(spec.hash);
    report::draw_map_page(canvas, spec, runs, header);
    render::Image image;
    render::FrameRenderer(width, height).render(canvas, image);
    render::write_png(file.string(), image);
}

}  // namespace stickslip::cli
