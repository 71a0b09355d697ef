// PNG writing (deterministic, atomic) and reading, and the comparison figures.
#include "render/image.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "render/image_compare.hpp"

namespace stickslip::render {
namespace {

Image gradient(int w, int h) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            img.pixel(x, y)[0] = static_cast<std::uint8_t>(x * 255 / (w - 1));
            img.pixel(x, y)[1] = static_cast<std::uint8_t>(y * 255 / (h - 1));
            img.pixel(x, y)[2] = 77;
        }
    return img;
}

TEST(Png, RoundTripAndDeterministicBytes) {
    const Image img = gradient(33, 17);
    EXPECT_EQ(encode_png(img), encode_png(img));
    const std::string dir = std::string(STICKSLIP_BINARY_DIR) + "/image-test";
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/g.png";
    write_png(path, img);
    EXPECT_TRUE(read_png(path) == img);
    // Nothing but the final file is left behind.
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.path().filename() == "g.png" ? 1 : 100;
    EXPECT_EQ(files, 1);
}

TEST(Png, FailuresThrowAndLeaveNoFile) {
    const Image img = gradient(8, 8);
    EXPECT_THROW(write_png("/nonexistent-dir/x.png", img), ImageIoError);
    EXPECT_THROW(read_png("/nonexistent-dir/x.png"), ImageIoError);
    Image bad;
    bad.width = 4;
    bad.height = 4;
    EXPECT_THROW(encode_png(bad), std::invalid_argument);
}

TEST(Compare, Figures) {
    const Image a = gradient(10, 10);
    Image b = a;
    EXPECT_TRUE(compare_images(a, b).identical);
    b.pixel(3, 3)[1] = static_cast<std::uint8_t>(b.pixel(3, 3)[1] + 40);
    const CompareResult r = compare_images(b, a, {16, 0.0});
    EXPECT_FALSE(r.identical);
    EXPECT_EQ(r.max_channel_delta, 40);
    EXPECT_EQ(r.pixels_over, 1u);
    EXPECT_DOUBLE_EQ(r.fraction_over, 0.01);
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(compare_images(b, a, {16, 0.02}).passed);
    EXPECT_FALSE(compare_images(gradient(10, 11), a).same_size);
    const Image diff = difference_image(b, a, 8, 16);
    EXPECT_EQ(diff.pixel(3, 3)[0], 255);  // marked magenta
    EXPECT_EQ(diff.pixel(3, 3)[1], 0);
}

TEST(Downsample, BoxFilter) {
    Image img(4, 2);
    img.pixel(0, 0)[0] = 100;
    img.pixel(1, 1)[0] = 200;
    const Image d = downsample(img, 2);
    EXPECT_EQ(d.width, 2);
    EXPECT_EQ(d.pixel(0, 0)[0], 75);
    EXPECT_THROW(downsample(img, 3), std::invalid_argument);
}

}  // namespace
}  // namespace stickslip::render
