#include "render/frame_damage.hpp"

#include <algorithm>
#include <cmath>

namespace stickslip::render {

namespace {

// Triangles closer than this to the box being grown join it: one box per glyph run, cursor or
// line tip rather than one per triangle (fewer copies), without spanning empty space.
constexpr int kClusterGap = 8;

struct Clusterer {
    int width, height;
    std::vector<PixelBox>& out;
    PixelBox open{};
    bool has_open = false;

    void add(float fx0, float fy0, float fx1, float fy1) {
        // A pixel of margin: the analytic anti-aliasing fringe is in the vertices, but a
        // triangle's edge on a pixel boundary may still touch the next pixel's centre.
        PixelBox b{static_cast<int>(std::floor(fx0)) - 1, static_cast<int>(std::floor(fy0)) - 1,
                   static_cast<int>(std::ceil(fx1)) + 1, static_cast<int>(std::ceil(fy1)) + 1};
        b.x0 = std::clamp(b.x0, 0, width);
        b.x1 = std::clamp(b.x1, 0, width);
        b.y0 = std::clamp(b.y0, 0, height);
        b.y1 = std::clamp(b.y1, 0, height);
        if (b.empty()) return;
        if (has_open && b.x0 <= open.x1 + kClusterGap && open.x0 <= b.x1 + kClusterGap && b.y0 <= open.y1 + kClusterGap &&
            open.y0 <= b.y1 + kClusterGap) {
            open = {std::min(open.x0, b.x0), std::min(open.y0, b.y0), std::max(open.x1, b.x1), std::max(open.y1, b.y1)};
            return;
        }
        flush();
        open = b;
        has_open = true;
    }
    void flush() {
        if (has_open) out.push_back(open);
        has_open = false;
    }
};

void triangle_boxes(const DrawList& list, std::uint32_t first, std::uint32_t count, Clusterer& c) {
    const std::size_t end = std::min<std::size_t>(std::size_t{first} + count, list.indices.size());
    for (std::size_t i = first; i + 3 <= end; i += 3) {
        const DrawVertex& a = list.vertices[list.indices[i]];
        const DrawVertex& b = list.vertices[list.indices[i + 1]];
        const DrawVertex& d = list.vertices[list.indices[i + 2]];
        c.add(std::min({a.x, b.x, d.x}), std::min({a.y, b.y, d.y}), std::max({a.x, b.x, d.x}),
              std::max({a.y, b.y, d.y}));
    }
}

template <typename Count>
void pieces_of(const DrawList& list, Count count_of, std::vector<LinePiece>& out) {
    bool clip_on = false;
    Rect clip;
    for (const DrawList::Command& cmd : list.commands) {
        if (cmd.kind == DrawList::Command::Kind::Clip) {
            clip_on = cmd.clip_enabled;
            clip = cmd.clip;
        }
        if (cmd.kind != DrawList::Command::Kind::Triangles || cmd.reveal < 0) continue;
        const auto [begin, end] = count_of(list.reveals[static_cast<std::size_t>(cmd.reveal)]);
        if (end > begin) out.push_back({cmd.first_index + begin, end - begin, clip_on, clip});
    }
}

}  // namespace

int chunks_at(float key) { return key < 0 ? 0 : static_cast<int>(std::floor(key / kLineChunkSeconds)); }

void line_pieces(const DrawList& list, float from, float to, std::vector<LinePiece>& out) {
    pieces_of(
        list, [&](const DrawList::Reveal& r) { return std::pair{r.count_at(from), r.count_at(to)}; }, out);
}

float chunk_start(int chunk) {
    // Chunk 0 starts before any key; a later one at its boundary, which the chunk before it
    // drew (count_at includes its key).
    return chunk == 0 ? -1.0f : float(chunk) * kLineChunkSeconds;
}

void chunk_pieces(const DrawList& list, int first_chunk, int end_chunk, std::vector<LinePiece>& out) {
    for (int j = first_chunk; j < end_chunk; ++j) line_pieces(list, chunk_start(j), chunk_start(j + 1), out);
}

void piece_boxes(const DrawList& list, std::span<const LinePiece> pieces, int width, int height,
                 std::vector<PixelBox>& out) {
    Clusterer c{width, height, out};
    for (const LinePiece& p : pieces) triangle_boxes(list, p.first_index, p.count, c);
    c.flush();
}

void list_boxes(const DrawList& list, int width, int height, std::vector<PixelBox>& out) {
    Clusterer c{width, height, out};
    for (const DrawList::Command& cmd : list.commands) {
        if (cmd.kind == DrawList::Command::Kind::Triangles) {
            triangle_boxes(list, cmd.first_index, cmd.index_count, c);
        } else if (cmd.kind == DrawList::Command::Kind::Scene) {
            const Rect& v = list.scenes[static_cast<std::size_t>(cmd.scene)].viewport;
            c.add(v.x, v.y, v.right(), v.bottom());
        }
    }
    c.flush();
}

}  // namespace stickslip::render
