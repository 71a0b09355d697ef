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

}  // namespace

PageZoom page_zoom(const Shot& shot, double t) {
    PageZoom z;
    double cx = 0.5, cy = 0.5;
    if (shot.zoom) {
        const Zoom& s = *shot.zoom;
        const double p = ease((t - s.from_s) / (s.to_s - s.from_s));
        z.scale = 1.0 + (s.scale - 1.0) * p;
        cx = 0.5 + (s.center_x - 0.5) * p;
        cy = 0.5 + (s.center_y - 0.5) * p;
    }
    const double w = 1.0 / z.scale;
    z.left = std::clamp(cx - w / 2, 0.0, 1.0 - w);
    z.top = std::clamp(cy - w / 2, 0.0, 1.0 - w);
    return z;
}

std::vector<double> zoom_levels(const Shot& shot) {
    const double end = shot.zoom ? shot.zoom->scale : 1.0;
    if (end <= 1.0) return {1.0};
    // The fewest levels at most 2x apart: each level is a strike of every font size the page
    // uses, and the glyph atlas is finite.
    const int steps = std::max(1, static_cast<int>(std::ceil(std::log(end) / std::log(2.0) - 1e-9)));
    std::vector<double> levels;
    for (int i = 0; i <= steps; ++i) levels.push_back(std::pow(end, double(i) / steps));
    levels.back() = end;
    return levels;
}

std::size_t nearest_level(const std::vector<double>& levels, double scale) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < levels.size(); ++i)
        if (std::abs(std::log(scale / levels[i])) < std::abs(std::log(scale / levels[best]))) best = i;
    return best;
}

}  // namespace stickslip::lesson
