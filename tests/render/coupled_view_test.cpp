// The views of a bit that cuts rock (docs/model.md §12): the bit lifts off the rock by the gap the
// trace records (exaggerated as the frame says), the OFF BOTTOM badge, the weight-on-bit and ROP
// plots on the speeds' time axis, and golden images of the single and the string view.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "clean_text.hpp"
#include "golden_util.hpp"
#include "render/frame.hpp"
#include "render/frame_renderer.hpp"
#include "render/image_compare.hpp"
#include "synthetic_coupled.hpp"

namespace stickslip::render {
namespace {

using testing::expect_clean_text;

struct CoupledFixture {
    Scenario lumped = test::with_synthetic_bit(test::synthetic_scenario(30.0));
    Scenario string = test::with_synthetic_bit(test::synthetic_string_scenario(30.0));
    std::vector<RunResult> runs, string_runs;
    CoupledFixture() {
        for (ControllerKind k : {ControllerKind::Pid, ControllerKind::Smc, ControllerKind::TfSmc, ControllerKind::TfSmcPid}) {
            runs.push_back(test::synthetic_run(lumped, k));
            test::add_synthetic_axial(runs.back(), lumped);
        }
        string_runs.push_back(test::synthetic_string_run(string, ControllerKind::Pid));
        test::add_synthetic_axial(string_runs.back(), string);
    }
    View single() const { return {&lumped, {&runs[0]}, Layout::Single}; }
    View string_single() const { return {&string, {&string_runs[0]}, Layout::Single}; }
    View tiles(Layout layout, std::size_t n) const {
        View v{&lumped, {}, layout};
        for (std::size_t i = 0; i < n; ++i) v.runs.push_back(&runs[i % runs.size()]);
        return v;
    }
};

const CoupledFixture& coupled_fixture() {
    static const CoupledFixture f;
    return f;
}

// The first sample after `from_s` with the bit off bottom by at least `gap_m` (or on bottom).
std::size_t first_bit_sample(const Trace& t, double from_s, bool off, double gap_m = 0.0) {
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t.t_s[i] >= from_s && (t.off_bottom[i] != 0.0) == off && (!off || t.h_b[i] >= gap_m)) return i;
    return t.size();
}

std::vector<std::string> coupled_texts(const Canvas& c) {
    std::vector<std::string> out;
    for (const auto& run : c.list().texts) out.push_back(run.text);
    return out;
}

bool draws_text(const Canvas& c, const std::string& part) {
    const auto texts = coupled_texts(c);
    return std::any_of(texts.begin(), texts.end(), [&](const std::string& s) { return s.find(part) != std::string::npos; });
}

TEST(CoupledView, TheSceneDrawsTheGapTheTraceRecordsExaggeratedAsTheFrameSays) {
    const CoupledFixture& f = coupled_fixture();
    const View view = f.single();
    Canvas c(1280, 720);
    const FramePlan plan = plan_frame(c, view);
    ASSERT_TRUE(plan.axial.coupled);
    const Trace& t = f.runs[0].trace;
    const double scale = plan.axial.exaggeration * plan.axial.units_per_m;
    int off = 0, on = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
        const SceneAxial a = scene_axial(plan.axial, 0, k);
        if (a.bit_lift >= kMaxAxialLift || a.rock_lift >= kMaxAxialLift) continue;
        // The drawn gap: the bit's lift less the rock's under it.
        const double gap = a.bit_lift - a.rock_lift;
        if (t.off_bottom[k] != 0.0) {
            ++off;
            EXPECT_NEAR(gap, scale * t.h_b[k], 1e-4) << t.t_s[k];
            EXPECT_GT(gap, 0.0) << t.t_s[k];
        } else {
            ++on;
            EXPECT_LE(gap, 0.0) << "on bottom, the bit sits in its cut: " << t.t_s[k];
        }
        EXPECT_GE(a.bit_lift, 0.0f);
    }
    EXPECT_GT(off, 100);
    EXPECT_GT(on, 100);
    // The exaggeration is the largest step that keeps the highest lift after the first cut in room.
    EXPECT_GE(plan.axial.exaggeration, 2.0);
    // The frame says it, under the rig.
    draw_static_layer(c, view, plan);
    EXPECT_TRUE(draws_text(c, "axial motion drawn " + exaggeration_text(plan.axial.exaggeration))) << ::testing::PrintToString(coupled_texts(c));
}

TEST(CoupledView, BadgeSaysOffBottomAndTheLabelsTheGap) {
    const CoupledFixture& f = coupled_fixture();
    const View view = f.single();
    Canvas c(1280, 720);
    const FramePlan plan = plan_frame(c, view);
    const Trace& t = f.runs[0].trace;
    const std::size_t off = first_bit_sample(t, 12.0, true, 0.003), on = first_bit_sample(t, 12.0, false);
    ASSERT_LT(off, t.size());
    ASSERT_LT(on, t.size());
    draw_dynamic_layer(c, view, plan, off);
    EXPECT_TRUE(draws_text(c, "OFF BOTTOM"));
    EXPECT_TRUE(draws_text(c, "gap "));
    expect_clean_text(c);
    Canvas d(1280, 720);
    draw_dynamic_layer(d, view, plan, on);
    EXPECT_FALSE(draws_text(d, "OFF BOTTOM"));
    EXPECT_FALSE(draws_text(d, "gap "));
    // On the rock: the shared rule's state (sim/bit_state.hpp), here drilling or in a cycle.
    const BitState state = plan.bit_states[0][on];
    EXPECT_NE(state, BitState::OffBottom);
    EXPECT_TRUE(draws_text(d, bit_state_label(state))) << bit_state_label(state);
}

TEST(CoupledView, SaysTorqueOnBitAndTheAxialLoad) {
    const CoupledFixture& f = coupled_fixture();
    for (const View& view : {f.single(), f.tiles(Layout::Quad, 4)}) {
        Canvas c(1280, 720);
        const FramePlan plan = plan_frame(c, view);
        draw_static_layer(c, view, plan);
        EXPECT_FALSE(draws_text(c, "friction"));
        EXPECT_TRUE(draws_text(c, "T_b"));
        // W_0 of the lumped plant, not the friction law's W_ob.
        EXPECT_NE(plan.subtitle.find("W_{0} 100 kN"), std::string::npos) << plan.subtitle;
        EXPECT_EQ(plan.subtitle.find("weight on bit"), std::string::npos) << plan.subtitle;
        EXPECT_TRUE(plan.subtitle_subscripts);
    }
    // The friction law keeps its words.
    const Scenario karnopp = test::synthetic_scenario(10.0);
    const RunResult run = test::synthetic_run(karnopp, ControllerKind::Pid);
    const View view{&karnopp, {&run}, Layout::Single};
    Canvas c(1280, 720);
    const FramePlan plan = plan_frame(c, view);
    draw_static_layer(c, view, plan);
    EXPECT_FALSE(plan.axial.coupled);
    EXPECT_TRUE(plan.wob_plots.empty());
    EXPECT_TRUE(draws_text(c, "Bit friction torque T_f"));
    EXPECT_NE(plan.subtitle.find("weight on bit"), std::string::npos);
}

// Layout, runs, width, height, string plant.
class CoupledLayout : public ::testing::TestWithParam<std::tuple<Layout, int, int, int, bool>> {};

TEST_P(CoupledLayout, BitPlotsUnderTheTorquesOnOneTimeAxisNoTextOverlaps) {
    const CoupledFixture& f = coupled_fixture();
    const auto [layout, n, w, h, string] = GetParam();
    const View view = layout == Layout::Single ? (string ? f.string_single() : f.single()) : f.tiles(layout, std::size_t(n));
    Canvas c{float(w), float(h)};
    const FramePlan plan = plan_frame(c, view);
    draw_static_layer(c, view, plan);
    draw_dynamic_layer(c, view, plan, first_bit_sample(view.runs[0]->trace, 12.0, true, 0.003));
    expect_clean_text(c);
    ASSERT_EQ(plan.wob_plots.size(), view.runs.size());
    EXPECT_EQ(plan.rop_plots.size(), layout == Layout::Single ? 1u : 0u);
    for (std::size_t i = 0; i < view.runs.size(); ++i) {
        const TileLayout& t = plan.layout.tiles[i];
        std::vector<const Plot*> column = {&plan.speed_plots[i], &plan.torque_plots[i], &plan.wob_plots[i]};
        if (layout == Layout::Single) {
            column.push_back(&plan.rop_plots[0]);
            if (string) column.push_back(&plan.depth_plots[0]);
            for (const Rect* card : {&t.speed_card, &t.torque_card, &t.bit_card}) EXPECT_TRUE(c.bounds().contains(*card));
            EXPECT_TRUE(t.bit_card.contains(t.wob_plot));
            EXPECT_TRUE(t.bit_card.contains(t.rop_plot));
            EXPECT_GE(t.bit_card.y, t.torque_card.bottom());
        } else {
            EXPECT_TRUE(t.card.contains(t.wob_plot));
        }
        // Stacked top to bottom on one time axis: the same data columns.
        for (std::size_t j = 1; j < column.size(); ++j) {
            EXPECT_GE(column[j]->frame().y, column[j - 1]->frame().bottom() - 0.5f) << j;
            EXPECT_FLOAT_EQ(column[j]->area().x, column[0]->area().x) << j;
            EXPECT_FLOAT_EQ(column[j]->area().w, column[0]->area().w) << j;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Layouts, CoupledLayout,
                         ::testing::Values(std::make_tuple(Layout::Single, 1, 1280, 720, false),
                                           std::make_tuple(Layout::Single, 1, 1920, 1080, false),
                                           std::make_tuple(Layout::Single, 1, 640, 360, false),
                                           std::make_tuple(Layout::Single, 1, 1280, 720, true),
                                           std::make_tuple(Layout::Single, 1, 640, 360, true),
                                           std::make_tuple(Layout::Compare, 2, 1280, 720, false),
                                           std::make_tuple(Layout::Quad, 4, 1280, 720, false),
                                           std::make_tuple(Layout::Quad, 7, 1280, 720, false),
                                           std::make_tuple(Layout::Quad, 8, 1920, 1080, false)));

FrameRenderer& coupled_renderer() {
    static FrameRenderer renderer(1280, 720);
    return renderer;
}

// A bounce at 12 s or after, the bit at least 6 mm off the rock.
TEST(Golden, CoupledSingleView) {
    const CoupledFixture& f = coupled_fixture();
    const View view = f.single();
    const std::size_t k = first_bit_sample(f.runs[0].trace, 12.0, true, 0.006);
    test::expect_golden("coupled_single", downsample(coupled_renderer().render(view, int(k)), 2));
}

TEST(Golden, CoupledStringView) {
    const CoupledFixture& f = coupled_fixture();
    const View view = f.string_single();
    const std::size_t k = first_bit_sample(f.string_runs[0].trace, 12.0, true, 0.006);
    test::expect_golden("coupled_string", downsample(coupled_renderer().render(view, int(k)), 2));
}

}  // namespace
}  // namespace stickslip::render
