#include "report/video_view.hpp"

#include <algorithm>
#include <cmath>

#include "base/input_error.hpp"
#include "render/frame.hpp"
#include "render/image.hpp"
#include "report/page_kit.hpp"
#include "report/theme.hpp"

namespace stickslip::report {

namespace fs = std::filesystem;

VideoView::VideoView(const VideoSettings& video, const ScenarioRuns& r, const render::NiceAxis& string_scale) {
    view_.scenario = &r.scenario();
    view_.string_torque_min_Nm = string_scale.min;
    view_.string_torque_max_Nm = string_scale.max;
    view_.layout = r.scenario().drive.open_loop || r.runs.size() == 1 ? render::Layout::Single : render::Layout::Quad;
    for (const RunResult& run : r.runs) {
        if (view_.runs.size() == render::kMaxQuadRuns || (view_.layout == render::Layout::Single && !view_.runs.empty()))
            break;
        view_.runs.push_back(&run);
    }
    timing_ = video_timing(video);
    samples_ = r.runs.empty() ? 0 : static_cast<int>(r.runs.front().trace.size());
    rate_hz_ = r.runs.empty() ? 1.0 : r.runs.front().trace.rate_hz;
    frames_ = samples_ > 0 ? timing_.frame_count(r.scenario().duration_s) : 0;
}

int VideoView::sample_of(int frame) const { return timing_.sample(frame, rate_hz_, samples_); }

void VideoView::render(render::FrameRenderer& renderer, int frame, std::uint8_t* rgb) const {
    render_sample(renderer, sample_of(frame), rgb);
}

void VideoView::render_sample(render::FrameRenderer& renderer, int sample, std::uint8_t* rgb) const {
    renderer.render_rgb(view_, sample, rgb);
}

int video_frames(const VideoSettings& video, const ScenarioRuns& runs) { return VideoView(video, runs).frame_count(); }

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
        const VideoView vv(vs, *pick, string_torque_scale(*ctx.runs));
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
