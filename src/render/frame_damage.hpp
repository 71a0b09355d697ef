#pragma once
// Which pixels a frame changes, so that a video frame redraws only those (no GL). A frame is
// the clean layer (the static layer and every whole chunk of the plot lines, drawn once each),
// then the lines' unfinished chunk, then the dynamic layer. The boxes here cover what the last
// two draw, so the renderer can restore just them from the clean layer next frame.
#include <cstdint>
#include <span>
#include <vector>

#include "render/canvas.hpp"

namespace stickslip::render {

/// Whole pixels [x0, x1) x [y0, y1), y down.
struct PixelBox {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
};

/// Part of one revealed line: `count` indices from `first_index`, under its clip.
struct LinePiece {
    std::uint32_t first_index = 0;
    std::uint32_t count = 0;
    bool clip_enabled = false;
    Rect clip;
};

/// The plot lines are drawn in chunks of this many seconds of the time axis, all lines of one
/// chunk before the next: a frame then draws the same triangles in the same order whether it
/// redraws everything or adds the chunks finished since the last frame.
inline constexpr float kLineChunkSeconds = 2.0f;

/// The revealed lines of a series list in order, with their clips: each line's indices
/// between keys `from` (exclusive) and `to` (inclusive), appended to `out` (empty pieces left
/// out). Line order is the list's.
void line_pieces(const DrawList& list, float from, float to, std::vector<LinePiece>& out);
/// The same for whole chunks `first_chunk` .. `end_chunk` - 1, chunk by chunk.
void chunk_pieces(const DrawList& list, int first_chunk, int end_chunk, std::vector<LinePiece>& out);
/// Whole chunks shown at key `key` (those ending at or before it).
int chunks_at(float key);
/// The key after which chunk `chunk`'s indices start.
float chunk_start(int chunk);

/// Boxes covering every pixel the triangles of `pieces` touch (clustered: neighbouring
/// triangles share a box), inside a `width` x `height` frame, appended to `out`.
void piece_boxes(const DrawList& list, std::span<const LinePiece> pieces, int width, int height,
                 std::vector<PixelBox>& out);
/// Boxes covering everything a list draws: its triangles and its scenes' viewports.
void list_boxes(const DrawList& list, int width, int height, std::vector<PixelBox>& out);

}  // namespace stickslip::render
