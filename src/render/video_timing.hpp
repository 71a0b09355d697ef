#pragma once
// When each video frame is: the one frame-to-sample mapping and frame count of every video
// and still (`video`, `frame`, `report`, `check`). Frame i shows simulated time
// i * speed / fps, at the trace sample nearest to it. Header-only and GL-free, so the
// commands that draw nothing can use it too.
#include <algorithm>
#include <cmath>

namespace stickslip::render {

struct VideoTiming {
    int fps = 30;        ///< frames per second of video
    double speed = 1.0;  ///< simulated seconds per second of video

    /// Frames of a run of `duration_s` simulated seconds (at least one).
    int frame_count(double duration_s) const {
        return std::max(1, static_cast<int>(std::lround(duration_s / speed * fps)));
    }
    /// The frame nearest simulated time `time_s`.
    int frame_at(double time_s) const { return static_cast<int>(std::lround(time_s / speed * fps)); }
    /// Trace sample frame `frame` shows, for a trace at `rate_hz` with `samples` samples.
    int sample(int frame, double rate_hz, int samples) const {
        const long s = std::lround(frame * speed / fps * rate_hz);
        return static_cast<int>(std::clamp<long>(s, 0, std::max(samples - 1, 0)));
    }
};

}  // namespace stickslip::render
