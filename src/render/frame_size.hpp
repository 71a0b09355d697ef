#pragma once
// The image sizes (and quad run counts) the renderer accepts; apart from the renderer so that
// input checks (the report loader, its fuzz target) need no GL.
#include "base/input_error.hpp"

namespace stickslip::render {

/// An image size the renderer refuses (odd, tiny or huge); thrown before any GL work.
/// Bad input (exit code 2): sizes come from a flag or a report file.
struct InvalidFrameSize : InputError {
    using InputError::InputError;
};

/// Sizes FrameRenderer accepts: even (for 4:2:0 video), 64 .. 8192 px each way.
inline constexpr int kMinFrameSize = 64;
inline constexpr int kMaxFrameSize = 8192;
/// Most runs a quad view shows: up to four in a 2 x 2 grid, five to eight in 4 x 2.
inline constexpr int kMaxQuadRuns = 8;

/// Throws InvalidFrameSize unless the size is acceptable.
void check_frame_size(int width, int height);

}  // namespace stickslip::render
