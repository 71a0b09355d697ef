// Frame layouts and layers as data: validation, fixed scales, no overlapping or clipped text
// (no GL).
#include "render/frame.hpp"
#include "render/legibility.hpp"

#include <gtest/gtest.h>

#include "clean_text.hpp"
#include "synthetic_trace.hpp"

namespace stickslip::render {
namespace {

struct Fixture {
    Scenario sc = test::synthetic_scenario(30.0);
    std::vector<RunResult> runs = test::synthetic_quad(sc);
    View single() const { return {&sc, {&runs[0]}, Layout::Single}; }
    View quad() const { return {&sc, {&runs[0], &runs[1], &runs[2], &runs[3]}, Layout::Quad}; }
    /// `n` tiles, the four runs repeated (the layout does not care which controller a run is).
    View quad(int n) const {
        View v{&sc, {}, Layout::Quad};
        for (int i = 0; i < n; ++i) v.runs.push_back(&runs[static_cast<std::size_t>(i) % runs.size()]);
        return v;
    }
};

TEST(FrameView, RejectsViewsItCannotDraw) {
    Fixture f;
    EXPECT_THROW(validate_view({nullptr, {&f.runs[0]}, Layout::Single}), InvalidView);
    EXPECT_THROW(validate_view({&f.sc, {}, Layout::Single}), InvalidView);
    EXPECT_THROW(validate_view({&f.sc, {&f.runs[0], &f.runs[1]}, Layout::Single}), InvalidView);
    EXPECT_THROW(validate_view({&f.sc, {nullptr}, Layout::Single}), InvalidView);
    std::vector<const RunResult*> nine(9, &f.runs[0]);
    try {
        validate_view({&f.sc, nine, Layout::Quad});
        ADD_FAILURE() << "nine runs accepted";
    } catch (const InvalidView& e) {
        EXPECT_NE(std::string(e.what()).find("1 to 8 runs, got 9"), std::string::npos) << e.what();
    }
    EXPECT_THROW(validate_view({&f.sc, {}, Layout::Quad}), InvalidView);
    RunResult empty;
    EXPECT_THROW(validate_view({&f.sc, {&empty}, Layout::Single}), InvalidView);
    RunResult ragged = f.runs[0];
    ragged.trace.T_m.pop_back();
    EXPECT_THROW(validate_view({&f.sc, {&ragged}, Layout::Single}), InvalidView);
    EXPECT_NO_THROW(validate_view(f.single()));
    EXPECT_NO_THROW(validate_view(f.quad()));
    for (int n : {1, 5, 8}) EXPECT_NO_THROW(validate_view(f.quad(n))) << n;
}

TEST(FrameScales, FixedRoundAxesCoveringEveryRun) {
    Fixture f;
    const FrameScales s = frame_scales(f.quad());
    EXPECT_DOUBLE_EQ(s.time.range.min, 0.0);
    EXPECT_DOUBLE_EQ(s.time.range.max, 30.0);
    for (const RunResult& r : f.runs) {
        for (double w : r.trace.omega_b) {
            EXPECT_GE(w, s.speed.range.min);
            EXPECT_LE(w, s.speed.range.max);
        }
    }
    // The torque axis covers every sample but a quad view's rarest peaks, which the plots clip
    // and mark: at most the 0.2 % tail at each end.
    std::size_t outside = 0, total = 0;
    for (const RunResult& r : f.runs)
        for (const auto* v : {&r.trace.T_m, &r.trace.T_f})
            for (double t : *v) {
                ++total;
                outside += t < s.torque.range.min || t > s.torque.range.max;
            }
    EXPECT_TRUE(s.torque_clipped || outside == 0);
    EXPECT_LE(outside, 2 * (total / 500 + 1));
    const FrameScales single = frame_scales(f.single());
    EXPECT_FALSE(single.torque_clipped);
    for (double t : f.runs[0].trace.T_m) {
        EXPECT_GE(t, single.torque.range.min);
        EXPECT_LE(t, single.torque.range.max);
    }
    EXPECT_STREQ(s.torque_unit, "kN m");
    EXPECT_DOUBLE_EQ(s.torque_scale, 1000.0);
    // Round limits: whole multiples of the step.
    EXPECT_NEAR(std::remainder(s.speed.range.max, s.speed.range.step), 0.0, 1e-9);
}

using testing::expect_clean_text;

// Layout, tiles (quad), width, height.
class FrameText : public ::testing::TestWithParam<std::tuple<Layout, int, int, int>> {};

TEST_P(FrameText, NoOverlapsAndNothingOutside) {
    Fixture f;
    const auto [layout, tiles, w, h] = GetParam();
    const View view = layout == Layout::Single ? f.single() : f.quad(tiles);
    Canvas c{float(w), float(h)};
    FramePlan plan = plan_frame(c, view);
    // The longest titles the registry may give (the lead's new controllers' names).
    if (layout == Layout::Quad)
        for (std::size_t i = 0; i < plan.run_titles.size(); i += 2) plan.run_titles[i] = "Soft-torque PID";
    draw_static_layer(c, view, plan);
    draw_dynamic_layer(c, view, plan, 1400);
    expect_clean_text(c);
    // Legible: no text under 14 px at 720 lines, none under 4.5:1 against what it is on.
    for (const std::string& problem : legibility_problems(c.list(), float(h))) ADD_FAILURE() << problem;
    ASSERT_EQ(plan.layout.tiles.size(), view.runs.size());
    // Scenes and plots sit inside their cards; cards inside the frame, apart.
    for (std::size_t i = 0; i < plan.layout.tiles.size(); ++i) {
        const TileLayout& t = plan.layout.tiles[i];
        EXPECT_TRUE(t.card.contains(t.scene));
        EXPECT_TRUE(c.bounds().contains(t.card));
        EXPECT_TRUE(c.bounds().contains(t.speed_plot));
        EXPECT_TRUE(c.bounds().contains(t.torque_plot));
        EXPECT_FALSE(t.speed_plot.intersects(t.torque_plot.inset(1)));
        if (layout == Layout::Single) continue;
        EXPECT_TRUE(t.card.contains(t.speed_plot));
        EXPECT_TRUE(t.card.contains(t.torque_plot));
        EXPECT_FALSE(t.scene.intersects(t.speed_plot));
        for (std::size_t j = i + 1; j < plan.layout.tiles.size(); ++j) EXPECT_FALSE(t.card.intersects(plan.layout.tiles[j].card));
    }
}

INSTANTIATE_TEST_SUITE_P(Layouts, FrameText,
                         ::testing::Values(std::make_tuple(Layout::Single, 1, 1280, 720),
                                           std::make_tuple(Layout::Quad, 4, 1280, 720),
                                           std::make_tuple(Layout::Single, 1, 1920, 1080),
                                           std::make_tuple(Layout::Quad, 4, 1920, 1080),
                                           std::make_tuple(Layout::Quad, 5, 1280, 720),
                                           std::make_tuple(Layout::Quad, 7, 1280, 720),
                                           std::make_tuple(Layout::Quad, 8, 1280, 720),
                                           std::make_tuple(Layout::Quad, 7, 1920, 1080),
                                           std::make_tuple(Layout::Quad, 8, 1920, 1080),
                                           std::make_tuple(Layout::Quad, 8, 640, 360)));

// A lesson's view keeps its caption band empty: every card ends above it, and what it draws
// still fits without overlaps.
TEST_P(FrameText, TheCaptionBandIsLeftEmpty) {
    Fixture f;
    const auto [layout, tiles, w, h] = GetParam();
    View view = layout == Layout::Single ? f.single() : f.quad(tiles);
    view.caption_band = 84;
    Canvas c{float(w), float(h)};
    const FramePlan plan = plan_frame(c, view);
    const Rect band = plan.layout.caption_band;
    EXPECT_NEAR(band.h, std::round(84 * plan.layout.unit), 0.5);
    EXPECT_EQ(band.bottom(), float(h));
    for (const TileLayout& t : plan.layout.tiles) EXPECT_LE(t.card.bottom(), band.y) << "a card reaches into the band";
    draw_static_layer(c, view, plan);
    draw_dynamic_layer(c, view, plan, 1400);
    expect_clean_text(c);
    for (const auto& t : c.list().texts) EXPECT_FALSE(t.bounds.intersects(band)) << "'" << t.text << "' is in the band";
}

// Up to four: the 2 x 2 grid; five to eight: 4 x 2, filled row by row, the same outer
// margins (the legend strip's), every tile the same size to a pixel.
TEST(FrameLayout, FiveToEightRunsInFourColumnsOfTwoRows) {
    for (auto [w, h] : {std::pair{1280.0f, 720.0f}, {1920.0f, 1080.0f}, {640.0f, 360.0f}}) {
        const FrameLayout four = frame_layout(Layout::Quad, w, h, 4);
        EXPECT_EQ(four.tiles[1].card.y, four.tiles[0].card.y);
        EXPECT_GT(four.tiles[2].card.y, four.tiles[0].card.y);
        for (int n = 5; n <= 8; ++n) {
            const FrameLayout L = frame_layout(Layout::Quad, w, h, n);
            ASSERT_EQ(L.tiles.size(), static_cast<std::size_t>(n));
            for (int i = 0; i < n; ++i) {
                const Rect& card = L.tiles[static_cast<std::size_t>(i)].card;
                EXPECT_EQ(card.y, four.tiles[i < 4 ? 0 : 2].card.y) << n << " tiles, tile " << i;
                EXPECT_EQ(card.h, four.tiles[0].card.h);
                EXPECT_NEAR(card.w, L.tiles[0].card.w, 1.0f);
                if (i % 4) {
                    EXPECT_GT(card.x, L.tiles[static_cast<std::size_t>(i - 1)].card.right());
                }
            }
            EXPECT_EQ(L.tiles[0].card.x, four.tiles[0].card.x);
            EXPECT_EQ(L.tiles[3].card.right(), L.legend.right());  // the 2 x 2 may end a pixel short
            EXPECT_LT(L.title_size, four.title_size);
        }
    }
    const FrameLayout nine = frame_layout(Layout::Quad, 1280, 720, 9);
    EXPECT_EQ(nine.tiles.size(), static_cast<std::size_t>(kMaxQuadRuns));
}

// The 4 x 2 plots are narrow: about three time intervals instead of six.
TEST(FrameLayout, NarrowPlotsThinTheTimeTicks) {
    Fixture f;
    Canvas c(1280, 720);
    const FramePlan four = plan_frame(c, f.quad(4));
    const FramePlan eight = plan_frame(c, f.quad(8));
    EXPECT_EQ(four.torque_plots[0].x_axis().range.ticks.size(), 7u);   // 0, 5, .. 30 s
    EXPECT_EQ(eight.torque_plots[0].x_axis().range.ticks.size(), 4u);  // 0, 10, 20, 30 s
    EXPECT_DOUBLE_EQ(eight.torque_plots[0].x_axis().range.max, 30.0);
}

TEST(FrameLayers, DynamicLayerAllocatesNothingOnceWarm) {
    Fixture f;
    const View view = f.quad();
    Canvas c(1280, 720);
    c.set_record_text(false);
    const FramePlan plan = plan_frame(c, view);
    for (std::size_t k : {100u, 2000u}) {
        c.clear();
        draw_dynamic_layer(c, view, plan, k);
    }
    const std::size_t vcap = c.list().vertices.capacity(), icap = c.list().indices.capacity();
    const std::size_t before = c.list().vertices.size();
    for (std::size_t k = 0; k < 3000; k += 97) {
        c.clear();
        draw_dynamic_layer(c, view, plan, k);
        EXPECT_LE(c.list().vertices.size(), vcap);
    }
    EXPECT_EQ(c.list().vertices.capacity(), vcap);
    EXPECT_EQ(c.list().indices.capacity(), icap);
    EXPECT_GT(before, 0u);
}

TEST(FrameLayers, ControllerNames) {
    EXPECT_STREQ(controller_display_name(ControllerKind::TfSmcPid), "TF-SMC-PID");
    EXPECT_STREQ(controller_display_name(ControllerKind::OpenLoop), "Open loop");
}

}  // namespace
}  // namespace stickslip::render
