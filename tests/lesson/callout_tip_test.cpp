// A callout on the bit points where the rig draws it: above the rock while the friction law's
// bit hangs off bottom, on the rock once it has tagged bottom.
#include <gtest/gtest.h>

#include "lesson/lesson_draw.hpp"
#include "render/frame.hpp"

#include "../render/synthetic_trace.hpp"

namespace stickslip::lesson {
namespace {

TEST(CalloutTip, ABitCalloutFollowsTheBitOffBottomAndOnIt) {
    Scenario sc = test::synthetic_scenario(30.0);
    sc.W_ob_schedule = Schedule({{0.0, 0.0}, {10.0, 0.0}, {20.0, 100000.0}});  // tags bottom at 10 s
    const RunResult run = test::synthetic_run(sc, ControllerKind::Pid);
    const render::View view{&sc, {&run}, render::Layout::Single};
    const render::Canvas c(1280, 720);
    const render::FramePlan plan = render::plan_frame(c, view);
    PlannedCallout bit;
    bit.part = Part::Bit;
    const float off = callout_tip(view, plan, bit, 5.0).y, on = callout_tip(view, plan, bit, 15.0).y;
    // Raised by the lift's projection: well over ten pixels at this size.
    EXPECT_LT(off, on - 10.0f) << "off bottom at y " << off << ", on bottom at y " << on;
    EXPECT_FLOAT_EQ(callout_tip(view, plan, bit, 25.0).y, on);
}

}  // namespace
}  // namespace stickslip::lesson
