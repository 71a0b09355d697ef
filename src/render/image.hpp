#pragma once
// RGB24 images (top row first) and their PNG files.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace stickslip::render {

/// An 8-bit RGB image, rows top to bottom, no padding: pixel (x, y) is at 3 (y width + x).
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}
    std::uint8_t* pixel(int x, int y) { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
    const std::uint8_t* pixel(int x, int y) const {
        return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
    }
    bool operator==(const Image&) const = default;
};

/// A band of a rendered frame as the GPU hands it over: `rows` rows of `width` RGBA8 pixels,
/// image rows first_row .. first_row + rows - 1 (top-down numbering); row r of the band is at
/// `pixels + r * stride` (negative for GL's bottom-up memory). The memory is the renderer's
/// scratch space, valid during the call only; a sink may change it.
struct PixelRows {
    std::uint8_t* pixels = nullptr;
    std::ptrdiff_t stride = 0;
    int first_row = 0;
    int rows = 0;
    int width = 0;
};
/// Receives a frame band by band, top band first.
using RowSink = std::function<void(const PixelRows&)>;

/// Reading or writing an image file failed (a runtime fault, not bad input).
struct ImageIoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// PNG bytes of the image; the same image always gives the same bytes.
std::vector<std::uint8_t> encode_png(const Image& image);

/// Writes the image as PNG atomically: to a temporary name beside `path`, then renamed, so a
/// failure never leaves a half-written file under the final name. Throws ImageIoError.
void write_png(const std::string& path, const Image& image);

/// Reads an 8-bit PNG (grey, RGB or RGBA; alpha is dropped). Throws ImageIoError.
Image read_png(const std::string& path);

/// Box-filter reduction by an integer factor (width and height must divide by it).
Image downsample(const Image& image, int factor);

/// Box-filter reduction to any smaller size (each output pixel the mean of the input pixels it
/// covers): a frame shown as a picture.
Image shrink(const Image& image, int width, int height);

/// Copies `from` into `into` with its top-left corner at (x, y); it must fit.
void paste(const Image& from, Image& into, int x, int y);

}  // namespace stickslip::render
