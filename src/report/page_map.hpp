#pragma once
// A stick-slip map page (docs/model.md §7): one heatmap per controller on a shared severity scale,
// suppressed cells in their own colours, the suppression boundary, the marked operating
// points and each controller's envelope figures. `stickslip map` writes it as map.png; the
// report shows it as a page.
#include <string>
#include <vector>

#include "map/map_run.hpp"
#include "report/page_kit.hpp"

namespace stickslip::report {

/// The header of a map's page as `stickslip map` draws it.
PageHeader map_page_header(const map::MapSpec& spec);

/// Draws the whole page (frame, header and heatmaps) on a 16:9 canvas.
void draw_map_page(Canvas& c, const map::MapSpec& spec, const std::vector<map::RunOutcome>& runs,
                   const PageHeader& header);

/// The page as `stickslip map` draws it: draw_map_page with map_page_header.
void draw_map_page_of(Canvas& c, const map::MapSpec& spec, const std::vector<map::RunOutcome>& runs);

/// A piece of the line where a cell share crosses `level`, in fractional cell indices (cell
/// (ix, iy)'s centre is (ix, iy)).
struct ContourSegment {
    double x0, y0, x1, y1;
};

/// The contour of `share` (one value per cell, the first axis slowest; NaN: no verdict, no
/// line through it) at `level`, by marching squares over the cell centres: linear between
/// neighbours, a saddle split by the square's mean. One axis (ny = 1): a point (x0) at each
/// crossing.
std::vector<ContourSegment> contour_segments(const std::vector<double>& share, int nx, int ny, double level);

/// The critical rotary speeds within a speed axis of a string map, in the axis' unit: one
/// turn per cycle of a natural frequency with the top drive clamped (as `modes` lists them).
/// Empty for a two-mass plant (its one mode sits far below any drilling speed) or another key.
std::vector<double> critical_speeds(const map::MapSpec& spec, const map::Axis& axis);

/// The envelope in one line, e.g. "down to ω_ref 5.5 rad/s (53 rpm), up to W_ob 180 kN; 62 % of the map
/// suppressed", and "; 3 runs failed" when some did.
std::string envelope_summary(const map::MapSpec& spec, const map::Envelope& e);

}  // namespace stickslip::report
