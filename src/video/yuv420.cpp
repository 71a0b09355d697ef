#include "video/yuv420.hpp"

#include <stdexcept>
#include <string>

namespace stickslip::video {
namespace {

// BT.709 luma weights; limited range puts Y in 16..235 and Cb, Cr in 16..240.
constexpr double kKr = 0.2126, kKb = 0.0722, kKg = 1.0 - kKr - kKb;
constexpr double kLumaScale = 219.0 / 255.0, kChromaScale = 224.0 / 255.0;
constexpr int kShift = 16;

constexpr int fixed(double x) { return static_cast<int>(x * (1 << kShift) + (x < 0 ? -0.5 : 0.5)); }

// Y weights sum to exactly 219/255 (white is 235); each chroma row sums to exactly 0 (every
// grey has Cb = Cr = 128): the last weight of each row takes the rounding.
constexpr int kYr = fixed(kKr * kLumaScale), kYb = fixed(kKb * kLumaScale);
constexpr int kYg = fixed(kLumaScale) - kYr - kYb;
constexpr double kCbScale = kChromaScale / (2.0 * (1.0 - kKb)), kCrScale = kChromaScale / (2.0 * (1.0 - kKr));
constexpr int kCbR = fixed(-kKr * kCbScale), kCbG = fixed(-kKg * kCbScale), kCbB = -kCbR - kCbG;
constexpr int kCrG = fixed(-kKg * kCrScale), kCrB = fixed(-kKb * kCrScale), kCrR = -kCrG - kCrB;

constexpr int kYOffset = (16 << kShift) + (1 << (kShift - 1));
// Chroma comes from a weighted sum of eight: three more bits of shift.
constexpr int kChromaShift = kShift + 3;
constexpr int kCOffset = (128 << kChromaShift) + (1 << (kChromaShift - 1));

inline std::uint8_t luma(int r, int g, int b) {
    return static_cast<std::uint8_t>((kYr * r + kYg * g + kYb * b + kYOffset) >> kShift);
}

template <int kBytes>
void convert_row_pair(const std::uint8_t* top, const std::uint8_t* bottom, int width, std::uint8_t* y0,
                      std::uint8_t* y1, std::uint8_t* u, std::uint8_t* v) {
    for (int x = 0; x < width; ++x) {
        const std::uint8_t* a = top + x * kBytes;
        const std::uint8_t* b = bottom + x * kBytes;
        y0[x] = luma(a[0], a[1], a[2]);
        y1[x] = luma(b[0], b[1], b[2]);
    }
    // H.264's default chroma siting ("left", as players assume): each sample sits on the even
    // column between the two rows, so it filters [1 2 1] / 4 across columns (the picture's
    // edge repeated) and averages the two rows.
    for (int x = 0; x < width / 2; ++x) {
        const int c = 2 * x * kBytes, l = x > 0 ? c - kBytes : c, r = c + kBytes;
        int sum[3];
        for (int k = 0; k < 3; ++k)
            sum[k] = 2 * (top[c + k] + bottom[c + k]) + top[l + k] + bottom[l + k] + top[r + k] + bottom[r + k];
        u[x] = static_cast<std::uint8_t>((kCbR * sum[0] + kCbG * sum[1] + kCbB * sum[2] + kCOffset) >> kChromaShift);
        v[x] = static_cast<std::uint8_t>((kCrR * sum[0] + kCrG * sum[1] + kCrB * sum[2] + kCOffset) >> kChromaShift);
    }
}

}  // namespace

void Yuv420Frame::resize(int width, int height) {
    if (width <= 0 || height <= 0 || width % 2 || height % 2)
        throw std::invalid_argument("4:2:0 picture size " + std::to_string(width) + "x" + std::to_string(height) +
                                    ": width and height must be even and positive");
    width_ = width;
    height_ = height;
    data_.resize(luma_size() + 2 * chroma_size());
}

Yuv420Planes Yuv420Frame::planes() {
    std::uint8_t* base = data_.data();
    return {base, base + luma_size(), base + luma_size() + chroma_size(), width_, width_ / 2, width_, height_};
}

void rgb_to_yuv420(const std::uint8_t* pixels, int pixel_bytes, std::ptrdiff_t stride, int first_row, int rows,
                   const Yuv420Planes& out) {
    if (pixel_bytes != 3 && pixel_bytes != 4)
        throw std::invalid_argument("rgb_to_yuv420: pixels of " + std::to_string(pixel_bytes) + " bytes (3 or 4)");
    if (first_row % 2 || rows % 2 || first_row < 0 || rows < 0 || first_row + rows > out.height)
        throw std::invalid_argument("rgb_to_yuv420: rows " + std::to_string(first_row) + " + " + std::to_string(rows) +
                                    " must be even and inside the picture's " + std::to_string(out.height));
    for (int r = 0; r < rows; r += 2) {
        const int row = first_row + r;
        const std::uint8_t* top = pixels + r * stride;
        const std::uint8_t* bottom = top + stride;
        std::uint8_t* y0 = out.y + row * out.y_stride;
        std::uint8_t* u = out.u + row / 2 * out.uv_stride;
        std::uint8_t* v = out.v + row / 2 * out.uv_stride;
        if (pixel_bytes == 4)
            convert_row_pair<4>(top, bottom, out.width, y0, y0 + out.y_stride, u, v);
        else
            convert_row_pair<3>(top, bottom, out.width, y0, y0 + out.y_stride, u, v);
    }
}

}  // namespace stickslip::video
