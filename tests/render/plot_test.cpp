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

namespace stickslip::render {
namespace {

TEST(NiceAxis, DegenerateAndReversedRanges) {
    const NiceAxis flat = nice_axis(5.0, 5.0);
    EXPECT_LT(flat.min, 5.0);
    EXPECT_GT(flat.max, 5.0);
    const NiceAxis zero = nice_axis(0.0, 0.0);
    EXPECT_LT(zero.min, 0.0);
    EXPECT_GT(zero.max, 0.0);
    const NiceAxis reversed = nice_axis(10.0, -10.0);
    EXPECT_LE(reversed.min, -10.0);
    EXPECT_GE(reversed.max, 10.0);
    const NiceAxis nan = nice_axis(std::nan(""), 1.0);
    EXPECT_TRUE(std::isfinite(nan.min) && std::isfinite(nan.max));
    const NiceAxis torque = nice_axis(-1234.0, 18750.0, 5);
    EXPECT_DOUBLE_EQ(torque.step, 5000.0);
    EXPECT_DOUBLE_EQ(torque.ticks.front(), -5000.0);
    EXPECT_DOUBLE_EQ(torque.ticks.back(), 20000.0);
}

TEST(FormatNumber, TrueMinusAndNoNegativeZero) {
    EXPECT_EQ(format_number(-1.25, 2), "\xE2\x88\x92" "1.25");
    EXPECT_EQ(format_number(-0.001, 1), "0.0");
    EXPECT_EQ(format_number(12.0, 0), "12");
}

// Issue 30: rpm beside rad/s had the left's ticks converted (0, 48, 95, 143, 191, 239); a
// second scale gets round ticks in its own unit, inside the plot's range.
TEST(SecondaryTicks, RoundInTheirOwnUnit) {
    const double rpm = 60.0 / (2.0 * std::acos(-1.0));
    const NiceAxis rad_s = nice_axis(0.0, 24.3, 5);  // 0 .. 25 rad/s in steps of 5
    const NiceAxis r = secondary_ticks(rad_s, rpm);
    ASSERT_GE(r.ticks.size(), 3u);
    const double step = r.ticks[1] - r.ticks[0];
    EXPECT_TRUE(step == 20 || step == 25 || step == 50 || step == 100) << step;
    for (double t : r.ticks) {
        EXPECT_NEAR(std::fmod(t, step), 0.0, 1e-9) << t;  // round: whole steps
        EXPECT_GE(t, 0.0);
        EXPECT_LE(t, 25.0 * rpm + 1e-9);  // 238.7 rpm: no tick beyond the plot
    }
    EXPECT_DOUBLE_EQ(r.ticks.front(), 0.0);
    EXPECT_EQ(r.decimals, 0);
    // A range that does not start at a round value: ticks stay inside it.
    const NiceAxis kn = nice_axis(-3.0, 12.0, 5);
    for (double t : secondary_ticks(kn, 3.3).ticks) {
        EXPECT_GE(t, kn.min * 3.3 - 1e-9);
        EXPECT_LE(t, kn.max * 3.3 + 1e-9);
    }
}

TEST(Simplify, KeepsEndsAndCornersAndBoundsSegments) {
    std::vector<Vec2> pts;
    std::vector<float> keys;
    for (int i = 0; i <= 100; ++i) {
        pts.push_back({float(i), i < 50 ? 10.0f : 10.0f + float(i - 50)});
        keys.push_back(float(i));
    }
    std::vector<Vec2> out;
    std::vector<float> out_keys;
    simplify_polyline(pts, keys, 0.15f, 4.0f, out, out_keys);
    ASSERT_EQ(out.size(), out_keys.size());
    EXPECT_LT(out.size(), pts.size() / 2);
    EXPECT_EQ(out.front(), pts.front());
    EXPECT_EQ(out.back(), pts.back());
    bool corner = false;
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (out[i] == Vec2{50, 10}) corner = true;
        if (i) {
            const Vec2 d = out[i] - out[i - 1];
            EXPECT_LE(std::sqrt(d.x * d.x + d.y * d.y), 4.0f + 1e-4f);
            EXPECT_GE(out_keys[i], out_keys[i - 1]);
        }
    }
    EXPECT_TRUE(corner);
}

TEST(PlotSeries, RevealDrawsOnlyUpToTheKey) {
    Canvas c(400, 200);
    AxisSpec x, y;
    x.range = nice_axis(0, 10);
    y.range = nice_axis(-1, 1);
    Plot plot(c, {0, 0, 400, 200}, x, y);
    std::vector<double> t, v;
    for (int i = 0; i <= 1000; ++i) {
        t.push_back(i * 0.01);
        v.push_back(std::sin(i * 0.01 * 3.0));
    }
    plot.draw_series(c, t, v, {2, Color::hex(0x1F5FA8)}, true);
    const DrawList& list = c.list();
    ASSERT_EQ(list.reveals.size(), 1u);
    const DrawList::Reveal& r = list.reveals[0];
    EXPECT_EQ(r.count_at(-1.0f), 0u);
    EXPECT_LT(r.count_at(5.0f), r.count_at(10.0f));
    EXPECT_GT(r.count_at(5.0f), 0u);
    std::uint32_t total = 0;
    for (const auto& cmd : list.commands) {
        if (cmd.reveal == 0) total = cmd.index_count;
    }
    EXPECT_EQ(r.count_at(10.0f), total);
    // Every vertex stays within the data area (plus the line's half width).
    for (const DrawVertex& vtx : list.vertices) {
        EXPECT_GE(vtx.x, plot.area().x - 3);
        EXPECT_LE(vtx.x, plot.area().right() + 3);
    }
}

TEST(PlotSeries, DecimatesToThePixelGrid) {
    Canvas c(300, 100);
    AxisSpec x, y;
    x.range = nice_axis(0, 100);
    y.range = nice_axis(-1, 1);
    Plot plot(c, {0, 0, 300, 100}, x, y);
    std::vector<double> t, v;
    for (int i = 0; i < 100000; ++i) {
        t.push_back(i * 0.001);
        v.push_back(std::sin(i * 0.001));
    }
    plot.draw_series(c, t, v, {1.5f, Color::hex(0x1F5FA8)});
    // Far fewer vertices than samples: at most a few per pixel column.
    EXPECT_LT(c.list().vertices.size(), 8 * 300u);
}

}  // namespace
}  // namespace stickslip::render
