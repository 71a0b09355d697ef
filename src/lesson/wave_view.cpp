#include "lesson/wave_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/scene.hpp"
#include "render/theme.hpp"

namespace stickslip::lesson {
namespace {

using namespace render;

constexpr float kWaveDesignHeight = 720;
constexpr Color kFront = Color::hex(0xF2A541);  // the lesson's callout amber: the front is what it points at

TextStyle wave_style(float size, Color color, FontFace face = FontFace::Regular) {
    TextStyle t;
    t.size = std::round(size);
    t.color = color;
    t.face = face;
    return t;
}

void wave_card(Canvas& c, const Rect& r, float u) {
    c.fill_rounded_rect({r.x, r.y + 1, r.w, r.h}, 8 * u, theme::card_shadow);
    c.fill_rounded_rect(r, 8 * u, theme::card_border);
    c.fill_rounded_rect(r.inset(1), 8 * u - 1, theme::card);
}

/// The window's samples of a string trace: the depth-time cells bin these only.
Trace window_of(const Trace& t, double from_s, double to_s) {
    Trace w;
    w.rate_hz = t.rate_hz;
    const auto n = static_cast<std::size_t>(t.string.elements);
    const auto last = t.size() - 1;
    const std::size_t i0 = std::min(last, static_cast<std::size_t>(std::max(0L, std::lround(from_s * t.rate_hz))));
    const std::size_t i1 = std::min(last, static_cast<std::size_t>(std::max(0L, std::lround(to_s * t.rate_hz))));
    w.t_s.assign(t.t_s.begin() + long(i0), t.t_s.begin() + long(i1) + 1);
    w.string.elements = t.string.elements;
    w.string.node_depth_m = t.string.node_depth_m;
    w.string.element_torque.assign(t.string.element_torque.begin() + long(i0 * n), t.string.element_torque.begin() + long((i1 + 1) * n));
    return w;
}

/// "0.61 s" with two decimals.
std::string wave_seconds(double s) { return format_number(s, 2) + " s"; }

}  // namespace

WavePlan plan_wave(const Canvas& c, const View& view, double from_s, double to_s, WaveFront front) {
    WavePlan p;
    p.frame = plan_frame(c, view);
    p.front = std::move(front);
    p.from_s = from_s;
    p.to_s = to_s;
    const float u = c.height() / kWaveDesignHeight, W = c.width();
    p.header = {0, 0, W, std::round(60 * u)};
    // Clear of the lesson's lower-third caption band (its top is at most 150 design px up).
    const float top = std::round(74 * u), bottom = std::round(570 * u);
    p.rig_card = {std::round(16 * u), top, std::round(340 * u), bottom - top};
    p.scene = {p.rig_card.x + std::round(8 * u), p.rig_card.y + std::round(40 * u), p.rig_card.w - std::round(16 * u),
               p.rig_card.h - std::round(48 * u)};
    const float px = p.rig_card.right() + std::round(16 * u);
    p.plot_card = {px, top, W - px - std::round(16 * u), bottom - top};
    p.colorbar = {p.plot_card.right() - std::round(300 * u), p.plot_card.y + std::round(20 * u), std::round(200 * u),
                  std::round(14 * u)};
    p.readout_y = p.plot_card.bottom() - std::round(16 * u);

    PlotStyle ps;
    ps.tick_font_size = std::round(kWaveMinTextPx * u);
    ps.label_font_size = ps.tick_font_size;
    ps.tick_length = std::round(5 * u);
    ps.line_width = std::max(1.0f, std::round(u));
    ps.margin_top = std::round(30 * u);
    ps.margin_right = std::round(24 * u);
    ps.grid_y = false;
    NiceAxis time = nice_axis(from_s, to_s, 6);
    time.min = from_s;
    time.max = to_s;
    std::erase_if(time.ticks, [&](double t) { return t < from_s - 1e-9 || t > to_s + 1e-9; });
    const double length = p.front.length_m;
    NiceAxis depth = nice_axis(0.0, length, 5);
    depth.max = length;  // the axis ends at the bit: no empty band below the pipe
    std::erase_if(depth.ticks, [&](double d) { return d > length * (1 + 1e-9); });
    AxisSpec x{time, 1.0, "s", "time"}, y{depth, 1.0, "m", "depth"};
    y.reversed = true;
    const Rect frame{p.plot_card.x + std::round(12 * u), p.plot_card.y + std::round(40 * u), p.plot_card.w - std::round(24 * u),
                     p.readout_y - std::round(34 * u) - (p.plot_card.y + std::round(40 * u))};
    p.plot.emplace(c, frame, x, y, ps);
    const Trace& trace = view.runs.front()->trace;
    const Trace window = window_of(trace, from_s, to_s);
    const auto [lo, hi] = std::minmax_element(window.string.element_torque.begin(), window.string.element_torque.end());
    p.torque = nice_axis(*lo, *hi, 4);
    p.style = p.frame.scene_style;
    p.style.torque_min_Nm = p.torque.min;
    p.style.torque_max_Nm = p.torque.max;
    p.style.torque_level_Nm = p.torque.step / 5.0;
    p.cells = depth_time_map(window, *p.plot, trace.string.node_depth_m, p.style);
    return p;
}

void draw_wave(Canvas& c, const View& view, const WavePlan& p, double t, double speed) {
    const float u = c.height() / kWaveDesignHeight;
    const float min_text = std::round(kWaveMinTextPx * u);
    const Trace& trace = view.runs.front()->trace;
    const auto k = static_cast<std::size_t>(std::clamp(std::lround(t * trace.rate_hz), 0L, long(trace.size()) - 1));
    const WaveFront& f = p.front;
    c.fill_rect(c.bounds(), theme::page);

    // Header: what is shown, and the clock (left of it the lesson's PAUSED mark has room).
    c.fill_rect(p.header, theme::header);
    const float x0 = std::round(24 * u);
    c.text({x0, std::round(28 * u)}, "The torsional wave, bit to top", wave_style(24 * u, theme::header_text, FontFace::Bold));
    c.text({x0, std::round(50 * u)}, p.frame.title, wave_style(min_text, theme::header_muted));
    char buf[64];
    TextStyle clock = wave_style(24 * u, theme::header_text, FontFace::Bold);
    clock.halign = HAlign::Right;
    std::snprintf(buf, sizeof buf, "t = %.2f s", trace.t_s[k]);
    c.text({c.width() - std::round(24 * u), std::round(28 * u)}, buf, clock);
    if (speed > 0 && speed < 0.999) {
        TextStyle slow = wave_style(min_text, theme::header_muted);
        slow.halign = HAlign::Right;
        std::snprintf(buf, sizeof buf, "slowed %.0f\xC3\x97", 1.0 / speed);
        c.text({c.width() - std::round(24 * u), std::round(50 * u)}, buf, slow);
    }

    // The rig, its pipe coloured by each element's torque at this instant.
    wave_card(c, p.rig_card, u);
    const TextStyle card_title = wave_style(min_text, theme::text, FontFace::Bold);
    c.text({p.rig_card.x + 16 * u, p.rig_card.y + 28 * u}, "The string now", card_title);
    c.scene(p.scene, string_scene_state(trace, k), p.style);
    const auto camera = rig_camera(p.scene.w / p.scene.h, p.frame.scene_style.zoom);
    TextStyle part = wave_style(min_text, theme::text_secondary);
    part.halign = HAlign::Right;
    part.valign = VAlign::Middle;
    for (const auto& [name, at] : {std::pair{"Top drive", rig_points::top_drive}, std::pair{"Bit", rig_points::bit}}) {
        const Vec2 q = project_to_viewport(camera, p.scene, at[0], at[1], at[2]);
        c.text({p.scene.right() - 4 * u, std::round(q.y)}, name, part);
    }

    // The depth-time plot over the window, up to now.
    wave_card(c, p.plot_card, u);
    c.text({p.plot_card.x + 16 * u, p.plot_card.y + 28 * u}, "String torque by depth and time", card_title);
    const int levels = int(std::lround((p.style.torque_max_Nm - p.style.torque_min_Nm) / p.style.torque_level_Nm));
    const Rect& cb = p.colorbar;
    for (int i = 0; i < levels; ++i) {
        const float a = std::round(cb.x + cb.w * float(i) / levels), b = std::round(cb.x + cb.w * float(i + 1) / levels);
        c.fill_rect({a, cb.y, b - a, cb.h}, torque_colormap((i + 0.5f) / levels));
    }
    c.stroke_rect(cb.inset(-1), 1, theme::card_border);
    const NiceAxis& range = p.torque;
    const double scale = p.frame.scales.torque_scale;
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(range.step / scale) + 1e-9)));
    TextStyle bar = wave_style(min_text, theme::text_secondary);
    bar.valign = VAlign::Middle;
    bar.halign = HAlign::Right;
    c.text({cb.x - 6 * u, cb.y + cb.h / 2}, format_number(range.min / scale, decimals), bar);
    bar.halign = HAlign::Left;
    c.text({cb.right() + 6 * u, cb.y + cb.h / 2}, format_number(range.max / scale, decimals) + " " + p.frame.scales.torque_unit, bar);

    const Plot& plot = *p.plot;
    plot.draw_axes(c);
    const std::size_t columns = p.cells.columns_at(float(t));
    const float edge = p.cells.extent.x + float(columns);
    const auto shown = static_cast<std::size_t>(
        std::lower_bound(p.cells.cells.begin(), p.cells.cells.end(), edge, [](const Rect& r, float x) { return r.x < x; }) -
        p.cells.cells.begin());
    if (shown > 0)
        c.fill_cells(std::span(p.cells.cells).first(shown), std::span(p.cells.colors).first(shown));
    plot.draw_cursor(c, trace.t_s[k], theme::cursor, std::max(1.0f, u));

    // The front as it climbs: through each element's arrival so far, to where it is now.
    const double now = trace.t_s[k];
    TextStyle readout = wave_style(min_text, theme::text);
    if (now >= f.slip_s && !f.arrival_s.empty()) {
        std::vector<Vec2> path = {{plot.to_px_x(f.slip_s), plot.to_px_y(f.length_m)}};
        for (std::size_t e = f.arrival_s.size(); e-- > 0;)
            if (f.arrival_s[e] <= now) path.push_back({plot.to_px_x(f.arrival_s[e]), plot.to_px_y(f.element_mid_m[e])});
        const double depth = f.depth_at(now);
        const bool arrived = f.reached_top() && now >= f.arrival_s.front();
        if (!arrived) path.push_back({plot.to_px_x(now), plot.to_px_y(depth)});
        c.push_clip(plot.area());
        c.polyline(path, {std::max(2.0f, 3 * u), kFront, 8 * u, 5 * u});
        c.fill_circle(path.back(), 6 * u, kFront);
        c.stroke_circle(path.back(), 6 * u, std::max(1.0f, 1.5f * u), theme::card);
        c.pop_clip();
        // The same depth on the drawn pipe: a marker beside it.
        const auto q3 = pipe_point(float(1.0 - depth / f.length_m));
        const Vec2 q = project_to_viewport(camera, p.scene, q3[0], q3[1], q3[2]);
        const float tip = q.x - std::round(14 * u);
        const Vec2 tri[3] = {{tip, q.y}, {tip - 18 * u, q.y - 11 * u}, {tip - 18 * u, q.y + 11 * u}};
        c.fill_convex(tri, kFront);
        TextStyle front = wave_style(min_text, theme::text, FontFace::Bold);
        front.valign = VAlign::Middle;
        front.halign = HAlign::Right;
        c.text({tip - 24 * u, q.y}, "front", front);
        if (arrived)
            std::snprintf(buf, sizeof buf, "Front, bit to top: %s, climbing at %.0f m/s", wave_seconds(f.transit_s()).c_str(),
                          f.front_speed_m_s());
        else
            std::snprintf(buf, sizeof buf, "Front %.0f m below the top, %s after break-away", depth, wave_seconds(now - f.slip_s).c_str());
    } else {
        std::snprintf(buf, sizeof buf, "Before the break-away at %s", wave_seconds(f.slip_s).c_str());
    }
    const float w = c.text({p.plot_card.x + 16 * u, p.readout_y}, buf, readout);
    if (f.expected_s() > 0) {
        char expected[96];
        std::snprintf(expected, sizeof expected, "c = %.0f m/s, L/c = %s", f.speed_m_s, wave_seconds(f.expected_s()).c_str());
        TextStyle e = readout;
        e.color = theme::text_secondary;
        e.halign = HAlign::Right;
        if (c.text_width(expected, e) + w + 40 * u < p.plot_card.w) c.text({p.plot_card.right() - 16 * u, p.readout_y}, expected, e);
    }
}

}  // namespace stickslip::lesson
