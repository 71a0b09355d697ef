// RGB -> BT.709 limited-range 4:2:0: reference colours, chroma siting, row order.
#include "video/yuv420.hpp"

#include <gtest/gtest.h>

#include <array>
#include <utility>
#include <vector>

namespace stickslip::video {
namespace {

struct Sample {
    int y, u, v;
};

// One colour over a 2x2 picture.
Sample convert(std::array<int, 3> rgb) {
    std::vector<std::uint8_t> pixels;
    for (int i = 0; i < 4; ++i)
        for (int c : rgb) pixels.push_back(static_cast<std::uint8_t>(c));
    Yuv420Frame f(2, 2);
    rgb_to_yuv420(pixels.data(), 3, 6, 0, 2, f.planes());
    for (int i = 1; i < 4; ++i) EXPECT_EQ(f.y()[i], f.y()[0]);
    return {f.y()[0], f.u()[0], f.v()[0]};
}

TEST(Yuv420, ReferenceColoursOfBt709LimitedRange) {
    // ITU-R BT.709 with 8-bit "TV" levels: Y 16..235, Cb and Cr 16..240.
    const struct {
        std::array<int, 3> rgb;
        Sample yuv;
    } cases[] = {
        {{0, 0, 0}, {16, 128, 128}},      {{255, 255, 255}, {235, 128, 128}},
        {{128, 128, 128}, {126, 128, 128}}, {{255, 0, 0}, {63, 102, 240}},
        {{0, 255, 0}, {173, 42, 26}},     {{0, 0, 255}, {32, 240, 118}},
    };
    for (const auto& c : cases) {
        const Sample s = convert(c.rgb);
        EXPECT_EQ(s.y, c.yuv.y) << c.rgb[0] << "," << c.rgb[1] << "," << c.rgb[2];
        EXPECT_EQ(s.u, c.yuv.u) << c.rgb[0] << "," << c.rgb[1] << "," << c.rgb[2];
        EXPECT_EQ(s.v, c.yuv.v) << c.rgb[0] << "," << c.rgb[1] << "," << c.rgb[2];
    }
}

// Cb and Cr of one RGB colour (0..255 each) by the BT.709 formulas, in floating point.
std::pair<int, int> reference_chroma(double r, double g, double b) {
    const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    const double cb = 128 + 224.0 / 255.0 * (b - y) / 1.8556, cr = 128 + 224.0 / 255.0 * (r - y) / 1.5748;
    return {static_cast<int>(cb + 0.5), static_cast<int>(cr + 0.5)};
}

TEST(Yuv420, ChromaIsLeftSited) {
    // Columns red, blue, green, green (both rows). Each chroma sample sits on an even column
    // and weighs it 1/2 and its neighbours 1/4 (column -1 repeats column 0):
    // sample 0 = 3/4 red + 1/4 blue, sample 1 = 1/4 blue + 3/4 green.
    const std::vector<std::uint8_t> row = {255, 0, 0, 0, 0, 255, 0, 255, 0, 0, 255, 0};
    std::vector<std::uint8_t> rgb = row;
    rgb.insert(rgb.end(), row.begin(), row.end());
    Yuv420Frame f(4, 2);
    rgb_to_yuv420(rgb.data(), 3, 12, 0, 2, f.planes());
    EXPECT_EQ(std::vector<int>(f.y(), f.y() + 4), (std::vector<int>{63, 32, 173, 173}));
    const auto first = reference_chroma(0.75 * 255, 0, 0.25 * 255);
    const auto second = reference_chroma(0, 0.75 * 255, 0.25 * 255);
    EXPECT_EQ(f.u()[0], first.first);
    EXPECT_EQ(f.v()[0], first.second);
    EXPECT_EQ(f.u()[1], second.first);
    EXPECT_EQ(f.v()[1], second.second);
}

TEST(Yuv420, RgbaBottomUpBandsGiveTheSamePlanes) {
    const int w = 6, h = 4;
    std::vector<std::uint8_t> rgb(w * h * 3), rgba_bottom_up(w * h * 4, 77);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                const auto value = static_cast<std::uint8_t>(37 * x + 53 * y + 91 * c);
                rgb[(y * w + x) * 3 + c] = value;
                rgba_bottom_up[((h - 1 - y) * w + x) * 4 + c] = value;
            }
    Yuv420Frame whole(w, h), banded(w, h);
    rgb_to_yuv420(rgb.data(), 3, 3 * w, 0, h, whole.planes());
    // Two bands of two rows, each handed over as GL reads it: last row first, negative stride.
    for (int top = 0; top < h; top += 2) {
        const std::uint8_t* band_top_row = rgba_bottom_up.data() + (h - 1 - top) * w * 4;
        rgb_to_yuv420(band_top_row, 4, -4 * w, top, 2, banded.planes());
    }
    EXPECT_EQ(std::vector<std::uint8_t>(whole.y(), whole.y() + whole.bytes()),
              std::vector<std::uint8_t>(banded.y(), banded.y() + banded.bytes()));
}

TEST(Yuv420, RefusesOddRowsOddSizesAndOtherPixelSizes) {
    Yuv420Frame f(4, 4);
    const std::vector<std::uint8_t> rgb(4 * 4 * 4);
    EXPECT_THROW(rgb_to_yuv420(rgb.data(), 3, 12, 1, 2, f.planes()), std::invalid_argument);
    EXPECT_THROW(rgb_to_yuv420(rgb.data(), 3, 12, 0, 3, f.planes()), std::invalid_argument);
    EXPECT_THROW(rgb_to_yuv420(rgb.data(), 3, 12, 2, 4, f.planes()), std::invalid_argument);
    EXPECT_THROW(rgb_to_yuv420(rgb.data(), 2, 8, 0, 2, f.planes()), std::invalid_argument);
    EXPECT_THROW(Yuv420Frame(5, 4), std::invalid_argument);
    EXPECT_THROW(Yuv420Frame(4, 0), std::invalid_argument);
}

}  // namespace
}  // namespace stickslip::video
