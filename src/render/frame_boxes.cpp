#include "render/frame_boxes.hpp"

#include <algorithm>
#include <cmath>

namespace stickslip::render {
namespace {

Rect united(const Rect& a, const Rect& b) {
    const float x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
    return {x0, y0, std::max(a.right(), b.right()) - x0, std::max(a.bottom(), b.bottom()) - y0};
}

void add_plot(std::vector<Box>& out, const std::vector<Plot>& plots, const char* name) {
    for (std::size_t i = 0; i < plots.size(); ++i)
        out.push_back({plots[i].area(), "data area of tile " + std::to_string(i + 1) + "'s " + name + " plot"});
}

}  // namespace

std::vector<Box> protected_boxes(const Canvas& measure, const View& view, const FramePlan& plan) {
    const FrameLayout& L = plan.layout;
    const float u = L.unit;
    std::vector<Box> out;
    out.push_back({united(L.header, L.progress), "header"});
    if (L.legend.w > 0) out.push_back({L.legend, "legend"});
    add_plot(out, plan.speed_plots, "speed");
    add_plot(out, plan.torque_plots, "torque");
    add_plot(out, plan.depth_plots, "depth-time");
    add_plot(out, plan.wob_plots, "weight-on-bit");
    add_plot(out, plan.rop_plots, "rate-of-penetration");
    const bool single = !is_tiled(view.layout);
    for (std::size_t i = 0; i < L.tiles.size(); ++i) {
        const TileLayout& t = L.tiles[i];
        const std::string tile = "tile " + std::to_string(i + 1) + "'s ";
        // The badge's widest label ("OFF BOTTOM", "ROTATING") fits this, right-aligned on its anchor.
        const float badge_w = std::round(150 * u);
        out.push_back({{t.badge_anchor.right() - badge_w, t.badge_anchor.y, badge_w, t.badge_anchor.h}, tile + "badge"});
        // The single view's readout grid is a block; a tile's header row holds its readouts
        // right-aligned: their texts (below) are protected, grown for wider values.
        if (single) out.push_back({t.readouts, tile + "readouts"});
        if (t.colorbar.w > 0) out.push_back({t.colorbar, tile + "colour bar"});
        if (t.depth_colorbar.w > 0) out.push_back({t.depth_colorbar, tile + "colour bar"});
        // The rig as drawn (raised by a bit that cuts rock as far as it goes, or hanging off
        // bottom) and, in the single view, its part labels and leader lines right of it.
        const auto camera = rig_camera(t.scene.w / t.scene.h, plan.scene_style.zoom);
        const bool hangs = i < plan.off_bottom_lift.size() && !plan.off_bottom_lift[i].empty();
        const float lift = plan.axial.coupled ? kMaxAxialLift : hangs ? kOffBottomLift : 0.0f;
        // Each part on its own: a callout's label may stand beside the pipe, above the rock,
        // and point at the bit without its arrow crossing the readouts.
        const auto parts = rig_screen_rects(camera, t.scene.w, t.scene.h, lift);
        const auto on_screen = [&](const Rect& r) { return Rect{t.scene.x + r.x, t.scene.y + r.y, r.w, r.h}; };
        const Rect rock = on_screen(parts[0]), pipe = on_screen(parts[1]);
        out.push_back({rock, tile + "rig (rock and bit)"});
        out.push_back({pipe, tile + "rig (top drive and pipe)"});
        if (single) {
            const float x = std::min(rock.right(), pipe.right());
            out.push_back({{x, t.scene.y, t.scene.right() - x, t.scene.h}, tile + "rig's part labels"});
        }
    }
    if (L.colorbar.w > 0) out.push_back({L.colorbar, "colour bar"});
    // Every text the frame draws: the static layer's, and the dynamic layer's at a few samples.
    Canvas c(measure.width(), measure.height(), measure.fonts());
    draw_static_layer(c, view, plan);
    const std::size_t n = view.runs.front()->trace.size();
    for (std::size_t k : {std::size_t{0}, n / 2, n - 1}) draw_dynamic_layer(c, view, plan, k);
    const float wider = std::round(40 * u);  // a few more digits than the samples drawn
    for (const DrawList::TextRun& t : c.list().texts) {
        Rect r = t.bounds;
        for (const TileLayout& tile : L.tiles)
            if (!single && tile.readouts.intersects(r)) r = {r.x - wider, r.y, r.w + wider, r.h};
        out.push_back({r, "text '" + t.text + "'"});
    }
    return out;
}

const Box* first_overlap(const Rect& r, const std::vector<Box>& boxes) {
    for (const Box& b : boxes)
        if (r.intersects(b.rect)) return &b;
    return nullptr;
}

namespace {

/// Whether the segment a-b runs through the inside of r (Liang-Barsky clipping), not only
/// along or at its edge.
bool passes_through(Vec2 a, Vec2 b, const Rect& r) {
    float t0 = 0, t1 = 1;
    const float d[2] = {b.x - a.x, b.y - a.y};
    const float lo[2] = {r.x - a.x, r.y - a.y}, hi[2] = {r.right() - a.x, r.bottom() - a.y};
    for (int k = 0; k < 2; ++k) {
        if (d[k] == 0) {
            if (lo[k] >= 0 || hi[k] <= 0) return false;
            continue;
        }
        float e0 = lo[k] / d[k], e1 = hi[k] / d[k];
        if (e0 > e1) std::swap(e0, e1);
        t0 = std::max(t0, e0);
        t1 = std::min(t1, e1);
    }
    return t1 - t0 > 1e-4f;
}

}  // namespace

const Box* first_crossed(Vec2 from, Vec2 tip, const std::vector<Box>& boxes) {
    for (const Box& b : boxes)
        if (!b.rect.contains(tip) && passes_through(from, tip, b.rect)) return &b;
    return nullptr;
}

}  // namespace stickslip::render
