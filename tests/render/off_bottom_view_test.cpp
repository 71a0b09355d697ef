// The friction law's views (no bit that cuts rock): the weight on bit shown with its unit at
// every frame, in the single view's readouts and the tiles' headers, and the rig's bit off the
// rock while no weight is on it, landing when it tags bottom (no GL: the display list).
#include "render/frame.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "synthetic_trace.hpp"

namespace stickslip::render {
namespace {

// Off bottom until it tags bottom at 10 s, then 100 kN by 20 s.
struct TaggingRun {
    Scenario sc = [] {
        Scenario s = test::synthetic_scenario(30.0);
        s.W_ob_schedule = Schedule({{0.0, 0.0}, {10.0, 0.0}, {20.0, 100000.0}});
        return s;
    }();
    std::vector<RunResult> runs = test::synthetic_quad(sc);
    View view(Layout layout) const {
        if (layout == Layout::Single) return {&sc, {&runs[0]}, layout};
        if (layout == Layout::Compare) return {&sc, {&runs[0], &runs[1]}, layout};
        return {&sc, {&runs[0], &runs[1], &runs[2], &runs[3]}, layout};
    }
};

std::size_t friction_sample(double t_s) { return static_cast<std::size_t>(t_s * 100.0); }  // synthetic_scenario: 100 Hz

std::vector<std::string> friction_texts(const Canvas& c) {
    std::vector<std::string> out;
    for (const DrawList::TextRun& t : c.list().texts) out.push_back(t.text);
    return out;
}

bool has_text(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

// The single view: a readout "Weight on bit W_ob" whose value is W_ob(t) in kN, followed by "kN".
TEST(FrictionLawView, TheSingleViewReadsTheWeightOnBitAtEachFrame) {
    TaggingRun f;
    const View view = f.view(Layout::Single);
    Canvas c(1280, 720);
    const FramePlan plan = plan_frame(c, view);
    draw_static_layer(c, view, plan);
    EXPECT_TRUE(has_text(friction_texts(c), "Weight on bit W_ob"));
    for (auto [t, value] : {std::pair{5.0, "0.0"}, {15.0, "50.0"}, {25.0, "100.0"}}) {
        c.clear();
        draw_dynamic_layer(c, view, plan, friction_sample(t));
        const std::vector<std::string> v = friction_texts(c);
        const auto it = std::find(v.begin(), v.end(), value);
        ASSERT_NE(it, v.end()) << "no readout " << value << " at " << t << " s";
        ASSERT_NE(it + 1, v.end());
        EXPECT_EQ(*(it + 1), "kN") << "at " << t << " s";
    }
}

// Compare and quad tiles: "W_ob 50 kN" in each header, clear of the badge at its widest.
TEST(FrictionLawView, EveryTileReadsTheWeightOnBitBesideItsBadge) {
    TaggingRun f;
    for (Layout layout : {Layout::Compare, Layout::Quad}) {
        const View view = f.view(layout);
        Canvas c(1280, 720);
        FramePlan plan = plan_frame(c, view);
        // The widest badge: OFF BOTTOM in every tile.
        for (auto& states : plan.bit_states) std::fill(states.begin(), states.end(), BitState::OffBottom);
        draw_dynamic_layer(c, view, plan, friction_sample(15.0));
        const std::vector<std::string> v = friction_texts(c);
        EXPECT_EQ(std::count(v.begin(), v.end(), "W_ob 50 kN"), static_cast<long>(view.runs.size()));
        std::vector<Rect> badges;
        for (const DrawList::Fill& fill : c.list().fills)
            if (fill.color == palette::off_bottom) badges.push_back(fill.rect);
        ASSERT_EQ(badges.size(), view.runs.size());
        for (const DrawList::TextRun& t : c.list().texts) {
            if (t.text == "OFF BOTTOM") continue;
            for (const Rect& b : badges) EXPECT_FALSE(t.bounds.intersects(b)) << "'" << t.text << "' under the badge";
        }
    }
}

float drawn_bit_lift(const Canvas& c, std::size_t scene) { return c.list().scenes.at(scene).state.axial.bit_lift; }

// Off bottom the bit hangs above the rock; it is lowered over the last 2 s and lands at the tag.
TEST(FrictionLawView, TheBitHangsOffBottomAndLandsWhenItTagsBottom) {
    TaggingRun f;
    for (Layout layout : {Layout::Single, Layout::Compare}) {
        const View view = f.view(layout);
        Canvas c(1280, 720);
        const FramePlan plan = plan_frame(c, view);
        const auto lift_at = [&](double t) {
            c.clear();
            draw_dynamic_layer(c, view, plan, friction_sample(t));
            return drawn_bit_lift(c, 0);
        };
        EXPECT_FLOAT_EQ(lift_at(0.0), kOffBottomLift);
        EXPECT_FLOAT_EQ(lift_at(5.0), kOffBottomLift);
        // W_ob(10 s) is still 0: the first sample on bottom is 10.01 s.
        EXPECT_NEAR(lift_at(9.01), 0.5f * kOffBottomLift, 1e-5);  // half way down
        EXPECT_NEAR(lift_at(10.0), 0.0f, 0.005f * kOffBottomLift);
        EXPECT_FLOAT_EQ(lift_at(10.01), 0.0f);
        EXPECT_FLOAT_EQ(lift_at(25.0), 0.0f);
        for (std::size_t k = 0; k < view.runs.size(); ++k) EXPECT_FLOAT_EQ(drawn_bit_lift(c, k), 0.0f);
    }
    // A constant weight: on bottom throughout, the rig as it always was.
    Scenario on = test::synthetic_scenario(30.0);
    const std::vector<RunResult> runs = test::synthetic_quad(on);
    const View view{&on, {&runs[0]}, Layout::Single};
    Canvas c(1280, 720);
    const FramePlan plan = plan_frame(c, view);
    EXPECT_TRUE(plan.off_bottom_lift.at(0).empty());
    draw_dynamic_layer(c, view, plan, friction_sample(5.0));
    EXPECT_FLOAT_EQ(drawn_bit_lift(c, 0), 0.0f);
}

// The lift's rule alone: lowered before a tag, raised after a pick-up, each over kBitLowering_s.
TEST(FrictionLawView, OffBottomLiftsFollowTheNearestOnBottomSample) {
    using B = BitState;
    const std::vector<double> t = {0, 1, 2, 3, 4, 5, 6, 7, 8};
    const std::vector<BitState> s = {B::OffBottom, B::OffBottom, B::OffBottom, B::Drilling, B::Stick,
                                     B::OffBottom, B::OffBottom, B::OffBottom, B::OffBottom};
    const std::vector<float> lift = off_bottom_lifts(s, t);
    ASSERT_EQ(lift.size(), t.size());
    EXPECT_FLOAT_EQ(lift[0], kOffBottomLift);         // 3 s before the tag
    EXPECT_FLOAT_EQ(lift[1], kOffBottomLift);         // 2 s
    EXPECT_FLOAT_EQ(lift[2], 0.5f * kOffBottomLift);  // 1 s
    EXPECT_FLOAT_EQ(lift[3], 0.0f);
    EXPECT_FLOAT_EQ(lift[4], 0.0f);
    EXPECT_FLOAT_EQ(lift[5], 0.5f * kOffBottomLift);  // 1 s after the pick-up
    EXPECT_FLOAT_EQ(lift[8], kOffBottomLift);
    EXPECT_TRUE(off_bottom_lifts({B::Drilling, B::Stick}, {0, 1}).empty());
}

}  // namespace
}  // namespace stickslip::render
