#pragma once
// Render-and-encode loop: frames are rendered on the calling thread (which owns
// the OpenGL context) while a worker thread encodes the previous ones.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <vector>

#include "base/interrupt.hpp"
#include "video/mp4_writer.hpp"
#include "video/yuv420.hpp"

namespace stickslip::video {

/// The encode was cancelled through its cancel flag; no file was left behind.
using Interrupted = stickslip::Interrupted;

/// Fills `picture` (already sized to the video) with frame `frame_index`, e.g. with
/// rgb_to_yuv420. The picture is reused: every pixel must be written. Must not resize it.
/// Handing over 4:2:0 rather than RGB halves the memory in flight and lets the conversion
/// run on the render thread, beside the encoder.
using RenderFn = std::function<void(int frame_index, Yuv420Frame& picture)>;

/// Called on the calling thread after each rendered frame and once at the end
/// (frames_done == frame_count) with the number of frames encoded so far.
using ProgressFn = std::function<void(int frames_done, int frame_count, double elapsed_seconds)>;

/// Renders and encodes frames 0 .. frame_count-1 into `path`. On success the
/// file is complete under its final name. On any failure (settings, libav,
/// an exception from `render` or `progress`) or on cancellation (`*cancel`
/// becomes true: throws Interrupted) the worker is joined, the partial file is
/// removed and the exception reaches the caller. The flag is polled between
/// frames (and every 20 ms while waiting), not during the final encoder flush:
/// a cancel that arrives then finds the video complete and is left to the caller.
void encode_video(const Mp4Writer::Settings& settings, const std::filesystem::path& path,
                  int frame_count, const RenderFn& render, const ProgressFn& progress = {},
                  const std::atomic<bool>* cancel = nullptr);

}  // namespace stickslip::video
