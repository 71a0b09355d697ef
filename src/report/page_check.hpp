#pragma once
// The layout rules of a report page (docs/report.md, "Page rules"), checked on what a Canvas
// recorded while the page was drawn (its texts with their boxes, sizes, colours and the fills
// under them, and its plots' data areas), so every page is checked as drawn, without GL:
//   1. every text on the page, none on another, each wholly on the fill it is drawn on (a card,
//      a table row, a badge);
//   2. none on a plot's data area, but a label the plot draws in it on purpose (declared with
//      TextStyle::in_plot: a threshold's name, a marked peak, a map's operating points) and
//      then wholly inside that one data area;
//   3. every text at least kMinPageTextPx at 1080 lines;
//   4. every text at least 4.5:1 against what it is drawn on (WCAG 2 AA);
//   5. every time axis titled with its unit, "time (s)".
#include <string>
#include <vector>

#include "render/canvas.hpp"

namespace stickslip::report {

/// What breaks those rules on a page `width` x `height` px, one line each ("'T_m' lies on the
/// data area of plot 2", "'0.25' 15.0 px at 1080 lines"). Empty: the page keeps them.
std::vector<std::string> page_layout_problems(const render::DrawList& list, float width, float height);

}  // namespace stickslip::report
