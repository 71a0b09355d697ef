#pragma once
// The picture of a card that shows a run at an instant ("picture": {"scenario": ...}): a
// drawing made for the card, not the video's dashboard shrunk onto it. The 3-D rig at that
// instant fills the left of the mat; its parts are named beside it, with leader lines, and
// the instant's speeds under them, every text at least 20 px at 720 lines.
#include "render/canvas.hpp"
#include "render/frame.hpp"

namespace stickslip::lesson {

/// The rig of `view`'s first run at simulated time `t_s` on `area` (the card's mat), styled as
/// `plan` (the view's frame plan) styles its scene.
void draw_rig_picture(render::Canvas& c, const render::Rect& area, const render::View& view,
                      const render::FramePlan& plan, double t_s);

}  // namespace stickslip::lesson
