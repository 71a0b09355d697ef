// The report's video view: how many runs it shows and the title chips it paints per tile (no GL).
#include "report/video_view.hpp"

#include <gtest/gtest.h>

#include "../render/synthetic_trace.hpp"
#include "render/frame.hpp"
#include "report/theme.hpp"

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

// Each tile's title gets an underline in its controller's colour, inside its card and above
// its plots, whatever the grid (2 x 2 or 4 x 2).
TEST(VideoView, TitleChipsUnderEveryTileTitle) {
    for (const std::size_t n : {4u, 7u}) {
        const Runs r(n);
        const VideoView v(VideoSettings{}, r.runs);
        constexpr int kW = 1280, kH = 720;
        std::vector<std::uint8_t> rgb(std::size_t(kW) * kH * 3, 255);
        draw_title_chips(v.view(), kW, kH, rgb.data());
        const render::FrameLayout L = render::frame_layout(render::Layout::Quad, kW, kH, static_cast<int>(n));
        ASSERT_EQ(L.tiles.size(), n);
        std::size_t painted = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                const std::uint8_t* p = &rgb[(std::size_t(y) * kW + x) * 3];
                if (p[0] == 255 && p[1] == 255 && p[2] == 255) continue;
                ++painted;
                const auto in = [&](const render::TileLayout& t) {
                    return x >= t.card.x && x < t.card.right() && y >= t.card.y && y < t.speed_plot.y;
                };
                EXPECT_TRUE(std::any_of(L.tiles.begin(), L.tiles.end(), in)) << "chip pixel at " << x << ", " << y;
            }
        EXPECT_GT(painted, 0u);
        for (std::size_t i = 0; i < n; ++i) {
            const render::TileLayout& t = L.tiles[i];
            const int x = static_cast<int>(t.title_at.x) + 2, y = static_cast<int>(std::round(t.title_at.y + 4 * L.unit));
            const std::uint8_t* p = &rgb[(std::size_t(y) * kW + x) * 3];
            const render::Color c = controller_color(r.runs.runs[i].controller);
            EXPECT_EQ(p[0], c.r) << "tile " << i;
            EXPECT_EQ(p[1], c.g) << "tile " << i;
            EXPECT_EQ(p[2], c.b) << "tile " << i;
        }
    }
}

}  // namespace
}  // namespace stickslip::report
