// Frame layouts and layers as data: validation, fixed scales, no overlapping or clipped text
// (no GL).
#include "render/frame.hpp"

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
};

TEST(FrameView, RejectsViewsItCannotDraw) {
    Fixture f;
    EXPECT_THROW(validate_view({nullptr, {&f.runs[0]}, Layout::Single}), InvalidView);
    EXPECT_THROW(validate_view({&f.sc, {}, Layout::Single}), InvalidView);
    EXPECT_THROW(validate_view({&f.sc, {&f.runs[0], &f.runs[1]}, Layout::Single}), InvalidView);
    EXPECT_THROW(validate_view({&f.sc, {nullptr}, Layout::Single}), InvalidView);
    std::vector<const RunResult*> five(5, &f.runs[0]);
    EXPECT_THROW(validate_view({&f.sc, five, Layout::Quad}), InvalidView);
    RunResult empty;
    EXPECT_THROW(validate_view({&f.sc, {&empty}, Layout::Single}), InvalidView);
    RunResult ragged = f.runs[0];
    ragged.trace.T_m.pop_back();
    EXPECT_THROW(validate_view({&f.sc, {&ragged}, Layout::Single}), InvalidView);
    EXPECT_NO_THROW(validate_view(f.single()));
    EXPECT_NO_THROW(validate_view(f.quad()));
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
        for (double t : r.trace.T_m) {
            EXPECT_GE(t, s.torque.range.min);
            EXPECT_LE(t, s.torque.range.max);
        }
    }
    EXPECT_STREQ(s.torque_unit, "kN m");
    EXPECT_DOUBLE_EQ(s.torque_scale, 1000.0);
    // Round limits: whole multiples of the step.
    EXPECT_NEAR(std::remainder(s.speed.range.max, s.speed.range.step), 0.0, 1e-9);
}

using testing::expect_clean_text;

class FrameText : public ::testing::TestWithParam<std::tuple<Layout, int, int>> {};

TEST_P(FrameText, NoOverlapsAndNothingOutside) {
    Fixture f;
    const auto [layout, w, h] = GetParam();
    const View view = layout == Layout::Single ? f.single() : f.quad();
    Canvas c{float(w), float(h)};
    const FramePlan plan = plan_frame(c, view);
    draw_static_layer(c, view, plan);
    draw_dynamic_layer(c, view, plan, 1400);
    expect_clean_text(c);
    // Scenes sit inside their cards; plots inside the frame.
    for (const TileLayout& t : plan.layout.tiles) {
        EXPECT_TRUE(t.card.contains(t.scene));
        EXPECT_TRUE(c.bounds().contains(t.speed_plot));
        EXPECT_TRUE(c.bounds().contains(t.torque_plot));
        EXPECT_FALSE(t.speed_plot.intersects(t.torque_plot.inset(1)));
    }
}

INSTANTIATE_TEST_SUITE_P(Layouts, FrameText,
                         ::testing::Values(std::make_tuple(Layout::Single, 1280, 720),
                                           std::make_tuple(Layout::Quad, 1280, 720),
                                           std::make_tuple(Layout::Single, 1920, 1080),
                                           std::make_tuple(Layout::Quad, 1920, 1080)));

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
