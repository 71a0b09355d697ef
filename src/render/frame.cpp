#include "render/frame.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <cstdio>
#include <limits>
#include <string_view>

#include "sim/controller_registry.hpp"

namespace stickslip::render {

namespace {

constexpr float kDesignWidth = 1280, kDesignHeight = 720;

// The 4 x 2 quad grid (five to eight runs).
bool is_narrow(const FrameLayout& L) { return L.layout == Layout::Quad && L.tiles.size() > 4; }

double value_at(const std::vector<double>& v, std::size_t i) {
    return v.empty() ? std::numeric_limits<double>::quiet_NaN() : v[std::min(i, v.size() - 1)];
}

void extend(double& lo, double& hi, const std::vector<double>& v) {
    for (double x : v) {
        if (!std::isfinite(x)) continue;
        lo = std::min(lo, x);
        hi = std::max(hi, x);
    }
}

const Trace& trace_of(const View& view, std::size_t tile) { return view.runs[tile]->trace; }

// The torque on the bit: a bit that cuts rock records it as T_b, the friction law as T_f.
const std::vector<double>& bit_torque(const Trace& t) { return t.T_b.empty() ? t.T_f : t.T_b; }


// "12.34" into a caller's buffer with a true minus sign; no allocation.
std::string_view format_into(char (&buf)[48], double value, int decimals) {
    const bool negative = value < 0 && std::abs(value) >= 0.5 * std::pow(10.0, -decimals);
    int n = std::snprintf(buf, sizeof buf, "%s%.*f", negative ? "\xE2\x88\x92" : "", decimals, std::abs(value));
    // snprintf returns the length it wanted: never read past what it wrote.
    return {buf, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof buf) - 1))};
}

Rect round_rect(Rect r) {
    const float x0 = std::round(r.x), y0 = std::round(r.y);
    return {x0, y0, std::round(r.right()) - x0, std::round(r.bottom()) - y0};
}

void draw_card(Canvas& c, const Rect& r, float u) {
    // A soft shadow line below, then the card with a hairline border.
    c.fill_rounded_rect({r.x, r.y + 1, r.w, r.h}, 8 * u, theme::card_shadow);
    c.fill_rounded_rect(r, 8 * u, theme::card_border);
    c.fill_rounded_rect(r.inset(1), 8 * u - 1, theme::card);
}

AxisSpec make_axis(NiceAxis range, double scale, const char* unit, const char* label) {
    return AxisSpec{std::move(range), scale, std::string(unit), std::string(label), true, false};
}

// A 2 x 2 tile: title, readouts and badge on one header row; the scene left of the plots.
// The plots of a tile from `top` down to `bottom`: speeds and torques, and with a bit that
// cuts rock its weight on bit under them.
// (`avail`: their height, as each tile has always computed it.)
void stack_tile_plots(TileLayout& t, float px, float pw, float top, float avail, float bottom, bool bit) {
    const float speed_h = std::floor(avail * (bit ? 0.35f : 0.47f));
    t.speed_plot = round_rect({px, top, pw, speed_h});
    if (!bit) {
        t.torque_plot = round_rect({px, t.speed_plot.bottom(), pw, bottom - t.speed_plot.bottom()});
        return;
    }
    t.torque_plot = round_rect({px, t.speed_plot.bottom(), pw, std::floor(avail * 0.30f)});
    t.wob_plot = round_rect({px, t.torque_plot.bottom(), pw, bottom - t.torque_plot.bottom()});
}

// The badge's width beyond that of STICK, px: it may read OFF BOTTOM in any view (no weight on
// the bit before tag bottom, a bit that left the rock), and draw_badge keeps it that wide.
float off_bottom_room(bool /*bit*/, float u) { return std::round(40 * u); }

TileLayout quad_tile(const Rect& c, float u, float scene_width, bool bit) {
    TileLayout t;
    t.card = c;
    t.title_at = {c.x + 12 * u, c.y + 23 * u};
    t.badge_anchor = round_rect({c.x, c.y + 7 * u, c.w - 10 * u, 22 * u});
    t.readouts = round_rect({c.x + 150 * u, c.y + 7 * u, c.w - 150 * u - 82 * u - off_bottom_room(bit, u), 22 * u});
    t.scene = round_rect({c.x + 4 * u, c.y + 34 * u, scene_width, c.h - 38 * u});
    const float px = t.scene.right() + 2 * u;
    const float pw = c.right() - 8 * u - px;
    stack_tile_plots(t, px, pw, c.y + 34 * u, c.h - 34 * u - 6 * u, c.bottom() - 6 * u, bit);
    return t;
}

// A 4 x 2 tile (a quarter of the width): the readouts get a second header row under the
// title and badge; the scene, narrower, stays left of the plots (the rig is tall).
TileLayout narrow_quad_tile(const Rect& c, float u, bool bit) {
    TileLayout t;
    t.card = c;
    t.title_at = {c.x + 10 * u, c.y + 21 * u};
    t.badge_anchor = round_rect({c.x, c.y + 6 * u, c.w - 8 * u, 20 * u});
    t.readouts = round_rect({c.x + 10 * u, c.y + 28 * u, c.w - 18 * u, 18 * u});
    const float body = c.y + 50 * u;
    t.scene = round_rect({c.x + 4 * u, body, 78 * u, c.bottom() - 4 * u - body});
    const float px = t.scene.right() + 2 * u;
    const float pw = c.right() - 6 * u - px;
    stack_tile_plots(t, px, pw, body, c.bottom() - 6 * u - body, c.bottom() - 6 * u, bit);
    return t;
}

// The single view's cards for a bit that cuts rock, all compact and sharing the lowest one's time
// axis: speeds, torques, the bit on the rock (weight on bit above the rate of penetration) and
// a string run's depth-time plot.
void single_bit_cards(TileLayout& t, float px, float top, float pw, float height, float u, bool depth_panel) {
    const float g = std::round(10 * u);
    const float avail = height - (depth_panel ? 3 : 2) * g;
    const float sh = std::floor(avail * (depth_panel ? 0.21f : 0.30f));
    t.speed_card = round_rect({px, top, pw, sh});
    t.torque_card = round_rect({px, t.speed_card.bottom() + g, pw, sh});
    const float bit_h = depth_panel ? std::floor(avail * 0.29f) : top + height - t.torque_card.bottom() - g;
    t.bit_card = round_rect({px, t.torque_card.bottom() + g, pw, bit_h});
    const auto compact = [u](const Rect& card) {
        return round_rect({card.x + 14 * u, card.y + 36 * u, card.w - 28 * u, card.h - 42 * u});
    };
    t.speed_plot = compact(t.speed_card);
    t.torque_plot = compact(t.torque_card);
    const Rect both = compact(t.bit_card);
    const float wob_h = std::floor((both.h - (depth_panel ? 0 : 18 * u)) * 0.5f);
    t.wob_plot = round_rect({both.x, both.y, both.w, wob_h});
    t.rop_plot = round_rect({both.x, t.wob_plot.bottom(), both.w, both.bottom() - t.wob_plot.bottom()});
    if (!depth_panel) return;
    t.depth_card = round_rect({px, t.bit_card.bottom() + g, pw, top + height - t.bit_card.bottom() - g});
    t.depth_plot = round_rect({t.depth_card.x + 14 * u, t.depth_card.y + 40 * u, t.depth_card.w - 28 * u,
                               t.depth_card.h - 46 * u});
    t.depth_colorbar = round_rect({t.depth_card.right() - 16 * u - 52 * u - 130 * u, t.depth_card.y + 17 * u,
                                   130 * u, 10 * u});
}

// The weight on bit (kN, from 0) or the rate of penetration (m/h, from 0) over every run.
AxisSpec bit_axis(const AxialView& a, bool wob) {
    double lo = 0.0, hi = 0.0;
    for (const AxialSeries& s : a.runs) extend(lo, hi, wob ? s.W_b_kN : s.rop_m_per_h);
    return make_axis(nice_axis(0.0, hi, 3), 1.0, wob ? "kN" : "m/h", "");
}

}  // namespace

const char* controller_display_name(ControllerKind kind) { return controller_entry(kind).display_name.c_str(); }

void validate_view(const View& view) {
    if (!view.scenario) throw InvalidView("view has no scenario");
    if (view.layout == Layout::Single && view.runs.size() != 1) {
        throw InvalidView("single layout needs exactly one run, got " + std::to_string(view.runs.size()));
    }
    if (view.layout == Layout::Compare && view.runs.size() != 2) {
        throw InvalidView("compare layout needs exactly two runs, got " + std::to_string(view.runs.size()));
    }
    if (view.layout == Layout::Quad && (view.runs.empty() || view.runs.size() > kMaxQuadRuns)) {
        throw InvalidView("quad layout shows 1 to " + std::to_string(kMaxQuadRuns) + " runs, got " +
                          std::to_string(view.runs.size()));
    }
    for (std::size_t i = 0; i < view.runs.size(); ++i) {
        const RunResult* run = view.runs[i];
        if (!run) throw InvalidView("run " + std::to_string(i) + " is null");
        const Trace& t = run->trace;
        const std::size_t n = t.size();
        if (n == 0) throw InvalidView("run " + std::to_string(i) + " has an empty trace (keep_trace off?)");
        for (const std::vector<double>* v : {&t.omega_r, &t.omega_b, &t.twist, &t.phi_r, &t.phi_b, &t.T_m, &t.T_f}) {
            if (v->size() != n) throw InvalidView("run " + std::to_string(i) + ": trace columns differ in length");
        }
        if (!is_string_run(t)) continue;
        const std::string run_name = "run " + std::to_string(i);
        if (!view.scenario->model->distributed())
            throw InvalidView(run_name + " has string samples but the scenario's plant is not a chain of elements");
        const auto e = static_cast<std::size_t>(t.string.elements);
        const auto chain = static_cast<std::size_t>(view.scenario->model->chain(*view.scenario).elements());
        if (chain != e) {
            throw InvalidView(run_name + " has " + std::to_string(e) + " string elements, the scenario's chain " +
                              std::to_string(chain));
        }
        if (t.string.node_depth_m.size() != e + 1) {
            throw InvalidView(run_name + " has " + std::to_string(e) + " string elements and " +
                              std::to_string(t.string.node_depth_m.size()) + " node depths");
        }
        if (t.string.element_twist.size() != n * e || t.string.element_torque.size() != n * e ||
            t.T_t.size() != n) {
            throw InvalidView(run_name + ": string columns (element twist, torque, T_t) differ in length");
        }
    }
}

bool is_string_run(const Trace& trace) { return trace.string.elements > 0; }

namespace {

/// A time axis over [lo, hi]: a run's rounds out to its ticks; a lesson clip's window ends
/// where it ends (rounding 5-20 s out to 0-25 s would give a third of the plot to no data),
/// with the nice ticks inside it.
NiceAxis window_axis(double lo, double hi, int ticks, bool window) {
    NiceAxis a = nice_axis(lo, hi, ticks);
    if (!window) return a;
    a.min = lo;
    a.max = hi;
    const double slack = 1e-9 * std::max(1.0, hi - lo);
    std::erase_if(a.ticks, [&](double t) { return t < lo - slack || t > hi + slack; });
    return a;
}

}  // namespace

FrameScales frame_scales(const View& view) {
    validate_view(view);
    FrameScales s;
    double speed_lo = 0, speed_hi = 0, torque_lo = 0, torque_hi = 0;
    double string_lo = std::min(0.0, view.string_torque_min_Nm), string_hi = std::max(0.0, view.string_torque_max_Nm);
    for (const RunResult* run : view.runs) {
        const Trace& t = run->trace;
        s.end_time_s = std::max(s.end_time_s, t.t_s.back());
        extend(speed_lo, speed_hi, t.omega_b);
        extend(speed_lo, speed_hi, t.omega_r);
        extend(speed_lo, speed_hi, t.omega_ref);
        extend(torque_lo, torque_hi, t.T_m);
        extend(torque_lo, torque_hi, t.T_f);
        // The colour map spans the torque at the top drive and a string's every element.
        extend(string_lo, string_hi, t.T_t);
        extend(string_lo, string_hi, t.string.element_torque);
    }
    if (is_tiled(view.layout)) {
        // A step's spike at t = 0 must not flatten every other curve of the view.
        std::vector<const std::vector<double>*> torques;
        for (const RunResult* run : view.runs) torques.insert(torques.end(), {&run->trace.T_m, &run->trace.T_f});
        const ValueRange r = range_without_spikes(torques);
        torque_lo = r.lo;
        torque_hi = r.hi;
        s.torque_clipped = r.clipped;
    }
    const double torque_extent = std::max(std::abs(torque_lo), std::abs(torque_hi));
    if (torque_extent >= 2000) {
        s.torque_scale = 1000;
        s.torque_unit = "kN m";
    }
    // A lesson clip's window with a margin of 2 % of it each side (none before t = 0), else the run.
    const bool window = view.axis_to_s > view.axis_from_s;
    const double margin = window ? 0.02 * (view.axis_to_s - view.axis_from_s) : 0.0;
    s.axis_from_s = window ? std::max(0.0, view.axis_from_s - margin) : 0.0;
    s.axis_to_s = window ? std::min(s.end_time_s, view.axis_to_s + margin) : s.end_time_s;
    s.time = make_axis(window_axis(s.axis_from_s, s.axis_to_s, 6, window), 1.0, "s", "time");
    s.speed = make_axis(nice_axis(speed_lo, speed_hi, 5), 1.0, "rad/s", "");
    s.torque = make_axis(nice_axis(torque_lo, torque_hi, 5), s.torque_scale, s.torque_unit, "");
    s.string_torque = nice_axis(string_lo, string_hi, 3);
    return s;
}

FrameLayout frame_layout(Layout layout, float width, float height_with_band, int tiles, bool depth_panel,
                         bool bit_panels, float caption_band) {
    FrameLayout L;
    L.layout = layout;
    L.width = width;
    L.height = height_with_band;
    const float u = std::min(width / kDesignWidth, height_with_band / kDesignHeight);
    L.unit = u;
    // The tiles end above the caption band, as if the frame were that much shorter.
    const float band = std::round(caption_band * u);
    const float height = height_with_band - band;
    if (band > 0) L.caption_band = {0, height, width, band};
    const float m = std::round(16 * u);
    L.title_size = std::round(15 * u);
    if (layout == Layout::Single) {
        L.header = round_rect({0, 0, width, 60 * u});
        L.progress = round_rect({0, L.header.bottom(), width, 3 * u});
        const float top = L.progress.bottom() + std::round(13 * u);
        TileLayout t;
        t.card = round_rect({m, top, 400 * u, height - top - m});
        const Rect& c = t.card;
        t.title_at = {c.x + 16 * u, c.y + 27 * u};
        t.badge_anchor = round_rect({c.x, c.y + 10 * u, c.w - 14 * u, 24 * u});
        t.readouts = round_rect({c.x + 16 * u, c.bottom() - 138 * u, c.w - 32 * u, 108 * u});
        t.scene = round_rect({c.x + 10 * u, c.y + 42 * u, c.w - 20 * u - 74 * u, t.readouts.y - c.y - 50 * u});
        t.colorbar = round_rect({t.scene.right() + 14 * u, t.scene.y + 44 * u, 12 * u, t.scene.h - 100 * u});
        const float px = c.right() + m;
        const float pw = width - px - m;
        const float gap = std::round(12 * u);
        if (bit_panels) {
            single_bit_cards(t, px, top, pw, c.h, u, depth_panel);
            L.tiles.push_back(t);
            return L;
        }
        if (depth_panel) {
            // Three cards sharing one time axis: speeds and torques compact (no time labels),
            // the depth-time plot largest, at the bottom with the time axis.
            const float g = std::round(10 * u);
            const float avail = c.h - 2 * g;
            const float sh = std::floor(avail * 0.28f);
            t.speed_card = round_rect({px, top, pw, sh});
            t.torque_card = round_rect({px, t.speed_card.bottom() + g, pw, sh});
            t.depth_card = round_rect({px, t.torque_card.bottom() + g, pw, c.bottom() - t.torque_card.bottom() - g});
            const auto compact = [u](const Rect& card) {
                return round_rect({card.x + 14 * u, card.y + 36 * u, card.w - 28 * u, card.h - 42 * u});
            };
            t.speed_plot = compact(t.speed_card);
            t.torque_plot = compact(t.torque_card);
            t.depth_plot = round_rect({t.depth_card.x + 14 * u, t.depth_card.y + 40 * u, t.depth_card.w - 28 * u,
                                       t.depth_card.h - 46 * u});
            t.depth_colorbar = round_rect({t.depth_card.right() - 16 * u - 52 * u - 130 * u, t.depth_card.y + 17 * u,
                                           130 * u, 10 * u});
            L.tiles.push_back(t);
            return L;
        }
        const float ph = std::floor((c.h - gap) * 0.5f);
        t.speed_card = round_rect({px, top, pw, ph});
        t.torque_card = round_rect({px, top + ph + gap, pw, c.h - ph - gap});
        t.speed_plot = round_rect({t.speed_card.x + 14 * u, t.speed_card.y + 44 * u, t.speed_card.w - 28 * u,
                                   t.speed_card.h - 52 * u});
        t.torque_plot = round_rect({t.torque_card.x + 14 * u, t.torque_card.y + 44 * u, t.torque_card.w - 28 * u,
                                    t.torque_card.h - 52 * u});
        L.tiles.push_back(t);
        return L;
    }
    L.header = round_rect({0, 0, width, 52 * u});
    L.progress = round_rect({0, L.header.bottom(), width, 3 * u});
    L.legend = round_rect({m, L.progress.bottom() + 6 * u, width - 2 * m, 26 * u});
    L.colorbar = round_rect({L.legend.right() - 172 * u, L.legend.y + 9 * u, 110 * u, 9 * u});
    const float top = L.legend.bottom() + std::round(6 * u);
    const float gap = std::round(10 * u);
    const int n = std::clamp(tiles, 1, kMaxQuadRuns);
    if (layout == Layout::Compare) {
        // Two tiles, full height: a taller rig and plots twice the quad's height.
        const float tw = std::floor((width - 2 * m - gap) * 0.5f);
        for (int i = 0; i < 2; ++i)
            L.tiles.push_back(
                quad_tile(round_rect({m + float(i) * (tw + gap), top, tw, height - top - m}), u, 170 * u, bit_panels));
        return L;
    }
    if (n <= 4) {
        const float tw = std::floor((width - 2 * m - gap) * 0.5f);
        const float th = std::floor((height - top - m - gap) * 0.5f);
        for (int i = 0; i < n; ++i) {
            const float x = m + (i % 2) * (tw + gap), y = top + float(i / 2) * (th + gap);
            L.tiles.push_back(quad_tile(round_rect({x, y, tw, th}), u, 124 * u, bit_panels));
        }
        return L;
    }
    // 4 x 2: edges rounded from fractional widths, so both outer margins are m exactly.
    L.title_size = std::round(14 * u);
    const float tw = (width - 2 * m - 3 * gap) / 4, th = std::floor((height - top - m - gap) * 0.5f);
    for (int i = 0; i < n; ++i) {
        const float x = m + float(i % 4) * (tw + gap), y = top + float(i / 4) * (th + gap);
        L.tiles.push_back(narrow_quad_tile(round_rect({x, y, tw, th}), u, bit_panels));
    }
    return L;
}

FramePlan plan_frame(const Canvas& canvas, const View& view) {
    FramePlan plan;
    plan.scales = frame_scales(view);
    const Scenario& sc = *view.scenario;
    bool any_string = false;
    for (const RunResult* run : view.runs) {
        // The runs of a view share the scenario, so its chain: the first string run's depths.
        if (any_string || !is_string_run(run->trace)) continue;
        any_string = true;
        plan.node_depth_m = run->trace.string.node_depth_m;
    }
    const bool depth_panel = view.layout == Layout::Single && any_string;
    std::vector<const Trace*> traces;
    for (const RunResult* run : view.runs) traces.push_back(&run->trace);
    plan.axial = axial_view(sc, traces);
    const bool bit = plan.axial.coupled;
    plan.layout = frame_layout(view.layout, canvas.width(), canvas.height(), static_cast<int>(view.runs.size()),
                               depth_panel, bit, view.caption_band);
    const float u = plan.layout.unit;
    plan.title = sc.title.empty() ? sc.name : sc.title;
    // "W_ob 97.5 kN" as the pages draw it, W with the subscript ob.
    if (const auto symbols = symbol_subscripts(plan.title)) {
        plan.title = *symbols;
        plan.title_subscripts = true;
    }
    char buf[160];
    if (sc.drive.open_loop) {
        std::snprintf(buf, sizeof buf, "constant top-drive torque %.1f kN m", sc.drive.torque_Nm / 1000.0);
    } else {
        std::snprintf(buf, sizeof buf, "speed reference %.2f rad/s (%.0f rpm)", sc.drive.omega_ref,
                      sc.drive.omega_ref * 60.0 / (2.0 * std::numbers::pi));
    }
    std::string drive = buf;
    // Off bottom in words; a weight of a few newtons in N, so it does not read "0.0 kN".
    const double tag = sc.W_ob_schedule.empty() ? -1.0 : sc.W_ob_schedule.first_rise_from_zero();
    if (sc.plant.W_ob == 0.0) std::snprintf(buf, sizeof buf, "off bottom");
    else if (sc.plant.W_ob < 100.0) std::snprintf(buf, sizeof buf, "weight on bit %g N", sc.plant.W_ob);
    else if (tag >= 0.0) std::snprintf(buf, sizeof buf, "tags bottom at %.0f s, weight on bit %.1f kN", tag, sc.plant.W_ob / 1000.0);
    else std::snprintf(buf, sizeof buf, "weight on bit %.1f kN", sc.plant.W_ob / 1000.0);
    std::string wob = buf;
    if (bit) {
        // A bit that cuts rock: the load that presses it down, not the friction law's W_ob.
        wob = coupled_load_text(sc);
        plan.subtitle_subscripts = true;
    }
    if (view.layout == Layout::Single) {
        plan.subtitle = std::string(controller_display_name(view.runs[0]->controller)) + " controller  \xC2\xB7  " +
                        drive + "  \xC2\xB7  " + wob;
    } else {
        plan.subtitle = "Controllers compared in sync  \xC2\xB7  " + drive + "  \xC2\xB7  " + wob;
    }
    if (plan.subtitle_subscripts) {
        // Drawn with subscripts only when no underscore of it is literal (a plugin's name).
        const auto symbols = symbol_subscripts(plan.subtitle);
        plan.subtitle_subscripts = symbols.has_value();
        if (symbols) plan.subtitle = *symbols;
    }
    for (const RunResult* run : view.runs) plan.run_titles.emplace_back(controller_display_name(run->controller));
    for (const RunResult* run : view.runs) plan.bit_states.push_back(bit_states(sc, *run));
    if (!bit)
        for (std::size_t i = 0; i < view.runs.size(); ++i)
            plan.off_bottom_lift.push_back(off_bottom_lifts(plan.bit_states[i], view.runs[i]->trace.t_s));

    plan.scene_style.torque_min_Nm = plan.scales.string_torque.min;
    plan.scene_style.torque_max_Nm = plan.scales.string_torque.max;
    plan.scene_style.background = theme::card;
    // String runs: filled contours, five levels per colour-bar interval (a wave of a tenth of
    // the range then moves a level edge along the pipe and across the depth-time plot).
    if (any_string) plan.scene_style.torque_level_Nm = plan.scales.string_torque.step / 5.0;

    PlotStyle style;
    const bool quad = is_tiled(view.layout);
    style.tick_font_size = std::round(theme::small_text * u * 2) / 2;
    style.label_font_size = style.tick_font_size;
    style.tick_length = std::round(6 * u);  // time labels clear of the rpm column's lowest
    style.muted = theme::text_secondary;  // the inline time unit: text, so it must read
    style.line_width = std::max(1.0f, std::round(u));
    style.margin_top = std::round((quad ? 16 : 20) * u);
    style.margin_right = std::round((quad ? 22 : 10) * u);
    style.x_title_inline = quad;
    AxisSpec speed = plan.scales.speed, torque = plan.scales.torque, time = plan.scales.time;
    if (!quad) {
        // A single view has room for rpm, the driller's unit, beside rad/s; every plot keeps one
        // right margin so their time axes line up.
        speed.secondary_factor = 60.0 / (2.0 * std::numbers::pi);
        speed.secondary_unit = "rpm";
        style.margin_right = std::max(style.margin_right, secondary_margin(canvas, style.tick_font_size));
    }
    if (quad) time.label.clear();
    // Narrow 4 x 2 plots: about half the time ticks, so their labels keep apart.
    if (is_narrow(plan.layout))
        time.range = window_axis(plan.scales.axis_from_s, plan.scales.axis_to_s, 3, view.axis_to_s > view.axis_from_s);
    AxisSpec time_hidden = time;
    time_hidden.tick_labels = false;
    float left = std::max(Plot::left_margin_for(canvas, speed, style), Plot::left_margin_for(canvas, torque, style));
    // Depth down the string, m: 0 at the top drive at the top of the plot.
    AxisSpec depth{nice_axis(0.0, plan.node_depth_m.empty() ? 1.0 : plan.node_depth_m.back(), 4), 1.0, "m", "depth"};
    depth.reversed = true;
    if (!plan.node_depth_m.empty()) {
        // The axis ends at the bit, not at the next round number: no empty band below the pipe.
        const double length = plan.node_depth_m.back();
        depth.range.max = length;
        std::erase_if(depth.range.ticks, [&](double t) { return t > length + 1e-9 * length; });
    }
    if (depth_panel) left = std::max(left, Plot::left_margin_for(canvas, depth, style));
    AxisSpec wob_axis, rop_axis;
    if (bit) {
        wob_axis = bit_axis(plan.axial, true);
        rop_axis = bit_axis(plan.axial, false);
        left = std::max({left, Plot::left_margin_for(canvas, wob_axis, style), Plot::left_margin_for(canvas, rop_axis, style)});
    }
    style.margin_left = left;
    // A short plot gets fewer, rounder y ticks, so that its labels keep apart.
    const auto fitted = [&](const AxisSpec& y, const Rect& frame, const PlotStyle& st) {
        const float font = st.tick_font_size;
        const float bottom = st.margin_bottom >= 0 ? st.margin_bottom : st.tick_length + 3 + 2.4f * font;
        const float area_h = frame.h - st.margin_top - bottom;
        AxisSpec a = y;
        for (int target = 4; target >= 1 && a.range.ticks.size() > 2 &&
                             area_h / float(a.range.ticks.size() - 1) < 1.35f * font;
             --target)
            a.range = nice_axis(y.range.min, y.range.max, target);
        return a;
    };
    for (const TileLayout& t : plan.layout.tiles) {
        // The string's depth-time plot, on the tile's lowest time axis, and its colour map.
        const auto add_depth_plot = [&] {
            PlotStyle depth_style = style;
            depth_style.grid_y = false;
            plan.depth_plots.emplace_back(canvas, t.depth_plot, time, depth, depth_style);
            plan.depth_map =
                depth_time_map(view.runs[0]->trace, plan.depth_plots.back(), plan.node_depth_m, plan.scene_style);
        };
        PlotStyle speed_style = style, torque_style = style;
        if (quad) speed_style.margin_bottom = std::round(6 * u);
        if (bit) {
            // Speeds, torques and the bit on the rock share the lowest plot's time axis.
            PlotStyle upper = style;
            upper.margin_top = std::round(16 * u);
            upper.margin_bottom = std::round(6 * u);
            plan.speed_plots.emplace_back(canvas, t.speed_plot, time_hidden, fitted(speed, t.speed_plot, upper), upper);
            plan.torque_plots.emplace_back(canvas, t.torque_plot, time_hidden, fitted(torque, t.torque_plot, upper), upper);
            if (quad) {
                PlotStyle lowest = upper;
                lowest.margin_bottom = style.margin_bottom;
                plan.wob_plots.emplace_back(canvas, t.wob_plot, time, fitted(wob_axis, t.wob_plot, lowest), lowest);
                continue;
            }
            plan.wob_plots.emplace_back(canvas, t.wob_plot, time_hidden, fitted(wob_axis, t.wob_plot, upper), upper);
            PlotStyle rop_style = upper;
            if (!depth_panel) rop_style.margin_bottom = style.margin_bottom;
            plan.rop_plots.emplace_back(canvas, t.rop_plot, depth_panel ? time_hidden : time, fitted(rop_axis, t.rop_plot, rop_style), rop_style);
        }
        if (bit && !depth_panel) continue;
        if (bit) {
            add_depth_plot();
            continue;
        }
        if (depth_panel) {
            // The three plots share the depth plot's time axis below: no time labels here.
            speed_style.margin_top = torque_style.margin_top = std::round(16 * u);
            speed_style.margin_bottom = torque_style.margin_bottom = std::round(6 * u);
            plan.speed_plots.emplace_back(canvas, t.speed_plot, time_hidden, fitted(speed, t.speed_plot, speed_style), speed_style);
            plan.torque_plots.emplace_back(canvas, t.torque_plot, time_hidden, fitted(torque, t.torque_plot, torque_style), torque_style);
            add_depth_plot();
            continue;
        }
        plan.speed_plots.emplace_back(canvas, t.speed_plot, quad ? time_hidden : time, fitted(speed, t.speed_plot, speed_style), speed_style);
        plan.torque_plots.emplace_back(canvas, t.torque_plot, time, fitted(torque, t.torque_plot, torque_style), torque_style);
    }
    plan.torque_excursions.resize(plan.torque_plots.size());
    if (plan.scales.torque_clipped)
        for (std::size_t i = 0; i < plan.torque_plots.size(); ++i) {
            const Trace& t = trace_of(view, i);
            const NiceAxis& a = plan.scales.torque.range;
            find_excursions(t.t_s, t.T_m, a.min, a.max, plan.torque_excursions[i]);
            find_excursions(t.t_s, t.T_f, a.min, a.max, plan.torque_excursions[i]);
        }
    return plan;
}

namespace {

// An open-loop run has no speed reference: no reference line, no legend entry.
std::vector<LegendEntry> speed_legend(float u, bool with_reference) {
    std::vector<LegendEntry> entries = {{"Bit speed \xCF\x89_b", {2 * u, palette::bit}, false},
                                        {"observer", {1.5f * u, theme::observer, 5 * u, 3 * u}, false},
                                        {"Top drive \xCF\x89_r", {2 * u, palette::top_drive}, false}};
    if (with_reference) entries.push_back({"reference", {1.5f * u, theme::reference, 5 * u, 3 * u}, false});
    return entries;
}
// A bit that cuts rock has a torque on bit, T_b, not a friction torque.
std::vector<LegendEntry> torque_legend(float u, bool bit) {
    return {{"Top-drive torque T_m", {2 * u, palette::top_drive}, false},
            {bit ? "Torque on bit T_b" : "Bit friction torque T_f", {2 * u, palette::bit}, false}};
}

// The weight on bit, its set point (the lumped plant's W_0, an autodriller's WOB) and the rate of
// penetration.
std::vector<LegendEntry> bit_legend(float u, const Scenario& sc) {
    std::vector<LegendEntry> entries = {{"Weight on bit W_b", {2 * u, palette::bit}, false}};
    const BitRock& b = *sc.bit_rock;
    if (!sc.model->distributed()) entries.push_back({"W_0", {1.5f * u, theme::reference, 5 * u, 3 * u}, false});
    else if (b.string.block && b.string.block->autodriller && b.string.block->driller.hold == Autodriller::Hold::WeightOnBit)
        entries.push_back({"autodriller set point (surface)", {1.5f * u, theme::reference, 5 * u, 3 * u}, false});
    entries.push_back({"ROP, last second", {2 * u, palette::rop}, false});
    return entries;
}

// The set point the weight-on-bit plot draws dashed at each sample, or empty.
std::vector<double> wob_set_point_kN(const Scenario& sc, const Trace& t) {
    std::vector<double> out;
    const BitRock& b = *sc.bit_rock;
    const auto fill = [&](double value, const Schedule& schedule) {
        out.reserve(t.size());
        for (double time : t.t_s) out.push_back((schedule.empty() ? value : schedule.at(time)) / 1000.0);
    };
    if (!sc.model->distributed()) fill(b.axial.W_0_N, b.axial.W_0_schedule);
    else if (b.string.block && b.string.block->autodriller && b.string.block->driller.hold == Autodriller::Hold::WeightOnBit)
        fill(b.string.block->driller.set_point, b.string.block->driller.set_point_schedule);
    return out;
}

// The single view's readouts in two rows of three: the speeds and the weight on bit, then the
// torques (and a bit that cuts rock's rate of penetration).
struct Readout {
    const char* label;
    Color chip;
};
std::vector<Readout> readouts(bool bit) {
    if (!bit)
        return {{"Bit speed \xCF\x89_b", palette::bit},     {"Top drive \xCF\x89_r", palette::top_drive},
                {"Weight on bit W_ob", palette::bit},      {"String torque T_t", torque_colormap(0.8f)},
                {"Bit friction torque T_f", palette::bit}};
    return {{"Bit speed \xCF\x89_b", palette::bit},        {"Top drive \xCF\x89_r", palette::top_drive},
            {"Weight on bit W_b", palette::bit},         {"String torque T_t", torque_colormap(0.8f)},
            {"Torque on bit T_b", palette::bit},         {"ROP, last second", palette::rop}};
}
// Top left of readout j of `count` in r: two rows of count / 2, or the friction law's five, the
// speeds and the weight on bit (its label the longest, so its column the widest) over the torques.
Vec2 readout_at(const Rect& r, int j, int count) {
    if (count == 5) {
        static constexpr float kUpper[] = {0.0f, 0.325f, 0.648f};  // "19.99 rad/s" fits each speed's
        if (j < 3) return {r.x + kUpper[j] * r.w, r.y};
        return {r.x + float(j - 3) * 0.5f * r.w, r.y + r.h * 0.5f};
    }
    const int columns = count / 2;
    return {r.x + float(j % columns) * (r.w / float(columns)), r.y + float(j / columns) * (r.h * 0.5f)};
}

void draw_header(Canvas& c, const FramePlan& plan, bool quad) {
    const FrameLayout& L = plan.layout;
    const float u = L.unit;
    c.fill_rect(L.header, theme::header);
    c.fill_rect(L.progress, theme::progress_track);
    TextStyle title;
    title.size = std::round((quad ? 19 : 21) * u);
    title.face = FontFace::Bold;
    title.color = theme::header_text;
    title.subscripts = plan.title_subscripts;
    const float x = std::round(16 * u) + std::round(8 * u);
    c.text({x, L.header.y + std::round((quad ? 23 : 27) * u)}, plan.title, title);
    TextStyle sub;
    sub.size = std::round(theme::small_text * u);
    sub.color = theme::header_muted;
    sub.subscripts = plan.subtitle_subscripts;
    c.text({x, L.header.y + std::round((quad ? 42 : 48) * u)}, plan.subtitle, sub);
}

// Colour levels of the string's torque map (string runs), or 0 for a continuous one.
int torque_levels(const FramePlan& plan) {
    const SceneStyle& s = plan.scene_style;
    if (s.torque_level_Nm <= 0) return 0;
    return static_cast<int>(std::lround((s.torque_max_Nm - s.torque_min_Nm) / s.torque_level_Nm));
}

void draw_colorbar_vertical(Canvas& c, const FramePlan& plan, const TileLayout& t) {
    const float u = plan.layout.unit;
    const Rect& r = t.colorbar;
    const NiceAxis& a = plan.scales.string_torque;
    const int levels = torque_levels(plan);
    const int slices = levels > 0 ? levels : std::max(8, static_cast<int>(r.h / 4));
    for (int i = 0; i < slices; ++i) {
        const float t0 = float(i) / slices, t1 = float(i + 1) / slices;
        const float y0 = r.bottom() - r.h * t1, y1 = r.bottom() - r.h * t0;
        if (levels > 0) {
            // One flat step per level, on whole pixels so the steps tile.
            const Color level = torque_colormap((i + 0.5f) / slices);
            c.fill_rect({r.x, std::round(y0), r.w, std::round(y1) - std::round(y0)}, level);
            continue;
        }
        c.fill_rect_gradient({r.x, std::floor(y0), r.w, std::ceil(y1) - std::floor(y0)}, torque_colormap(t1),
                             torque_colormap(t0));
    }
    c.stroke_rect(r.inset(-1), 1, theme::card_border);
    TextStyle ts;
    ts.size = std::round(theme::small_text * u * 2) / 2;
    ts.color = theme::text_secondary;
    ts.valign = VAlign::Middle;
    const double scale = plan.scales.torque_scale;
    const double step = a.step / scale;
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    for (double v : a.ticks) {
        const float y = std::floor(r.bottom() - float((v - a.min) / (a.max - a.min)) * r.h) + 0.5f;
        c.line({r.right(), y}, {r.right() + 3 * u, y}, {1, theme::muted});
        c.text({r.right() + 5 * u, y}, format_number(v / scale, decimals), ts);
    }
    TextStyle title = ts;
    title.valign = VAlign::Baseline;
    title.halign = HAlign::Center;
    title.color = theme::text_secondary;
    title.subscripts = true;
    const float cx = r.x + r.w * 0.5f + 6 * u;
    c.text({cx, r.y - 29 * u}, "String", title);
    c.text({cx, r.y - 12 * u}, "torque", title);
    title.color = theme::text_secondary;
    c.text({cx, r.bottom() + 26 * u}, plan.scales.torque_unit, title);
}

// A horizontal colour bar at r: min and max (with the unit) at its ends, `label` (if any)
// before them.
void draw_colorbar_horizontal(Canvas& c, const FramePlan& plan, const Rect& r, const char* label) {
    const float u = plan.layout.unit;
    const NiceAxis& a = plan.scales.string_torque;
    const int levels = torque_levels(plan);
    const int slices = levels > 0 ? levels : std::max(8, static_cast<int>(r.w / 2));
    for (int i = 0; i < slices; ++i) {
        const float x0 = r.x + r.w * float(i) / slices, x1 = r.x + r.w * float(i + 1) / slices;
        if (levels > 0) {
            c.fill_rect({std::round(x0), r.y, std::round(x1) - std::round(x0), r.h}, torque_colormap((i + 0.5f) / slices));
            continue;
        }
        c.fill_rect({std::floor(x0), r.y, std::ceil(x1) - std::floor(x0), r.h}, torque_colormap((i + 0.5f) / slices));
    }
    c.stroke_rect(r.inset(-1), 1, theme::card_border);
    TextStyle ts;
    ts.size = std::round(theme::small_text * u * 2) / 2;
    ts.color = theme::text_secondary;
    ts.valign = VAlign::Middle;
    const double scale = plan.scales.torque_scale;
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(a.step / scale) + 1e-9)));
    const float cy = r.y + r.h * 0.5f;
    ts.halign = HAlign::Right;
    c.text({r.x - 5 * u, cy}, format_number(a.min / scale, decimals), ts);
    ts.halign = HAlign::Left;
    c.text({r.right() + 5 * u, cy}, format_number(a.max / scale, decimals) + " " + plan.scales.torque_unit, ts);
    if (!label) return;
    ts.halign = HAlign::Right;
    const float label_x = r.x - 5 * u - c.text_width(format_number(a.min / scale, decimals), ts) - 8 * u;
    c.text({label_x, cy}, label, ts);
}

// The depth-time card of a string run: title, what the colours are, the colour bar.
void draw_depth_card(Canvas& c, const FramePlan& plan, const TileLayout& t, const TextStyle& card_title) {
    const float u = plan.layout.unit;
    draw_card(c, t.depth_card, u);
    const Vec2 at{t.depth_card.x + 16 * u, t.depth_card.y + 27 * u};
    const char* title = "String torque along the pipe";
    c.text(at, title, card_title);
    TextStyle note = card_title;
    note.face = FontFace::Regular;
    note.size = std::round(theme::small_text * u);
    note.color = theme::text_secondary;
    note.subscripts = true;
    c.text({at.x + c.text_width(title, card_title) + 8 * u, at.y}, "T_i by depth and time", note);
    draw_colorbar_horizontal(c, plan, t.depth_colorbar, nullptr);
}

}  // namespace

void draw_static_layer(Canvas& c, const View& view, const FramePlan& plan) {
    const FrameLayout& L = plan.layout;
    const float u = L.unit;
    const bool quad = is_tiled(view.layout);
    c.fill_rect(c.bounds(), theme::page);
    draw_header(c, plan, quad);

    TextStyle card_title;
    card_title.size = std::round(15 * u);
    card_title.face = FontFace::Bold;
    card_title.color = theme::text;
    const float legend_font = std::round(theme::small_text * u * 2) / 2;
    if (!quad) {
        const TileLayout& t = L.tiles[0];
        draw_card(c, t.card, u);
        draw_card(c, t.speed_card, u);
        draw_card(c, t.torque_card, u);
        c.text(t.title_at, "Rig", card_title);
        TextStyle note = card_title;
        note.face = FontFace::Regular;
        note.size = std::round(theme::small_text * u);
        note.color = theme::text_secondary;
        c.text({t.title_at.x + c.text_width("Rig", card_title) + 8 * u, t.title_at.y}, "schematic", note);
        draw_colorbar_vertical(c, plan, t);
        // Readout labels (values are dynamic).
        TextStyle label;
        label.size = std::round(theme::small_text * u);
        label.color = theme::text_secondary;
        label.subscripts = true;
        const Rect& r = t.readouts;
        c.line({r.x, std::floor(r.y) - 8 * u + 0.5f}, {r.right(), std::floor(r.y) - 8 * u + 0.5f}, {1, theme::card_border});
        const std::vector<Readout> cells = readouts(plan.axial.coupled);
        for (std::size_t i = 0; i < cells.size(); ++i) {
            const Vec2 at = readout_at(r, int(i), int(cells.size()));
            c.fill_rounded_rect({at.x, at.y + 4 * u, 4 * u, 40 * u}, 2 * u, cells[i].chip);
            c.text({at.x + 12 * u, at.y + 15 * u}, cells[i].label, label);
        }
        TextStyle caption;
        caption.size = std::round(theme::small_text * u * 2) / 2;
        caption.color = theme::text_secondary;
        const bool depth_panel = !plan.depth_plots.empty();
        const bool bit = plan.axial.coupled;
        if (bit) {
            // The exaggeration said where the rig is drawn.
            const std::string g = exaggeration_text(plan.axial.exaggeration);
            char line[160];
            if (depth_panel)
                std::snprintf(line, sizeof line, "Schematic: %g m in %d elements; axial %s.",
                              plan.node_depth_m.back(), static_cast<int>(plan.node_depth_m.size()) - 1, g.c_str());
            else
                std::snprintf(line, sizeof line, "Schematic: axial motion drawn %s; rock to scale.", g.c_str());
            c.text({t.card.x + 16 * u, t.card.bottom() - 12 * u}, line, caption);
        } else if (depth_panel) {
            char line[160];
            std::snprintf(line, sizeof line, "Schematic: %g m in %d elements, shortened.",
                          plan.node_depth_m.back(), static_cast<int>(plan.node_depth_m.size()) - 1);
            c.text({t.card.x + 16 * u, t.card.bottom() - 12 * u}, line, caption);
        } else {
            c.text({t.card.x + 16 * u, t.card.bottom() - 12 * u},
                   "Schematic: string shortened; twist to scale.", caption);
        }
        // Compact cards (string runs) put their titles higher.
        const bool compact = depth_panel || bit;
        const float title_dy = (compact ? 24 : 27) * u, legend_dy = (compact ? 19 : 22) * u;
        c.text({t.speed_card.x + 16 * u, t.speed_card.y + title_dy}, "Speeds", card_title);
        c.text({t.torque_card.x + 16 * u, t.torque_card.y + title_dy}, "Torques", card_title);
        const auto sl = speed_legend(u, !view.scenario->drive.open_loop);
        const auto tl = torque_legend(u, bit);
        if (bit) {
            draw_card(c, t.bit_card, u);
            c.text({t.bit_card.x + 16 * u, t.bit_card.y + title_dy}, "Bit on rock", card_title);
            Plot::draw_legend(c, {t.bit_card.right() - 16 * u, t.bit_card.y + legend_dy}, bit_legend(u, *view.scenario),
                              legend_font, theme::text_secondary, HAlign::Right);
        }
        Plot::draw_legend(c, {t.speed_card.right() - 16 * u, t.speed_card.y + legend_dy}, sl, legend_font,
                          theme::text_secondary, HAlign::Right);
        Plot::draw_legend(c, {t.torque_card.right() - 16 * u, t.torque_card.y + legend_dy}, tl, legend_font,
                          theme::text_secondary, HAlign::Right);
        if (depth_panel) draw_depth_card(c, plan, t, card_title);
    } else {
        auto entries = speed_legend(u, !view.scenario->drive.open_loop);
        const std::size_t first_torque = entries.size();
        const bool bit = plan.axial.coupled;
        for (auto& e : torque_legend(u, bit)) entries.push_back(e);
        entries[first_torque].label = "T_m";
        entries[first_torque + 1].label = bit ? "T_b" : "T_f";
        entries[first_torque].stroke.width = entries[first_torque + 1].stroke.width = 1.5f * u;
        if (bit) entries.push_back({"W_b", {1.5f * u, palette::bit}, false});
        const float legend_w = Plot::draw_legend(c, {L.legend.x + 8 * u, L.legend.y + L.legend.h * 0.5f}, entries,
                                                 legend_font, theme::text_secondary, HAlign::Left);
        if (bit) {
            // The rigs' axial exaggeration, after the legend.
            TextStyle note;
            note.size = legend_font;
            note.color = theme::text_secondary;
            note.valign = VAlign::Middle;
            c.text({L.legend.x + 8 * u + legend_w + 18 * u, L.legend.y + L.legend.h * 0.5f},
                   "rigs: axial motion " + exaggeration_text(plan.axial.exaggeration), note);
        }
        draw_colorbar_horizontal(c, plan, L.colorbar, "String torque");
        TextStyle tile_title = card_title;
        tile_title.size = L.title_size;
        for (std::size_t i = 0; i < L.tiles.size(); ++i) {
            const TileLayout& t = L.tiles[i];
            draw_card(c, t.card, u);
            const float w = c.text(t.title_at, plan.run_titles[i], tile_title);
            // Underlined in the controller's colour, the colour of its lines on the report pages.
            const float x0 = std::round(t.title_at.x), y0 = std::round(t.title_at.y + 4 * u);
            c.fill_rect({x0, y0, std::round(t.title_at.x + w) - x0, std::max(2.0f, std::round(3 * u))},
                        Color::hex(controller_entry(view.runs[i]->controller).color_rgb));
        }
    }
    for (std::size_t i = 0; i < L.tiles.size(); ++i) {
        plan.speed_plots[i].draw_axes(c);
        plan.torque_plots[i].draw_axes(c);
    }
    for (const Plot& p : plan.depth_plots) p.draw_axes(c);
    for (const Plot& p : plan.wob_plots) p.draw_axes(c);
    for (const Plot& p : plan.rop_plots) p.draw_axes(c);
    // Tagging bottom, where a weight-on-bit schedule rises from 0 (a bit that cuts rock: its first
    // cut after a start off bottom): a line across the plots.
    const double tag = view.scenario->W_ob_schedule.empty() ? -1.0 : view.scenario->W_ob_schedule.first_rise_from_zero();
    TextStyle note;
    note.size = std::round(theme::small_text * u);
    note.color = theme::text_secondary;
    for (std::size_t i = 0; i < L.tiles.size(); ++i) {
        double at = tag;
        std::vector<const Plot*> plots = {&plan.speed_plots[i], &plan.torque_plots[i]};
        if (plan.axial.coupled) {
            const AxialSeries& a = plan.axial.runs[i];
            const Trace& t = trace_of(view, i);
            at = a.first_contact > 0 && a.first_contact < t.size() ? t.t_s[a.first_contact] : -1.0;
            plots.push_back(&plan.wob_plots[i]);
            if (i < plan.rop_plots.size()) plots.push_back(&plan.rop_plots[i]);
        }
        if (at < 0.0) continue;
        for (const Plot* p : plots) {
            const float x = std::round(p->to_px_x(at)) + 0.5f;
            c.line({x, p->area().y}, {x, p->area().bottom()}, {std::max(1.0f, u), theme::leader, 4 * u, 3 * u});
            if (p == plots.front()) c.text({x + 4 * u, p->area().y + 10 * u}, "tag bottom", note);
        }
    }
    // The whole depth-time map; each frame covers the columns after "now".
    if (!plan.depth_map.cells.empty()) c.fill_cells(plan.depth_map.cells, plan.depth_map.colors);
}

std::size_t DepthTimeMap::columns_at(float now) const {
    return static_cast<std::size_t>(std::upper_bound(column_keys.begin(), column_keys.end(), now) - column_keys.begin());
}

DepthTimeMap depth_time_map(const Trace& t, const Plot& p, const std::vector<double>& depth, const SceneStyle& style) {
    DepthTimeMap m;
    const auto n = static_cast<std::size_t>(t.string.elements);
    if (n == 0 || depth.size() != n + 1 || t.size() == 0) return m;
    // Inside the axes: right of the y axis line, above the x axis line.
    const Rect& a = p.area();
    const float top = a.y, bottom = a.bottom() - 1;
    std::vector<float> rows(n + 1);
    for (std::size_t e = 0; e <= n; ++e) rows[e] = std::clamp(std::round(p.to_px_y(depth[e])), top, bottom);
    const int first_x = static_cast<int>(std::max(std::round(p.to_px_x(t.t_s.front())), a.x + 1));
    const int end_x = std::max(static_cast<int>(std::round(std::min(p.to_px_x(t.t_s.back()), a.right()))), first_x + 1);
    const double s_per_px = (p.x_axis().range.max - p.x_axis().range.min) / double(a.w);
    std::vector<double> mean(n);
    // An axis that starts later than the run (a lesson clip's window): from its first column's samples.
    const double t_first = p.x_axis().range.min + (first_x - a.x) * s_per_px;
    std::size_t first = std::size_t(std::lower_bound(t.t_s.begin(), t.t_s.end(), t_first) - t.t_s.begin());
    if (first >= t.size()) return m;
    for (int x = first_x; x < end_x; ++x) {
        // The samples whose time falls in this column (the last column takes the rest).
        const double t_end = p.x_axis().range.min + (x + 1 - a.x) * s_per_px;
        std::size_t last = first;
        while (last < t.size() && (t.t_s[last] < t_end || x + 1 == end_x)) ++last;
        std::size_t from = first, to = last;
        if (to == from) {  // fewer samples than columns: the nearest one
            from = std::min(first, t.size() - 1);
            to = from + 1;
        }
        std::fill(mean.begin(), mean.end(), 0.0);
        for (std::size_t k = from; k < to; ++k) {
            for (std::size_t e = 0; e < n; ++e) mean[e] += t.string.element_torque[k * n + e];
        }
        for (double& v : mean) v /= double(to - from);
        // Neighbouring elements on one colour level make one cell (fewer triangles).
        for (std::size_t e = 0; e < n;) {
            const Color color = torque_color(mean[e], style);
            std::size_t end = e + 1;
            while (end < n && torque_color(mean[end], style) == color) ++end;
            m.cells.push_back({float(x), rows[e], 1.0f, rows[end] - rows[e]});
            m.colors.push_back(color);
            e = end;
        }
        m.column_keys.push_back(static_cast<float>(t.t_s[to - 1]));
        first = last;
    }
    m.extent = {float(first_x), top, float(end_x - first_x), rows[n] - top};
    return m;
}

void draw_series_layer(Canvas& c, const View& view, const FramePlan& plan) {
    const float u = plan.layout.unit;
    const bool quad = is_tiled(view.layout);
    const float main = (quad ? 1.5f : 2.0f) * u, thin = (quad ? 1.25f : 1.5f) * u;
    for (std::size_t i = 0; i < plan.layout.tiles.size(); ++i) {
        const Trace& t = trace_of(view, i);
        const Plot& sp = plan.speed_plots[i];
        const Plot& tp = plan.torque_plots[i];
        if (!t.omega_ref.empty() && !view.scenario->drive.open_loop) sp.draw_series(c, t.t_s, t.omega_ref, {thin, theme::reference, 5 * u, 3 * u}, true);
        sp.draw_series(c, t.t_s, t.omega_r, {main, palette::top_drive}, true);
        if (!t.omega_b_hat.empty()) sp.draw_series(c, t.t_s, t.omega_b_hat, {thin, theme::observer, 5 * u, 3 * u}, true);
        sp.draw_series(c, t.t_s, t.omega_b, {main, palette::bit}, true);
        tp.draw_series(c, t.t_s, t.T_m, {main, palette::top_drive}, true);
        tp.draw_series(c, t.t_s, bit_torque(t), {main, palette::bit}, true);
        if (!plan.axial.coupled) continue;
        const AxialSeries& a = plan.axial.runs[i];
        const std::vector<double> set_point = wob_set_point_kN(*view.scenario, t);
        if (!set_point.empty()) plan.wob_plots[i].draw_series(c, t.t_s, set_point, {thin, theme::reference, 5 * u, 3 * u}, true);
        plan.wob_plots[i].draw_series(c, t.t_s, a.W_b_kN, {main, palette::bit}, true);
        if (i < plan.rop_plots.size()) plan.rop_plots[i].draw_series(c, t.t_s, a.rop_m_per_h, {main, palette::rop}, true);
    }
}

SceneAxial tile_axial(const FramePlan& plan, std::size_t tile, std::size_t sample) {
    if (plan.axial.coupled) return scene_axial(plan.axial, tile, sample);
    SceneAxial a;
    if (tile < plan.off_bottom_lift.size() && !plan.off_bottom_lift[tile].empty())
        a.bit_lift = plan.off_bottom_lift[tile][std::min(sample, plan.off_bottom_lift[tile].size() - 1)];
    return a;
}

float reveal_key(const View& view, std::size_t sample) {
    const Trace& t = view.runs.front()->trace;
    return static_cast<float>(t.t_s[std::min(sample, t.size() - 1)]);
}

namespace {

TextStyle badge_style(float font) {
    TextStyle ts;
    ts.size = font;
    ts.face = FontFace::Bold;
    ts.color = theme::on_fill;
    ts.valign = VAlign::Middle;
    ts.halign = HAlign::Center;
    return ts;
}

// Where the badge is drawn: right-aligned on its anchor, as wide as its widest label so that it
// does not jump.
Rect badge_rect(const Canvas& c, const Rect& anchor, float u, float font) {
    const float w = std::round(c.text_width("OFF BOTTOM", badge_style(font)) + 20 * u);
    const float h = std::round(font * 1.6f);
    return {anchor.right() - w, std::round(anchor.y + (anchor.h - h) * 0.5f), w, h};
}

// What the bit does (sim/bit_state.hpp's rule, shared with the verdicts): OFF BOTTOM, STICK,
// SLIP (only in the slip phase of a stick-slip cycle) or DRILLING.
void draw_badge(Canvas& c, const Rect& anchor, BitState state, float u, float font) {
    const TextStyle ts = badge_style(font);
    const char* label = bit_state_label(state);
    const Rect r = badge_rect(c, anchor, u, font);
    const Color fill = state == BitState::OffBottom ? palette::off_bottom
                       : state == BitState::Stick   ? palette::stick
                       : state == BitState::Slip    ? palette::slip
                                                    : palette::drilling;
    c.fill_rounded_rect(r, r.h * 0.5f, fill);
    c.text({r.x + r.w * 0.5f, r.y + r.h * 0.5f}, label, ts);
}

// The depth-time map is drawn whole in the static layer; the columns not yet reached are
// covered here with the plot's background and its vertical grid lines, as the empty plot shows
// them (one rectangle a frame instead of the map's cells).
void cover_depth_map_after(Canvas& c, const Plot& p, const DepthTimeMap& m, float now) {
    const float x = m.extent.x + float(m.columns_at(now));
    if (x >= m.extent.right()) return;
    const Rect cover{x, m.extent.y, m.extent.right() - x, m.extent.h};
    const PlotStyle& style = p.style();
    c.fill_cells(std::span<const Rect>(&cover, 1), std::span<const Color>(&style.background, 1));
    if (!style.grid_x) return;
    for (double tick : p.x_axis().range.ticks) {
        const float px = std::floor(p.to_px_x(tick)) + 0.5f;
        if (std::abs(px - p.area().x) < 1.0f || px < cover.x || px > cover.right()) continue;
        c.line({px, cover.y}, {px, cover.bottom()}, {style.line_width, style.grid});
    }
}


void draw_heads(Canvas& c, const Plot& sp, const Plot& tp, const Trace& t, std::size_t k, float u, bool quad) {
    const double now = t.t_s[k];
    const float main = (quad ? 1.5f : 2.0f) * u;
    sp.draw_series_tail(c, t.t_s, t.omega_r, {main, palette::top_drive}, k);
    sp.draw_series_tail(c, t.t_s, t.omega_b, {main, palette::bit}, k);
    tp.draw_series_tail(c, t.t_s, t.T_m, {main, palette::top_drive}, k);
    tp.draw_series_tail(c, t.t_s, bit_torque(t), {main, palette::bit}, k);
    sp.draw_cursor(c, now, theme::cursor, std::max(1.0f, u));
    tp.draw_cursor(c, now, theme::cursor, std::max(1.0f, u));
    const float r = 3.0f * u;
    sp.draw_marker(c, now, value_at(t.omega_r, k), palette::top_drive, r);
    sp.draw_marker(c, now, value_at(t.omega_b, k), palette::bit, r);
    tp.draw_marker(c, now, value_at(t.T_m, k), palette::top_drive, r);
    tp.draw_marker(c, now, value_at(bit_torque(t), k), palette::bit, r);
}

// Off bottom: a bracket between the bit and the rock under it, where the scene draws the gap
// exaggerated, and its true height in words ending at (right, y); returns their width.
float draw_gap(Canvas& c, const Rect& scene, const std::array<float, 16>& camera, const SceneAxial& ax, double gap_m,
               float right, float y, float u) {
    constexpr float kBitBottom = 0.02f, kBesideBlades = 0.8f;  // scene units (scene.cpp's bit)
    const Vec2 top = project_to_viewport(camera, scene, kBesideBlades, kBitBottom + ax.bit_lift, 0.0f);
    const Vec2 bottom = project_to_viewport(camera, scene, kBesideBlades, ax.rock_lift, 0.0f);
    const Stroke pen{std::max(1.5f, 2 * u), palette::off_bottom};
    const float x = std::round(top.x + 3 * u) + 0.5f;
    c.line({x, top.y}, {x, bottom.y}, pen);
    for (const Vec2& end : {top, bottom}) c.line({x - 4 * u, end.y}, {x + 4 * u, end.y}, pen);
    if (ax.bit_lift >= kMaxAxialLift) {
        // Drawn shorter than its exaggeration would: a break in the bracket says so.
        const float mid = 0.5f * (top.y + bottom.y);
        c.fill_rect({x - 5 * u, mid - 3 * u, 10 * u, 6 * u}, theme::card);
        for (float dy : {-3 * u, 3 * u}) c.line({x - 5 * u, mid + dy + 2 * u}, {x + 5 * u, mid + dy - 2 * u}, pen);
    }
    TextStyle words;
    words.size = std::round(theme::small_text * u);
    words.face = FontFace::Bold;
    words.color = palette::off_bottom;
    words.valign = VAlign::Middle;
    words.halign = HAlign::Right;
    char buf[48], text[64];
    std::snprintf(text, sizeof text, "gap %s mm", std::string(format_into(buf, gap_m * 1000.0, 1)).c_str());
    return c.text({right, y}, text, words);
}

// The bit on the rock's plots at sample k: weight on bit, and the rate of penetration (single).
void draw_bit_heads(Canvas& c, const FramePlan& plan, std::size_t tile, const Trace& t, std::size_t k, float u,
                    bool quad) {
    const double now = t.t_s[k];
    const float main = (quad ? 1.5f : 2.0f) * u, r = 3.0f * u;
    const AxialSeries& a = plan.axial.runs[tile];
    const Plot& wp = plan.wob_plots[tile];
    wp.draw_series_tail(c, t.t_s, a.W_b_kN, {main, palette::bit}, k);
    wp.draw_cursor(c, now, theme::cursor, std::max(1.0f, u));
    wp.draw_marker(c, now, value_at(a.W_b_kN, k), palette::bit, r);
    if (tile >= plan.rop_plots.size()) return;
    const Plot& rp = plan.rop_plots[tile];
    rp.draw_series_tail(c, t.t_s, a.rop_m_per_h, {main, palette::rop}, k);
    rp.draw_cursor(c, now, theme::cursor, std::max(1.0f, u));
    rp.draw_marker(c, now, value_at(a.rop_m_per_h, k), palette::rop, r);
}

}  // namespace

void draw_dynamic_layer(Canvas& c, const View& view, const FramePlan& plan, std::size_t sample) {
    const FrameLayout& L = plan.layout;
    const float u = L.unit;
    const bool quad = is_tiled(view.layout);
    const Trace& first = trace_of(view, 0);
    const std::size_t k0 = std::min(sample, first.size() - 1);
    const double now = first.t_s[k0];
    char buf[48];

    // Time and progress.
    TextStyle time_style;
    time_style.size = std::round((quad ? 20 : 24) * u);
    time_style.face = FontFace::Bold;
    time_style.color = theme::header_text;
    time_style.halign = HAlign::Right;
    const float right = L.width - std::round(24 * u);
    const float unit_w = std::round(c.text_width(" s", time_style));
    const float time_y = L.header.y + std::round((quad ? 25 : 29) * u);
    c.text({right, time_y}, " s", time_style);
    // Digits are tabular, so "t =" moves only when the digit count changes.
    const float num_w = c.text({right - unit_w, time_y}, format_into(buf, now, 1), time_style);
    c.text({right - unit_w - num_w - std::round(6 * u), time_y}, "t =", time_style);
    TextStyle of = time_style;
    of.size = std::round(theme::small_text * u);
    of.face = FontFace::Regular;
    of.color = theme::header_muted;
    char total[48];
    std::snprintf(total, sizeof total, "of %.1f s", plan.scales.end_time_s);
    c.text({right, L.header.y + std::round((quad ? 44 : 50) * u)}, total, of);
    const double fraction = plan.scales.end_time_s > 0 ? std::clamp(now / plan.scales.end_time_s, 0.0, 1.0) : 0.0;
    c.fill_rect({L.progress.x, L.progress.y, std::round(float(L.progress.w * fraction)), L.progress.h}, theme::accent);

    for (std::size_t i = 0; i < L.tiles.size(); ++i) {
        const TileLayout& tile = L.tiles[i];
        const Trace& t = trace_of(view, i);
        const std::size_t k = std::min(sample, t.size() - 1);
        SceneState state = string_scene_state(t, k);
        const bool bit = plan.axial.coupled;
        state.axial = tile_axial(plan, i, k);
        // The friction law's weight on bit, kN (a bit that cuts rock has its W_b instead).
        const double W_ob_kN = bit ? 0.0 : friction_W_ob(*view.scenario, t.t_s[k]) / 1000.0;
        c.scene(tile.scene, state, plan.scene_style);
        draw_heads(c, plan.speed_plots[i], plan.torque_plots[i], t, k, u, quad);
        if (bit) draw_bit_heads(c, plan, i, t, k, u, quad);
        plan.torque_plots[i].draw_excursions(c, plan.torque_excursions[i], t.t_s[k], plan.scales.torque_scale,
                                             plan.scales.torque_unit, std::round(theme::small_text * u));
        if (i < plan.depth_plots.size()) {
            cover_depth_map_after(c, plan.depth_plots[i], plan.depth_map, static_cast<float>(t.t_s[k]));
            plan.depth_plots[i].draw_cursor(c, t.t_s[k], theme::cursor, std::max(1.0f, u));
        }
        draw_badge(c, tile.badge_anchor, plan.bit_states[i][std::min(k, plan.bit_states[i].size() - 1)], u,
                   std::round(theme::small_text * u));
        const double tscale = plan.scales.torque_scale;
        if (!quad) {
            // Readout values under their labels.
            TextStyle value;
            value.size = std::round(20 * u);
            value.face = FontFace::Bold;
            value.color = theme::text;
            TextStyle unit_style;
            unit_style.size = std::round(theme::small_text * u);
            unit_style.color = theme::text_secondary;
            const Rect& r = tile.readouts;
            struct Value {
                double v;
                const char* unit;
                int decimals;
            };
            std::vector<Value> values = {{state.omega_b, "rad/s", 2},
                                         {state.omega_r, "rad/s", 2},
                                         {state.string_torque_Nm / tscale, plan.scales.torque_unit, 2},
                                         {state.bit_torque_Nm / tscale, plan.scales.torque_unit, 2}};
            if (bit) {
                // In the order of readouts(true): W_b after the speeds, the ROP last.
                const AxialSeries& a = plan.axial.runs[i];
                values.insert(values.begin() + 2, {value_at(a.W_b_kN, k), "kN", 1});
                values.push_back({value_at(a.rop_m_per_h, k), "m/h", 1});
            } else {
                values.insert(values.begin() + 2, {W_ob_kN, "kN", 1});
            }
            for (std::size_t j = 0; j < values.size(); ++j) {
                const Vec2 at = readout_at(r, int(j), int(values.size()));
                const float w = c.text({at.x + 12 * u, at.y + 40 * u}, format_into(buf, values[j].v, values[j].decimals), value);
                c.text({at.x + 12 * u + w + 5 * u, at.y + 40 * u}, values[j].unit, unit_style);
            }
            // Colour bar marker at the string torque.
            const Rect& cb = tile.colorbar;
            const NiceAxis& a = plan.scales.string_torque;
            const float f = std::clamp(float((state.string_torque_Nm - a.min) / (a.max - a.min)), 0.0f, 1.0f);
            const float y = cb.bottom() - f * cb.h;
            const Vec2 tri[3] = {{cb.x - 2 * u, y}, {cb.x - 9 * u, y - 5 * u}, {cb.x - 9 * u, y + 5 * u}};
            c.fill_convex(tri, theme::text);
            // Part labels with leader lines, over the scene.
            const auto cam = rig_camera(tile.scene.w / tile.scene.h, plan.scene_style.zoom);
            TextStyle part;
            part.size = std::round(theme::small_text * u);
            part.color = theme::text_secondary;
            part.valign = VAlign::Middle;
            struct Label {
                std::string_view text;
                const float* point;
                float lift;  // a bit that cuts rock: how far the part is raised, scene units
            };
            const SceneAxial& ax = state.axial;
            const float mid_lift = ax.rigid_string ? ax.bit_lift : ax.bit_lift * 0.5f;
            const Label labels[] = {{"Top drive", rig_points::top_drive, 0.0f},
                                    {"Drill string", rig_points::string_mid, mid_lift},
                                    {"Bit", rig_points::bit, ax.bit_lift},
                                    {"Rock", rig_points::rock, ax.rock_lift}};
            for (const Label& lb : labels) {
                const Vec2 p = project_to_viewport(cam, tile.scene, lb.point[0], lb.point[1] + lb.lift, lb.point[2]);
                float lx = tile.scene.right() - 2 * u;
                // Off bottom, the bit's label ends with the gap's true height.
                if (bit && state.off_bottom && lb.point == rig_points::bit)
                    lx -= draw_gap(c, tile.scene, cam, ax, value_at(t.h_b, k), lx, std::round(p.y), u) + 6 * u;
                part.halign = HAlign::Right;
                const float w = c.text_width(lb.text, part);
                const float ly = std::round(p.y);
                c.text({lx, ly}, lb.text, part);
                c.line({p.x + 3 * u, ly + 0.5f}, {lx - w - 5 * u, ly + 0.5f}, {std::max(1.0f, u), theme::leader});
                c.fill_circle({p.x + 2 * u, ly + 0.5f}, 2 * u, theme::text_secondary);
            }
        } else {
            TextStyle ts;
            ts.size = std::round(theme::small_text * u);
            ts.color = theme::text_secondary;
            ts.valign = VAlign::Middle;
            ts.halign = HAlign::Right;
            ts.subscripts = true;
            const Rect& r = tile.readouts;
            const float cy = r.y + r.h * 0.5f;
            // Right to left: the weight on bit, torque, then bit speed.
            char line[96];
            // Clear of the badge at its widest when they share the header row (not the 4 x 2 tiles').
            const Rect badge = badge_rect(c, tile.badge_anchor, u, std::round(theme::small_text * u));
            const bool beside = badge.y < r.bottom() && r.y < badge.bottom();
            float right = beside ? std::min(r.right(), badge.x - std::round(12 * u)) : r.right();
            std::snprintf(line, sizeof line, bit ? "W_b %s kN" : "W_ob %s kN",
                          std::string(format_into(buf, bit ? value_at(plan.axial.runs[i].W_b_kN, k) : W_ob_kN, 0)).c_str());
            right -= c.text({right, cy}, line, ts) + 14 * u;
            std::snprintf(line, sizeof line, "T_m %s %s", std::string(format_into(buf, state.top_torque_Nm / tscale, 1)).c_str(),
                          plan.scales.torque_unit);
            right -= c.text({right, cy}, line, ts) + 14 * u;
            std::snprintf(line, sizeof line, "\xCF\x89_b %s rad/s", std::string(format_into(buf, state.omega_b, 2)).c_str());
            c.text({right, cy}, line, ts);
        }
    }
}

}  // namespace stickslip::render
