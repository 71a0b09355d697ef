#pragma once
// Line charts (and grouped bar charts) on a Canvas: fixed axes with round ticks, tick labels,
// units, grid, series decimated to the pixel grid, legend and a "now" cursor. Used by the
// video frames and by the report pages.
#include <span>
#include <string>
#include <vector>

#include "render/canvas.hpp"
#include "render/theme.hpp"

namespace stickslip::render {

/// Round axis limits and ticks covering [lo, hi].
struct NiceAxis {
    double min = 0.0, max = 1.0, step = 0.2;
    std::vector<double> ticks = {};
    int decimals = 1;  ///< for tick labels
};
/// About `target_ticks` intervals with steps of 1, 2, 2.5 or 5 times a power of ten. An empty
/// or non-finite range becomes a unit one around it.
NiceAxis nice_axis(double lo, double hi, int target_ticks = 5);

/// A number for a label with `decimals` places and a true minus sign (U+2212).
std::string format_number(double value, int decimals);

struct AxisSpec {
    NiceAxis range;
    double scale = 1.0;         ///< labels show value / scale (e.g. 1000 for N m drawn in kN m)
    std::string unit;           ///< e.g. "rad/s", drawn at the end of the axis
    std::string label;          ///< e.g. "time", drawn with the unit: "time (s)"
    bool tick_labels = true;
    bool categorical = false;   ///< groups of bars: no numeric ticks or vertical grid
    bool reversed = false;      ///< y only: the maximum at the bottom (depth down)
    /// y only, > 0: a second scale on the right in another unit, value x factor (rpm beside
    /// rad/s: 60 / 2π), with round ticks of its own (secondary_ticks); leave room with
    /// PlotStyle::margin_right.
    double secondary_factor = 0.0;
    std::string secondary_unit = {};
};

/// A secondary axis's own round ticks: `primary` (value units) times `factor`, ticked at about
/// as many round steps of the second unit (rpm at 0, 20, 40 ... beside rad/s), only those
/// inside the primary range. Values in the second unit.
NiceAxis secondary_ticks(const NiceAxis& primary, double factor);

/// Room on the right for secondary tick labels of up to `digits` digits at the style's size, px.
float secondary_margin(const Canvas& canvas, float font_size, int digits = 3);

struct PlotStyle {
    float tick_font_size = 12.0f;
    float label_font_size = 12.0f;
    float tick_length = 4.0f;
    float line_width = 1.0f;    ///< axes and grid, px
    Color text = theme::plot_text;
    Color muted = theme::muted;
    Color grid = theme::grid;
    Color axis = theme::axis;
    Color background = theme::card;
    bool grid_x = true, grid_y = true;
    bool x_title_inline = false;  ///< x title after the last tick label instead of a row below
    /// Space between the frame and the data area, px; negative: computed from the labels.
    float margin_left = -1, margin_right = 8, margin_top = 18, margin_bottom = -1;
};

/// A series' range for an axis that rare spikes must not flatten: an end where the rarest
/// 0.2 % of the samples reach beyond the rest by more than half their span is cut to the rest
/// plus a tenth of it (`clipped`); the plots then clip those peaks and mark them.
struct ValueRange {
    double lo = 0.0, hi = 0.0;
    bool clipped = false;
};
ValueRange range_without_spikes(const std::vector<const std::vector<double>*>& series);

/// A stretch of a series beyond its axis, by its peak: marked where the plot clips it.
struct Excursion {
    double x = 0.0;     ///< where it peaks (time, s)
    double peak = 0.0;  ///< its value there
};
/// Appends the stretches of y beyond [lo, hi] (a few per series).
void find_excursions(std::span<const double> x, std::span<const double> y, double lo, double hi,
                     std::vector<Excursion>& out);

struct LegendEntry {
    std::string label;          ///< may use _ subscripts
    Stroke stroke;              ///< how the series is drawn
    bool swatch = false;        ///< draw a filled square (bars) instead of a line sample
};

/// Drops points that lie within `tolerance` px of the chord between their neighbours kept,
/// never making a segment longer than `max_segment` px (so a revealed line stays close to
/// "now"). Keys follow their points.
void simplify_polyline(std::span<const Vec2> points, std::span<const float> keys, float tolerance, float max_segment,
                       std::vector<Vec2>& out, std::vector<float>& out_keys);

class Plot {
public:
    static constexpr float kSimplifyTolerance = 0.15f;  ///< px
    static constexpr float kMaxSegment = 4.0f;          ///< px

    /// The data area is `frame` less the margins (tick labels below and left, the y unit above).
    Plot(const Canvas& canvas, const Rect& frame, AxisSpec x, AxisSpec y, PlotStyle style = {});

    const Rect& frame() const { return frame_; }
    const Rect& area() const { return area_; }
    const AxisSpec& x_axis() const { return x_; }
    const AxisSpec& y_axis() const { return y_; }
    const PlotStyle& style() const { return style_; }
    float to_px_x(double x) const;
    float to_px_y(double y) const;

    /// Width of the y tick labels plus spacing: the left margin this plot would compute, so
    /// stacked plots can share one.
    static float left_margin_for(const Canvas& canvas, const AxisSpec& y, const PlotStyle& style);

    /// Grid, axis lines, ticks, tick labels, the y unit at the top left and the x label.
    void draw_axes(Canvas& canvas) const;

    /// A line series, min/max decimated per pixel column (the shape is kept: every column's
    /// first, lowest, highest and last sample), clipped to the data area. With `reveal`, it is
    /// drawn progressively with x as the key (a live plot: up to "now"). NaN breaks the line.
    void draw_series(Canvas& canvas, std::span<const double> x, std::span<const double> y, const Stroke& stroke,
                     bool reveal = false) const;

    /// The last few samples up to `now` drawn directly: the revealed line ends at its last
    /// whole segment (at most kMaxSegment px back); this joins it to the sample itself.
    void draw_series_tail(Canvas& canvas, std::span<const double> x, std::span<const double> y, const Stroke& stroke,
                          std::size_t now) const;

    /// The excursions reached by `now`: a triangle on the data area's edge pointing out, and
    /// the largest one's value ("peak 276 kN m", the value / scale in `unit`) beside it.
    void draw_excursions(Canvas& canvas, const std::vector<Excursion>& all, double now, double scale,
                         const std::string& unit, float font_size) const;

    /// Vertical "now" line across the data area.
    void draw_cursor(Canvas& canvas, double x, Color color, float width = 1.0f) const;
    /// A dot on a value (the series' head at "now"), with a white ring.
    void draw_marker(Canvas& canvas, double x, double y, Color color, float radius = 3.5f) const;

    /// Grouped bars over categorical x: values[group][series]; x ticks are the group labels.
    /// Use an x AxisSpec whose range is [0, groups] (see bar_axis).
    void draw_bar_groups(Canvas& canvas, std::span<const std::string> group_labels,
                         const std::vector<std::vector<double>>& values, std::span<const Color> colors,
                         float group_fill = 0.75f) const;
    /// An x axis for draw_bar_groups: [0, groups], no numeric tick labels, no vertical grid.
    static AxisSpec bar_axis(int groups);

    /// Legend entries in one row starting at `at` (left, or right end with HAlign::Right),
    /// vertically centred on at.y; returns the row's width.
    static float draw_legend(Canvas& canvas, Vec2 at, std::span<const LegendEntry> entries, float font_size,
                             Color text, HAlign align = HAlign::Left);
    static float legend_width(const Canvas& canvas, std::span<const LegendEntry> entries, float font_size);

private:
    Rect frame_, area_;
    AxisSpec x_, y_;
    PlotStyle style_;
};

}  // namespace stickslip::render
