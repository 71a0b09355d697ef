// Encode-only throughput of Mp4Writer (RGB -> yuv420p -> x264 -> MP4) on
// plot-like frames: a flat background, a grid and a few moving anti-aliased
// curves, which is what the simulator's videos look like (not noise).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "video/mp4_writer.hpp"

namespace {

namespace fs = std::filesystem;
using stickslip::video::Mp4Writer;

// Frames are rendered before timing starts. Motion is periodic over kRing
// frames so a longer clip can cycle through them without a jump.
constexpr int kRing = 16;
constexpr int kClipFrames = 120;  // 4 s at 30 fps: past x264's lookahead fill

struct Rgb {
    std::uint8_t r, g, b;
};

void blend(std::vector<std::uint8_t>& img, int w, int x, int y, Rgb c, double alpha) {
    std::uint8_t* p = &img[(static_cast<std::size_t>(y) * w + x) * 3];
    p[0] = static_cast<std::uint8_t>(std::lround(p[0] + (c.r - p[0]) * alpha));
    p[1] = static_cast<std::uint8_t>(std::lround(p[1] + (c.g - p[1]) * alpha));
    p[2] = static_cast<std::uint8_t>(std::lround(p[2] + (c.b - p[2]) * alpha));
}

// A 2-pixel-wide curve y(x) in a plot panel, anti-aliased vertically.
template <class Curve>
void draw_curve(std::vector<std::uint8_t>& img, int w, int h, int top, int bottom, Rgb c, Curve y_of) {
    for (int x = 0; x < w; ++x) {
        const double yc = top + (bottom - top) * (0.5 - 0.4 * y_of(static_cast<double>(x) / w));
        for (int y = static_cast<int>(yc) - 2; y <= static_cast<int>(yc) + 3; ++y) {
            const double cover = std::clamp(1.5 - std::abs(y - yc), 0.0, 1.0);
            if (y >= 0 && y < h && cover > 0) blend(img, w, x, y, c, cover);
        }
    }
}

std::vector<std::uint8_t> plot_frame(int w, int h, int frame) {
    std::vector<std::uint8_t> img(static_cast<std::size_t>(w) * h * 3, 246);
    const double phase = 6.283185307179586 * frame / kRing;
    // Two panels with a light grid and dark axes.
    const int mid = h / 2;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool axis = x == w / 12 || y == mid - 4 || y == h - 8;
            const bool grid = x % (w / 12) == 0 || y % (h / 8) == 0;
            if (axis) blend(img, w, x, y, {40, 40, 40}, 1.0);
            else if (grid) blend(img, w, x, y, {215, 215, 220}, 1.0);
        }
    // Rotation speed with stick-slip-like bursts, travelling along the trace.
    draw_curve(img, w, h, 0, mid, {31, 119, 180},
               [&](double u) { return std::sin(12 * u - phase) * std::exp(-2 * u); });
    draw_curve(img, w, h, 0, mid, {255, 127, 14},
               [&](double u) { return 0.6 * std::cos(5 * u - phase); });
    draw_curve(img, w, h, mid, h, {44, 160, 44},
               [&](double u) { return 0.8 * std::tanh(4 * std::sin(3 * u - phase)); });
    return img;
}

void BM_EncodePlotVideo(benchmark::State& state) {
    Mp4Writer::Settings s;
    s.width = static_cast<int>(state.range(0));
    s.height = static_cast<int>(state.range(1));
    s.fps = 30;
    s.crf = 20;
    s.preset = "medium";
    std::vector<std::vector<std::uint8_t>> frames;
    for (int i = 0; i < kRing; ++i) frames.push_back(plot_frame(s.width, s.height, i));
    const fs::path out =
        fs::temp_directory_path() / ("stickslip-bench-video-" + std::to_string(::getpid()) + ".mp4");

    std::int64_t encoded = 0;
    for (auto _ : state) {
        Mp4Writer writer(out, s);
        for (int i = 0; i < kClipFrames; ++i)
            writer.write_frame(frames[i % kRing].data(), std::ptrdiff_t{3} * s.width);
        writer.finish();  // the flush is part of the cost
        encoded += kClipFrames;
    }
    state.counters["fps"] = benchmark::Counter(static_cast<double>(encoded), benchmark::Counter::kIsRate);
    state.counters["kB_per_frame"] = static_cast<double>(fs::file_size(out)) / kClipFrames / 1000.0;
    fs::remove(out);
}

// Real time: x264 encodes on its own threads, the caller's CPU time means nothing.
BENCHMARK(BM_EncodePlotVideo)
    ->Args({1280, 720})
    ->Args({1920, 1080})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
