// stickslip frame SCENARIO.json --time T --out FILE.png [--controller NAME | --quad] [--size WxH]
#include <cmath>
#include <cstdio>

#include "cli/draw_module.hpp"
#include "cli/view_options.hpp"
#include "io/atomic_file.hpp"
#include "base/input_error.hpp"
#include "render/frame_renderer.hpp"
#include "render/video_timing.hpp"
#include "render/image.hpp"

namespace stickslip::cli {

namespace {

void check_frame_args(const FrameArgs& a) {
    parse_size(a.view.size);
    if (!(a.fps >= 1 && a.fps <= 240)) throw InputError("--fps " + std::to_string(a.fps) + ": expected 1 to 240");
    if (!(a.speed > 0.0 && a.speed <= 1000.0)) throw InputError("--speed: expected a value in (0, 1000]");
}

/// The trace sample of the video frame nearest to args.time_s, so the still matches the video
/// pixel for pixel.
int frame_sample(const PreparedView& view, const FrameArgs& a) {
    const double duration = view.scenario.duration_s;
    if (!(a.time_s >= 0.0 && a.time_s <= duration))
        throw InputError("--time " + std::to_string(a.time_s) + ": expected a simulated time from 0 to " +
                         std::to_string(duration) + " s");
    const render::VideoTiming timing{a.fps, a.speed};
    return timing.sample(timing.frame_at(a.time_s), view.trace_rate_hz(), static_cast<int>(view.runs.front().trace.size()));
}

}  // namespace

int run_frame(const FrameArgs& a) {
    check_frame_args(a);
    const auto [width, height] = parse_size(a.view.size);
    check_output_path(a.out, "--out");
    const auto prepared = prepare_view(a.view);
    const int sample = frame_sample(*prepared, a);
    start_gl_backend();
    render::FrameRenderer renderer(width, height);
    render::write_png(a.out, renderer.render(prepared->view, sample));
    std::fprintf(stderr, "wrote %s (t = %.3f s, %dx%d)\n", a.out.c_str(), sample / prepared->trace_rate_hz(), width, height);
    return 0;
}

void frame_rgb(const PreparedView& view, const FrameArgs& a, unsigned char* rgb) {
    check_frame_args(a);
    const auto [width, height] = parse_size(a.view.size);
    const int sample = frame_sample(view, a);
    start_gl_backend();
    render::FrameRenderer renderer(width, height);
    renderer.render_rgb(view.view, sample, rgb);
}

}  // namespace stickslip::cli
