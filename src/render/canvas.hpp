#pragma once
// The 2-D drawing layer shared by video frames and report pages: filled and rounded rects,
// anti-aliased lines and polylines of any pixel width, dashes, circles, text, clipping, and
// 3-D rig scenes placed in rectangles. A Canvas records into a DrawList (plain vertex and
// command arrays, no GL); the GL back end draws a DrawList. Coordinates are pixels, origin at
// the top left, y down; a pixel's centre is at (x + 0.5, y + 0.5).
//
// Anti-aliasing is analytic (a one-pixel alpha fringe around every shape, as Dear ImGui does),
// so 2-D content needs no multisampling; the 3-D scenes are multisampled.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "render/font.hpp"
#include "render/scene.hpp"
#include "render/types.hpp"

namespace stickslip::render {

enum class HAlign { Left, Center, Right };
enum class VAlign {
    Baseline,  ///< y is the baseline
    Top,       ///< y is the top of the tallest glyphs (ascent)
    Middle,    ///< y is half the cap height above the baseline: centres text on a line
    Bottom,    ///< y is the bottom of descenders
};

struct TextStyle {
    float size = 14.0f;                       ///< em size, px
    Color color = Color::hex(0x1F2933);
    FontFace face = FontFace::Regular;
    HAlign halign = HAlign::Left;
    VAlign valign = VAlign::Baseline;
    bool subscripts = false;                  ///< "T_m", "ω_{ref}" draw the part after '_' lowered and smaller
    /// A label a plot draws on its own data area on purpose (a threshold's name, a marked peak):
    /// the page check lets it lie there, inside that one area (report/page_check.hpp).
    bool in_plot = false;
};

struct Stroke {
    float width = 1.0f;     ///< px
    Color color = Color::hex(0x1F2933);
    float dash = 0.0f;      ///< dash length, px; 0 draws a solid line
    float gap = 0.0f;       ///< gap between dashes, px
};

struct DrawVertex {
    float x, y;             ///< px
    float u, v;             ///< atlas texture coordinates
    std::uint8_t r, g, b, a;
};

/// A 3-D rig drawn into a rectangle of the canvas.
struct SceneItem {
    Rect viewport;
    SceneState state;
    SceneStyle style;
};

/// What a canvas recorded: triangles with per-vertex colour and atlas coordinates, in
/// commands drawn in order.
struct DrawList {
    struct Command {
        enum class Kind : std::uint8_t { Triangles, Scene, Clip };
        Kind kind = Kind::Triangles;
        std::uint32_t first_index = 0;  ///< Triangles
        std::uint32_t index_count = 0;  ///< Triangles
        int reveal = -1;                ///< Triangles: index into reveals, or -1 for always all
        int scene = -1;                 ///< Scene: index into scenes
        bool clip_enabled = false;      ///< Clip
        Rect clip;                      ///< Clip
    };
    /// Triangles drawn only up to a key (the time axis of a live plot): the first
    /// `index_counts[i]` indices are drawn once the key reaches `keys[i]`.
    struct Reveal {
        std::vector<float> keys;
        std::vector<std::uint32_t> index_counts;
        /// Indices to draw for a key (0 before the first mark).
        std::uint32_t count_at(float key) const;
    };
    /// Where a string was drawn, how large and in which colour on what, for layout and
    /// legibility checks (overlap, clipping, size, contrast).
    struct TextRun {
        Rect bounds;
        std::string text;
        float size = 0;      ///< em size, px
        Color color;
        Color background;    ///< the recorded fills under the text's centre, composited
        bool in_plot = false;  ///< TextStyle::in_plot
    };
    /// An area filled (rects, rounded rects by their bounds, scene backgrounds), recorded with
    /// the texts: what a text is drawn on.
    struct Fill {
        Rect rect;
        Color color;
    };
    /// A box the drawing names for whoever lays text over the picture (a lesson's callout on a
    /// map cell): its kind (e.g. "map cell"), the series it belongs to (a controller) and its
    /// data coordinates. Recorded always; placed by append as the picture is.
    struct Mark {
        std::string kind, series;
        double x = 0, y = 0;
        Rect box;
    };

    /// A plot's data area and its frame (the area with its axes' labels), recorded with the
    /// texts by Plot::draw_axes and the report's heatmaps: what texts must leave visible, and
    /// whose x axis needs its unit.
    struct PlotArea {
        Rect area, frame;
        std::string x_unit, x_label;  ///< the x axis's, "s" and "time" for a time axis
        bool x_tick_labels = true;    ///< false: a stacked plot's x axis, labelled on the plot below
    };

    std::vector<DrawVertex> vertices;
    std::vector<std::uint32_t> indices;
    std::vector<Command> commands;
    std::vector<Reveal> reveals;
    std::vector<SceneItem> scenes;
    std::vector<TextRun> texts;
    std::vector<Fill> fills;
    std::vector<Mark> marks;
    std::vector<PlotArea> plots;
};

class Canvas {
public:
    /// A canvas of the given size in pixels; text uses FontAtlas::shared().
    Canvas(float width, float height);
    /// The same with text from `fonts` (which must outlive the canvas and whatever renders it).
    Canvas(float width, float height, FontAtlas& fonts);

    float width() const { return width_; }
    float height() const { return height_; }
    Rect bounds() const { return {0, 0, width_, height_}; }
    FontAtlas& fonts() const { return *fonts_; }

    /// Empties the recording, keeping its storage (no allocation when a frame is redrawn).
    void clear();
    /// Whether text runs (and the fills under them) are recorded in the DrawList (for tests and
    /// layout checks); on by default.
    void set_record_text(bool on) { record_text_ = on; }
    /// Names a box of the picture (DrawList::Mark).
    void mark(DrawList::Mark m) { list_.marks.push_back(std::move(m)); }
    /// Records a plot's data area with the texts (Plot::draw_axes does for its plots).
    void record_plot(const DrawList::PlotArea& plot);

    // Shapes. Fills with straight edges on whole pixels stay crisp.
    void fill_rect(const Rect& r, Color c);
    void fill_rect_gradient(const Rect& r, Color top, Color bottom);
    void fill_rounded_rect(const Rect& r, float radius, Color c);
    void stroke_rect(const Rect& r, float width, Color c);
    void stroke_rounded_rect(const Rect& r, float radius, float width, Color c);
    void fill_circle(Vec2 centre, float radius, Color c);
    void stroke_circle(Vec2 centre, float radius, float width, Color c);
    /// A convex polygon, points in either winding.
    void fill_convex(std::span<const Vec2> points, Color c);
    /// Rectangles without the anti-aliasing fringe, for heat maps whose cells tile on whole
    /// pixels (fringes would leave seams between neighbours).
    void fill_cells(std::span<const Rect> cells, std::span<const Color> colors);

    /// A straight line, butt ends; a 1 px line on a pixel centre (x + 0.5) is one pixel wide.
    void line(Vec2 a, Vec2 b, const Stroke& stroke);
    /// An open polyline with mitred joins (clipped past a limit). With `reveal_keys` (one per
    /// point, non-decreasing) it is recorded as its own Reveal: segment i is drawn once the
    /// renderer's reveal key reaches reveal_keys[i + 1] (a live plot's history up to "now").
    void polyline(std::span<const Vec2> points, const Stroke& stroke, std::span<const float> reveal_keys = {});

    // Text, UTF-8. Returns the advance width, px. The baseline is snapped to whole pixels.
    float text(Vec2 at, std::string_view utf8, const TextStyle& style);
    float text_width(std::string_view utf8, const TextStyle& style) const;
    FontMetrics font_metrics(const TextStyle& style) const;
    /// The box the text would occupy if drawn at `at` (ascent to descent, advance width).
    Rect text_bounds(Vec2 at, std::string_view utf8, const TextStyle& style) const;

    /// Clip everything that follows to `r` (intersected with the current clip) until pop_clip.
    void push_clip(const Rect& r);
    void pop_clip();

    /// Records another canvas's recording (the same font atlas), every point p drawn at
    /// p * scale + offset: a page shown small beside a card, or zoomed onto a region. Its
    /// clips are kept inside this canvas's current clip.
    void append(const DrawList& other, float scale, Vec2 offset);

    /// A 3-D rig scene filling `viewport` (drawn over what is below, under what follows).
    void scene(const Rect& viewport, const SceneState& state, const SceneStyle& style);

    /// The recording so far (pending triangles are closed into a command first).
    const DrawList& list() const;

private:
    void flush_command() const;
    std::uint32_t vertex(Vec2 p, Color c);
    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
    void fill_convex_aa(std::span<const Vec2> points, Color c);
    void stroke_polyline(std::span<const Vec2> points, float width, Color c, bool closed,
                         std::span<const float> keys);
    void rounded_rect_path(const Rect& r, float radius, std::vector<Vec2>& out) const;
    std::vector<Vec2>& circle_path(Vec2 centre, float radius);
    void set_clip_command();
    void record_fill(const Rect& r, Color c);
    Color background_at(Vec2 p) const;

    float width_, height_;
    FontAtlas* fonts_;
    mutable DrawList list_;
    mutable std::uint32_t command_start_ = 0;  // first index not yet in a command
    bool record_text_ = true;
    std::vector<Rect> clip_stack_;
    // Scratch buffers reused across calls.
    std::vector<Vec2> path_, normals_, dash_points_;
    std::vector<float> dash_keys_;
    std::vector<Vec2> stroke_points_, stroke_normals_;
    std::vector<float> stroke_keys_;
    std::vector<GlyphQuad> glyphs_;
    float white_u_, white_v_;
};

/// Breaks text into lines no wider than `width` at spaces (a word wider than that stays whole).
std::vector<std::string> wrap_text(const Canvas& c, std::string_view text, const TextStyle& style, float width);

}  // namespace stickslip::render
