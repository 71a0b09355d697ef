// The report's video view: how many runs it shows, and that its frames are the renderer's.
#include "report/video_view.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "../render/synthetic_trace.hpp"
#include "render/frame.hpp"
#include "render/frame_renderer.hpp"
#include "report/theme.hpp"
#include "video/yuv420.hpp"

namespace stickslip::report {
namespace {

// A closed-loop scenario with `n` synthetic runs (the four kinds repeated: the layout does not
// care which controller a run is).
struct Runs {
    ScenarioEntry entry;
    ScenarioRuns runs;
    explicit Runs(std::size_t n) {
        entry.scenario = test::synthetic_scenario(10.0);
        runs.entry = &entry;
        const std::vector<RunResult> four = test::synthetic_quad(entry.scenario);
        for (std::size_t i = 0; i < n; ++i) runs.runs.push_back(four[i % four.size()]);
    }
};

TEST(VideoView, QuadShowsUpToEightRuns) {
    for (const std::size_t n : {4u, 7u, 8u, 9u}) {
        const Runs r(n);
        const VideoView v(VideoSettings{}, r.runs);
        EXPECT_EQ(v.view().layout, render::Layout::Quad);
        EXPECT_EQ(v.view().runs.size(), std::min<std::size_t>(n, render::kMaxQuadRuns)) << n;
    }
}

// Each tile's title is underlined in its controller's colour by the frame itself (part of
// the view, not painted afterwards), so a report video frame is the renderer's frame, pixel
// for pixel, and the same frame a `frame` or `video` of that view gives.
TEST(VideoView, FramesAreTheRenderersFramesWithTitleChips) {
    for (const std::size_t n : {4u, 7u}) {
        const Runs r(n);
        const VideoView v(VideoSettings{}, r.runs);
        constexpr int kW = 1280, kH = 720;
        render::FrameRenderer renderer(kW, kH);
        std::vector<std::uint8_t> video(std::size_t(kW) * kH * 3), still(video.size());
        v.render(renderer, 10, video.data());
        renderer.render_rgb(v.view(), v.sample_of(10), still.data());
        EXPECT_TRUE(video == still) << n << " runs";
        const render::FrameLayout L = render::frame_layout(render::Layout::Quad, kW, kH, static_cast<int>(n));
        ASSERT_EQ(L.tiles.size(), n);
        for (std::size_t i = 0; i < n; ++i) {
            const render::TileLayout& t = L.tiles[i];
            const int x = static_cast<int>(t.title_at.x) + 2, y = static_cast<int>(std::round(t.title_at.y + 4 * L.unit)) + 1;
            const std::uint8_t* p = &video[(std::size_t(y) * kW + x) * 3];
            const render::Color c = controller_color(r.runs.runs[i].controller);
            EXPECT_NEAR(p[0], c.r, 2) << "tile " << i;
            EXPECT_NEAR(p[1], c.g, 2) << "tile " << i;
            EXPECT_NEAR(p[2], c.b, 2) << "tile " << i;
        }
    }
}

// The report encodes its frames through the renderer's banded path (RGBA bands converted
// while in cache), as `stickslip video` does: the same YUV as converting the whole RGB frame.
TEST(VideoView, BandedYuvIsTheWholeFramesYuv) {
    const Runs r(7);
    const VideoView v(VideoSettings{}, r.runs);
    constexpr int kW = 640, kH = 360;
    render::FrameRenderer renderer(kW, kH);
    std::vector<std::uint8_t> rgb(std::size_t(kW) * kH * 3);
    v.render(renderer, 20, rgb.data());
    video::Yuv420Frame whole(kW, kH), banded(kW, kH);
    video::rgb_to_yuv420(rgb.data(), 3, std::ptrdiff_t{3} * kW, 0, kH, whole.planes());
    const video::Yuv420Planes planes = banded.planes();
    renderer.render_rows(v.view(), v.sample_of(20), [&](const render::PixelRows& band) {
        video::rgb_to_yuv420(band.pixels, 4, band.stride, band.first_row, band.rows, planes);
    });
    const video::Yuv420Planes a = whole.planes(), b = banded.planes();
    for (int y = 0; y < kH; ++y) ASSERT_EQ(std::memcmp(a.y + y * a.y_stride, b.y + y * b.y_stride, kW), 0) << "row " << y;
    for (int y = 0; y < kH / 2; ++y) {
        ASSERT_EQ(std::memcmp(a.u + y * a.uv_stride, b.u + y * b.uv_stride, kW / 2), 0) << "u row " << y;
        ASSERT_EQ(std::memcmp(a.v + y * a.uv_stride, b.v + y * b.uv_stride, kW / 2), 0) << "v row " << y;
    }
}

}  // namespace
}  // namespace stickslip::report
