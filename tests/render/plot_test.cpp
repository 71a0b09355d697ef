// Axis ticks, number formatting and series decimation (no GL).
#include "render/plot.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stickslip::render {
namespace {

TEST(NiceAxis, RoundLimitsAndSteps) {
    const NiceAxis a = nice_axis(0.0, 60.0, 6);
    EXPECT_DOUBLE_EQ(a.min, 0.0);
    EXPECT_DOUBLE_EQ(a.max, 60.0);
    EXPECT_DOUBLE_EQ(a.step, 10.0);
    ASSERT_EQ(a.ticks.size(), 7u);
    EXPECT_EQ(a.decimals, 0);

    const NiceAxis b = nice_axis(-0.3, 17.8, 5);
    EXPECT_LE(b.min, -0.3);
    EXPECT_GE(b.max, 17.8);
    EXPECT_DOUBLE_EQ(b.step, 5.0);
    EXPECT_DOUBLE_EQ(b.min, -5.0);
    EXPECT_DOUBLE_EQ(b.max, 20.0);
}

}  // namespace
}  // namespace stickslip::render
