#include "render/canvas.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace stickslip::render {

namespace {
constexpr float kMiterLimit = 4.0f;  // longest miter, in half-widths

Vec2 normalized(Vec2 v) {
    const float len = std::sqrt(v.x * v.x + v.y * v.y);
    return len > 0 ? Vec2{v.x / len, v.y / len} : Vec2{0, 0};
}
float length(Vec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }
Color transparent(Color c) { return {c.r, c.g, c.b, 0}; }
}  // namespace

std::uint32_t DrawList::Reveal::count_at(float key) const {
    const auto it = std::upper_bound(keys.begin(), keys.end(), key);
    if (it == keys.begin()) return 0;
    return index_counts[static_cast<std::size_t>(it - keys.begin() - 1)];
}

Canvas::Canvas(float width, float height) : Canvas(width, height, FontAtlas::shared()) {}

Canvas::Canvas(float width, float height, FontAtlas& fonts)
    : width_(width),
      height_(height),
      fonts_(&fonts),
      white_u_(fonts_->white_u()),
      white_v_(fonts_->white_v()) {}

void Canvas::clear() {
    list_.vertices.clear();
    list_.indices.clear();
    list_.commands.clear();
    list_.reveals.clear();
    list_.scenes.clear();
    list_.texts.clear();
    list_.fills.clear();
    list_.marks.clear();
    list_.plots.clear();
    clip_stack_.clear();
    command_start_ = 0;
}

void Canvas::flush_command() const {
    const auto end = static_cast<std::uint32_t>(list_.indices.size());
    if (end > command_start_) {
        DrawList::Command cmd;
        cmd.kind = DrawList::Command::Kind::Triangles;
        cmd.first_index = command_start_;
        cmd.index_count = end - command_start_;
        list_.commands.push_back(cmd);
    }
    command_start_ = end;
}

const DrawList& Canvas::list() const {
    flush_command();
    return list_;
}

std::uint32_t Canvas::vertex(Vec2 p, Color c) {
    list_.vertices.push_back({p.x, p.y, white_u_, white_v_, c.r, c.g, c.b, c.a});
    return static_cast<std::uint32_t>(list_.vertices.size() - 1);
}

void Canvas::triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    list_.indices.push_back(a);
    list_.indices.push_back(b);
    list_.indices.push_back(c);
}

// Convex fill with a one-pixel fringe straddling the edge: inner ring at edge - 0.5 px (opaque),
// outer ring at edge + 0.5 px (transparent), which box-filters axis-aligned edges exactly.
void Canvas::fill_convex_aa(std::span<const Vec2> pts, Color c) {
    const std::size_t n = pts.size();
    if (n < 3 || c.a == 0) return;
    float area = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = pts[i], b = pts[(i + 1) % n];
        area += a.x * b.y - b.x * a.y;
    }
    if (area == 0) return;
    const float outward = area > 0 ? 1.0f : -1.0f;  // y down: positive area is clockwise on screen
    normals_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 d = normalized(pts[(i + 1) % n] - pts[i]);
        normals_[i] = Vec2{d.y, -d.x} * outward;
    }
    const auto first = static_cast<std::uint32_t>(list_.vertices.size());
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 n0 = normals_[(i + n - 1) % n], n1 = normals_[i];
        Vec2 dm = (n0 + n1) * 0.5f;
        const float d2 = dm.x * dm.x + dm.y * dm.y;
        if (d2 > 1e-6f) dm = dm * std::min(1.0f / d2, 100.0f);
        vertex(pts[i] - dm * 0.5f, c);
        vertex(pts[i] + dm * 0.5f, transparent(c));
    }
    for (std::uint32_t i = 2; i < n; ++i) triangle(first, first + (i - 1) * 2, first + i * 2);
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t j = static_cast<std::uint32_t>((i + 1) % n);
        const std::uint32_t ii = first + i * 2, jj = first + j * 2;
        triangle(ii, ii + 1, jj + 1);
        triangle(ii, jj + 1, jj);
    }
}

void Canvas::record_fill(const Rect& r, Color c) {
    if (record_text_ && c.a > 0) list_.fills.push_back({r, c});
}

Color Canvas::background_at(Vec2 p) const {
    // Every fill under p in drawing order, blended as the GL back end blends them.
    Color out = Color::hex(0x000000);
    for (const DrawList::Fill& f : list_.fills) {
        if (!f.rect.contains(p)) continue;
        const float a = f.color.a / 255.0f;
        out = {static_cast<std::uint8_t>(std::lround(out.r + (f.color.r - out.r) * a)),
               static_cast<std::uint8_t>(std::lround(out.g + (f.color.g - out.g) * a)),
               static_cast<std::uint8_t>(std::lround(out.b + (f.color.b - out.b) * a)), 255};
    }
    return out;
}

void Canvas::fill_rect(const Rect& r, Color c) {
    if (r.w <= 0 || r.h <= 0) return;
    record_fill(r, c);
    const Vec2 pts[4] = {{r.x, r.y}, {r.right(), r.y}, {r.right(), r.bottom()}, {r.x, r.bottom()}};
    fill_convex_aa(pts, c);
}

void Canvas::fill_rect_gradient(const Rect& r, Color top, Color bottom) {
    if (r.w <= 0 || r.h <= 0) return;
    const auto first = static_cast<std::uint32_t>(list_.vertices.size());
    fill_rect(r, top);
    for (std::size_t i = first; i < list_.vertices.size(); ++i) {
        DrawVertex& v = list_.vertices[i];
        const Color m = mix(top, bottom, (v.y - r.y) / r.h);
        v.r = m.r;
        v.g = m.g;
        v.b = m.b;
    }
}

void Canvas::rounded_rect_path(const Rect& r, float radius, std::vector<Vec2>& out) const {
    out.clear();
    radius = std::clamp(radius, 0.0f, std::min(r.w, r.h) * 0.5f);
    if (radius < 0.5f) {
        out = {{r.x, r.y}, {r.right(), r.y}, {r.right(), r.bottom()}, {r.x, r.bottom()}};
        return;
    }
    const int steps = std::clamp(static_cast<int>(std::ceil(radius * 0.7f)), 3, 16);
    const Vec2 centres[4] = {{r.right() - radius, r.y + radius},
                             {r.right() - radius, r.bottom() - radius},
                             {r.x + radius, r.bottom() - radius},
                             {r.x + radius, r.y + radius}};
    for (int corner = 0; corner < 4; ++corner) {
        const float a0 = -std::numbers::pi_v<float> * 0.5f + corner * std::numbers::pi_v<float> * 0.5f;
        for (int s = 0; s <= steps; ++s) {
            const float a = a0 + (std::numbers::pi_v<float> * 0.5f) * float(s) / float(steps);
            out.push_back({centres[corner].x + radius * std::cos(a), centres[corner].y + radius * std::sin(a)});
        }
    }
}

void Canvas::fill_rounded_rect(const Rect& r, float radius, Color c) {
    if (r.w <= 0 || r.h <= 0) return;
    record_fill(r, c);
    std::vector<Vec2>& path = path_;
    rounded_rect_path(r, radius, path);
    fill_convex_aa(path, c);
}

void Canvas::stroke_rect(const Rect& r, float width, Color c) {
    // Centred on the rectangle inset by half the width, so the stroke lies inside `r`.
    const float h = width * 0.5f;
    const Vec2 pts[4] = {{r.x + h, r.y + h}, {r.right() - h, r.y + h}, {r.right() - h, r.bottom() - h},
                         {r.x + h, r.bottom() - h}};
    stroke_polyline(pts, width, c, true, {});
}

void Canvas::stroke_rounded_rect(const Rect& r, float radius, float width, Color c) {
    std::vector<Vec2>& path = path_;
    const float h = width * 0.5f;
    rounded_rect_path(r.inset(h), std::max(0.0f, radius - h), path);
    stroke_polyline(path, width, c, true, {});
}

// A circle as a polygon with about 2.5 px edges (12 to 128 of them), into path_.
std::vector<Vec2>& Canvas::circle_path(Vec2 centre, float radius) {
    std::vector<Vec2>& path = path_;
    path.clear();
    const int n = std::clamp(static_cast<int>(std::ceil(2 * std::numbers::pi_v<float> * radius / 2.5f)), 12, 128);
    for (int i = 0; i < n; ++i) {
        const float a = 2 * std::numbers::pi_v<float> * float(i) / float(n);
        path.push_back({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)});
    }
    return path;
}

void Canvas::fill_circle(Vec2 centre, float radius, Color c) {
    if (radius <= 0) return;
    std::vector<Vec2>& path = circle_path(centre, radius);
    fill_convex_aa(path, c);
}

void Canvas::stroke_circle(Vec2 centre, float radius, float width, Color c) {
    if (radius <= 0) return;
    std::vector<Vec2>& path = circle_path(centre, radius);
    stroke_polyline(path, width, c, true, {});
}

void Canvas::fill_convex(std::span<const Vec2> points, Color c) { fill_convex_aa(points, c); }

void Canvas::fill_cells(std::span<const Rect> cells, std::span<const Color> colors) {
    assert(colors.size() == cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const Rect& r = cells[i];
        if (r.w <= 0 || r.h <= 0 || colors[i].a == 0) continue;
        const std::uint32_t a = vertex({r.x, r.y}, colors[i]);
        vertex({r.right(), r.y}, colors[i]);
        vertex({r.right(), r.bottom()}, colors[i]);
        vertex({r.x, r.bottom()}, colors[i]);
        triangle(a, a + 1, a + 2);
        triangle(a, a + 2, a + 3);
    }
}

void Canvas::line(Vec2 a, Vec2 b, const Stroke& stroke) {
    const Vec2 pts[2] = {a, b};
    polyline(pts, stroke, {});
}

void Canvas::polyline(std::span<const Vec2> points, const Stroke& stroke, std::span<const float> keys) {
    if (points.size() < 2 || stroke.color.a == 0 || stroke.width <= 0) return;
    const bool revealed = !keys.empty();
    assert(!revealed || keys.size() == points.size());
    if (revealed) {
        flush_command();
        list_.reveals.emplace_back();
    }
    if (stroke.dash > 0 && stroke.gap > 0) {
        // Split into dashes by arc length; every dash is an open polyline of its own.
        float along = 0;             // arc length at the start of the current segment
        float next = stroke.dash;    // arc length of the next on/off switch
        bool on = true;
        dash_points_.assign(1, points[0]);
        dash_keys_.clear();
        if (revealed) dash_keys_.push_back(keys[0]);
        const auto flush_dash = [&] {
            if (dash_points_.size() >= 2) stroke_polyline(dash_points_, stroke.width, stroke.color, false, dash_keys_);
            dash_points_.clear();
            dash_keys_.clear();
        };
        for (std::size_t i = 0; i + 1 < points.size(); ++i) {
            const Vec2 a = points[i], b = points[i + 1];
            const float seg = length(b - a);
            while (next <= along + seg) {
                const float t = (next - along) / seg;
                const Vec2 p = a + (b - a) * t;
                if (!on) dash_points_.clear(), dash_keys_.clear();
                dash_points_.push_back(p);
                if (revealed) dash_keys_.push_back(keys[i] + (keys[i + 1] - keys[i]) * t);
                if (on) flush_dash();
                on = !on;
                next += on ? stroke.dash : stroke.gap;
            }
            along += seg;
            if (on) {
                dash_points_.push_back(b);
                if (revealed) dash_keys_.push_back(keys[i + 1]);
            }
        }
        if (on) flush_dash();
    } else {
        stroke_polyline(points, stroke.width, stroke.color, false, keys);
    }
    if (revealed) {
        const auto end = static_cast<std::uint32_t>(list_.indices.size());
        DrawList::Command cmd;
        cmd.kind = DrawList::Command::Kind::Triangles;
        cmd.first_index = command_start_;
        cmd.index_count = end - command_start_;
        cmd.reveal = static_cast<int>(list_.reveals.size() - 1);
        DrawList::Reveal& reveal = list_.reveals.back();
        for (auto& count : reveal.index_counts) count -= command_start_;
        if (cmd.index_count > 0) list_.commands.push_back(cmd);
        command_start_ = end;
    }
}

// Anti-aliased polyline as one strip, two vertices per point on the mitred normal. The
// fragment shader turns the interpolated across-coordinate into box-filtered coverage (see
// canvas.frag.glsl), so a segment costs two triangles whatever the width.
void Canvas::stroke_polyline(std::span<const Vec2> in, float width, Color c, bool closed,
                             std::span<const float> keys) {
    // Drop repeated points (zero-length segments have no direction).
    std::vector<Vec2>& pts = stroke_points_;
    std::vector<float>& kept_keys = stroke_keys_;
    pts.clear();
    kept_keys.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
        if (!pts.empty() && std::abs(in[i].x - pts.back().x) < 1e-4f && std::abs(in[i].y - pts.back().y) < 1e-4f) {
            if (!keys.empty()) kept_keys.back() = keys[i];
            continue;
        }
        pts.push_back(in[i]);
        if (!keys.empty()) kept_keys.push_back(keys[i]);
    }
    if (closed && pts.size() > 2 && std::abs(pts.front().x - pts.back().x) < 1e-4f &&
        std::abs(pts.front().y - pts.back().y) < 1e-4f) {
        pts.pop_back();
    }
    const std::size_t n = pts.size();
    if (n < 2) return;
    const std::size_t segments = closed ? n : n - 1;

    // Lines thinner than a pixel are drawn one pixel wide and proportionally fainter.
    const float alpha_scale = width < 1.0f ? width : 1.0f;
    const float w = std::max(width, 1.0f);
    const float extent = w * 0.5f + 0.5f;  // half-width of the strip: coverage reaches 0 there
    const Color col{c.r, c.g, c.b, static_cast<std::uint8_t>(std::lround(c.a * alpha_scale))};

    std::vector<Vec2>& normal = stroke_normals_;
    normal.resize(segments);
    for (std::size_t i = 0; i < segments; ++i) {
        const Vec2 d = normalized(pts[(i + 1) % n] - pts[i]);
        normal[i] = {-d.y, d.x};
    }
    const auto base = static_cast<std::uint32_t>(list_.vertices.size());
    for (std::size_t i = 0; i < n; ++i) {
        Vec2 dm;
        if (!closed && i == 0) {
            dm = normal[0];
        } else if (!closed && i == n - 1) {
            dm = normal[segments - 1];
        } else {
            const Vec2 n0 = normal[(i + segments - 1) % segments], n1 = normal[i % segments];
            dm = (n0 + n1) * 0.5f;
            const float d2 = dm.x * dm.x + dm.y * dm.y;
            if (d2 > 1e-6f) dm = dm * std::min(1.0f / d2, kMiterLimit);
        }
        const Vec2 p = pts[i];
        const Vec2 a = p + dm * extent, b = p - dm * extent;
        // u: -1 .. 1 across the line; v < 0 marks a line vertex and carries -extent.
        list_.vertices.push_back({a.x, a.y, 1.0f, -extent, col.r, col.g, col.b, col.a});
        list_.vertices.push_back({b.x, b.y, -1.0f, -extent, col.r, col.g, col.b, col.a});
    }
    DrawList::Reveal* reveal = keys.empty() ? nullptr : &list_.reveals.back();
    for (std::size_t i = 0; i < segments; ++i) {
        const std::uint32_t a = base + static_cast<std::uint32_t>(i) * 2;
        const std::uint32_t b = base + static_cast<std::uint32_t>((i + 1) % n) * 2;
        triangle(a, a + 1, b + 1);
        triangle(a, b + 1, b);
        if (reveal) {
            reveal->keys.push_back(kept_keys[i + 1]);
            reveal->index_counts.push_back(static_cast<std::uint32_t>(list_.indices.size()));
        }
    }
}

FontMetrics Canvas::font_metrics(const TextStyle& style) const { return fonts_->metrics(style.face, style.size); }

float Canvas::text_width(std::string_view utf8, const TextStyle& style) const {
    return fonts_->text_width(utf8, style.face, style.size, style.subscripts);
}

Rect Canvas::text_bounds(Vec2 at, std::string_view utf8, const TextStyle& style) const {
    const FontMetrics m = font_metrics(style);
    const float w = text_width(utf8, style);
    float x = at.x;
    if (style.halign == HAlign::Center) x -= w * 0.5f;
    if (style.halign == HAlign::Right) x -= w;
    float baseline = at.y;
    switch (style.valign) {
        case VAlign::Baseline: break;
        case VAlign::Top: baseline += m.ascent; break;
        case VAlign::Middle: baseline += m.cap_height * 0.5f; break;
        case VAlign::Bottom: baseline -= m.descent; break;
    }
    x = std::round(x);
    baseline = std::round(baseline);
    return {x, baseline - m.ascent, w, m.ascent + m.descent};
}

float Canvas::text(Vec2 at, std::string_view utf8, const TextStyle& style) {
    if (utf8.empty()) return 0;
    const Rect box = text_bounds(at, utf8, style);
    const float baseline = box.y + fonts_->metrics(style.face, style.size).ascent;
    glyphs_.clear();
    const float advance =
        fonts_->layout(utf8, style.face, style.size, box.x, std::round(baseline), style.subscripts, glyphs_);
    const Color c = style.color;
    for (const GlyphQuad& q : glyphs_) {
        const auto i = static_cast<std::uint32_t>(list_.vertices.size());
        list_.vertices.push_back({q.x0, q.y0, q.u0, q.v0, c.r, c.g, c.b, c.a});
        list_.vertices.push_back({q.x1, q.y0, q.u1, q.v0, c.r, c.g, c.b, c.a});
        list_.vertices.push_back({q.x1, q.y1, q.u1, q.v1, c.r, c.g, c.b, c.a});
        list_.vertices.push_back({q.x0, q.y1, q.u0, q.v1, c.r, c.g, c.b, c.a});
        triangle(i, i + 1, i + 2);
        triangle(i, i + 2, i + 3);
    }
    if (record_text_)
        list_.texts.push_back({box, std::string(utf8), style.size, c, background_at(box.center()), style.in_plot});
    return advance;
}

void Canvas::record_plot(const DrawList::PlotArea& plot) {
    if (record_text_) list_.plots.push_back(plot);
}

void Canvas::set_clip_command() {
    flush_command();
    DrawList::Command cmd;
    cmd.kind = DrawList::Command::Kind::Clip;
    cmd.clip_enabled = !clip_stack_.empty();
    if (cmd.clip_enabled) cmd.clip = clip_stack_.back();
    list_.commands.push_back(cmd);
}

void Canvas::push_clip(const Rect& r) {
    Rect c = r;
    if (!clip_stack_.empty()) {
        const Rect& t = clip_stack_.back();
        const float x0 = std::max(c.x, t.x), y0 = std::max(c.y, t.y);
        const float x1 = std::min(c.right(), t.right()), y1 = std::min(c.bottom(), t.bottom());
        c = {x0, y0, std::max(0.0f, x1 - x0), std::max(0.0f, y1 - y0)};
    }
    clip_stack_.push_back(c);
    set_clip_command();
}

void Canvas::pop_clip() {
    assert(!clip_stack_.empty());
    clip_stack_.pop_back();
    set_clip_command();
}

void Canvas::scene(const Rect& viewport, const SceneState& state, const SceneStyle& style) {
    record_fill(viewport, style.background);
    flush_command();
    list_.scenes.push_back({viewport, state, style});
    DrawList::Command cmd;
    cmd.kind = DrawList::Command::Kind::Scene;
    cmd.scene = static_cast<int>(list_.scenes.size() - 1);
    list_.commands.push_back(cmd);
}

void Canvas::append(const DrawList& other, float scale, Vec2 offset) {
    flush_command();
    const auto vertex_base = static_cast<std::uint32_t>(list_.vertices.size());
    const auto index_base = static_cast<std::uint32_t>(list_.indices.size());
    const auto place = [&](const Rect& r) { return Rect{r.x * scale + offset.x, r.y * scale + offset.y, r.w * scale, r.h * scale}; };
    for (DrawVertex v : other.vertices) {
        v.x = v.x * scale + offset.x;
        v.y = v.y * scale + offset.y;
        if (v.v < 0) v.v *= scale;  // a line's half-width, px (canvas.frag.glsl)
        list_.vertices.push_back(v);
    }
    for (std::uint32_t i : other.indices) list_.indices.push_back(i + vertex_base);
    const auto reveal_base = static_cast<int>(list_.reveals.size());
    list_.reveals.insert(list_.reveals.end(), other.reveals.begin(), other.reveals.end());
    const Rect* outer = clip_stack_.empty() ? nullptr : &clip_stack_.back();
    for (DrawList::Command cmd : other.commands) {
        switch (cmd.kind) {
            case DrawList::Command::Kind::Triangles:
                cmd.first_index += index_base;
                if (cmd.reveal >= 0) cmd.reveal += reveal_base;
                break;
            case DrawList::Command::Kind::Clip:
                if (cmd.clip_enabled) cmd.clip = place(cmd.clip);
                if (outer) {
                    const Rect c = cmd.clip_enabled ? cmd.clip : *outer;
                    const float x0 = std::max(c.x, outer->x), y0 = std::max(c.y, outer->y);
                    const float x1 = std::min(c.right(), outer->right()), y1 = std::min(c.bottom(), outer->bottom());
                    cmd.clip = {x0, y0, std::max(0.0f, x1 - x0), std::max(0.0f, y1 - y0)};
                    cmd.clip_enabled = true;
                }
                break;
            case DrawList::Command::Kind::Scene: {
                SceneItem item = other.scenes[static_cast<std::size_t>(cmd.scene)];
                item.viewport = place(item.viewport);
                list_.scenes.push_back(item);
                cmd.scene = static_cast<int>(list_.scenes.size() - 1);
                break;
            }
        }
        list_.commands.push_back(cmd);
    }
    for (DrawList::Mark m : other.marks) {
        m.box = place(m.box);
        list_.marks.push_back(std::move(m));
    }
    if (record_text_) {
        for (const DrawList::Fill& f : other.fills) list_.fills.push_back({place(f.rect), f.color});
        for (DrawList::TextRun t : other.texts) {
            t.bounds = place(t.bounds);
            t.size *= scale;
            list_.texts.push_back(std::move(t));
        }
        for (DrawList::PlotArea p : other.plots) {
            p.area = place(p.area);
            p.frame = place(p.frame);
            list_.plots.push_back(std::move(p));
        }
    }
    command_start_ = static_cast<std::uint32_t>(list_.indices.size());
    // The appended clips end with the recording: this canvas's own clip applies again.
    if (outer || std::any_of(other.commands.begin(), other.commands.end(),
                             [](const DrawList::Command& c) { return c.kind == DrawList::Command::Kind::Clip; }))
        set_clip_command();
}

std::vector<std::string> wrap_text(const Canvas& c, std::string_view text, const TextStyle& style, float width) {
    std::vector<std::string> lines;
    std::string line;
    std::size_t i = 0;
    while (i <= text.size()) {
        std::size_t j = text.find(' ', i);
        if (j == std::string_view::npos) j = text.size();
        const std::string word(text.substr(i, j - i));
        const std::string candidate = line.empty() ? word : line + " " + word;
        if (!line.empty() && c.text_width(candidate, style) > width) {
            lines.push_back(line);
            line = word;
        } else {
            line = candidate;
        }
        i = j + 1;
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

}  // namespace stickslip::render
