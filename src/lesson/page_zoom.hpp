#pragma once
// Where a page shot's zoom is at a time, and the few sizes its page is laid out at: a page is
// drawn for the size it is shown at (text, lines and map cells on that size's pixels), never
// blown up from another. At rest (before and after the move) it is drawn 1:1; during the move
// the nearest of these sizes is scaled, by at most sqrt 2 either way.
#include <vector>

#include "lesson/lesson_spec.hpp"

namespace stickslip::lesson {

/// The region of a page shown: magnification and its top-left corner, fractions of the page.
struct PageZoom {
    double scale = 1.0;
    double left = 0.0, top = 0.0;
};

/// The shot's zoom at `t_s` s from its start (eased in and out; the region stays on the page).
PageZoom page_zoom(const Shot& shot, double t_s);

/// The magnifications the page is laid out at: 1 and the zoom's end, and between them steps
/// at most 2x apart (for a zoom beyond 2x).
std::vector<double> zoom_levels(const Shot& shot);

/// The level (index into zoom_levels) nearest `scale` on a log scale.
std::size_t nearest_level(const std::vector<double>& levels, double scale);

}  // namespace stickslip::lesson
