// FrameRenderer end to end on the environment's GL back end: size checks, determinism, caching, errors.
#include "render/frame_renderer.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <optional>

#include "synthetic_trace.hpp"

namespace stickslip::render {
namespace {

TEST(FrameRenderer, RefusesBadSizesBeforeAnyWork) {
    for (auto [w, h] : {std::pair{1281, 720}, {1280, 719}, {32, 32}, {0, 720}, {-2, 4}, {10000, 720}, {1280, 9000}}) {
        EXPECT_THROW(FrameRenderer(w, h), InvalidFrameSize) << w << "x" << h;
        EXPECT_THROW(check_frame_size(w, h), InputError);
    }
    EXPECT_NO_THROW(check_frame_size(1920, 1080));
}

TEST(FrameRenderer, DeterministicAndIndependentOfHistory) {
    const Scenario sc = test::synthetic_scenario(20.0);
    const std::vector<RunResult> runs = test::synthetic_quad(sc);
    const View single{&sc, {&runs[0]}, Layout::Single};
    const View quad{&sc, {&runs[0], &runs[1], &runs[2], &runs[3]}, Layout::Quad};
    FrameRenderer a(640, 360);
    const Image first = a.render(single, 900);
    // Other frames and another view in between, then the same frame again.
    a.render(single, 10);
    a.render(quad, 1500);
    a.render(single, 1999);
    EXPECT_TRUE(a.render(single, 900) == first);
    FrameRenderer b(640, 360);
    EXPECT_TRUE(b.render(single, 900) == first);
    EXPECT_TRUE(b.render(quad, 1500) == a.render(quad, 1500));
    // A later frame differs (the plots grew, the rig turned).
    EXPECT_FALSE(a.render(single, 950) == first);
}

TEST(FrameRenderer, RendersIntoCallerBuffers) {
    const Scenario sc = test::synthetic_scenario(5.0);
    const RunResult run = test::synthetic_run(sc, ControllerKind::Pid);
    const View view{&sc, {&run}, Layout::Single};
    FrameRenderer r(320, 180);
    std::vector<std::uint8_t> rgb(320 * 180 * 3, 7);
    r.render_rgb(view, 100, rgb.data());
    EXPECT_EQ(rgb, r.render(view, 100).rgb);
    Image reused;
    r.render(view, 200, reused);
    EXPECT_EQ(reused.width, 320);
    EXPECT_EQ(reused.rgb.size(), 320u * 180u * 3u);
}

TEST(FrameRenderer, BandsAreTheFramesRowsTopDown) {
    const Scenario sc = test::synthetic_scenario(5.0);
    const RunResult run = test::synthetic_run(sc, ControllerKind::Pid);
    const View view{&sc, {&run}, Layout::Single};
    // 180 rows: five full bands of 32 and a last one of 20.
    FrameRenderer r(320, 180);
    const Image expected = r.render(view, 100);
    Image banded(320, 180);
    int next_row = 0;
    r.render_rows(view, 100, [&](const PixelRows& band) {
        EXPECT_EQ(band.first_row, next_row);
        EXPECT_EQ(band.width, 320);
        EXPECT_EQ(band.rows % 2, 0);
        for (int y = 0; y < band.rows; ++y)
            for (int x = 0; x < band.width; ++x)
                for (int c = 0; c < 3; ++c)
                    banded.pixel(x, band.first_row + y)[c] = band.pixels[y * band.stride + 4 * x + c];
        next_row += band.rows;
    });
    EXPECT_EQ(next_row, 180);
    EXPECT_TRUE(banded == expected);
}

/// A frame handed over band by band, as an image.
Image from_bands(int w, int h, const std::function<void(const RowSink&)>& read) {
    Image img(w, h);
    int next_row = 0;
    read([&](const PixelRows& band) {
        EXPECT_EQ(band.first_row, next_row);
        for (int y = 0; y < band.rows; ++y)
            for (int x = 0; x < band.width; ++x)
                for (int c = 0; c < 3; ++c) img.pixel(x, band.first_row + y)[c] = band.pixels[y * band.stride + 4 * x + c];
        next_row += band.rows;
    });
    EXPECT_EQ(next_row, h);
    return img;
}

TEST(FrameRenderer, FramesReadAheadAreTheFramesOfRenderRows) {
    const Scenario sc = test::synthetic_scenario(10.0);
    const std::vector<RunResult> runs = test::synthetic_quad(sc);
    const View single{&sc, {&runs[0]}, Layout::Single};
    const View quad{&sc, {&runs[0], &runs[1], &runs[2], &runs[3]}, Layout::Quad};
    FrameRenderer ahead(320, 180), plain(320, 180);
    ahead.set_read_back(FrameRenderer::ReadBack::Ring);  // llvmpipe would read at once
    // A video's order (each call queues the next), then calls that break it: a sample other
    // than the one queued, another view, a page in between, and no next frame at the end.
    const std::vector<std::pair<const View*, int>> calls = {
        {&single, 0}, {&single, 30}, {&single, 60}, {&single, 600}, {&quad, 90}, {&quad, 120}, {&single, 150}, {&single, 180}};
    for (std::size_t i = 0; i < calls.size(); ++i) {
        const auto [view, sample] = calls[i];
        // What the next call asks for, except at 60 (600 comes instead) and at the end; at 600
        // the next is the quad view's (the ring holds the single view's: dropped).
        std::optional<int> next;
        if (i + 1 < calls.size() && sample != 60) next = calls[i + 1].second;
        if (sample == 150) {  // a page in between
            plain.render(Canvas(320, 180));
            ahead.render(Canvas(320, 180));
        }
        const Image got = from_bands(320, 180, [&](const RowSink& s) { ahead.render_rows_ahead(*view, sample, next, s); });
        const Image want = from_bands(320, 180, [&](const RowSink& s) { plain.render_rows(*view, sample, s); });
        EXPECT_TRUE(got == want) << "call " << i << " (sample " << sample << ")";
    }
}

TEST(FrameRenderer, ErrorsAreClear) {
    const Scenario sc = test::synthetic_scenario(2.0);
    const RunResult run = test::synthetic_run(sc, ControllerKind::Pid);
    FrameRenderer r(320, 180);
    const View view{&sc, {&run}, Layout::Single};
    EXPECT_THROW(r.render(view, -1), std::out_of_range);
    EXPECT_THROW(r.render(view, static_cast<int>(run.trace.size())), std::out_of_range);
    EXPECT_THROW(r.render(View{&sc, {}, Layout::Single}, 0), InvalidView);
    Canvas wrong(640, 360);
    EXPECT_THROW(r.render(wrong), std::invalid_argument);
    // "EGL surfaceless: llvmpipe (...), 4.5 (Core Profile) Mesa ..." or "OSMesa: ...".
    EXPECT_EQ(r.gl_description().rfind(r.gl_info().backend + ": " + r.gl_info().renderer, 0), 0u) << r.gl_description();
}

TEST(FrameRenderer, PagesFromACanvas) {
    FrameRenderer r(64, 64);
    Canvas c(64, 64);
    c.fill_rect({0, 0, 32, 64}, Color::hex(0xFF0000));
    const Image img = r.render(c);
    const std::uint8_t* left = img.pixel(10, 10);
    const std::uint8_t* right = img.pixel(50, 10);
    EXPECT_EQ(left[0], 255);
    EXPECT_EQ(left[1], 0);
    EXPECT_EQ(right[0], 255);
    EXPECT_EQ(right[1], 255);  // cleared to white
    // Crisp edge: pixel 31 is fully red, 32 fully white.
    EXPECT_EQ(img.pixel(31, 5)[1], 0);
    EXPECT_EQ(img.pixel(32, 5)[1], 255);
    // Top row first: a rect at the top appears at the top.
    Canvas top(64, 64);
    top.fill_rect({0, 0, 64, 8}, Color::hex(0x0000FF));
    const Image t = r.render(top);
    EXPECT_EQ(t.pixel(5, 2)[2], 255);
    EXPECT_EQ(t.pixel(5, 2)[0], 0);
    EXPECT_EQ(t.pixel(5, 60)[0], 255);
}

}  // namespace
}  // namespace stickslip::render
