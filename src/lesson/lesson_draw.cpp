#include "lesson/lesson_draw.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "io/json_reader.hpp"
#include "render/scene.hpp"
#include "render/theme.hpp"

namespace stickslip::lesson {
namespace {

using namespace render;

constexpr float kDesignHeight = 720;
constexpr Color kCallout = Color::hex(0xF2A541);     // amber: apart from the bit's blue and the top drive's orange
constexpr Color kCardBack = theme::header;
constexpr Color kCaptionBack = Color::hex(0x16212D);

constexpr Ink kInks[] = {
    {"card title", theme::header_text, kCardBack},
    {"card lines", Color::hex(0xD5DEE8), kCardBack},
    {"card kicker", theme::accent, kCardBack},
    {"caption", theme::header_text, kCaptionBack},
    {"callout label", theme::header_text, kCaptionBack},
    {"freeze mark", kCaptionBack, kCallout},
};
constexpr Color ink(std::size_t i) { return kInks[i].text; }

float unit(const Canvas& c) { return c.height() / kDesignHeight; }

TextStyle style(float size, Color color, FontFace face = FontFace::Regular) {
    TextStyle t;
    t.size = std::round(size);
    t.color = color;
    t.face = face;
    return t;
}

double linear(std::uint8_t v) {
    const double s = v / 255.0;
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}
double luminance(Color c) { return 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b); }

/// Where a callout points, px: a rig part where the scene draws it (the rig turns about its
/// axis, the parts stay put); a plot line at the callout's start (the point of the event it
/// marks), which stays on the line as the plot runs on.
Vec2 part_point(const View& view, const FramePlan& plan, const PlannedCallout& k) {
    const TileLayout& tile = plan.layout.tiles[k.tile];
    const Trace& trace = view.runs[k.tile]->trace;
    const auto last = static_cast<long>(trace.size()) - 1;
    const auto start = static_cast<std::size_t>(std::clamp(std::lround(k.from_s * trace.rate_hz), 0L, last));
    const auto on_rig = [&](std::array<float, 3> p) {
        const auto camera = rig_camera(tile.scene.w / tile.scene.h, plan.scene_style.zoom);
        return project_to_viewport(camera, tile.scene, p[0], p[1], p[2]);
    };
    const auto on_plot = [&](const Plot& plot, const std::vector<double>& values) {
        const Rect& a = plot.area();
        return Vec2{plot.to_px_x(trace.t_s[start]), std::clamp(plot.to_px_y(values[start]), a.y, a.bottom())};
    };
    switch (k.part) {
        case Part::Bit: return on_rig({rig_points::bit[0], rig_points::bit[1], rig_points::bit[2]});
        case Part::TopDrive: return on_rig({rig_points::top_drive[0], rig_points::top_drive[1], rig_points::top_drive[2]});
        case Part::Pipe: {
            float along = 0.5f;
            if (k.element > 0 && plan.node_depth_m.size() > std::size_t(k.element)) {
                const double length = plan.node_depth_m.back();
                const double mid = 0.5 * (plan.node_depth_m[std::size_t(k.element - 1)] + plan.node_depth_m[std::size_t(k.element)]);
                along = static_cast<float>(1.0 - mid / length);
            }
            return on_rig(pipe_point(along));
        }
        case Part::BitSpeed: return on_plot(plan.speed_plots[k.tile], trace.omega_b);
        case Part::TopDriveSpeed: return on_plot(plan.speed_plots[k.tile], trace.omega_r);
        case Part::TopDriveTorque: return on_plot(plan.torque_plots[k.tile], trace.T_m);
        case Part::BitTorque: return on_plot(plan.torque_plots[k.tile], trace.T_f);
    }
    return {};
}

void arrow(Canvas& c, Vec2 from, Vec2 to, float u) {
    const float dx = to.x - from.x, dy = to.y - from.y, len = std::hypot(dx, dy);
    if (len < 1) return;
    const Vec2 d{dx / len, dy / len}, n{-d.y, d.x};
    const float head = 12 * u;
    const Vec2 base = to - d * head;
    c.line(from, base, {std::max(2.0f, 3 * u), kCallout});
    const Vec2 tri[3] = {to, base + n * (head * 0.5f), base - n * (head * 0.5f)};
    c.fill_convex(tri, kCallout);
    c.stroke_circle(to, 5 * u, std::max(1.5f, 2 * u), kCallout);
}

}  // namespace

std::span<const Ink> lesson_inks() { return kInks; }

double contrast_ratio(Color a, Color b) {
    const double la = luminance(a), lb = luminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

Rect card_picture_area(const Canvas& c) {
    const float u = unit(c), W = c.width(), H = c.height();
    const float pw = std::round(W * 0.52f), ph = std::round(pw * H / W);
    return {W - pw - std::round(48 * u), std::round((H - ph) * 0.5f), pw, ph};
}

namespace {

/// A card's text wrapped to its column: beside a picture or across the card.
struct CardText {
    float x, width;
    std::vector<std::string> title, body;
    float title_lh, body_lh, gap;
    TextStyle kicker_style, title_style, line_style;

    float height() const { return title_lh * float(title.size()) + (body.empty() ? 0 : gap + body_lh * float(body.size())); }
    /// The highest text block the card holds: the kicker above it, the accent bar below.
    static float room(const Canvas& c) { return c.height() - std::round(120 * unit(c)); }
};

CardText card_text(const Canvas& c, const Shot& shot, bool picture) {
    const float u = unit(c);
    CardText t;
    t.x = std::round(72 * u);
    t.width = picture ? card_picture_area(c).x - t.x - std::round(40 * u) : c.width() - 2 * t.x;
    t.kicker_style = style(22 * u, ink(2), FontFace::Bold);
    t.title_style = style(46 * u, ink(0), FontFace::Bold);
    t.line_style = style(27 * u, ink(1));
    t.title = wrap_text(c, shot.title, t.title_style, t.width);
    for (const std::string& l : shot.lines)
        for (const std::string& w : wrap_text(c, l, t.line_style, t.width)) t.body.push_back(w);
    t.title_lh = std::round(56 * u);
    t.body_lh = std::round(40 * u);
    t.gap = std::round(28 * u);
    return t;
}

bool has_picture(const Shot& shot) { return !shot.picture.empty() || shot.still_at.has_value(); }

}  // namespace

void check_cards(const Lesson& lesson, int width, int height) {
    Canvas c{float(width), float(height)};
    for (const Shot& shot : lesson.shots) {
        if (shot.kind != Shot::Kind::Card) continue;
        const CardText t = card_text(c, shot, has_picture(shot));
        if (t.height() <= CardText::room(c)) continue;
        const int fit = static_cast<int>(std::floor((CardText::room(c) - t.title_lh * float(t.title.size()) - t.gap) / t.body_lh));
        json::fail_at(lesson.file, shot.path,
                      "the card's lines wrap to " + std::to_string(t.body.size()) + " lines at " + std::to_string(width) + "x" +
                          std::to_string(height) + (has_picture(shot) ? " beside its picture" : "") + ", and " +
                          std::to_string(std::max(fit, 0)) + " fit under its title",
                      "shorter lines or title");
    }
}

void draw_card(Canvas& c, const Lesson& lesson, const Shot& shot, const DrawList* picture, bool still) {
    const float u = unit(c), W = c.width(), H = c.height();
    c.fill_rect(c.bounds(), kCardBack);
    c.fill_rect({0, H - std::round(6 * u), W, std::round(6 * u)}, theme::accent);
    if (picture || still) {
        // The page or still at the right on a white mat.
        const Rect mat = card_picture_area(c);
        c.fill_rounded_rect(mat.inset(-6 * u), 10 * u, theme::card);
        if (picture) {
            c.push_clip(mat);
            c.append(*picture, 1.0f, {mat.x, mat.y});
            c.pop_clip();
        }
    }
    const CardText t = card_text(c, shot, picture || still);
    float y = std::round((H - t.height()) * 0.5f + 30 * u);
    c.text({t.x, y - t.title_lh - std::round(4 * u)}, lesson.title, t.kicker_style);
    for (const std::string& l : t.title) {
        c.text({t.x, y}, l, t.title_style);
        y += t.title_lh;
    }
    y += t.gap - t.title_lh + t.body_lh;
    for (const std::string& l : t.body) {
        c.text({t.x, y}, l, t.line_style);
        y += t.body_lh;
    }
}

void draw_caption(Canvas& c, std::string_view text, CaptionBand where) {
    const float u = unit(c), W = c.width(), H = c.height();
    const bool top = where == CaptionBand::Top, header = where == CaptionBand::Header;
    const TextStyle s = [&] {
        // In the header: two lines in its 60 design px, clear of the clock and the PAUSED mark.
        TextStyle t = style((header ? 22 : 27) * u, ink(3), FontFace::Bold);
        t.halign = HAlign::Center;
        return t;
    }();
    const float max_w = header ? std::round(W - 2 * 330 * u) : std::round(W * 0.78f);
    auto lines = wrap_text(c, text, s, max_w - 48 * u);
    if (lines.size() > 2) {  // the loader caps the length; keep the band two lines high
        std::string rest;
        for (std::size_t i = 1; i < lines.size(); ++i) rest += (i > 1 ? " " : "") + lines[i];
        lines = {lines[0], rest};
    }
    float widest = 0;
    for (const auto& l : lines) widest = std::max(widest, c.text_width(l, s));
    const float lh = std::round((header ? 26 : 36) * u), pad = std::round((header ? 4 : 12) * u);
    const float bw = std::round(std::min(max_w, widest + 48 * u)), bh = std::round(lh * float(lines.size()) + (header ? 2 * pad : 24 * u));
    const float y0 = header ? std::round((60 * u - bh) * 0.5f) : top ? std::round(84 * u) : std::round(H - 40 * u - bh);
    const Rect band{std::round((W - bw) * 0.5f), y0, bw, bh};
    // In the header it stands in for the title and subtitle, which would show around it.
    if (header) c.fill_rect({0, 0, std::round(W - 330 * u), std::round(60 * u)}, theme::header);
    c.fill_rounded_rect(band, 10 * u, kCaptionBack.with_alpha(0.94f));
    float y = band.y + pad + c.font_metrics(s).ascent;
    for (const auto& l : lines) {
        c.text({band.center().x, std::round(y)}, l, s);
        y += lh;
    }
}

void draw_freeze_mark(Canvas& c) {
    const float u = unit(c);
    TextStyle s = style(20 * u, ink(5), FontFace::Bold);
    const float w = std::round(c.text_width("PAUSED", s) + 28 * u), h = std::round(32 * u);
    // In the header band, left of the video's clock.
    const Rect r{std::round(c.width() - 200 * u - w), std::round(14 * u), w, h};
    c.fill_rounded_rect(r, h / 2, kCallout);
    s.halign = HAlign::Center;
    s.valign = VAlign::Middle;
    c.text(r.center(), "PAUSED", s);
}

void draw_callouts(Canvas& c, const View& view, const FramePlan& plan, const std::vector<PlannedCallout>& callouts,
                   double t) {
    const float u = unit(c);
    const TextStyle s = style(22 * u, ink(4), FontFace::Bold);
    for (const PlannedCallout& k : callouts) {
        if (t < k.from_s - 1e-9 || t > k.to_s + 1e-9) continue;
        const Vec2 at = part_point(view, plan, k);
        const float w = std::round(c.text_width(k.label, s) + 24 * u), h = std::round(36 * u);
        // Rig parts: the label right of the rig. Plot lines: inside the plot, on the side of
        // the head with more room (left once the run is past the middle; below a high value).
        const bool rig = k.part == Part::Bit || k.part == Part::TopDrive || k.part == Part::Pipe;
        const TileLayout& tile = plan.layout.tiles[k.tile];
        Vec2 box;
        Rect room = c.bounds().inset(8 * u);
        if (rig) {
            box = {tile.scene.right() + 10 * u, at.y - 70 * u};
        } else {
            const bool speed = k.part == Part::BitSpeed || k.part == Part::TopDriveSpeed;
            room = (speed ? plan.speed_plots : plan.torque_plots)[k.tile].area();
            const bool left = at.x > room.center().x, below = at.y < room.center().y;
            box = {left ? at.x - w - 50 * u : at.x + 50 * u, below ? at.y + 40 * u : at.y - h - 40 * u};
        }
        box.x = std::clamp(box.x, room.x, std::max(room.x, room.right() - w));
        box.y = std::clamp(box.y, std::max(room.y, 64 * u), std::max(room.y, room.bottom() - h));
        const Rect r{std::round(box.x), std::round(box.y), w, h};
        const Vec2 from{std::clamp(at.x, r.x, r.right()), at.y < r.y ? r.y : r.bottom()};
        arrow(c, from, at, u);
        c.fill_rounded_rect(r, 8 * u, kCaptionBack.with_alpha(0.95f));
        c.stroke_rounded_rect(r, 8 * u, std::max(1.5f, 2 * u), kCallout);
        TextStyle centred = s;
        centred.halign = HAlign::Center;
        centred.valign = VAlign::Middle;
        c.text(r.center(), k.label, centred);
    }
}

}  // namespace stickslip::lesson
