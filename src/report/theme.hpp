#pragma once
// Report look: controller colours (one per controller, the same on every page and in the
// videos), type sizes and the page grid. Pages are designed at 1920 x 1080; `u` scales them to any 16:9 size.
#include "render/canvas.hpp"
#include "render/scene.hpp"
#include "render/theme.hpp"
#include "sim/controller_registry.hpp"
#include "sim/scenario.hpp"

namespace stickslip::report {

using render::Color;

// The colours are the videos' (render/theme.hpp), defined once for both.
namespace theme = render::theme;

/// One colour per controller: line, bar and video title colour, from its registry entry.
/// Chosen apart from the signal colours of the videos (top drive orange, bit blue) and
/// readable on white.
inline Color controller_color(ControllerKind kind) { return Color::hex(controller_entry(kind).color_rgb); }

/// One line on what the controller does (cover page, index.html), from its registry entry.
inline const char* controller_blurb(ControllerKind kind) { return controller_entry(kind).blurb.c_str(); }

/// Table highlights, one meaning each on every page: green text is a pass (suppressed,
/// reproduced), red a fail, amber between; the best value of a column is bold on blue; the
/// run a page's plots show is outlined.
namespace highlight {
inline constexpr Color best_fill = Color::hex(0xDCE8FB);
inline constexpr Color best_text = Color::hex(0x1E3A8A);
inline constexpr Color shown_outline = Color::hex(0x1F2937);
}  // namespace highlight

/// Type sizes at the 1920 x 1080 design size, px (none under kMinPageTextPx, below).
namespace type {
inline constexpr float page_title = 38;
inline constexpr float page_subtitle = 20;
inline constexpr float card_title = 22;
inline constexpr float body = 18;
inline constexpr float small = 17;  ///< the floor, kMinPageTextPx
inline constexpr float table = 17;
inline constexpr float tick = 17;
inline constexpr float legend = 17;
}  // namespace type

inline constexpr float kDesignWidth = 1920, kDesignHeight = 1080;

/// The smallest text of a page, em px at 1080 lines (report/page_check.hpp): 7 pt when the page
/// is printed 277 mm wide (landscape A4 with 10 mm margins, 176 px per inch), the smallest type a
/// journal's figure guide allows. Every size in `type` is at least this.
inline constexpr float kMinPageTextPx = 17;

}  // namespace stickslip::report
