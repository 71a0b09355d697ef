#pragma once
// The boxes of a view's frames that a lesson's captions and callouts must never cover: the
// header (title, clock), every plot's data area, every text the frame draws (axis ticks and
// titles, legends, card titles, readout labels and values, colour-bar labels), the badges, the
// colour bars, the readouts and the rig with its part labels. Pure: drawn on a scratch canvas,
// no GL.
#include <string>
#include <vector>

#include "render/frame.hpp"

namespace stickslip::render {

struct Box {
    Rect rect;
    std::string what;  ///< "data area of tile 1's speed plot", "text 'rad/s'", for messages
};

/// Every box the view's frames draw that must stay visible, at the canvas's size. The dynamic
/// texts (clock, readouts, part labels) are taken at the first, middle and last samples.
std::vector<Box> protected_boxes(const Canvas& measure, const View& view, const FramePlan& plan);

/// The first box of `boxes` that `r` overlaps, or nullptr.
const Box* first_overlap(const Rect& r, const std::vector<Box>& boxes);

/// The first box of `boxes` that the line from `from` to `tip` passes through, leaving out the
/// boxes `tip` lies in (what an arrow points into), or nullptr.
const Box* first_crossed(Vec2 from, Vec2 tip, const std::vector<Box>& boxes);

}  // namespace stickslip::render
