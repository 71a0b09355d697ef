#pragma once
// Shared helpers for the video tests: a synthetic moving pattern, PSNR,
// MP4 top-level box order, and a scratch folder per test.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace stickslip::video::test {

namespace fs = std::filesystem;

/// Smooth colour gradients plus a soft-edged disc and a bar that move with
/// `frame`: content an encoder can code well, with motion to estimate.
/// Gradients are separable, so the trigonometry is per row/column (fast even
/// in sanitizer builds).
inline void draw_pattern(int frame, int width, int height, std::uint8_t* rgb, std::ptrdiff_t stride) {
    constexpr double kTwoPi = 6.283185307179586;
    const double t = frame / 30.0;
    const double cx = width * (0.2 + 0.6 * (0.5 + 0.5 * std::sin(2.0 * t)));
    const double cy = height * (0.5 + 0.3 * std::cos(3.0 * t));
    const double radius = height * 0.15;
    const int bar = (frame * 4) % width;
    auto byte = [](double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0))); };

    std::vector<double> red(width);
    for (int x = 0; x < width; ++x) red[x] = 128 + 80 * std::sin(kTwoPi * x / width + t);
    std::vector<double> blue(static_cast<std::size_t>(width) + height);
    for (int k = 0; k < width + height; ++k) blue[k] = 90 + 60 * std::cos(kTwoPi * k / (width + height) - t);
    for (int y = 0; y < height; ++y) {
        std::uint8_t* row = rgb + y * stride;
        const double green = 40 + 170.0 * y / height;
        for (int x = 0; x < width; ++x) {
            row[3 * x + 0] = byte(red[x]);
            row[3 * x + 1] = byte(green);
            row[3 * x + 2] = byte(blue[x + y]);
        }
    }
    // Disc with a 3-pixel ramp at its edge (anti-aliased, like a renderer's).
    const int x0 = std::max(0, static_cast<int>(cx - radius - 3));
    const int x1 = std::min(width - 1, static_cast<int>(cx + radius + 3));
    const int y0 = std::max(0, static_cast<int>(cy - radius - 3));
    const int y1 = std::min(height - 1, static_cast<int>(cy + radius + 3));
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const double cover = std::clamp(0.5 - (std::hypot(x - cx, y - cy) - radius) / 3.0, 0.0, 1.0);
            std::uint8_t* p = rgb + y * stride + 3 * x;
            p[0] = byte(p[0] + (250 - p[0]) * cover);
            p[1] = byte(p[1] + (240 - p[1]) * cover);
            p[2] = byte(p[2] + (60 - p[2]) * cover);
        }
    for (int y = 0; y < height; ++y)
        for (int x = std::max(0, bar - 2); x <= std::min(width - 1, bar + 2); ++x)
            std::fill_n(rgb + y * stride + 3 * x, 3, std::uint8_t{20});
}

inline std::vector<std::uint8_t> pattern(int frame, int width, int height) {
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width) * height * 3);
    draw_pattern(frame, width, height, rgb.data(), std::ptrdiff_t{3} * width);
    return rgb;
}

inline double psnr(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    EXPECT_EQ(a.size(), b.size());
    double sum = 0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
        const double d = double(a[i]) - double(b[i]);
        sum += d * d;
    }
    const double mse = sum / static_cast<double>(a.size());
    return mse == 0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

inline std::string read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Types of the top-level ISO-BMFF boxes ("ftyp", "moov", "mdat", ...) in file order.
inline std::vector<std::string> top_level_boxes(const fs::path& path) {
    const std::string bytes = read_bytes(path);
    std::vector<std::string> boxes;
    std::size_t pos = 0;
    auto be = [&](std::size_t at, int n) {
        std::uint64_t v = 0;
        for (int i = 0; i < n; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
        return v;
    };
    while (pos + 8 <= bytes.size()) {
        std::uint64_t size = be(pos, 4);
        boxes.push_back(bytes.substr(pos + 4, 4));
        if (size == 1 && pos + 16 <= bytes.size()) size = be(pos + 8, 8);  // 64-bit size
        if (size == 0) break;                                              // to end of file
        if (size < 8) break;                                               // corrupt
        pos += size;
    }
    return boxes;
}

/// A fresh, empty folder for one test, removed afterwards.
class ScratchDir : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() /
              ("stickslip-video-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
               std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    /// Names of everything in the folder, hidden files included.
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
        return names;
    }

    fs::path dir;
};

}  // namespace stickslip::video::test
