#include "render/frame_size.hpp"

#include <string>

namespace stickslip::render {

void check_frame_size(int width, int height) {
    const auto bad = [&](const std::string& why) {
        throw InvalidFrameSize("frame size " + std::to_string(width) + "x" + std::to_string(height) + " refused: " + why);
    };
    if (width < kMinFrameSize || height < kMinFrameSize) bad("below " + std::to_string(kMinFrameSize) + " px");
    if (width > kMaxFrameSize || height > kMaxFrameSize) bad("above " + std::to_string(kMaxFrameSize) + " px");
    if (width % 2 || height % 2) bad("width and height must be even (4:2:0 video)");
}

}  // namespace stickslip::render
