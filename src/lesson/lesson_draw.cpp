#include "lesson/lesson_draw.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <limits>

#include "io/json_reader.hpp"
#include "lesson/page_zoom.hpp"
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

Rect caption_band(const Canvas& c) {
    const float band = std::round(kCaptionBand * unit(c));
    return {0, c.height() - band, c.width(), band};
}

Rect card_picture_area(const Canvas& c) {
    const float u = unit(c), W = c.width(), H = caption_band(c).y;
    const float pw = std::round(W * 0.52f), ph = std::round(pw * c.height() / W);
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
    static float room(const Canvas& c) { return caption_band(c).y - std::round(120 * unit(c)); }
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
    float y = std::round((caption_band(c).y - t.height()) * 0.5f + 30 * u);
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

CaptionLayout caption_layout(const Canvas& c, std::string_view text) {
    const float u = unit(c), W = c.width();
    const Rect band = caption_band(c);
    CaptionLayout k;
    k.style = style(24 * u, ink(3), FontFace::Bold);
    k.style.halign = HAlign::Center;
    k.line_height = std::round(30 * u);
    k.pad = std::round(8 * u);
    const float max_w = std::round(W - 2 * 16 * u), side = std::round(20 * u);
    k.lines = wrap_text(c, text, k.style, max_w - 2 * side);
    float widest = 0;
    for (const auto& l : k.lines) widest = std::max(widest, c.text_width(l, k.style));
    const float bw = std::round(std::min(max_w, widest + 2 * side));
    const float bh = std::round(k.line_height * float(k.lines.size()) + 2 * k.pad);
    // Two lines fill the band less its margins; one sits at the band's middle.
    k.box = {std::round((W - bw) * 0.5f), std::round(band.y + (band.h - bh) * 0.5f), bw, bh};
    return k;
}

void draw_caption(Canvas& c, const CaptionLayout& k) {
    c.fill_rounded_rect(k.box, 10 * unit(c), kCaptionBack);
    float y = k.box.y + k.pad + (k.line_height - c.font_metrics(k.style).line_height) * 0.5f + c.font_metrics(k.style).ascent;
    for (const auto& l : k.lines) {
        c.text({k.box.center().x, std::round(y)}, l, k.style);
        y += k.line_height;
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

namespace {

const std::vector<double>& trace_values(const Trace& t, Part p) {
    switch (p) {
        case Part::BitSpeed: return t.omega_b;
        case Part::TopDriveSpeed: return t.omega_r;
        case Part::TopDriveTorque: return t.T_m;
        default: return t.T_b.empty() ? t.T_f : t.T_b;  // the torque on the bit, as the plot draws it
    }
}

TextStyle callout_style(const Canvas& c) { return style(18 * unit(c), ink(4), FontFace::Bold); }

Rect grown(const Rect& r, float d) { return {r.x - d, r.y - d, r.w + 2 * d, r.h + 2 * d}; }

float distance(const Rect& r, Vec2 p) {
    const float dx = std::max({r.x - p.x, 0.0f, p.x - r.right()}), dy = std::max({r.y - p.y, 0.0f, p.y - r.bottom()});
    return std::hypot(dx, dy);
}

std::size_t sample_of(const Trace& t, double time) {
    const auto last = static_cast<long>(t.size()) - 1;
    return static_cast<std::size_t>(std::clamp(std::lround(time * t.rate_hz), 0L, last));
}

/// The free place for a w x h label nearest `aim` within `room` (scanned on a `step` grid),
/// `clear` px off every protected box and every label in `others`, with its arrow to each of
/// `tips` crossing no protected box but the one the tip is in; none if there is none.
std::optional<Rect> place_label(const Rect& room, float w, float h, float step, float clear, Vec2 aim,
                                const std::vector<Box>& protect, const std::vector<Rect>& others,
                                const std::vector<Vec2>& tips = {}) {
    float best = std::numeric_limits<float>::infinity();
    std::optional<Rect> chosen;
    for (float y = room.y; y + h <= room.bottom(); y += step)
        for (float x = room.x; x + w <= room.right(); x += step) {
            const Rect r{x, y, w, h};
            const float d = distance(r, aim);
            if (d >= best) continue;
            const Rect margin = grown(r, clear);
            if (first_overlap(margin, protect)) continue;
            if (std::any_of(others.begin(), others.end(), [&](const Rect& o) { return margin.intersects(o); })) continue;
            if (std::any_of(tips.begin(), tips.end(), [&](Vec2 tip) { return first_crossed(arrow_start(r, tip), tip, protect); }))
                continue;
            best = d;
            chosen = r;
        }
    return chosen;
}

}  // namespace

Vec2 arrow_start(const Rect& r, Vec2 tip) { return {std::clamp(tip.x, r.x, r.right()), std::clamp(tip.y, r.y, r.bottom())}; }

const Plot* callout_plot(const FramePlan& plan, const PlannedCallout& k) {
    if (!is_trace(k.part)) return nullptr;
    const bool speed = k.part == Part::BitSpeed || k.part == Part::TopDriveSpeed;
    return &(speed ? plan.speed_plots : plan.torque_plots)[k.tile];
}

Vec2 callout_tip(const View& view, const FramePlan& plan, const PlannedCallout& k, double t_s) {
    const TileLayout& tile = plan.layout.tiles[k.tile];
    const Trace& trace = view.runs[k.tile]->trace;
    if (const Plot* plot = callout_plot(plan, k)) {
        const std::size_t i = sample_of(trace, k.at_s >= 0 ? k.at_s : t_s);
        return {plot->to_px_x(trace.t_s[i]), plot->to_px_y(trace_values(trace, k.part)[i])};
    }
    // A rig part where the scene draws it (the rig turns about its axis, the parts stay put).
    const auto on_rig = [&](std::array<float, 3> p) {
        const auto camera = rig_camera(tile.scene.w / tile.scene.h, plan.scene_style.zoom);
        return project_to_viewport(camera, tile.scene, p[0], p[1], p[2]);
    };
    switch (k.part) {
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
        default: {
            // Where the scene draws the bit: raised off bottom.
            const float lift = tile_axial(plan, k.tile, sample_of(trace, t_s)).bit_lift;
            return on_rig({rig_points::bit[0], rig_points::bit[1] + lift, rig_points::bit[2]});
        }
    }
}

namespace {

/// Every place the callout's tip takes while it is shown: its point at each of the trace's
/// samples over that time, less those within a pixel of the one before.
std::vector<Vec2> callout_tips(const View& view, const FramePlan& plan, const PlannedCallout& k) {
    const double rate = view.runs[k.tile]->trace.rate_hz;
    std::vector<Vec2> tips;
    const auto add = [&](Vec2 p) {
        if (tips.empty() || std::abs(p.x - tips.back().x) > 1 || std::abs(p.y - tips.back().y) > 1) tips.push_back(p);
    };
    for (double t = k.from_s; t < k.to_s; t += 1.0 / rate) add(callout_tip(view, plan, k, t));
    add(callout_tip(view, plan, k, k.to_s));
    return tips;
}

}  // namespace

ShotLayout clip_layout(const Canvas& c, const Lesson& lesson, const View& view, const FramePlan& plan,
                       const std::vector<PlannedCallout>& callouts) {
    const float u = unit(c);
    ShotLayout out;
    out.protect = protected_boxes(c, view, plan);
    const TextStyle s = callout_style(c);
    const float h = std::round(28 * u), step = std::max(2.0f, std::round(4 * u)), clear = std::round(3 * u);
    // Between the header and the caption band, which is the caption's.
    const Rect room = {std::round(8 * u), plan.layout.progress.bottom(), c.width() - 2 * std::round(8 * u),
                       caption_band(c).y - plan.layout.progress.bottom()};
    // The rig's parts first: the places their arrows can come from are few, beside the rig;
    // a trace's label has the gaps around its plot.
    std::vector<std::size_t> order(callouts.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_partition(order.begin(), order.end(), [&](std::size_t i) { return !is_trace(callouts[i].part); });
    out.callout_boxes.resize(callouts.size());
    std::vector<bool> placed(callouts.size(), false);
    for (const std::size_t i : order) {
        const PlannedCallout& k = callouts[i];
        const float w = std::round(c.text_width(k.label, s) + 20 * u);
        // Near where the arrow ends in the middle of its time: the label stays put, the tip moves.
        const Vec2 aim = callout_tip(view, plan, k, 0.5 * (k.from_s + k.to_s));
        std::vector<Rect> others;
        for (std::size_t j = 0; j < callouts.size(); ++j)
            if (placed[j] && callouts[j].from_s <= k.to_s && k.from_s <= callouts[j].to_s) others.push_back(out.callout_boxes[j]);
        const std::vector<Vec2> tips = callout_tips(view, plan, k);
        const std::optional<Rect> chosen = place_label(room, w, h, step, clear, aim, out.protect, others, tips);
        if (!chosen) {
            // What the arrow from the nearest place for the label alone would cross.
            std::string crossed;
            if (const std::optional<Rect> near = place_label(room, w, h, step, clear, aim, out.protect, others))
                for (Vec2 tip : tips)
                    if (const Box* b = first_crossed(arrow_start(*near, tip), tip, out.protect)) {
                        crossed = "; from the nearest free place its arrow would cross " + b->what;
                        break;
                    }
            json::fail_at(lesson.file, k.path + ".label",
                          "no room in the view for the label '" + k.label + "' (" + std::to_string(int(w)) + " px at " +
                              std::to_string(int(c.width())) + "x" + std::to_string(int(c.height())) +
                              ") that covers neither data, axes, legend, badge, colour bar, readouts, the rig nor another "
                              "callout, with an arrow that crosses none of them" + crossed,
                          "a shorter label, or fewer callouts at once");
        }
        out.callout_boxes[i] = *chosen;
        placed[i] = true;
    }
    return out;
}

ShotLayout card_layout(const Canvas& c, const Lesson& lesson, const Shot& shot) {
    ShotLayout out;
    Canvas scratch(c.width(), c.height(), c.fonts());
    const bool picture = has_picture(shot);
    draw_card(scratch, lesson, shot, nullptr, picture);
    for (const auto& t : scratch.list().texts) out.protect.push_back({t.bounds, "card text '" + t.text + "'"});
    if (picture) out.protect.push_back({card_picture_area(c), "card picture"});
    return out;
}

float page_reserved(const Canvas& c, const Shot& shot) { return shot.captions.empty() ? 0.0f : c.height() - caption_band(c).y; }

ShotLayout page_layout(const Canvas& c, const Lesson& lesson, const Shot& shot, const PlannedShot& planned,
                       const ShotSources& sources, std::size_t s) {
    ShotLayout out;
    const Rect above = {0, 0, c.width(), caption_band(c).y};
    if (planned.callouts.empty()) {
        out.protect.push_back({above, "page"});
        return out;
    }
    // At rest after the zoom, as the painter draws it: the level's layout and its marks.
    const PagePlacement at = place_page(shot, shot.zoom ? shot.zoom->to_s : 0.0, c.width(), c.height(), page_reserved(c, shot));
    const Rect shown{at.x0, at.y0, at.x1 - at.x0, at.y1 - at.y0};
    const float top = std::max(shown.y, 0.0f), bottom = std::min(shown.bottom(), above.bottom());
    out.protect.push_back({{std::max(shown.x, 0.0f), top, std::min(shown.right(), c.width()) - std::max(shown.x, 0.0f), bottom - top}, "page"});
    render::FontAtlas fonts;  // the page's own, as the painter's: its sizes would fill the video's atlas
    Canvas laid(at.layout_w, at.layout_h, fonts);
    laid.set_record_text(false);
    sources.draw_page(s, laid);
    const float u = unit(c);
    const TextStyle style = callout_style(c);
    const float h = std::round(28 * u), step = std::max(2.0f, std::round(4 * u)), clear = std::round(3 * u);
    for (std::size_t i = 0; i < planned.callouts.size(); ++i) {
        const PlannedCallout& k = planned.callouts[i];
        const CellRef& want = *k.cell;
        const auto same = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); };
        const render::DrawList::Mark* found = nullptr;
        std::vector<std::string> panels;
        for (const auto& m : laid.list().marks) {
            if (m.kind != "map cell") continue;
            if (std::find(panels.begin(), panels.end(), m.series) == panels.end()) panels.push_back(m.series);
            if (m.series == want.controller && same(m.x, want.x) && same(m.y, want.y)) found = &m;
        }
        if (!found) {
            std::string list;
            for (const std::string& p : panels) list += (list.empty() ? "" : ", ") + p;
            json::fail_at(lesson.file, k.path + ".cell",
                          "the page has no map cell of " + want.controller + " at x = " + shortest_number(want.x) +
                              ", y = " + shortest_number(want.y) + (panels.empty() ? " (it shows no map)" : " (its panels: " + list + ")"),
                          "a panel's controller and the cell's axis values as the map file's grid gives them");
        }
        const Rect cell{found->box.x * at.scale + at.dx, found->box.y * at.scale + at.dy, found->box.w * at.scale,
                        found->box.h * at.scale};
        if (!shown.contains(cell))
            json::fail_at(lesson.file, k.path + ".cell", "the cell lies outside what the page shows at the zoom's end",
                          "a cell inside the zoom's region");
        // The label: the free place nearest the cell, off the page shown, the band and the others.
        const float w = std::round(c.text_width(k.label, style) + 20 * u);
        const Vec2 aim = cell.center();
        std::vector<Rect> others;  // the labels shown with it
        for (std::size_t j = 0; j < i; ++j)
            if (planned.callouts[j].from_s <= k.to_s && k.from_s <= planned.callouts[j].to_s) others.push_back(out.callout_boxes[j]);
        const float edge = std::round(8 * u);
        const Rect room{edge, edge, c.width() - 2 * edge, above.bottom() - edge};
        const std::optional<Rect> chosen = place_label(room, w, h, step, clear, aim, out.protect, others);
        if (!chosen)
            json::fail_at(lesson.file, k.path + ".label",
                          "no room beside the page for the label '" + k.label + "' (" + std::to_string(int(w)) + " px at " +
                              std::to_string(int(c.width())) + "x" + std::to_string(int(c.height())) +
                              ") that covers none of what the page shows",
                          "a shorter label, or a zoom onto a region that leaves the frame's sides free");
        out.callout_boxes.push_back(*chosen);
        out.cells.push_back(cell);
        // The arrow ends on the cell's edge, towards its label.
        const Vec2 from = chosen->center();
        out.cell_tips.push_back({std::clamp(from.x, cell.x, cell.right()), std::clamp(from.y, cell.y, cell.bottom())});
    }
    return out;
}

Overlay overlay_at(const Canvas& c, const LessonPlan& plan, std::size_t s, std::size_t j, const ShotLayout& layout,
                   const View* view, const FramePlan* frame_plan) {
    Overlay o;
    const PlannedShot& p = plan.shots[s];
    if (p.caption[j] >= 0) o.caption = caption_layout(c, plan.texts[std::size_t(p.caption[j])]);
    const double t = p.times[j];
    if (!layout.cells.empty()) {  // a page's callouts, which stand still
        for (std::size_t i = 0; i < p.callouts.size(); ++i)
            if (t >= p.callouts[i].from_s - 1e-9 && t <= p.callouts[i].to_s + 1e-9)
                o.callouts.push_back({i, layout.callout_boxes[i], layout.cell_tips[i], layout.cells[i]});
        return o;
    }
    if (!view || !frame_plan) return o;
    for (std::size_t i = 0; i < p.callouts.size(); ++i) {
        const PlannedCallout& k = p.callouts[i];
        if (t < k.from_s - 1e-9 || t > k.to_s + 1e-9) continue;
        o.callouts.push_back({i, layout.callout_boxes[i], callout_tip(*view, *frame_plan, k, t)});
    }
    return o;
}

LaidOutShot lay_out_shot(const Canvas& c, const Lesson& lesson, const LessonPlan& plan, const ShotSources& sources,
                         std::size_t s) {
    const Shot& shot = lesson.shots[s];
    const PlannedShot& p = plan.shots[s];
    LaidOutShot out;
    if (shot.kind == Shot::Kind::Clip) {
        out.view = clip_view(sources, p, s);
        out.plan = plan_frame(c, *out.view);
        out.layout = clip_layout(c, lesson, *out.view, *out.plan, p.callouts);
    } else {
        out.layout = shot.kind == Shot::Kind::Card ? card_layout(c, lesson, shot) : page_layout(c, lesson, shot, p, sources, s);
    }
    return out;
}

void check_layout(const Lesson& lesson, const LessonPlan& plan, const ShotSources& sources, int width, int height) {
    const Canvas c{float(width), float(height)};
    for (std::size_t s = 0; s < lesson.shots.size(); ++s) {
        const Shot& shot = lesson.shots[s];
        const PlannedShot& p = plan.shots[s];
        // A caption wider than two lines of the band would spill out of it.
        for (std::size_t j = 0; j < p.frames(); ++j) {
            if (p.caption[j] < 0) continue;
            const std::string& text = plan.texts[std::size_t(p.caption[j])];
            if (caption_layout(c, text).lines.size() > 2)
                json::fail_at(lesson.file, shot.path,
                              "the caption '" + text + "' wraps to more than the band's two lines at " + std::to_string(width) +
                                  "x" + std::to_string(height),
                              "a shorter caption");
        }
        if (p.callouts.empty() || shot.kind == Shot::Kind::Card) continue;
        if (shot.kind == Shot::Kind::Page) {
            lay_out_shot(c, lesson, plan, sources, s);  // refuses a cell not on the page, a label with no room
            continue;
        }
        const LaidOutShot laid = lay_out_shot(c, lesson, plan, sources, s);  // refuses a label with no room
        const View& view = *laid.view;
        const FramePlan& frame_plan = *laid.plan;
        for (std::size_t j = 0; j < p.frames(); ++j)
            for (const PlannedCallout& k : p.callouts) {
                const double t = p.times[j];
                const Plot* plot = callout_plot(frame_plan, k);
                if (!plot || t < k.from_s - 1e-9 || t > k.to_s + 1e-9) continue;
                if (!plot->area().contains(callout_tip(view, frame_plan, k, t)))
                    json::fail_at(lesson.file, k.path,
                                  "at " + shortest_number(std::round(t * 1000) / 1000) +
                                      " s the point it names lies outside its plot (a value beyond the axis)",
                                  "another time, or a shorter span");
            }
    }
}

void draw_callouts(Canvas& c, const PlannedShot& shot, const Overlay& overlay) {
    const float u = unit(c);
    TextStyle s = callout_style(c);
    s.halign = HAlign::Center;
    s.valign = VAlign::Middle;
    for (const Overlay::Arrow& a : overlay.callouts) {
        const Rect& r = a.box;
        const Vec2 from = arrow_start(r, a.tip);
        if (a.ring) c.stroke_rounded_rect(grown(*a.ring, std::round(2 * u)), 3 * u, std::max(2.0f, 3 * u), kCallout);
        arrow(c, from, a.tip, u);
        c.fill_rounded_rect(r, 8 * u, kCaptionBack);
        c.stroke_rounded_rect(r, 8 * u, std::max(1.5f, 2 * u), kCallout);
        c.text(r.center(), shot.callouts[a.callout].label, s);
    }
}

}  // namespace stickslip::lesson
