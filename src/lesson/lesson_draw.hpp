#pragma once
// What a lesson draws over or instead of the renderer's frames: title and text cards, the
// lower-third caption, callouts on the rig and the plots, and a page zoomed onto a region.
// Pure functions on a Canvas (no GL), laid out on a 1280 x 720 design scaled to any 16:9 size.
#include <span>
#include <string_view>
#include <vector>

#include "lesson/lesson_spec.hpp"
#include "lesson/timeline.hpp"
#include "render/canvas.hpp"
#include "render/frame.hpp"

namespace stickslip::lesson {

/// Readable on a phone at 1280 x 720: no lesson text smaller than this (px at 720 lines), and
/// each text colour at least kMinContrast (WCAG's ratio) against what it is drawn on.
inline constexpr float kMinTextPx = 20.0f;
inline constexpr double kMinContrast = 4.5;

/// A text colour and its background, as the lesson draws them (for the contrast test).
struct Ink {
    const char* use;
    render::Color text, background;
};
/// Every text colour of the lesson's own drawing on its background.
std::span<const Ink> lesson_inks();
/// WCAG 2 contrast ratio of two opaque sRGB colours, 1 to 21.
double contrast_ratio(render::Color a, render::Color b);

/// Where a card's picture goes, px: 52 % of the width, at the right, 16:9.
render::Rect card_picture_area(const render::Canvas& c);

/// Refuses (InputError naming the lesson and the shot) a card whose text, wrapped at this
/// video size, is too high for the card. Needs no GL: call it before the runs.
void check_cards(const Lesson& lesson, int width, int height);

/// A title or text card: the lesson's title, the card's title and lines; beside them `picture`
/// (a page recorded on a canvas of card_picture_area's size) when given, or with `still` an empty
/// mat at card_picture_area, which the frame still is pasted into after rendering.
void draw_card(render::Canvas& c, const Lesson& lesson, const Shot& shot, const render::DrawList* picture,
               bool still = false);

/// Where a caption goes: the lower third; under the header (a view whose lower third holds what
/// the shot is about: a string's depth-time plot); or in the header band itself, over the
/// title, in a smaller face (a view with plots top and bottom: a bit that cuts rock's).
enum class CaptionBand { Bottom, Top, Header };
/// The caption (wrapped to two lines at most) in its band.
void draw_caption(render::Canvas& c, std::string_view text, CaptionBand band = CaptionBand::Bottom);

/// A freeze frame's "PAUSED" mark, in the header left of the clock.
void draw_freeze_mark(render::Canvas& c);

/// The callouts active at simulated time `t_s`, pointing at their parts in the view's frame
/// (`plan` is the view's frame plan at this canvas's size): a rig part where it is drawn, a
/// plot line at the callout's start.
void draw_callouts(render::Canvas& c, const render::View& view, const render::FramePlan& plan,
                   const std::vector<PlannedCallout>& callouts, double t_s);

}  // namespace stickslip::lesson
