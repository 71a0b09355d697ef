#pragma once
// What a lesson draws over or instead of the renderer's frames: title and text cards, the
// lower-third caption, callouts on the rig and the plots, and a page zoomed onto a region.
// Pure functions on a Canvas (no GL), laid out on a 1280 x 720 design scaled to any 16:9 size.
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "lesson/lesson_spec.hpp"
#include "lesson/timeline.hpp"
#include "lesson/lesson_video.hpp"
#include "render/canvas.hpp"
#include "render/frame.hpp"
#include "render/frame_boxes.hpp"
#include "render/legibility.hpp"

namespace stickslip::lesson {

/// A text colour and its background, as the lesson draws them (for the contrast test).
struct Ink {
    const char* use;
    render::Color text, background;
};
/// Every text colour of the lesson's own drawing on its background.
std::span<const Ink> lesson_inks();
using render::contrast_ratio;
using render::kMinContrast;

/// Design px (of 720) at the bottom of every shot kept for its caption: two lines. Views leave
/// it empty (View::caption_band), cards and pages end above it.
inline constexpr float kCaptionBand = 84.0f;

/// The caption band of a canvas, px.
render::Rect caption_band(const render::Canvas& c);

/// Where a card's picture goes, px: 52 % of the width, at the right, 16:9.
render::Rect card_picture_area(const render::Canvas& c);

/// Refuses (InputError naming the lesson and the shot) a card whose text, wrapped at this
/// video size, is too high for the card. Needs no GL: call it before the runs.
void check_cards(const Lesson& lesson, int width, int height);

/// What a caption looks like in the band: its lines (at most two fit) and its box.
struct CaptionLayout {
    render::Rect box;
    std::vector<std::string> lines;
    render::TextStyle style;
    float line_height = 0, pad = 0;
};
CaptionLayout caption_layout(const render::Canvas& c, std::string_view text);

/// Where a lesson's texts go in one shot, fixed for the shot: the boxes they must not cover
/// (a view's data areas, axes, legends, badge, colour bar, readouts, rig; a card's text and
/// picture; a page) and each callout's label box, placed by the tool clear of them all.
struct ShotLayout {
    std::vector<render::Box> protect;
    std::vector<render::Rect> callout_boxes;  ///< per PlannedCallout of the shot
    /// A page's callouts, which stand still (shown at rest after the zoom): per PlannedCallout,
    /// the cell's box on the frame (ringed) and where the arrow ends on it.
    std::vector<render::Rect> cells;
    std::vector<render::Vec2> cell_tips;
};

/// What the lesson draws over frame j of a shot: the caption and the callouts shown, each
/// with its label box and the point its arrow ends on.
struct Overlay {
    std::optional<CaptionLayout> caption;
    struct Arrow {
        std::size_t callout;  ///< index into the shot's PlannedCallouts
        render::Rect box;
        render::Vec2 tip;
        std::optional<render::Rect> ring = {};  ///< a page's map cell, ringed
    };
    std::vector<Arrow> callouts;
};

/// A clip's layout; InputError (the lesson file and the callout's path) for a callout whose
/// label finds no place that covers nothing.
ShotLayout clip_layout(const render::Canvas& c, const Lesson& lesson, const render::View& view,
                       const render::FramePlan& plan, const std::vector<PlannedCallout>& callouts);
/// A card's layout (no callouts).
ShotLayout card_layout(const render::Canvas& c, const Lesson& lesson, const Shot& shot);
/// A page's: what the page shows at the zoom's end is protected; each callout's map cell is
/// found among the page's marks (InputError naming the callout when it is not there) and its
/// label placed clear of the page, the band and the other labels.
ShotLayout page_layout(const render::Canvas& c, const Lesson& lesson, const Shot& shot, const PlannedShot& planned,
                       const ShotSources& sources, std::size_t s);
/// The frame's height a page shot keeps clear at the bottom: the caption band when it has captions.
float page_reserved(const render::Canvas& c, const Shot& shot);

/// Shot s laid out once for all its frames: a clip's windowed view (clip_view) and its frame
/// plan, and the shot's layout. The one selection the painter, check_layout and the layout
/// tests share, so that what is checked is what is drawn.
struct LaidOutShot {
    std::optional<render::View> view;        ///< clips only
    std::optional<render::FramePlan> plan;   ///< clips only
    ShotLayout layout;
    const render::View* view_or_null() const { return view ? &*view : nullptr; }
    const render::FramePlan* plan_or_null() const { return plan ? &*plan : nullptr; }
};
LaidOutShot lay_out_shot(const render::Canvas& c, const Lesson& lesson, const LessonPlan& plan,
                         const ShotSources& sources, std::size_t s);

/// The overlay of frame j of shot s (`view`, `plan`: the shot's view and frame plan, clips only).
Overlay overlay_at(const render::Canvas& c, const LessonPlan& plan, std::size_t s, std::size_t j,
                   const ShotLayout& layout, const render::View* view, const render::FramePlan* frame_plan);

/// Where a callout's arrow ends at simulated time `t_s`: a rig part where the scene draws it, a
/// trace's point at its `at` time or, without one, at t_s.
render::Vec2 callout_tip(const render::View& view, const render::FramePlan& plan, const PlannedCallout& k, double t_s);
/// Where a callout's arrow from its label box `r` to `tip` starts: the box's edge nearest the tip.
render::Vec2 arrow_start(const render::Rect& r, render::Vec2 tip);
/// The data area a trace callout points into (nullptr: a rig part).
const render::Plot* callout_plot(const render::FramePlan& plan, const PlannedCallout& k);

/// Refuses (InputError naming the lesson and the shot or callout) a lesson whose text cannot be
/// placed without covering what its shots show: a caption over two lines in the band, a callout
/// with no room for its label or whose arrow would end outside its plot's data area. No GL.
void check_layout(const Lesson& lesson, const LessonPlan& plan, const ShotSources& sources, int width, int height);

/// A title or text card: the lesson's title, the card's title and lines; beside them `picture`
/// (a page recorded on a canvas of card_picture_area's size) when given, or with `still` an empty
/// mat at card_picture_area, which the frame still is pasted into after rendering.
void draw_card(render::Canvas& c, const Lesson& lesson, const Shot& shot, const render::DrawList* picture,
               bool still = false);

/// The caption laid out by caption_layout.
void draw_caption(render::Canvas& c, const CaptionLayout& caption);

/// A freeze frame's "PAUSED" mark, in the header left of the clock.
void draw_freeze_mark(render::Canvas& c);

/// The overlay's callouts: an arrow from each label box to its tip.
void draw_callouts(render::Canvas& c, const PlannedShot& shot, const Overlay& overlay);

}  // namespace stickslip::lesson
