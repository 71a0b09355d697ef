// stickslip frame SCENARIO.json --time T --out FILE.png [--controller NAME | --quad] [--size WxH]
#include <cmath>
#include <cstdio>

#include "cli/draw_module.hpp"
#include "cli/view_options.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "render/frame_renderer.hpp"
#include "render/video_timing.hpp"
#include "render/image.hpp"

namespace stickslip::cli {

int run_frame(const FrameArgs& a) {
    const auto [width, height] = parse_size(a.view.size);
    if (!(a.fps >= 1 && a.fps <= 240)) throw InputError("--fps " + std::to_string(a.fps) + ": expected 1 to 240");
    if (!(a.speed > 0.0 && a.speed <= 1000.0)) throw InputError("--speed: expected a value in (0, 1000]");
    check_output_path(a.out, "--out");
    const auto prepared = prepare_view(a.view);
    const double duration = prepared->scenario.duration_s;
    if (!(a.time_s >= 0.0 && a.time_s <= duration))
        throw InputError("--time " + std::to_string(a.time_s) + ": expected a simulated time from 0 to " +
                         std::to_string(duration) + " s");
    // The video frame nearest to T, so the still matches the video pixel for pixel.
    const render::VideoTiming timing{a.fps, a.speed};
    const int sample = timing.sample(timing.frame_at(a.time_s), prepared->trace_rate_hz(),
                                     static_cast<int>(prepared->runs.front().trace.size()));
    start_gl_backend();
    render::FrameRenderer renderer(width, height);
    render::write_png(a.out, renderer.render(prepared->view, sample));
    std::fprintf(stderr, "wrote %s (t = %.3f s, %dx%d)\n", a.out.c_str(), sample / prepared->trace_rate_hz(), width, height);
    return 0;
}

}  // namespace stickslip::cli
