#include "report/page_map.hpp"

#include "map/map_theory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "io/json_reader.hpp"
#include "io/modes_json.hpp"
#include "map/map_files.hpp"
#include "map/map_run.hpp"
#include "report/pages_detail.hpp"
#include "sim/metrics.hpp"
#include "sim/modes.hpp"

namespace stickslip::report {
namespace {

constexpr double kSsiLow = 1e-4, kSsiHigh = 2.0;  // the colour scale's ends
constexpr Color kDiverged = Color::hex(0x2B2F36);
constexpr Color kFailed = Color::hex(0x7C3AED);  // violet: off the severity scale and unlike diverged
constexpr Color kBoundary = Color::hex(0x1F2933);

Color mix(Color a, Color b, double t) {
    t = std::clamp(t, 0.0, 1.0);
    const auto ch = [t](std::uint8_t x, std::uint8_t y) {
        return static_cast<std::uint8_t>(std::lround(x + (y - x) * t));
    };
    return {ch(a.r, b.r), ch(a.g, b.g), ch(a.b, b.b), 255};
}

/// Position of ssi on a log scale between lo and hi, 0..1.
double log_share(double ssi, double lo, double hi) {
    return (std::log10(std::clamp(ssi, lo, hi)) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
}

/// Suppressed cells: pale to mid green; stick-slip: yellow through red to dark red.
Color severity_color(double ssi) {
    if (!(ssi == ssi)) return Color::hex(0x5C0A0A);  // NaN: the bit never turns
    if (ssi < kSuppressedSsi) return mix(Color::hex(0xEAF6EF), Color::hex(0x8FCFA8), log_share(ssi, kSsiLow, kSuppressedSsi));
    static const Color warm[] = {Color::hex(0xFDE68A), Color::hex(0xF59E42), Color::hex(0xD7301F), Color::hex(0x6E0B0B)};
    const double t = log_share(ssi, kSuppressedSsi, kSsiHigh) * 3.0;
    const int i = std::min(2, static_cast<int>(t));
    return mix(warm[i], warm[i + 1], t - i);
}

Color cell_color(const map::RunOutcome& r) {
    return r.metrics ? severity_color(r.metrics->ssi) : r.failed() ? kFailed : kDiverged;
}

// ---- under an uncertain plant: P(stick-slip) per cell (docs/maps.md) ----

/// The shares the contours follow, and their colours (one table: the map and its legend).
struct ContourLevel {
    double share;
    const char* label;
    Color color;
};
constexpr ContourLevel kContours[] = {
    {0.05, "P = 5 %", Color::hex(0x0369A1)},
    {0.50, "P = 50 %", Color::hex(0x111827)},
    {0.95, "P = 95 %", Color::hex(0xFFFFFF)},
};
constexpr Color kRobust = Color::hex(0x047857);
constexpr Color kNominal = Color::hex(0xC026D3);  // magenta: unlike every contour and the envelope

/// P = 0 pale green, through yellow and orange, to dark red at P = 1.
Color probability_color(double p) {
    static const Color stops[] = {Color::hex(0xEAF6EF), Color::hex(0xFDE68A), Color::hex(0xF59E42),
                                  Color::hex(0xD7301F), Color::hex(0x6E0B0B)};
    const double t = std::clamp(p, 0.0, 1.0) * 4.0;
    const int i = std::min(3, static_cast<int>(t));
    return mix(stops[i], stops[i + 1], t - i);
}

/// A run's P(stick-slip) among its samples; NaN without a verdict (or without samples).
double share_of(const map::RunOutcome& r) {
    return r.ensemble ? r.ensemble->p_stick_slip() : std::numeric_limits<double>::quiet_NaN();
}

render::Stroke contour_stroke(const ContourLevel& l, float u) { return {std::max(2.0f, 2.5f * u), l.color}; }
render::Stroke robust_stroke(float u) { return {std::max(3.0f, 3.5f * u), kRobust}; }
render::Stroke nominal_stroke(float u) { return {std::max(2.0f, 2.5f * u), kNominal, 6 * u, 4 * u}; }

/// The contour's segments in pixels: `centre(fx, fy)` places a fractional cell position; one
/// axis: a cross line over the strip at each crossing.
template <class Centre>
void draw_contour(Canvas& c, const std::vector<double>& share, int nx, int ny, double level, const render::Stroke& stroke,
                  const Centre& centre, float strip_top, float strip_bottom) {
    for (const ContourSegment& s : contour_segments(share, nx, ny, level)) {
        if (ny == 1) {
            const float x = centre(s.x0, 0.0).x;
            c.line({x, strip_top}, {x, strip_bottom}, stroke);
        } else {
            c.line(centre(s.x0, s.y0), centre(s.x1, s.y1), stroke);
        }
    }
}

/// A failed cell's mark: a light dot, where a diverged cell has a cross.
void draw_failed_mark(Canvas& c, const Rect& r, float u) {
    c.fill_circle({r.x + r.w / 2, r.y + r.h / 2}, std::max(1.5f, std::min({r.w, r.h, 12 * u}) / 4), Color::hex(0xF5F3FF));
}

/// Display scale of an axis: N shown in kN when the values are large.
double display_scale(const map::Axis& a) { return a.unit == "N" && a.to >= 1e4 ? 1000.0 : 1.0; }
std::string display_unit(const map::Axis& a) { return display_scale(a) == 1000.0 ? "kN" : a.unit; }

/// A tick label: three figures at most (a log axis's grid values), trailing zeros dropped.
std::string axis_value(const map::Axis& a, double v) { return sig_trimmed(v / display_scale(a)); }

/// A measured value on an axis (an envelope's reach), to three significant figures: "×0.545".
std::string with_unit(const map::Axis& a, double v) {
    const std::string u = display_unit(a), value = sig(v / display_scale(a));
    return a.key == map::kGainScale ? "\xC3\x97" + value : value + (u.empty() ? "" : " " + u);
}

/// "W_ob (kN)"; a speed in rad/s gives its rpm too, as drillers read speeds.
std::string axis_title(const map::Axis& a) {
    const std::string u = display_unit(a);
    if (a.key == "drive.omega_ref") return a.label + " (rad/s; 1 rad/s = 9.55 rpm)";
    return a.label + (u.empty() ? "" : " (" + u + ")");
}

/// Fractional grid index of a value (for marks between grid points).
double grid_position(const map::Axis& a, double v) {
    if (a.log) return std::log(v / a.from) / std::log(a.to / a.from) * (a.count - 1);
    return (v - a.from) / (a.to - a.from) * (a.count - 1);
}

std::vector<double> tick_values(const map::Axis& a) {
    std::vector<double> ticks;
    if (a.log) {
        for (int q = 0; q <= 4; ++q) ticks.push_back(a.values[static_cast<std::size_t>(q * (a.count - 1) / 4)]);
        ticks.erase(std::unique(ticks.begin(), ticks.end()), ticks.end());
        return ticks;
    }
    for (const double v : render::nice_axis(a.from, a.to, 7).ticks)
        if (v >= a.from - 1e-9 * (a.to - a.from) && v <= a.to + 1e-9 * (a.to - a.from)) ticks.push_back(v);
    return ticks;
}

constexpr Color kCritical = Color::hex(0x1D4ED8);
render::Stroke critical_stroke(float u) { return {std::max(1.5f, 2 * u), kCritical, 7 * u, 5 * u}; }

struct Grid {
    Rect area;
    int nx = 1, ny = 1;
    float cw = 0, ch = 0;
    Rect cell(int ix, int iy) const {  // iy = 0 at the bottom
        const float x0 = std::round(area.x + ix * cw), x1 = std::round(area.x + (ix + 1) * cw);
        const float y1 = std::round(area.bottom() - iy * ch), y0 = std::round(area.bottom() - (iy + 1) * ch);
        return {x0, y0, x1 - x0, y1 - y0};
    }
};

constexpr Color kTheory = Color::hex(0x6D28D9);
render::Stroke theory_stroke(float u) { return {std::max(2.0f, 2.5f * u), kTheory, 9 * u, 4 * u}; }

void draw_heatmap(Canvas& c, const map::MapSpec& spec, const std::vector<map::RunOutcome>& runs, std::size_t ctrl,
                  const Rect& inner, const std::vector<int>& theory) {
    const float u = unit_of(c);
    const bool two = spec.axes.size() == 2;
    const map::Axis& ax = two ? spec.axes[0] : spec.axes[0];
    const map::Axis* ay = two ? &spec.axes[1] : nullptr;
    TextStyle tick = text_style(c, type::tick, theme::text_secondary);
    const float left = two ? std::round(64 * u) : 0, bottom = std::round(44 * u);
    Grid g;
    g.nx = ax.count;
    g.ny = two ? ay->count : 1;
    const float height = two ? inner.h - bottom : std::min(inner.h - bottom, 90 * u);
    g.area = {inner.x + left, inner.y, inner.w - left, height};
    g.cw = g.area.w / g.nx;
    g.ch = g.area.h / g.ny;
    const std::size_t n_c = spec.controllers.size();
    const auto run_at = [&](int ix, int iy) -> const map::RunOutcome& {
        const std::size_t cell = two ? static_cast<std::size_t>(ix) * g.ny + iy : static_cast<std::size_t>(ix);
        return runs[cell * n_c + ctrl];
    };
    const bool ensemble = spec.uncertainty.has_value();  // then each cell is P(stick-slip) over its samples
    for (int ix = 0; ix < g.nx; ++ix)
        for (int iy = 0; iy < g.ny; ++iy) {
            const Rect r = g.cell(ix, iy);
            // Named, so that a lesson's callout can point at a cell by its controller and values.
            c.mark({"map cell", controller_name(spec.controllers[ctrl].kind), ax.values[std::size_t(ix)],
                    two ? ay->values[std::size_t(iy)] : 0.0, r});
            if (ensemble) {
                const double p = share_of(run_at(ix, iy));
                c.fill_rect(r, p == p ? probability_color(p) : kDiverged);  // no sample with a verdict
                continue;
            }
            c.fill_rect(r, cell_color(run_at(ix, iy)));
            if (run_at(ix, iy).failed()) {
                draw_failed_mark(c, r, u);
            } else if (!run_at(ix, iy).metrics) {  // diverged: a light cross
                const render::Stroke s{std::max(1.0f, u), Color::hex(0xE4E8EE)};
                c.line({r.x + 2, r.y + 2}, {r.right() - 2, r.bottom() - 2}, s);
                c.line({r.right() - 2, r.y + 2}, {r.x + 2, r.bottom() - 2}, s);
            }
        }
    // Every edge between two cells on either side of a rule: the suppression boundary (solid;
    // dashed, as the nominal plant's, over a probability map) and the robust envelope.
    const auto draw_edges = [&](const auto& inside, const render::Stroke& edge) {
        for (int ix = 0; ix < g.nx; ++ix)
            for (int iy = 0; iy < g.ny; ++iy) {
                const bool s = inside(run_at(ix, iy));
                const Rect r = g.cell(ix, iy);
                if (ix + 1 < g.nx && inside(run_at(ix + 1, iy)) != s) c.line({r.right(), r.y}, {r.right(), r.bottom()}, edge);
                if (iy + 1 < g.ny && inside(run_at(ix, iy + 1)) != s) c.line({r.x, r.y}, {r.right(), r.y}, edge);
            }
    };
    const auto suppressed = [](const map::RunOutcome& r) { return r.suppressed(); };
    if (ensemble) {
        draw_edges([](const map::RunOutcome& r) { return r.ensemble && map::robust(*r.ensemble); }, robust_stroke(u));
        const auto centre = [&](double fx, double fy) {
            return Vec2{g.area.x + static_cast<float>(fx + 0.5) * g.cw, g.area.bottom() - static_cast<float>(fy + 0.5) * g.ch};
        };
        std::vector<double> share;  // cell order: the first axis slowest
        for (int ix = 0; ix < g.nx; ++ix)
            for (int iy = 0; iy < g.ny; ++iy) share.push_back(share_of(run_at(ix, iy)));
        for (const ContourLevel& l : kContours)
            draw_contour(c, share, g.nx, g.ny, l.share, contour_stroke(l, u), centre, g.area.y, g.area.bottom());
        draw_edges(suppressed, nominal_stroke(u));
    } else {
        draw_edges(suppressed, {std::max(2.0f, std::round(2.5f * u)), kBoundary});
    }
    // Theory beside simulation (docs/model.md §12): every edge between a cell where steady
    // drilling is stable (no root of χ in the right half-plane) and one where it is not.
    if (!theory.empty()) {
        const auto unstable = [&](int ix, int iy) {
            return theory[two ? static_cast<std::size_t>(ix) * g.ny + iy : static_cast<std::size_t>(ix)] > 0;
        };
        const auto stable = [&](int ix, int iy) {
            return theory[two ? static_cast<std::size_t>(ix) * g.ny + iy : static_cast<std::size_t>(ix)] == 0;
        };
        const render::Stroke st = theory_stroke(u);
        for (int ix = 0; ix < g.nx; ++ix)
            for (int iy = 0; iy < g.ny; ++iy) {
                const Rect r = g.cell(ix, iy);
                const bool a = unstable(ix, iy), b = stable(ix, iy);
                if (ix + 1 < g.nx && ((a && stable(ix + 1, iy)) || (b && unstable(ix + 1, iy))))
                    c.line({r.right(), r.y}, {r.right(), r.bottom()}, st);
                if (iy + 1 < g.ny && ((a && stable(ix, iy + 1)) || (b && unstable(ix, iy + 1))))
                    c.line({r.x, r.y}, {r.right(), r.y}, st);
            }
    }
    c.stroke_rect(g.area, std::max(1.0f, u), theme::card_border);
    c.record_plot({g.area, inner, display_unit(ax), ax.label, true});
    // Critical rotary speeds, labelled in rpm as a driller reads them.
    TextStyle crit = text_style(c, type::tick, kCritical, render::FontFace::Bold);
    crit.halign = HAlign::Center;
    crit.in_plot = true;  // names the line it sits on
    for (const double v : critical_speeds(spec, ax)) {
        const float x = g.area.x + static_cast<float>(grid_position(ax, v) + 0.5) * g.cw;
        c.line({x, g.area.y}, {x, g.area.bottom()}, critical_stroke(u));
        char b[32];
        std::snprintf(b, sizeof b, "%.0f rpm", ax.key == "drive.rpm" ? v : rpm(v));
        const float w = c.text_width(b, crit) + 8 * u;
        c.fill_rounded_rect({x - w / 2, g.area.y + 4 * u, w, 20 * u}, 4 * u, Color::hex(0xFFFFFF, 225));
        c.text({x, g.area.y + 19 * u}, b, crit);
    }

    // Ticks at round values (linear axes) or at quarters of the range (log axes).
    tick.halign = HAlign::Center;
    for (const double v : tick_values(ax)) {
        const float x = g.area.x + static_cast<float>(grid_position(ax, v) + 0.5) * g.cw;
        c.line({x, g.area.bottom()}, {x, g.area.bottom() + 5 * u}, {std::max(1.0f, u), theme::muted});
        c.text({x, g.area.bottom() + 22 * u}, axis_value(ax, v), tick);
    }
    TextStyle title = text_style(c, type::tick, theme::text_secondary, render::FontFace::Bold);
    title.halign = HAlign::Center;
    c.text({g.area.x + g.area.w / 2, g.area.bottom() + 44 * u}, axis_title(ax), title);
    if (two) {
        tick.halign = HAlign::Right;
        tick.valign = VAlign::Middle;
        for (const double v : tick_values(*ay)) {
            const float y = g.area.bottom() - static_cast<float>(grid_position(*ay, v) + 0.5) * g.ch;
            c.line({g.area.x - 5 * u, y}, {g.area.x, y}, {std::max(1.0f, u), theme::muted});
            c.text({g.area.x - 8 * u, y}, axis_value(*ay, v), tick);
        }
        TextStyle yt = text_style(c, type::tick, theme::text_secondary, render::FontFace::Bold);
        c.text({inner.x, inner.y - 8 * u}, axis_title(*ay), yt);
    }
    // Marked operating points.
    TextStyle ml = text_style(c, type::small, theme::text, render::FontFace::Bold);
    ml.valign = VAlign::Middle;
    ml.in_plot = true;  // names the mark beside it
    std::vector<Vec2> at;  // the marks on the map, then their labels (a label must not hide a mark)
    std::vector<const map::Mark*> shown;
    for (const map::Mark& m : spec.marks) {
        const double fx = grid_position(ax, m.at[0]), fy = two ? grid_position(*ay, m.at[1]) : 0.0;
        if (fx < -0.5 || fx > g.nx - 0.5 || fy < -0.5 || fy > g.ny - 0.5) continue;
        at.push_back({g.area.x + static_cast<float>(fx + 0.5) * g.cw, g.area.bottom() - static_cast<float>(fy + 0.5) * g.ch});
        shown.push_back(&m);
    }
    for (const Vec2& p : at) {
        c.fill_circle(p, 7 * u, Color::hex(0xFFFFFF));
        c.stroke_circle(p, 7 * u, std::max(2.0f, 2 * u), kBoundary);
        c.fill_circle(p, 2.5f * u, kBoundary);
    }
    // Each label right of its mark if it fits there, else left, above or below: the first
    // place that hides no other mark and no label placed before it.
    std::vector<Rect> placed;
    const auto overlaps = [](const Rect& a, const Rect& b) {
        return a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom();
    };
    for (std::size_t k = 0; k < at.size(); ++k) {
        const Vec2 p = at[k];
        const float w = c.text_width(shown[k]->label, ml), pw = w + 8 * u, ph = 22 * u;
        const Rect right{p.x + 11 * u, p.y - 11 * u, pw, ph}, left{p.x - 15 * u - w, p.y - 11 * u, pw, ph};
        const Rect above{p.x - pw / 2, p.y - 12 * u - ph, pw, ph}, below{p.x - pw / 2, p.y + 12 * u, pw, ph};
        const auto clear = [&](const Rect& r) {
            for (std::size_t j = 0; j < at.size(); ++j)
                if (j != k && overlaps(r, {at[j].x - 8 * u, at[j].y - 8 * u, 16 * u, 16 * u})) return false;
            for (const Rect& q : placed)
                if (overlaps(r, q)) return false;
            return true;
        };
        const bool right_fits = p.x + 12 * u + w < g.area.right();
        Rect pill = right_fits ? right : left;
        if (!clear(pill))
            for (const Rect& r : {left, above, below})
                if (r.x >= g.area.x && r.right() <= g.area.right() && r.y >= g.area.y && r.bottom() <= g.area.bottom() && clear(r)) {
                    pill = r;
                    break;
                }
        placed.push_back(pill);
        c.fill_rounded_rect(pill, 5 * u, Color::hex(0xFFFFFF, 225));
        c.text({pill.x + 4 * u, pill.y + ph / 2}, shown[k]->label, ml);
    }
}

void draw_scale(Canvas& c, const Rect& r, bool critical, bool theory, bool failed) {
    const float u = unit_of(c);
    TextStyle ts = text_style(c, type::small, theme::text_secondary);
    TextStyle bold = text_style(c, type::small, theme::text, render::FontFace::Bold);
    float x = r.x;
    x += c.text({x, r.y + 22 * u}, "Stick-slip severity SSI (shared scale):", bold) + 16 * u;
    // The legend keeps 420 px (at 1920 wide) right of the bar, and 130 more for failed runs.
    // 480 px: the legend after it ends where it did at the smaller type it had (a lesson's zoom
    // onto the key keeps "boundary" whole).
    const float bar_w = std::min(480 * u, r.right() - x - (failed ? 550 : 420) * u), bar_h = 16 * u, top = r.y + 8 * u;
    const int steps = 140;
    for (int i = 0; i < steps; ++i) {
        const double t = static_cast<double>(i) / steps;
        const double ssi = std::pow(10.0, std::log10(kSsiLow) + t * (std::log10(kSsiHigh) - std::log10(kSsiLow)));
        const float x0 = std::round(x + bar_w * i / steps), x1 = std::round(x + bar_w * (i + 1) / steps);
        c.fill_rect({x0, top, x1 - x0, bar_h}, severity_color(ssi));
    }
    ts.halign = HAlign::Center;
    for (const double v : {1e-4, 1e-3, 1e-2, 0.05, 0.2, 1.0, 2.0}) {
        const float px = x + bar_w * static_cast<float>(log_share(v, kSsiLow, kSsiHigh));
        c.line({px, top + bar_h}, {px, top + bar_h + 4 * u}, {std::max(1.0f, u), theme::muted});
        char b[16];
        std::snprintf(b, sizeof b, "%g", v);
        c.text({px, top + bar_h + 20 * u}, b, ts);
    }
    const float split = x + bar_w * static_cast<float>(log_share(kSuppressedSsi, kSsiLow, kSsiHigh));
    c.line({split, top - 4 * u}, {split, top + bar_h + 4 * u}, {std::max(2.0f, 2.5f * u), kBoundary});
    ts.halign = HAlign::Left;
    x += bar_w + 28 * u;
    c.fill_rect({x, top, 16 * u, bar_h}, mix(Color::hex(0xEAF6EF), Color::hex(0x8FCFA8), 0.5));
    x += 24 * u + c.text({x + 24 * u, top + 13 * u}, "suppressed (SSI < 0.05)", ts) + 18 * u;
    c.fill_rect({x, top, 16 * u, bar_h}, kDiverged);
    x += 24 * u + c.text({x + 24 * u, top + 13 * u}, "diverged", ts) + 18 * u;
    if (failed) {  // only on a map that has them: the other maps keep their pixels
        const Rect swatch{x, top, 16 * u, bar_h};
        c.fill_rect(swatch, kFailed);
        draw_failed_mark(c, swatch, u);
        x += 24 * u + c.text({x + 24 * u, top + 13 * u}, "run failed", ts) + 18 * u;
    }
    c.line({x, top + bar_h / 2}, {x + 22 * u, top + bar_h / 2}, {std::max(2.0f, 2.5f * u), kBoundary});
    x += 30 * u + c.text({x + 30 * u, top + 13 * u}, "boundary", ts) + 18 * u;
    if (critical) {
        c.line({x, top + bar_h / 2}, {x + 22 * u, top + bar_h / 2}, critical_stroke(u));
        x += 30 * u + c.text({x + 30 * u, top + 13 * u}, "critical rotary speed", ts) + 18 * u;
    }
    if (theory) {
        c.line({x, top + bar_h / 2}, {x + 22 * u, top + bar_h / 2}, theory_stroke(u));
        c.text({x + 30 * u, top + 13 * u}, "steady drilling stable | unstable (theory)", ts);
    }
}

/// The legend of a probability map: the P scale with its contours, then the lines drawn over it.
void draw_probability_scale(Canvas& c, const Rect& r, int samples, bool critical, bool theory) {
    const float u = unit_of(c);
    TextStyle ts = text_style(c, type::small, theme::text_secondary);
    TextStyle bold = text_style(c, type::small, theme::text, render::FontFace::Bold);
    float x = r.x;
    x += c.text({x, r.y + 22 * u}, "P(stick-slip), % of " + std::to_string(samples) + " sampled plants:", bold) + 16 * u;
    const float bar_w = 300 * u, bar_h = 16 * u, top = r.y + 8 * u;
    const int steps = 100;
    for (int i = 0; i < steps; ++i) {
        const float x0 = std::round(x + bar_w * i / steps), x1 = std::round(x + bar_w * (i + 1) / steps);
        c.fill_rect({x0, top, x1 - x0, bar_h}, probability_color((i + 0.5) / steps));
    }
    ts.halign = HAlign::Center;
    for (const double v : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        const float px = x + bar_w * static_cast<float>(v);
        c.line({px, top + bar_h}, {px, top + bar_h + 4 * u}, {std::max(1.0f, u), theme::muted});
        c.text({px, top + bar_h + 20 * u}, shortest_number(100 * v), ts);
    }
    for (const ContourLevel& l : kContours) {  // each contour's colour across the bar, at its share
        const float px = x + bar_w * static_cast<float>(l.share);
        c.line({px, top - 4 * u}, {px, top + bar_h + 4 * u}, contour_stroke(l, u));
    }
    ts.halign = HAlign::Left;
    x += bar_w + 28 * u;
    const auto item = [&](const render::Stroke& s, const std::string& label) {
        c.line({x, top + bar_h / 2}, {x + 22 * u, top + bar_h / 2}, s);
        x += 30 * u + c.text({x + 30 * u, top + 13 * u}, label, ts) + 18 * u;
    };
    for (const ContourLevel& l : kContours) {  // on a swatch of its own share: the white 95 % line shows
        c.fill_rect({x, top, 22 * u, bar_h}, probability_color(l.share));
        item(contour_stroke(l, u), l.label);
    }
    item(robust_stroke(u), "robust: P \xE2\x89\xA4 5 %, upper end < 10 %");
    item(nominal_stroke(u), "nominal plant's boundary");
    c.fill_rect({x, top, 16 * u, bar_h}, kDiverged);
    x += 24 * u + c.text({x + 24 * u, top + 13 * u}, "no verdict", ts) + 18 * u;
    if (critical) item(critical_stroke(u), "critical rotary speed");
    if (theory) item(theory_stroke(u), "steady drilling stable | unstable");
}

}  // namespace

std::vector<ContourSegment> contour_segments(const std::vector<double>& share, int nx, int ny, double level) {
    std::vector<ContourSegment> out;
    const auto at = [&](int ix, int iy) { return share[static_cast<std::size_t>(ix) * ny + iy]; };
    const auto cut = [&](double a, double b) { return (level - a) / (b - a); };  // a, b on either side
    const auto known = [](double v) { return v == v; };
    if (ny == 1) {
        for (int ix = 0; ix + 1 < nx; ++ix) {
            const double a = at(ix, 0), b = at(ix + 1, 0);
            if (!known(a) || !known(b) || (a > level) == (b > level)) continue;
            const double x = ix + cut(a, b);
            out.push_back({x, 0.0, x, 0.0});
        }
        return out;
    }
    for (int ix = 0; ix + 1 < nx; ++ix)
        for (int iy = 0; iy + 1 < ny; ++iy) {
            // Corners counter-clockwise from the lower left; edge k runs from corner k to k + 1.
            const double v[4] = {at(ix, iy), at(ix + 1, iy), at(ix + 1, iy + 1), at(ix, iy + 1)};
            constexpr double px[4] = {0, 1, 1, 0}, py[4] = {0, 0, 1, 1};
            if (!known(v[0]) || !known(v[1]) || !known(v[2]) || !known(v[3])) continue;
            std::vector<std::pair<double, double>> p;  // where the level crosses each edge, in edge order
            for (int k = 0; k < 4; ++k) {
                const int n = (k + 1) % 4;
                if ((v[k] > level) == (v[n] > level)) continue;
                const double t = cut(v[k], v[n]);
                p.emplace_back(ix + px[k] + t * (px[n] - px[k]), iy + py[k] + t * (py[n] - py[k]));
            }
            const auto segment = [&](std::size_t i, std::size_t j) {
                out.push_back({p[i].first, p[i].second, p[j].first, p[j].second});
            };
            if (p.size() == 2) segment(0, 1);
            if (p.size() == 4) {  // a saddle: the corners on the side of the square's mean stay joined
                if (((v[0] + v[1] + v[2] + v[3]) / 4 > level) == (v[0] > level)) {
                    segment(0, 1);  // corners 1 and 3 cut off
                    segment(2, 3);
                } else {
                    segment(3, 0);  // corners 0 and 2 cut off
                    segment(1, 2);
                }
            }
        }
    return out;
}

std::vector<double> critical_speeds(const map::MapSpec& spec, const map::Axis& a) {
    if (!spec.base.model->distributed() || (a.key != "drive.omega_ref" && a.key != "drive.rpm")) return {};
    std::vector<double> out;
    for (const double w : natural_frequencies(spec.base.model->chain(spec.base), TopEnd::Clamped)) {
        const double v = a.key == "drive.rpm" ? rpm(w) : w;
        if (v >= std::min(a.from, a.to) && v <= std::max(a.from, a.to)) out.push_back(v);
    }
    return out;
}

std::string envelope_summary(const map::MapSpec& spec, const map::Envelope& e) {
    std::string s;
    for (std::size_t a = 0; a < spec.axes.size(); ++a) {
        const map::Axis& ax = spec.axes[a];
        const map::AxisReach& r = e.reach[a];
        if (!r.low) {  // every axis shares the design cell
            s = "stick-slip at the design point";
            break;
        }
        if (!s.empty()) s += ", ";
        if (ax.key == "drive.omega_ref") {  // with rpm, the driller's unit
            char turns[32];
            std::snprintf(turns, sizeof turns, " (%.0f rpm)", rpm(*r.low));
            s += "down to " + ax.label + " " + with_unit(ax, *r.low) + turns;
        }
        else if (ax.key == "plant.W_ob") s += "up to " + ax.label + " " + with_unit(ax, *r.high);
        else s += ax.label + " " + with_unit(ax, *r.low) + " \xE2\x80\x93 " + with_unit(ax, *r.high);
    }
    char pct[48];
    std::snprintf(pct, sizeof pct, "; %.0f %% of the map suppressed", 100.0 * e.suppressed_fraction);
    s += pct;
    if (e.failed_runs > 0) s += "; " + std::to_string(e.failed_runs) + (e.failed_runs == 1 ? " run" : " runs") + " failed";
    if (e.robust_cells) {
        char robust[96];
        // 0 of N samples has its upper end 3.84 / (N + 3.84): under 10 % from N = 35 on
        if (const int needed = map::robust_min_samples(); *e.robust_cells == 0 && spec.uncertainty->samples < needed)
            std::snprintf(robust, sizeof robust, "; no robust envelope: %d samples, %d needed", spec.uncertainty->samples, needed);
        else std::snprintf(robust, sizeof robust, "; robust envelope %.0f %%", 100.0 * *e.robust_cells / spec.cell_count());
        s += robust;
    }
    return s;
}

PageHeader map_page_header(const map::MapSpec& spec) {
    PageHeader header;
    header.title = spec.title;
    header.title_subscripts = true;
    header.subtitle = "Each cell: one " + shortest_number(spec.base.duration_s) + " s run " +
                      run_start_words(spec.base) + ", at fixed gains (" + spec.base.name + "); SSI over the last " +
                      shortest_number(spec.base.metrics_window_s) + " s";
    if (spec.uncertainty) {
        const map::Uncertainty& un = *spec.uncertainty;
        std::string keys;
        for (const map::UncertainParameter& p : un.parameters) keys += (keys.empty() ? "" : ", ") + map::key_label(p.key);
        header.subtitle = "Each cell: P(stick-slip) over " + std::to_string(un.samples) + " plants drawn per cell (" + keys +
                          "), " + shortest_number(spec.base.duration_s) + " s runs " + run_start_words(spec.base) +
                          "; controllers and observer designed on the nominal plant (" + spec.base.name + ")";
    }
    header.report_title = "stickslip map " + spec.name;
    header.footer = spec.file.filename().string() + " \xC2\xB7 spec " + map::hash_text(spec.hash);
    return header;
}

void draw_map_page_of(Canvas& c, const map::MapSpec& spec, const std::vector<map::RunOutcome>& runs) {
    draw_map_page(c, spec, runs, map_page_header(spec));
}

void draw_map_page(Canvas& c, const map::MapSpec& spec, const std::vector<map::RunOutcome>& runs,
                   const PageHeader& header) {
    const float u = unit_of(c);
    const Rect content = draw_page_frame(c, header);
    const Rect scale_row{content.x, content.bottom() - 44 * u, content.w, 44 * u};
    const Rect panels{content.x, content.y, content.w, content.h - 56 * u};
    const std::size_t n = spec.controllers.size();
    const bool two = spec.axes.size() == 2;
    // Two axes: 2 columns up to four controllers, then 3 or 4, so each heatmap keeps its aspect;
    // one axis: a strip per row, in 2 columns beyond four (a strip keeps its height).
    const int cols = two ? (n == 1 ? 1 : n <= 4 ? 2 : n <= 6 ? 3 : 4) : (n <= 4 ? 1 : 2);
    const int rows = static_cast<int>((n + cols - 1) / cols);
    const float gap = 20 * u;
    const float pw = (panels.w - gap * (cols - 1)) / cols, ph = (panels.h - gap * (rows - 1)) / rows;
    // The envelope figures go under the title, wrapped (an uncertain plant's are longer).
    const bool narrow = cols > 2 || (!two && cols > 1) || (spec.uncertainty && cols > 1);
    const std::vector<int> theory = map::steady_drilling_roots(spec);
    for (std::size_t i = 0; i < n; ++i) {
        const int col = static_cast<int>(i) % cols, row = static_cast<int>(i) / cols;
        const Rect card{panels.x + col * (pw + gap), panels.y + row * (ph + gap), pw, ph};
        const map::Envelope e = map::envelope(spec, runs, i);
        const std::string summary = envelope_summary(spec, e);
        Rect inner = draw_card(c, card, detail::display_name(spec.controllers[i].kind), narrow ? "" : summary);
        c.fill_rect({card.x + 1, card.y + 8 * u, 5 * u, 40 * u}, controller_color(spec.controllers[i].kind));
        if (narrow) {
            const float below = draw_wrapped(c, {inner.x, inner.y - 2 * u}, summary, text_style(c, type::small, theme::text_secondary),
                                             inner.w, 20 * u);
            inner = {inner.x, below, inner.w, inner.bottom() - below};
        }
        draw_heatmap(c, spec, runs, i, {inner.x, inner.y + (two ? 18 * u : 0), inner.w, inner.h - (two ? 18 * u : 0)},
                     theory);
    }
    bool critical = false, failed = false;
    for (const map::Axis& a : spec.axes) critical = critical || !critical_speeds(spec, a).empty();
    for (const map::RunOutcome& r : runs) failed = failed || r.failed();
    if (spec.uncertainty) draw_probability_scale(c, scale_row, spec.uncertainty->samples, critical, !theory.empty());
    else draw_scale(c, scale_row, critical, !theory.empty(), failed);
}

}  // namespace stickslip::report
