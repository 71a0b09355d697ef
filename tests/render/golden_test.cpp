// Golden images (320 x 180) of the scene in stick and slip, a plot panel, the quad layout (four
// and seven runs) and text; and proof that the comparison's tolerance still catches real regressions.
#include <gtest/gtest.h>

#include "golden_util.hpp"
#include "render/frame_renderer.hpp"
#include "render/image_compare.hpp"
#include "render/plot.hpp"
#include "synthetic_trace.hpp"

namespace stickslip::render {
namespace {

constexpr int kW = 320, kH = 180;

FrameRenderer& small_renderer() {
    static FrameRenderer renderer(kW, kH);
    return renderer;
}

SceneState rig_state(bool stuck) {
    SceneState s;
    s.time_s = 12.0;
    s.phi_r = stuck ? 31.0 : 40.2;
    s.phi_b = stuck ? 6.0 : 29.0;
    s.twist = s.phi_r - s.phi_b;
    s.omega_r = stuck ? 6.0 : 9.0;
    s.omega_b = stuck ? 0.0 : 14.0;
    s.string_torque_Nm = stuck ? 11800.0 : 5200.0;
    s.stuck = stuck;
    return s;
}

Image scene_image(bool stuck) {
    Canvas c(kW, kH);
    c.fill_rect(c.bounds(), Color::hex(0xFFFFFF));
    SceneStyle style;
    style.torque_min_Nm = 0;
    style.torque_max_Nm = 15000;
    c.scene({0, 0, kW, kH}, rig_state(stuck), style);
    return small_renderer().render(c);
}

Image plot_image(Color bit_color = Color::hex(0x1F5FA8), float shift_px = 0.0f) {
    static const Scenario sc = test::synthetic_scenario(30.0);
    static const RunResult run = test::synthetic_run(sc, ControllerKind::Pid);
    Canvas c(kW, kH);
    c.fill_rect(c.bounds(), Color::hex(0xFFFFFF));
    // Aggregate initialisation (assigning short literals trips GCC 12's -Wrestrict, PR 105329).
    const AxisSpec x{nice_axis(0, 30, 6), 1.0, "s", "time"};
    const AxisSpec y{nice_axis(0, 22, 4), 1.0, "rad/s", ""};
    PlotStyle style;
    style.tick_font_size = 10;
    style.label_font_size = 10;
    Plot plot(c, {0 + shift_px, 4, kW, kH - 4}, x, y, style);
    plot.draw_axes(c);
    plot.draw_series(c, run.trace.t_s, run.trace.omega_r, {1.5f, Color::hex(0xD9731F)});
    plot.draw_series(c, run.trace.t_s, run.trace.omega_b, {1.5f, bit_color});
    plot.draw_cursor(c, 20.0, Color::hex(0x1F2D3D, 150));
    const LegendEntry entries[] = {{"bit \xCF\x89_b", {1.5f, bit_color}}, {"top \xCF\x89_r", {1.5f, Color::hex(0xD9731F)}}};
    Plot::draw_legend(c, {kW - 8.0f, 10}, entries, 10, Color::hex(0x52606D), HAlign::Right);
    return small_renderer().render(c);
}

TEST(Golden, SceneStick) { test::expect_golden("scene_stick", scene_image(true)); }
TEST(Golden, SceneSlip) { test::expect_golden("scene_slip", scene_image(false)); }
TEST(Golden, PlotPanel) { test::expect_golden("plot_panel", plot_image()); }

TEST(Golden, QuadLayout) {
    const Scenario sc = test::synthetic_scenario(30.0);
    const std::vector<RunResult> runs = test::synthetic_quad(sc);
    FrameRenderer renderer(1280, 720);
    const View view{&sc, {&runs[0], &runs[1], &runs[2], &runs[3]}, Layout::Quad};
    // The layout as watched (1280 x 720), reduced 4x for a small baseline.
    test::expect_golden("quad_layout", downsample(renderer.render(view, 1400), 4));
}

// Seven runs (the report's seven controllers) in the 4 x 2 grid; the four synthetic runs
// repeated, which is all the layout needs.
TEST(Golden, QuadSeven) {
    const Scenario sc = test::synthetic_scenario(30.0);
    const std::vector<RunResult> runs = test::synthetic_quad(sc);
    View view{&sc, {}, Layout::Quad};
    for (std::size_t i = 0; i < 7; ++i) view.runs.push_back(&runs[i % runs.size()]);
    FrameRenderer renderer(1280, 720);
    test::expect_golden("quad_seven", downsample(renderer.render(view, 1400), 4));
}

TEST(Golden, Text) {
    Canvas c(kW, kH);
    c.fill_rect(c.bounds(), Color::hex(0xFFFFFF));
    TextStyle s;
    s.size = 11;
    c.text({8, 18}, "Regular 11 px: 0123456789 rad/s", s);
    s.face = FontFace::Bold;
    s.size = 16;
    c.text({8, 42}, "Bold 16: STICK / SLIP", s);
    s.face = FontFace::Regular;
    s.size = 14;
    s.subscripts = true;
    s.color = Color::hex(0x1F5FA8);
    c.text({8, 66}, "\xCF\x89_b = \xE2\x88\x92" "1.25 rad/s, T_m, \xCF\x89_{ref}", s);
    s.subscripts = false;
    s.color = Color::hex(0x1F2933);
    s.size = 12;
    s.halign = HAlign::Right;
    c.text({312, 92}, "right aligned \xC2\xB7 kN m \xC3\x97 2", s);
    s.halign = HAlign::Center;
    s.valign = VAlign::Middle;
    c.line({0, 120.5f}, {kW, 120.5f}, {1, Color::hex(0xD9731F)});
    c.text({kW / 2.0f, 120.5f}, "centred on the line", s);
    s.size = 24;
    s.face = FontFace::Bold;
    s.valign = VAlign::Baseline;
    c.text({kW / 2.0f, 165}, "t = 12.3 s", s);
    test::expect_golden("text", small_renderer().render(c));
}

// The tolerance lets llvmpipe's few-level differences through but not a moved or recoloured line.
TEST(GoldenTolerance, CatchesOnePixelShiftOfALine) {
    const Image base = plot_image();
    const Image shifted = plot_image(Color::hex(0x1F5FA8), 1.0f);
    const CompareResult r = compare_images(shifted, base);
    EXPECT_FALSE(r.passed) << r.summary();
    EXPECT_GT(r.pixels_over, 0u);
}

TEST(GoldenTolerance, CatchesAWrongColour) {
    const Image base = plot_image();
    const Image recoloured = plot_image(Color::hex(0x2E8B57));
    const CompareResult r = compare_images(recoloured, base);
    EXPECT_FALSE(r.passed) << r.summary();
}

TEST(GoldenTolerance, AcceptsSmallNoiseEverywhere) {
    const Image base = plot_image();
    Image noisy = base;
    // +-3 levels on every channel, as a different CPU's llvmpipe might give.
    for (std::size_t i = 0; i < noisy.rgb.size(); ++i) {
        const int d = int(i * 2654435761u % 7) - 3;
        noisy.rgb[i] = static_cast<std::uint8_t>(std::clamp(int(noisy.rgb[i]) + d, 0, 255));
    }
    const CompareResult r = compare_images(noisy, base);
    EXPECT_FALSE(r.identical);
    EXPECT_TRUE(r.passed) << r.summary();
}

TEST(GoldenTolerance, WritesActualExpectedAndDiffOnFailure) {
    const Image base = plot_image();
    const Image recoloured = plot_image(Color::hex(0x2E8B57));
    const std::string dir = std::string(STICKSLIP_BINARY_DIR) + "/golden-selftest";
    GoldenOptions o;
    o.golden_dir = dir;
    o.diff_dir = dir + "/diff";
    o.update = true;
    ASSERT_TRUE(check_golden("selftest", base, o).updated);
    o.update = false;
    const GoldenOutcome fail = check_golden("selftest", recoloured, o);
    EXPECT_FALSE(fail.passed);
    EXPECT_NE(fail.message.find("selftest-diff.png"), std::string::npos) << fail.message;
    for (const char* suffix : {"-actual.png", "-expected.png", "-diff.png"}) {
        const Image img = read_png(o.diff_dir + "/selftest" + suffix);
        EXPECT_EQ(img.width, kW);
    }
    EXPECT_TRUE(check_golden("selftest", base, o).passed);
}

}  // namespace
}  // namespace stickslip::render
