#pragma once
// The one set of colours of every frame, still and report page: a calm, light theme with the
// top drive orange and the bit blue, as in the rig. Video frames (frame.cpp) and report pages
// (src/report) both draw with these; nothing else writes a theme colour out.
#include "render/types.hpp"

namespace stickslip::render {

namespace theme {
/// The smallest text of a video frame, px at 720 lines (legibility.hpp): ticks, legends, units.
inline constexpr float small_text = 14.0f;
inline constexpr Color page = Color::hex(0xEEF1F5);
inline constexpr Color card = Color::hex(0xFFFFFF);
inline constexpr Color card_border = Color::hex(0xD8DEE6);
inline constexpr Color card_shadow = Color::hex(0xC9D1DB, 120);
inline constexpr Color header = Color::hex(0x1F2D3D);
inline constexpr Color header_text = Color::hex(0xFFFFFF);
inline constexpr Color header_muted = Color::hex(0xB8C4D1);
inline constexpr Color progress_track = Color::hex(0x2F4154);
inline constexpr Color accent = Color::hex(0x5FA8D3);  ///< the videos' progress bar, the pages' accents
inline constexpr Color text = Color::hex(0x1F2933);
inline constexpr Color text_secondary = Color::hex(0x52606D);
inline constexpr Color muted = Color::hex(0x7B8794);
inline constexpr Color on_fill = Color::hex(0xFFFFFF);  ///< text on badges and pills
inline constexpr Color cursor = Color::hex(0x1F2D3D, 150);
inline constexpr Color reference = Color::hex(0x5B6770);
inline constexpr Color observer = Color::hex(0x7FA8D8);  ///< observer estimates, dashed
inline constexpr Color leader = Color::hex(0x9AA5B1);    ///< part labels' leader lines
// Plots.
inline constexpr Color plot_text = Color::hex(0x3E4C59);
inline constexpr Color grid = Color::hex(0xE6EAEF);
inline constexpr Color axis = Color::hex(0x9AA5B1);
// Report pages.
inline constexpr Color rule = Color::hex(0xE4E8EE);
inline constexpr Color zebra = Color::hex(0xF7F9FB);
inline constexpr Color best_fill = Color::hex(0xE3F4EA);
inline constexpr Color best_text = Color::hex(0x1E7A46);
// As text on white and white on them, at least 4.5:1 (WCAG AA): 5.3, 5.4, 5.8 and 6.5:1.
inline constexpr Color pass = Color::hex(0x1E7A46);
inline constexpr Color fail = Color::hex(0xC0392B);
inline constexpr Color partial = Color::hex(0x8A5C00);
inline constexpr Color not_evaluated = Color::hex(0x52606D);
}  // namespace theme

/// Signal colours: the rig's bodies, the plot lines that belong to them, the badges.
namespace palette {
inline constexpr Color top_drive = Color::hex(0xD9731F);
inline constexpr Color bit = Color::hex(0x1F5FA8);
inline constexpr Color stick = Color::hex(0xC0392B);
inline constexpr Color slip = Color::hex(0x9A6700);      ///< the slip phase of stick-slip: amber, a warning (white on it 4.9:1)
inline constexpr Color drilling = Color::hex(0x2A8050);  ///< on bottom, turning smoothly: green (white on it 4.9:1, WCAG AA)
inline constexpr Color off_bottom = Color::hex(0x6C3FA0);  ///< a bit that cuts rock, off bottom: bit bounce
inline constexpr Color rop = Color::hex(0x8A5A2B);         ///< rate of penetration: the rock's brown
}  // namespace palette

}  // namespace stickslip::render
