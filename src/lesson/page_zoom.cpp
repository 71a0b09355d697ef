#include "lesson/page_zoom.hpp"

#include <algorithm>
#include <cmath>

namespace stickslip::lesson {
namespace {

/// Eases 0..1 in and out (a camera move that starts and stops gently).
double ease(double p) {
    p = std::clamp(p, 0.0, 1.0);
    return p * p * (3.0 - 2.0 * p);
}

/// The zoom's end: its scale and where the page's origin goes, frame pixels.
/// A scale that makes the page a whole number of pixels wide: its layout then lands 1:1.
double whole(double scale, double W) { return std::round(scale * W) / W; }

PageZoom end_of(const Zoom& z, double W, double H, double reserved) {
    PageZoom e;
    e.progress = 1.0;
    if (!z.region.empty()) {
        const double rw = (z.region[2] - z.region[0]) * W, rh = (z.region[3] - z.region[1]) * H;
        const double aw = W, ah = std::max(1.0, H - reserved);
        e.scale = whole(std::max(1.0, 0.96 * std::min(aw / rw, ah / rh)), W);
        e.dx = aw / 2 - e.scale * z.center_x * W;
        e.dy = ah / 2 - e.scale * z.center_y * H;
        return e;
    }
    e.scale = whole(z.scale, W);
    const double w = 1.0 / e.scale;
    e.dx = -std::clamp(z.center_x - w / 2, 0.0, 1.0 - w) * e.scale * W;
    e.dy = -std::clamp(z.center_y - w / 2, 0.0, 1.0 - w) * e.scale * H;
    return e;
}

/// The whole page at rest: the full frame, or with captions the frame above the band (the
/// page scaled to its height, centred across), so that no caption covers any of it.
PageZoom rest_of(double W, double H, double reserved) {
    PageZoom r;
    if (reserved <= 0) return r;
    r.scale = std::floor(std::max(1.0, H - reserved) / H * W) / W;  // whole pixels wide, never into the band
    r.dx = std::round((W - r.scale * W) / 2);
    return r;
}

}  // namespace

PageZoom page_zoom(const Shot& shot, double t, double W, double H, double reserved) {
    const PageZoom r = rest_of(W, H, reserved);
    if (!shot.zoom) return r;
    const Zoom& z = *shot.zoom;
    const PageZoom e = end_of(z, W, H, reserved);
    const double p = ease((t - z.from_s) / (z.to_s - z.from_s));
    if (p <= 0) return r;
    return {r.scale + (e.scale - r.scale) * p, r.dx + (e.dx - r.dx) * p, r.dy + (e.dy - r.dy) * p, p};
}

std::vector<double> zoom_levels(const Shot& shot, double W, double H, double reserved) {
    const double rest = rest_of(W, H, reserved).scale;
    const double end = shot.zoom ? end_of(*shot.zoom, W, H, reserved).scale : rest;
    if (end <= rest) return {rest};
    // Two layouts at most (the shot's atlas holds a strike of every font size of each).
    return {rest, std::min(end, kMaxLayout)};
}

PagePlacement place_page(const Shot& shot, double t, double W, double H, double reserved) {
    PagePlacement p;
    p.zoom = page_zoom(shot, t, W, H, reserved);
    const std::vector<double> levels = zoom_levels(shot, W, H, reserved);
    p.level = nearest_level(levels, p.zoom.scale);
    p.layout_w = float(std::round(W * levels[p.level]));
    p.layout_h = float(std::round(H * levels[p.level]));
    p.scale = float(p.zoom.scale * W / p.layout_w);  // the layout is layout_w px wide for a page W px wide
    p.dx = float(std::round(p.zoom.dx));
    p.dy = float(std::round(p.zoom.dy));
    const double px = p.zoom.scale * W, py = p.zoom.scale * H;
    std::vector<double> g = {0, 0, 1, 1};
    if (shot.zoom && !shot.zoom->region.empty()) g = shot.zoom->region;
    p.x0 = float(std::round(p.dx + g[0] * px));
    p.x1 = float(std::round(p.dx + g[2] * px));
    p.y0 = float(std::round(p.dy + g[1] * py));
    p.y1 = float(std::round(p.dy + g[3] * py));
    return p;
}

std::size_t nearest_level(const std::vector<double>& levels, double scale) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < levels.size(); ++i)
        if (std::abs(std::log(scale / levels[i])) < std::abs(std::log(scale / levels[best]))) best = i;
    return best;
}

}  // namespace stickslip::lesson
