#pragma once
// 8-bit RGB to the video's pixel format: BT.709, limited range ("TV" levels), 4:2:0. The
// conversion is integer arithmetic, so the same pixels give the same planes on every CPU.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace stickslip::video {

/// Where the three planes of a 4:2:0 picture are: Y has width x height samples, U and V
/// (Cb, Cr) have (width / 2) x (height / 2), each row `stride` bytes after the previous.
struct Yuv420Planes {
    std::uint8_t* y = nullptr;
    std::uint8_t* u = nullptr;
    std::uint8_t* v = nullptr;
    std::ptrdiff_t y_stride = 0;
    std::ptrdiff_t uv_stride = 0;
    int width = 0;   ///< even
    int height = 0;  ///< even
};

/// A 4:2:0 picture in one allocation, planes unpadded (Y, then U, then V).
class Yuv420Frame {
public:
    Yuv420Frame() = default;
    Yuv420Frame(int width, int height) { resize(width, height); }
    /// Sizes the planes for an even width and height (contents unspecified).
    void resize(int width, int height);
    int width() const { return width_; }
    int height() const { return height_; }
    Yuv420Planes planes();
    const std::uint8_t* y() const { return data_.data(); }
    const std::uint8_t* u() const { return data_.data() + luma_size(); }
    const std::uint8_t* v() const { return u() + chroma_size(); }
    std::size_t bytes() const { return data_.size(); }

private:
    std::size_t luma_size() const { return static_cast<std::size_t>(width_) * height_; }
    std::size_t chroma_size() const { return luma_size() / 4; }
    int width_ = 0, height_ = 0;
    std::vector<std::uint8_t> data_;
};

/// Converts `rows` rows of full-range RGB pixels (R, G, B first in each pixel of
/// `pixel_bytes` = 3 or 4 bytes; a fourth byte is ignored) into rows first_row ..
/// first_row + rows - 1 of `out`. Row r of the source is at `pixels + r * stride` (a negative
/// stride reads bottom-up memory such as glReadPixels'). first_row and rows must be even:
/// chroma is sited as H.264 assumes by default (on even columns, between row pairs). Throws
/// std::invalid_argument for odd rows, rows outside the picture or another pixel size.
void rgb_to_yuv420(const std::uint8_t* pixels, int pixel_bytes, std::ptrdiff_t stride, int first_row, int rows,
                   const Yuv420Planes& out);

}  // namespace stickslip::video
