#pragma once
// Video frames as data: the layout of a view (Single or Quad), its fixed scales, and the three
// layers a frame is drawn in: static (drawn once per view), series (the plot lines, drawn once
// and revealed up to "now"), dynamic (scene, cursor, readouts: drawn per frame). Pure
// functions on a Canvas; no GL.
#include <cstddef>
#include <string>
#include <vector>

#include "sim/bit_state.hpp"

#include "render/canvas.hpp"
#include "render/frame_axial.hpp"
#include "render/frame_renderer.hpp"
#include "render/plot.hpp"

namespace stickslip::render {

/// Scales fixed for a whole video, from the whole traces of every run (so tiles compare).
struct FrameScales {
    AxisSpec time;            ///< s
    AxisSpec speed;           ///< rad/s: bit, top drive and reference (the observer is clipped)
    AxisSpec torque;          ///< N m, labelled in torque_unit: T_m and T_f
    NiceAxis string_torque;   ///< N m: the string's colour map range and the colour bar's ticks (string runs: every element's torque)
    double torque_scale = 1.0;     ///< 1000 when torques are labelled in kN m
    const char* torque_unit = "N m";
    double end_time_s = 0.0;
    double axis_from_s = 0.0, axis_to_s = 0.0;  ///< the time axis's span before rounding (View's window or the run)
    /// The torque axis leaves out rare peaks (a quad view: a step's t = 0 spike must not
    /// flatten every other curve); the plots clip them and mark where they are.
    bool torque_clipped = false;
};



/// Throws InvalidView if the view cannot be drawn.
void validate_view(const View& view);

FrameScales frame_scales(const View& view);

/// Display name of a controller: "PID", "SMC", "TF-SMC", "TF-SMC-PID", "Open loop".
const char* controller_display_name(ControllerKind kind);

/// Where the parts of one run go.
struct TileLayout {
    Rect card;          ///< the tile's (single: the rig card's) background
    Rect scene;         ///< the 3-D viewport
    Rect badge_anchor;  ///< STICK/SLIP badge: right end at x + w, centred on y + h/2
    Rect colorbar;      ///< single only: the vertical colour bar
    Rect readouts;      ///< single: 2x2 readout grid; quad: the header row's right part (4 x 2: a second header row)
    Rect speed_card, torque_card;  ///< single only: the plot cards
    Rect speed_plot, torque_plot;  ///< plot frames (axes and labels inside)
    Rect depth_card, depth_plot;   ///< single string run only: the depth-time plot of string torque (else empty)
    Rect depth_colorbar;           ///< its horizontal colour bar, in the card's title row
    /// A bit that cuts rock (else empty): the weight on bit under the torques (every layout) and
    /// the rate of penetration under it (single only, on the card `bit_card` with it).
    Rect bit_card, wob_plot, rop_plot;
    Vec2 title_at;      ///< baseline start of the run's title
};

struct FrameLayout {
    Layout layout = Layout::Single;
    float width = 0, height = 0;
    float unit = 1;     ///< px per design unit (the design is 1280 x 720)
    Rect header;
    Rect progress;      ///< thin bar under the header showing t / duration
    Rect legend;        ///< quad only: shared legend strip
    Rect colorbar;      ///< quad only: horizontal colour bar in the legend strip
    float title_size = 0;  ///< px: the tiles' run titles (bold); set by frame_layout
    Rect caption_band;  ///< the strip at the bottom kept for a lesson's captions (empty: none)
    std::vector<TileLayout> tiles;
};

/// Layout for `tiles` runs at this size (quad: 1 to 4 in 2 x 2, 5 to kMaxQuadRuns in 4 x 2,
/// row by row). `depth_panel` (single only): a third plot card, the depth-time plot of a
/// string run, under the speeds and torques. `bit_panels`: a bit that cuts rock, whose weight on
/// bit (and in the single view its rate of penetration) is plotted under the torques.
/// `caption_band` (design px): a strip at the bottom the tiles leave empty (View::caption_band).
FrameLayout frame_layout(Layout layout, float width, float height, int tiles, bool depth_panel = false,
                         bool bit_panels = false, float caption_band = 0.0f);

/// Whether a run has per-element samples (a string plant, docs/model.md §8).
bool is_string_run(const Trace& trace);

/// The depth-time plot's cells (string runs): drawn whole with the static layer, and each
/// frame covers the columns after "now", so a frame costs one rectangle, not the map.
struct DepthTimeMap {
    std::vector<Rect> cells;         ///< whole pixels; neighbouring elements on one colour level merged
    std::vector<Color> colors;       ///< per cell: the torque colour of the column's mean torque
    std::vector<float> column_keys;  ///< per pixel column from extent.x: time of its last sample, s
    Rect extent;                     ///< all columns by the string's depth, px (inside the axes)
    /// Columns shown at time `now`, s: those whose last sample is at or before it.
    std::size_t columns_at(float now) const;
};

/// One pixel column of plot `p` per time bin (the mean torque of its samples, so no wave is
/// aliased away), each element's cell spanning its depths; empty for a two-mass trace.
DepthTimeMap depth_time_map(const Trace& trace, const Plot& p, const std::vector<double>& node_depth_m,
                            const SceneStyle& style);

/// Everything about a view that stays the same from frame to frame.
struct FramePlan {
    FrameLayout layout;
    FrameScales scales;
    std::vector<Plot> speed_plots, torque_plots;  ///< per tile
    std::vector<std::vector<Excursion>> torque_excursions;  ///< per tile: T_m and T_f beyond the axis
    std::vector<Plot> depth_plots;                ///< single string run: the depth-time plot
    std::vector<Plot> wob_plots, rop_plots;       ///< a bit that cuts rock: per tile (ROP: single only)
    AxialView axial;                              ///< a bit that cuts rock: its axial series
    std::vector<double> node_depth_m;             ///< string runs: depth of each node, m
    DepthTimeMap depth_map;                       ///< single string run: the depth-time plot's cells
    std::vector<std::vector<BitState>> bit_states;  ///< per tile, per sample: the badge (sim/bit_state.hpp)
    /// The friction law: per tile, per sample, how high the bit hangs above the rock off bottom
    /// (off_bottom_lifts); a tile's is empty when its bit is on bottom throughout.
    std::vector<std::vector<float>> off_bottom_lift;
    SceneStyle scene_style;
    std::string title, subtitle;
    bool title_subscripts = false;                ///< the title's "W_ob"-style symbols drawn as subscripts
    bool subtitle_subscripts = false;             ///< the same for the subtitle ("W_0 100 kN")
    std::vector<std::string> run_titles;          ///< per tile
};

/// Builds the plan (validating the view). The canvas gives the size and measures text.
FramePlan plan_frame(const Canvas& canvas, const View& view);

/// Backgrounds, header, cards, axes, legends, colour bars, captions.
void draw_static_layer(Canvas& canvas, const View& view, const FramePlan& plan);
/// Every plot line over the whole run, recorded as reveals keyed by time.
void draw_series_layer(Canvas& canvas, const View& view, const FramePlan& plan);
/// Scenes, STICK/SLIP badges, cursors, series heads, readouts, time and progress at `sample`.
void draw_dynamic_layer(Canvas& canvas, const View& view, const FramePlan& plan, std::size_t sample);

/// The rig's axial state of tile `tile` at `sample` as the scene draws it: a bit that cuts rock's
/// (scene_axial), or the friction law's bit hanging off bottom (FramePlan::off_bottom_lift).
SceneAxial tile_axial(const FramePlan& plan, std::size_t tile, std::size_t sample);

/// Time of a sample, s (the series layer's reveal key for that frame).
float reveal_key(const View& view, std::size_t sample);

}  // namespace stickslip::render
