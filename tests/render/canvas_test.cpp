// The 2-D canvas's recording: commands, clipping, text metrics and alignment (no GL).
#include "render/canvas.hpp"

#include <gtest/gtest.h>

namespace stickslip::render {
namespace {

TEST(Canvas, RecordsTrianglesInOneCommandUntilStateChanges) {
    Canvas c(200, 100);
    c.fill_rect({10, 10, 50, 20}, Color::hex(0xFF0000));
    c.fill_rounded_rect({10, 40, 50, 20}, 6, Color::hex(0x00FF00));
    c.line({0, 0.5f}, {100, 0.5f}, {1, Color::hex(0x0000FF)});
    ASSERT_EQ(c.list().commands.size(), 1u);
    EXPECT_EQ(c.list().commands[0].index_count, c.list().indices.size());
    EXPECT_EQ(c.list().indices.size() % 3, 0u);
    c.push_clip({0, 0, 50, 50});
    c.fill_circle({25, 25}, 10, Color::hex(0x000000));
    c.pop_clip();
    const auto& cmds = c.list().commands;
    ASSERT_EQ(cmds.size(), 4u);
    EXPECT_EQ(cmds[1].kind, DrawList::Command::Kind::Clip);
    EXPECT_TRUE(cmds[1].clip_enabled);
    EXPECT_EQ(cmds[3].kind, DrawList::Command::Kind::Clip);
    EXPECT_FALSE(cmds[3].clip_enabled);
}

TEST(Canvas, NestedClipsIntersect) {
    Canvas c(200, 100);
    c.push_clip({0, 0, 100, 100});
    c.push_clip({50, 20, 100, 100});
    const Rect r = c.list().commands.back().clip;
    EXPECT_EQ(r, (Rect{50, 20, 50, 80}));
}

TEST(Canvas, ClearKeepsNothingButStorage) {
    Canvas c(200, 100);
    for (int i = 0; i < 3; ++i) {
        c.clear();
        c.fill_rect({0, 0, 10, 10}, Color::hex(0x123456));
        c.text({5, 50}, "abc", {});
        EXPECT_EQ(c.list().texts.size(), 1u);
    }
}

TEST(Canvas, TextMeasuresAndAligns) {
    Canvas c(400, 100);
    TextStyle s;
    s.size = 14;
    const float w = c.text_width("Bit speed", s);
    EXPECT_GT(w, 40);
    EXPECT_LT(w, 90);
    s.face = FontFace::Bold;
    EXPECT_GT(c.text_width("Bit speed", s), w);
    s.face = FontFace::Regular;
    // Tabular digits: readouts do not jitter.
    EXPECT_FLOAT_EQ(c.text_width("1111", s), c.text_width("8888", s));
    s.halign = HAlign::Right;
    const Rect right = c.text_bounds({300, 50}, "Bit speed", s);
    EXPECT_NEAR(right.right(), 300, 1.0);
    s.halign = HAlign::Center;
    const Rect centre = c.text_bounds({200, 50}, "Bit speed", s);
    EXPECT_NEAR(centre.center().x, 200, 1.0);
    s.valign = VAlign::Top;
    EXPECT_NEAR(c.text_bounds({200, 50}, "Hg", s).y, 50, 1.0);
    // Subscripts are smaller than the same letters inline.
    s.subscripts = true;
    EXPECT_LT(c.text_width("T_m", s), c.text_width("Tm", TextStyle{}));
}

TEST(Canvas, Utf8Decoding) {
    const std::string s = "\xCF\x89" "a\xE2\x88\x92\xF0\x9F\x98\x80\xFF";
    std::size_t i = 0;
    EXPECT_EQ(next_code_point(s, i), U'\u03C9');
    EXPECT_EQ(next_code_point(s, i), U'a');
    EXPECT_EQ(next_code_point(s, i), U'\u2212');
    EXPECT_EQ(next_code_point(s, i), U'\U0001F600');
    EXPECT_EQ(next_code_point(s, i), 0xFFFDu);
    EXPECT_EQ(i, s.size());
    const std::string truncated = "\xE2\x88";
    i = 0;
    EXPECT_EQ(next_code_point(truncated, i), 0xFFFDu);
    EXPECT_EQ(i, truncated.size());
}

TEST(Canvas, DashedLinesAreSplit) {
    Canvas c(200, 100);
    const Vec2 pts[2] = {{0, 10}, {100, 10}};
    c.polyline(pts, {1, Color::hex(0), 6, 4});
    // 100 px of 6 on / 4 off: ten dashes of one quad (two triangles) each.
    EXPECT_EQ(c.list().indices.size(), 10u * 6u);
}

TEST(Canvas, ScenesAreCommandsWithTheirState) {
    Canvas c(200, 100);
    SceneState s;
    s.stuck = true;
    c.scene({10, 10, 50, 80}, s, {});
    ASSERT_EQ(c.list().scenes.size(), 1u);
    EXPECT_TRUE(c.list().scenes[0].state.stuck);
    EXPECT_EQ(c.list().commands.back().kind, DrawList::Command::Kind::Scene);
}

}  // namespace
}  // namespace stickslip::render
