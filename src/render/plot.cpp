#include "render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace stickslip::render {

NiceAxis nice_axis(double lo, double hi, int target_ticks) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) lo = hi = 0.0;
    if (lo > hi) std::swap(lo, hi);
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
        const double pad = std::abs(hi) > 0 ? std::abs(hi) * 0.1 : 1.0;
        lo -= pad;
        hi += pad;
    }
    target_ticks = std::max(target_ticks, 1);
    const double raw = (hi - lo) / target_ticks;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double fraction = raw / magnitude;
    double nice = 10.0;
    for (double candidate : {1.0, 2.0, 2.5, 5.0, 10.0}) {
        if (fraction <= candidate * (1.0 + 1e-9)) {
            nice = candidate;
            break;
        }
    }
    NiceAxis a;
    a.step = nice * magnitude;
    // Snap to the step grid; the small slack keeps 60.000000001 from adding a tick.
    a.min = std::floor(lo / a.step + 1e-9) * a.step;
    a.max = std::ceil(hi / a.step - 1e-9) * a.step;
    const int count = static_cast<int>(std::lround((a.max - a.min) / a.step));
    for (int i = 0; i <= count; ++i) {
        double t = a.min + a.step * i;
        if (std::abs(t) < a.step * 1e-9) t = 0.0;
        a.ticks.push_back(t);
    }
    const double digits = -std::floor(std::log10(a.step) + 1e-9);
    a.decimals = std::max(0, static_cast<int>(digits) + (nice == 2.5 ? 1 : 0));
    return a;
}

std::string format_number(double value, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 12), std::abs(value));
    // "-0.0" would be odd: a value that rounds to zero has no sign.
    bool zero = true;
    for (const char* p = buf; *p; ++p) {
        if (*p >= '1' && *p <= '9') zero = false;
    }
    std::string out;
    if (value < 0 && !zero) out = "\xE2\x88\x92";  // U+2212 minus sign
    out += buf;
    return out;
}

void simplify_polyline(std::span<const Vec2> points, std::span<const float> keys, float tolerance,
                       float max_segment, std::vector<Vec2>& out, std::vector<float>& out_keys) {
    out.clear();
    out_keys.clear();
    const std::size_t n = points.size();
    if (n == 0) return;
    const bool with_keys = keys.size() == n;
    const auto keep = [&](std::size_t i) {
        out.push_back(points[i]);
        if (with_keys) out_keys.push_back(keys[i]);
    };
    keep(0);
    std::size_t anchor = 0;
    for (std::size_t i = 2; i < n; ++i) {
        // Can the chord anchor -> i stand for every point in between?
        const Vec2 a = points[anchor], b = points[i];
        const Vec2 d = b - a;
        const float len = std::sqrt(d.x * d.x + d.y * d.y);
        bool fits = len <= max_segment;
        for (std::size_t j = anchor + 1; fits && j < i; ++j) {
            const Vec2 p = points[j] - a;
            const float dist = len > 0 ? std::abs(p.x * d.y - p.y * d.x) / len : std::sqrt(p.x * p.x + p.y * p.y);
            fits = dist <= tolerance;
        }
        if (!fits) {
            anchor = i - 1;
            keep(anchor);
        }
    }
    if (n > 1) keep(n - 1);
}

namespace {
float crisp(float v) { return std::floor(v) + 0.5f; }
int tick_decimals(const AxisSpec& axis) {
    // Ticks in a scaled unit (N m shown as kN m) need the step's decimals in that unit.
    const double step = axis.range.step / axis.scale;
    return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)) +
                           (std::abs(step / std::pow(10.0, std::floor(std::log10(step) + 1e-9)) - 2.5) < 1e-6 ? 1 : 0));
}
std::string axis_title(const AxisSpec& axis) {
    if (axis.label.empty()) return axis.unit;
    if (axis.unit.empty()) return axis.label;
    return axis.label + " (" + axis.unit + ")";
}
}  // namespace

float Plot::left_margin_for(const Canvas& canvas, const AxisSpec& y, const PlotStyle& style) {
    if (!y.tick_labels) return style.tick_length + 4;
    TextStyle ts;
    ts.size = style.tick_font_size;
    float widest = 0;
    const int decimals = tick_decimals(y);
    for (double t : y.range.ticks) widest = std::max(widest, canvas.text_width(format_number(t / y.scale, decimals), ts));
    return std::ceil(widest + style.tick_length + 6);
}

Plot::Plot(const Canvas& canvas, const Rect& frame, AxisSpec x, AxisSpec y, PlotStyle style)
    : frame_(frame), x_(std::move(x)), y_(std::move(y)), style_(style) {
    const float left = style_.margin_left >= 0 ? style_.margin_left : left_margin_for(canvas, y_, style_);
    float bottom = style_.margin_bottom;
    if (bottom < 0) {
        bottom = style_.tick_length + 2;
        if (x_.tick_labels) bottom += 3 + style_.tick_font_size * 1.2f;
        if (x_.tick_labels && !axis_title(x_).empty() && !style_.x_title_inline) {
            bottom += 2 + style_.label_font_size * 1.2f;
        }
        bottom = std::ceil(bottom);
    }
    area_ = {std::round(frame.x + left), std::round(frame.y + style_.margin_top),
             std::round(frame.w - left - style_.margin_right), std::round(frame.h - style_.margin_top - bottom)};
}

float Plot::to_px_x(double x) const {
    const double t = (x - x_.range.min) / (x_.range.max - x_.range.min);
    return area_.x + static_cast<float>(t * area_.w);
}

float Plot::to_px_y(double y) const {
    double t = (y - y_.range.min) / (y_.range.max - y_.range.min);
    if (y_.reversed) t = 1.0 - t;
    return area_.bottom() - static_cast<float>(t * area_.h);
}

NiceAxis secondary_ticks(const NiceAxis& primary, double factor) {
    const double lo = primary.min * factor, hi = primary.max * factor;
    const int intervals = std::max(1, static_cast<int>(primary.ticks.size()) - 1);
    NiceAxis a = nice_axis(lo, hi, intervals);
    // nice_axis rounds outwards; a second scale must stay within the plot.
    const double slack = 1e-9 * std::max(1.0, std::abs(hi - lo));
    std::erase_if(a.ticks, [&](double t) { return t < lo - slack || t > hi + slack; });
    a.min = lo;
    a.max = hi;
    return a;
}

float secondary_margin(const Canvas& canvas, float font_size, int digits) {
    TextStyle t;
    t.size = font_size;
    // The labels, their own tick marks (about half the font size) and a gap.
    return std::ceil(canvas.text_width(std::string(static_cast<std::size_t>(digits), '0'), t) + 8 + 0.5f * font_size);
}

void Plot::draw_axes(Canvas& canvas) const {
    canvas.record_plot({area_, frame_, x_.categorical ? "" : x_.unit, x_.label, x_.tick_labels && !x_.categorical});
    const float lw = style_.line_width;
    TextStyle tick;
    tick.size = style_.tick_font_size;
    tick.color = style_.muted;
    // Grid first, then axes over it.
    if (style_.grid_y) {
        for (double t : y_.range.ticks) {
            const float py = crisp(to_px_y(t));
            if (std::abs(py - area_.bottom()) < 1.0f) continue;
            canvas.line({area_.x, py}, {area_.right(), py}, {lw, style_.grid});
        }
    }
    if (style_.grid_x && !x_.categorical) {
        for (double t : x_.range.ticks) {
            const float px = crisp(to_px_x(t));
            if (std::abs(px - area_.x) < 1.0f) continue;
            canvas.line({px, area_.y}, {px, area_.bottom()}, {lw, style_.grid});
        }
    }
    const float x_axis_y = crisp(area_.bottom() - 1);
    const float y_axis_x = crisp(area_.x);
    canvas.line({area_.x, x_axis_y}, {area_.right(), x_axis_y}, {lw, style_.axis});
    canvas.line({y_axis_x, area_.y}, {y_axis_x, area_.bottom()}, {lw, style_.axis});
    // Y ticks and labels.
    const int y_decimals = tick_decimals(y_);
    tick.halign = HAlign::Right;
    tick.valign = VAlign::Middle;
    for (double t : y_.range.ticks) {
        const float py = crisp(to_px_y(t));
        canvas.line({area_.x - style_.tick_length, py}, {area_.x, py}, {lw, style_.axis});
        if (y_.tick_labels) {
            canvas.text({area_.x - style_.tick_length - 4, py}, format_number(t / y_.scale, y_decimals), tick);
        }
    }
    if (y_.secondary_factor > 0.0 && y_.tick_labels) {
        // The same ticks in the second unit on the right (rpm beside rad/s).
        TextStyle right = tick;
        right.halign = HAlign::Left;
        // Its own round ticks (0, 20, 40 rpm), not the left's converted (48, 95, 143).
        const NiceAxis second = secondary_ticks(y_.range, y_.secondary_factor / y_.scale);
        // The x axis's last tick label sits under the lowest of them: where they would touch,
        // that one keeps its tick mark only.
        Rect last_x{};
        if (!x_.categorical && x_.tick_labels && !x_.range.ticks.empty()) {
            TextStyle xt = tick;
            xt.halign = HAlign::Center;
            xt.valign = VAlign::Top;
            const double t = x_.range.ticks.back();
            last_x = canvas.text_bounds({crisp(to_px_x(t)), area_.bottom() + style_.tick_length + 3},
                                        format_number(t / x_.scale, tick_decimals(x_)), xt);
        }
        for (double t : second.ticks) {
            const float py = crisp(to_px_y(t / (y_.secondary_factor / y_.scale)));
            canvas.line({area_.right(), py}, {area_.right() + style_.tick_length, py}, {lw, style_.axis});
            const Vec2 at{area_.right() + style_.tick_length + 3, py};
            const std::string label = format_number(t, second.decimals);
            if (last_x.w > 0 && canvas.text_bounds(at, label, right).inset(1).intersects(last_x.inset(1))) continue;
            canvas.text(at, label, right);
        }
        // The unit above the plot's right end, clear of the labels' column (as the left's is).
        right.valign = VAlign::Baseline;
        right.halign = HAlign::Right;
        right.color = style_.text;
        canvas.text({area_.right() - 4, area_.y - 5}, y_.secondary_unit, right);
    }
    // X ticks and labels.
    tick.halign = HAlign::Center;
    tick.valign = VAlign::Top;
    if (!x_.categorical) {
        const int x_decimals = tick_decimals(x_);
        for (double t : x_.range.ticks) {
            const float px = crisp(to_px_x(t));
            canvas.line({px, area_.bottom()}, {px, area_.bottom() + style_.tick_length}, {lw, style_.axis});
            if (x_.tick_labels) {
                canvas.text({px, area_.bottom() + style_.tick_length + 3}, format_number(t / x_.scale, x_decimals),
                            tick);
            }
        }
    }
    // Axis titles: y unit just above the top of the y axis (clear of the tick labels), x title
    // centred under the x tick labels.
    TextStyle title;
    title.size = style_.label_font_size;
    title.color = style_.text;
    title.subscripts = true;
    const std::string y_title = axis_title(y_);
    if (!y_title.empty()) {
        title.valign = VAlign::Baseline;
        title.halign = HAlign::Left;
        canvas.text({area_.x + 4, area_.y - 5}, y_title, title);
    }
    const std::string x_title = axis_title(x_);
    if (!x_title.empty() && x_.tick_labels && style_.x_title_inline && !x_.range.ticks.empty()) {
        // After the last tick label, on its row (compact plots).
        const int x_decimals = tick_decimals(x_);
        const double last = x_.range.ticks.back();
        const float w = canvas.text_width(format_number(last / x_.scale, x_decimals), tick);
        title.halign = HAlign::Left;
        title.valign = VAlign::Top;
        title.color = style_.muted;
        title.size = style_.tick_font_size;
        canvas.text({crisp(to_px_x(last)) + w * 0.5f + 4, area_.bottom() + style_.tick_length + 3}, x_title, title);
    } else if (!x_title.empty() && x_.tick_labels) {
        title.halign = HAlign::Center;
        title.valign = VAlign::Top;
        const float y = area_.bottom() + style_.tick_length + 3 + style_.tick_font_size * 1.2f + 2;
        canvas.text({area_.x + area_.w * 0.5f, y}, x_title, title);
    }
}

void Plot::draw_series(Canvas& canvas, std::span<const double> xs, std::span<const double> ys, const Stroke& stroke,
                       bool reveal) const {
    const std::size_t n = std::min(xs.size(), ys.size());
    if (n == 0) return;
    std::vector<Vec2> pts, kept_pts;
    std::vector<float> keys, kept_keys;
    pts.reserve(std::min<std::size_t>(n, static_cast<std::size_t>(area_.w) * 4 + 8));
    const auto flush = [&] {
        simplify_polyline(pts, keys, kSimplifyTolerance, kMaxSegment, kept_pts, kept_keys);
        if (kept_pts.size() >= 2) {
            canvas.polyline(kept_pts, stroke, reveal ? std::span<const float>(kept_keys) : std::span<const float>());
        }
        pts.clear();
        keys.clear();
    };
    const auto emit = [&](std::size_t i) {
        pts.push_back({to_px_x(xs[i]), to_px_y(ys[i])});
        keys.push_back(static_cast<float>(xs[i]));
    };
    // Per pixel column keep first, min, max, last in time order (M4 aggregation).
    bool open = false;
    long column = 0;
    std::size_t first = 0, last = 0, lo = 0, hi = 0;
    const auto close_column = [&] {
        if (!open) return;
        std::size_t picks[4] = {first, lo, hi, last};
        std::sort(picks, picks + 4);
        for (int k = 0; k < 4; ++k) {
            if (k > 0 && picks[k] == picks[k - 1]) continue;
            emit(picks[k]);
        }
        open = false;
    };
    canvas.push_clip({area_.x, area_.y - stroke.width, area_.w, area_.h + 2 * stroke.width});
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(xs[i]) || !std::isfinite(ys[i])) {
            close_column();
            flush();
            continue;
        }
        const long c = static_cast<long>(std::floor(to_px_x(xs[i])));
        if (!open || c != column) {
            close_column();
            open = true;
            column = c;
            first = last = lo = hi = i;
            continue;
        }
        last = i;
        if (ys[i] < ys[lo]) lo = i;
        if (ys[i] > ys[hi]) hi = i;
    }
    close_column();
    flush();
    canvas.pop_clip();
}

void Plot::draw_series_tail(Canvas& canvas, std::span<const double> xs, std::span<const double> ys,
                            const Stroke& stroke, std::size_t now) const {
    const std::size_t n = std::min(xs.size(), ys.size());
    if (n == 0) return;
    now = std::min(now, n - 1);
    // Back far enough to cover the longest segment a revealed line can lag behind by.
    const double span = double(kMaxSegment + 1.5f) / area_.w * (x_.range.max - x_.range.min);
    std::size_t start = now;
    while (start > 0 && xs[start - 1] >= xs[now] - span) --start;
    if (start > 0) --start;
    Vec2 pts[64];
    std::size_t count = 0;
    const std::size_t step = std::max<std::size_t>(1, (now - start) / 63 + 1);
    for (std::size_t i = start; i <= now && count < 63; i += step) {
        if (!std::isfinite(xs[i]) || !std::isfinite(ys[i])) return;
        pts[count++] = {to_px_x(xs[i]), to_px_y(ys[i])};
    }
    if (count == 0 || !(pts[count - 1] == Vec2{to_px_x(xs[now]), to_px_y(ys[now])})) {
        pts[count++] = {to_px_x(xs[now]), to_px_y(ys[now])};
    }
    if (count < 2) return;
    canvas.push_clip({area_.x, area_.y - stroke.width, area_.w, area_.h + 2 * stroke.width});
    canvas.polyline(std::span<const Vec2>(pts, count), stroke);
    canvas.pop_clip();
}

namespace {
// The share of the samples an axis may leave out at each end: one step's spike at t = 0, not
// a peak that lasts; and only at an end that reaches beyond the rest by half their span.
constexpr double kSpikeTail = 0.002;
constexpr double kSpikeReach = 0.5;
}  // namespace

ValueRange range_without_spikes(const std::vector<const std::vector<double>*>& series) {
    std::vector<double> all;
    for (const auto* v : series)
        for (double x : *v)
            if (std::isfinite(x)) all.push_back(x);
    ValueRange r;
    if (all.empty()) return r;
    const auto [min, max] = std::minmax_element(all.begin(), all.end());
    r.lo = std::min(0.0, *min);
    r.hi = std::max(0.0, *max);
    const auto at = [&](double share) {
        const auto k = static_cast<std::size_t>(share * static_cast<double>(all.size() - 1));
        std::nth_element(all.begin(), all.begin() + static_cast<long>(k), all.end());
        return all[k];
    };
    const double lo = std::min(0.0, at(kSpikeTail)), hi = std::max(0.0, at(1.0 - kSpikeTail)), span = hi - lo;
    if (!(span > 0.0)) return r;
    if (r.hi - hi > kSpikeReach * span) r.hi = hi + 0.1 * span, r.clipped = true;
    if (lo - r.lo > kSpikeReach * span) r.lo = lo - 0.1 * span, r.clipped = true;
    return r;
}

void find_excursions(std::span<const double> x, std::span<const double> y, double lo, double hi,
                     std::vector<Excursion>& out) {
    constexpr std::size_t kMost = 6;
    std::optional<Excursion> open;
    for (std::size_t i = 0; i <= y.size(); ++i) {
        const bool outside = i < y.size() && (y[i] > hi || y[i] < lo);
        if (outside) {
            if (!open || std::abs(y[i]) > std::abs(open->peak)) open = Excursion{x[i], y[i]};
            continue;
        }
        if (open && out.size() < kMost) out.push_back(*open);
        open.reset();
    }
}

void Plot::draw_excursions(Canvas& c, const std::vector<Excursion>& all, double now, double scale,
                           const std::string& unit, float font_size) const {
    const Rect& a = area_;
    const float s = font_size / 10.0f;  // marks scale with the labels
    const Excursion* largest = nullptr;
    for (const Excursion& e : all) {
        if (e.x > now) continue;
        const float x = std::clamp(to_px_x(e.x), a.x + 4 * s, a.right() - 4 * s);
        const bool up = e.peak > 0;
        const float edge = up ? a.y : a.bottom(), base = up ? edge + 6 * s : edge - 6 * s;
        const Vec2 tri[3] = {{x, edge}, {x - 4 * s, base}, {x + 4 * s, base}};
        c.fill_convex(tri, theme::text_secondary);
        if (!largest || std::abs(e.peak) > std::abs(largest->peak)) largest = &e;
    }
    if (!largest) return;
    TextStyle label;
    label.size = font_size;
    label.color = theme::text_secondary;
    label.in_plot = true;  // names the mark on the area's edge
    const bool up = largest->peak > 0;
    const float x = std::clamp(to_px_x(largest->x), a.x + 4 * s, a.right() - 4 * s);
    c.text({x + 7 * s, up ? a.y + 9 * s : a.bottom() - 3 * s},
           "peak " + format_number(largest->peak / scale, 0) + " " + unit, label);
}

void Plot::draw_cursor(Canvas& canvas, double x, Color color, float width) const {
    const float px = to_px_x(x);
    canvas.line({px, area_.y}, {px, area_.bottom()}, {width, color});
}

void Plot::draw_marker(Canvas& canvas, double x, double y, Color color, float radius) const {
    const Vec2 p{to_px_x(x), to_px_y(y)};
    if (!area_.inset(-radius).contains(p)) return;
    canvas.fill_circle(p, radius + 1.5f, theme::card);
    canvas.fill_circle(p, radius, color);
}

AxisSpec Plot::bar_axis(int groups) {
    AxisSpec a;
    a.range.min = 0;
    a.range.max = std::max(groups, 1);
    a.range.step = 1;
    a.tick_labels = true;
    a.categorical = true;
    return a;
}

void Plot::draw_bar_groups(Canvas& canvas, std::span<const std::string> group_labels,
                           const std::vector<std::vector<double>>& values, std::span<const Color> colors,
                           float group_fill) const {
    const double base = std::clamp(0.0, y_.range.min, y_.range.max);
    TextStyle label;
    label.size = style_.tick_font_size;
    label.color = style_.text;
    label.halign = HAlign::Center;
    label.valign = VAlign::Top;
    label.subscripts = true;
    for (std::size_t g = 0; g < values.size(); ++g) {
        const std::size_t series = values[g].size();
        if (series == 0) continue;
        const float x0 = to_px_x(double(g) + (1.0 - group_fill) * 0.5);
        const float x1 = to_px_x(double(g) + 1.0 - (1.0 - group_fill) * 0.5);
        const float bar = (x1 - x0) / float(series);
        for (std::size_t s = 0; s < series; ++s) {
            const double v = std::clamp(values[g][s], y_.range.min, y_.range.max);
            const float ya = to_px_y(base), yb = to_px_y(v);
            const Color c = colors.empty() ? style_.text : colors[s % colors.size()];
            canvas.fill_rect({std::round(x0 + bar * s) + 1, std::min(ya, yb), std::round(bar) - 2, std::abs(ya - yb)}, c);
        }
        if (g < group_labels.size()) {
            canvas.text({to_px_x(double(g) + 0.5), area_.bottom() + style_.tick_length + 3}, group_labels[g], label);
        }
    }
}

float Plot::legend_width(const Canvas& canvas, std::span<const LegendEntry> entries, float font_size) {
    TextStyle ts;
    ts.size = font_size;
    ts.subscripts = true;
    const float sample = std::round(font_size * 1.6f), gap = std::round(font_size * 0.45f),
                spacing = std::round(font_size * 1.3f);
    float w = 0;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        if (i) w += spacing;
        w += (entries[i].swatch ? std::round(font_size * 0.8f) : sample) + gap + canvas.text_width(entries[i].label, ts);
    }
    return w;
}

float Plot::draw_legend(Canvas& canvas, Vec2 at, std::span<const LegendEntry> entries, float font_size, Color text,
                        HAlign align) {
    const float total = legend_width(canvas, entries, font_size);
    float x = align == HAlign::Right ? at.x - total : (align == HAlign::Center ? at.x - total * 0.5f : at.x);
    x = std::round(x);
    TextStyle ts;
    ts.size = font_size;
    ts.color = text;
    ts.valign = VAlign::Middle;
    ts.subscripts = true;
    const float sample = std::round(font_size * 1.6f), gap = std::round(font_size * 0.45f),
                spacing = std::round(font_size * 1.3f);
    const float cy = std::round(at.y) + 0.5f;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const LegendEntry& e = entries[i];
        if (i) x += spacing;
        if (e.swatch) {
            const float s = std::round(font_size * 0.8f);
            canvas.fill_rounded_rect({x, std::round(cy - s * 0.5f), s, s}, 2, e.stroke.color);
            x += s;
        } else {
            Stroke st = e.stroke;
            if (st.dash > 0) {
                // Fit whole dashes in the sample.
                st.gap = std::max(st.gap, 2.0f);
            }
            canvas.line({x, cy}, {x + sample, cy}, st);
            x += sample;
        }
        x += gap;
        x += canvas.text({x, cy}, e.label, ts);
    }
    return total;
}

}  // namespace stickslip::render
