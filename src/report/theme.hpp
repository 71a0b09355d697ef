#pragma once
// Report look: colours (one per controller, the same on every page and in the videos), type
// sizes and the page grid. Pages are designed at 1920 x 1080; `u` scales them to any 16:9 size.
#include "render/canvas.hpp"
#include "render/scene.hpp"
#include "sim/controller_registry.hpp"
#include "sim/scenario.hpp"

namespace stickslip::report {

using render::Color;

namespace theme {
// Same light theme as the video frames (src/render/frame.cpp).
inline constexpr Color page = Color::hex(0xEEF1F5);
inline constexpr Color card = Color::hex(0xFFFFFF);
inline constexpr Color card_border = Color::hex(0xD8DEE6);
inline constexpr Color header = Color::hex(0x1F2D3D);
inline constexpr Color header_text = Color::hex(0xFFFFFF);
inline constexpr Color header_muted = Color::hex(0xB8C4D1);
inline constexpr Color accent = Color::hex(0x5FA8D3);
inline constexpr Color text = Color::hex(0x1F2933);
inline constexpr Color text_secondary = Color::hex(0x52606D);
inline constexpr Color muted = Color::hex(0x7B8794);
inline constexpr Color rule = Color::hex(0xE4E8EE);
inline constexpr Color zebra = Color::hex(0xF7F9FB);
inline constexpr Color best_fill = Color::hex(0xE3F4EA);
inline constexpr Color best_text = Color::hex(0x1E7A46);
inline constexpr Color reference = Color::hex(0x5B6770);
inline constexpr Color pass = Color::hex(0x2E8B57);
inline constexpr Color fail = Color::hex(0xC0392B);
inline constexpr Color partial = Color::hex(0xC98A00);
inline constexpr Color not_evaluated = Color::hex(0x7B8794);
inline constexpr Color estimate = Color::hex(0xD9731F);  // observer estimates (dashed) over true values
}  // namespace theme

/// One colour per controller: line, bar and video title colour, from its registry entry.
/// Chosen apart from the signal colours of the videos (top drive orange, bit blue) and
/// readable on white.
inline Color controller_color(ControllerKind kind) { return Color::hex(controller_entry(kind).color_rgb); }

/// One line on what the controller does (cover page, index.html), from its registry entry.
inline const char* controller_blurb(ControllerKind kind) { return controller_entry(kind).blurb.c_str(); }

/// Type sizes at the 1920 x 1080 design size, px.
namespace type {
inline constexpr float page_title = 38;
inline constexpr float page_subtitle = 20;
inline constexpr float card_title = 22;
inline constexpr float body = 18;
inline constexpr float small = 15;
inline constexpr float table = 17;
inline constexpr float tick = 15;
inline constexpr float legend = 16;
}  // namespace type

inline constexpr float kDesignWidth = 1920, kDesignHeight = 1080;

}  // namespace stickslip::report
