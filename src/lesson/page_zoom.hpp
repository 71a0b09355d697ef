#pragma once
// Where a page shot's zoom is at a time, and the sizes its page is laid out at: a page is drawn
// for the size it is shown at (text, lines and map cells on that size's pixels), never blown up
// from another. At rest (before and after the move) it is drawn 1:1 up to a zoom of
// kMaxLayout; during the move the nearer of its two layouts is scaled.
#include <vector>

#include "lesson/lesson_spec.hpp"

namespace stickslip::lesson {

/// The deepest magnification a page is laid out at (a glyph atlas holds its font sizes).
inline constexpr double kMaxLayout = 2.5;

/// The page on the frame: every page pixel p lands at p * scale + (dx, dy), frame pixels.
struct PageZoom {
    double scale = 1.0;
    double dx = 0.0, dy = 0.0;
    double progress = 0.0;  ///< of the move, eased: 0 at the whole page, 1 at the end
};

/// The shot's zoom at `t_s` s from its start on a `width` x `height` frame (eased in and out).
/// At rest the whole page fills the frame above `reserved_bottom` px, centred across.
/// Center and scale: the region around center stays on the page. A region: it ends whole in
/// the frame above `reserved_bottom` px (the caption band), centred, with a 4 % margin.
PageZoom page_zoom(const Shot& shot, double t_s, double width, double height, double reserved_bottom);

/// The magnifications the page is laid out at: 1 and the zoom's end (at most kMaxLayout).
std::vector<double> zoom_levels(const Shot& shot, double width, double height, double reserved_bottom);

/// The level (index into zoom_levels) nearest `scale` on a log scale.
std::size_t nearest_level(const std::vector<double>& levels, double scale);

/// How page shot `shot` goes on a W x H frame at t s: the size its page is laid out at (the
/// level nearest the zoom now), the scale and whole-pixel offset that layout is drawn at, and
/// the part of the frame it shows (a zoom's region, else the whole page), frame px.
struct PagePlacement {
    PageZoom zoom;
    std::size_t level = 0;
    float layout_w = 0, layout_h = 0;
    float scale = 1, dx = 0, dy = 0;
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
PagePlacement place_page(const Shot& shot, double t_s, double width, double height, double reserved_bottom);

}  // namespace stickslip::lesson
