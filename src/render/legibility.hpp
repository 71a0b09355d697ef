#pragma once
// Text a classroom can read at 1280 x 720: every text's em size at least kMinTextPx at 720 lines
// (the font's pixel size, scaled to the frame's height: its cap height is about 0.73 of it), and
// its colour at least kMinContrast (WCAG 2 AA) against what it is drawn on. Checked on what a
// Canvas recorded (DrawList::texts), so frames and pages are checked as drawn, without GL.
#include <string>
#include <vector>

#include "render/canvas.hpp"
#include "render/theme.hpp"

namespace stickslip::render {

inline constexpr float kMinTextPx = theme::small_text;  ///< em size at 720 lines
inline constexpr double kMinContrast = 4.5;  ///< WCAG 2 AA for body text

/// WCAG 2 contrast ratio of two opaque sRGB colours, 1 to 21.
double contrast_ratio(Color a, Color b);

/// What is wrong with the texts `list` recorded on a canvas `height` px high: one line each,
/// "'T_m' 11.0 px at 720 lines" or "'rad/s' contrast 3.6:1". Empty: all legible. A report page
/// has a floor of its own: `min_px` at `lines` (report/page_check.hpp).
std::vector<std::string> legibility_problems(const DrawList& list, float height, float min_px = kMinTextPx,
                                             float lines = 720.0f);

}  // namespace stickslip::render
