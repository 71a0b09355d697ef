#pragma once
// The wave view of a lesson clip ("view": "wave", docs/lessons.md): a break-away's torsional
// wave seen travelling up a string. Left, the 3-D rig with its pipe coloured by element torque;
// right, the depth-time plot of string torque over the clip's few seconds only (time across,
// depth down), revealed up to "now", with the measured front drawn as it climbs from the bit
// to the top, marked on the pipe at the same depth, and its transit beside L/c. Pure drawing
// on a Canvas (the scene is a canvas item), laid out on a 1280 x 720 design; the bottom band
// is left for the lesson's caption.
#include <optional>
#include <vector>

#include "lesson/wave_front.hpp"
#include "render/canvas.hpp"
#include "render/frame.hpp"

namespace stickslip::lesson {

/// No text of the wave view is smaller than this, px (em size) at 720 lines.
inline constexpr float kWaveMinTextPx = 18.0f;

/// What stays the same over a wave shot's frames.
struct WavePlan {
    render::FramePlan frame;        ///< the run view's plan: its title
    /// The torque colours of the window: its own range in fine levels, so that a wave of a few
    /// hundred N m moves a level edge (the run's 0-15 kN m scale would show one flat colour).
    render::NiceAxis torque;
    render::SceneStyle style;
    std::optional<render::Plot> plot;  ///< the depth-time plot over the window
    render::DepthTimeMap cells;     ///< its cells, the window's samples only
    WaveFront front;
    render::Rect header, rig_card, scene, plot_card, colorbar;
    float readout_y = 0;            ///< baseline of the transit line under the plot
    double from_s = 0, to_s = 0;    ///< the window, s
};

/// Plans the wave view of `view` (a single string run) over [from_s, to_s], with the front of
/// the break-away at front.slip_s.
WavePlan plan_wave(const render::Canvas& c, const render::View& view, double from_s, double to_s, WaveFront front);

/// The wave view at simulated time `t_s`; `speed` (simulated s per video s) is shown in the
/// header when it is slow motion.
void draw_wave(render::Canvas& c, const render::View& view, const WavePlan& plan, double t_s, double speed);

}  // namespace stickslip::lesson
