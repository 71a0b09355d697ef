#include "report/video_view.hpp"

#include <algorithm>
#include <cmath>

#include "io/input_error.hpp"
#include "render/frame.hpp"
#include "render/image.hpp"
#include "report/theme.hpp"

namespace stickslip::report {

namespace fs = std::filesystem;

VideoView::VideoView(const VideoSettings& video, const ScenarioRuns& r) {
    view_.scenario = &r.scenario();
    view_.layout = r.scenario().drive.open_loop || r.runs.size() == 1 ? render::Layout::Single : render::Layout::Quad;
    for (const RunResult& run : r.runs) {
        if (view_.runs.size() == render::kMaxQuadRuns || (view_.layout == render::Layout::Single && !view_.runs.empty()))
            break;
        view_.runs.push_back(&run);
    }
    per_frame_ = samples_per_frame(video, r.scenario());
    samples_ = r.runs.empty() ? 0 : static_cast<int>(r.runs.front().trace.size());
    frames_ = samples_ > 0 ? (samples_ - 1) / per_frame_ + 1 : 0;
}

int VideoView::sample_of(int frame) const { return std::min(frame * per_frame_, std::max(samples_ - 1, 0)); }

void VideoView::render(render::FrameRenderer& renderer, int frame, std::uint8_t* rgb) const {
    render_sample(renderer, sample_of(frame), rgb);
}

void VideoView::render_sample(render::FrameRenderer& renderer, int sample, std::uint8_t* rgb) const {
    renderer.render_rgb(view_, sample, rgb);
    draw_title_chips(view_, renderer.width(), renderer.height(), rgb);
}

int video_frames(const VideoSettings& video, const ScenarioRuns& runs) { return VideoView(video, runs).frame_count(); }

void draw_title_chips(const render::View& view, int width, int height, std::uint8_t* rgb) {
    if (view.layout != render::Layout::Quad) return;
    const render::FrameLayout L =
        render::frame_layout(render::Layout::Quad, static_cast<float>(width), static_cast<float>(height),
                             static_cast<int>(view.runs.size()));
    const float u = L.unit;
    // Measured as the frame draws the tile titles: bold at the layout's title size.
    static render::Canvas measure(64, 64);
    render::TextStyle title;
    title.size = L.title_size;
    title.face = render::FontFace::Bold;
    for (std::size_t i = 0; i < L.tiles.size() && i < view.runs.size(); ++i) {
        const render::TileLayout& t = L.tiles[i];
        const float w = measure.text_width(render::controller_display_name(view.runs[i]->controller), title);
        const int x0 = static_cast<int>(std::round(t.title_at.x));
        const int x1 = std::min(width, static_cast<int>(std::round(t.title_at.x + w)));
        const int y0 = static_cast<int>(std::round(t.title_at.y + 4 * u));
        const int y1 = std::min(height, y0 + std::max(2, static_cast<int>(std::round(3 * u))));
        const render::Color c = controller_color(view.runs[i]->controller);
        for (int y = std::max(0, y0); y < y1; ++y)
            for (int x = std::max(0, x0); x < x1; ++x) {
                std::uint8_t* p = rgb + (static_cast<std::size_t>(y) * width + x) * 3;
                p[0] = c.r;
                p[1] = c.g;
                p[2] = c.b;
            }
    }
}

void write_previews(const ReportContext& ctx, const std::vector<PagePlan>& pages, const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw RuntimeFailure("cannot create " + dir.string() + ": " + ec.message());
    // The quad still: the first closed-loop scenario's poster frame, rendered at the preview
    // size so the text stays crisp.
    const ScenarioRuns* pick = nullptr;
    for (const ScenarioRuns& r : *ctx.runs)
        if (!r.scenario().drive.open_loop) {
            pick = &r;
            break;
        }
    if (!pick && !ctx.runs->empty()) pick = &ctx.runs->front();
    constexpr int kW = 960, kH = 540;
    if (pick) {
        VideoSettings vs = ctx.spec->video;
        const VideoView vv(vs, *pick);
        render::FrameRenderer renderer(kW, kH);
        render::Image image(kW, kH);
        vv.render_sample(renderer, vv.poster_sample(), image.rgb.data());
        render::write_png((dir / "quad-video.png").string(), image);
    }
    // One report page: that scenario's comparison page, drawn at full size and halved.
    std::size_t page = 0;
    for (std::size_t i = 0; i < pages.size(); ++i)
        if (pages[i].kind == PageKind::Scenarios && pick && (*ctx.runs)[static_cast<std::size_t>(pages[i].scenario)].entry == pick->entry) page = i;
    if (!pages.empty()) {
        render::FrameRenderer renderer(2 * kW, 2 * kH);
        render::Canvas canvas(2 * kW, 2 * kH);
        draw_page(canvas, ctx, pages, page);
        render::write_png((dir / "report-page.png").string(), render::downsample(renderer.render(canvas), 2));
    }
}

}  // namespace stickslip::report
