#include "report/page_kit.hpp"

#include "report/runs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>

namespace stickslip::report {

namespace {
Rect round_rect(Rect r) {
    const float x0 = std::round(r.x), y0 = std::round(r.y);
    return {x0, y0, std::round(r.right()) - x0, std::round(r.bottom()) - y0};
}
}  // namespace

float text_px(const Canvas& c, float size) {
    const float u = unit_of(c);
    return std::max(std::round(size * u * 2) / 2, std::ceil(kMinPageTextPx * u * 2) / 2);
}

TextStyle text_style(const Canvas& c, float size, Color color, render::FontFace face) {
    TextStyle ts;
    ts.size = text_px(c, size);
    ts.color = color;
    ts.face = face;
    ts.subscripts = true;
    return ts;
}

Rect draw_page_frame(Canvas& c, const PageHeader& h) {
    const float u = unit_of(c);
    c.fill_rect(c.bounds(), theme::page);
    const Rect band = round_rect({0, 0, c.width(), 112 * u});
    c.fill_rect(band, theme::header);
    c.fill_rect(round_rect({0, band.bottom(), c.width(), 4 * u}), theme::accent);
    const float x = std::round(40 * u);
    TextStyle title = text_style(c, type::page_title, theme::header_text, render::FontFace::Bold);
    title.subscripts = h.title_subscripts;
    c.text({x, std::round(56 * u)}, h.title, title);
    TextStyle sub = text_style(c, type::page_subtitle, theme::header_muted);
    sub.subscripts = h.subtitle_subscripts;
    c.text({x, std::round(90 * u)}, h.subtitle, sub);
    TextStyle right = text_style(c, type::small, theme::header_muted);
    right.halign = HAlign::Right;
    right.subscripts = false;
    const float rx = c.width() - x;
    c.text({rx, std::round(52 * u)}, h.report_title, right);
    char page[48];
    std::snprintf(page, sizeof page, "page %d of %d", h.number, h.count);
    c.text({rx, std::round(84 * u)}, page, right);

    TextStyle foot = text_style(c, type::small, theme::text_secondary);
    foot.subscripts = false;
    const float fy = c.height() - std::round(18 * u);
    c.text({x, fy}, h.footer, foot);
    foot.halign = HAlign::Right;
    c.text({rx, fy}, "SI units throughout; speeds are angular (rad/s)", foot);
    return round_rect({x, band.bottom() + 24 * u, c.width() - 2 * x, c.height() - band.bottom() - 24 * u - 48 * u});
}

Rect draw_card(Canvas& c, const Rect& r0, std::string_view title, std::string_view note) {
    const float u = unit_of(c);
    const Rect r = round_rect(r0);
    const float radius = 10 * u;
    c.fill_rounded_rect({r.x, r.y + std::max(1.0f, u), r.w, r.h}, radius, theme::card_shadow);
    c.fill_rounded_rect(r, radius, theme::card_border);
    c.fill_rounded_rect(r.inset(std::max(1.0f, std::round(u))), radius - 1, theme::card);
    if (title.empty()) return r.inset(20 * u);
    TextStyle ts = text_style(c, type::card_title, theme::text, render::FontFace::Bold);
    const Vec2 at{r.x + 24 * u, r.y + 40 * u};
    const float w = c.text(at, title, ts);
    if (!note.empty()) {
        TextStyle ns = text_style(c, type::small, theme::text_secondary);
        c.text({at.x + w + 12 * u, at.y}, note, ns);
    }
    return round_rect({r.x + 24 * u, r.y + 58 * u, r.w - 48 * u, r.h - 58 * u - 18 * u});
}

float draw_wrapped(Canvas& c, Vec2 at, std::string_view text, const TextStyle& style, float width, float line_height) {
    float y = at.y;
    for (const std::string& line : wrap_text(c, text, style, width)) {
        c.text({at.x, y}, line, style);
        y += line_height;
    }
    return y;
}

Rect draw_badge(Canvas& c, float x, float cy, std::string_view text, Color fill, float size, HAlign anchor) {
    const float u = unit_of(c);
    TextStyle ts = text_style(c, size, theme::on_fill, render::FontFace::Bold);
    ts.halign = HAlign::Center;
    ts.valign = VAlign::Middle;
    ts.subscripts = false;
    const float w = std::round(c.text_width(text, ts) + 24 * u);
    const float h = std::round(size * u * 1.75f);
    const float left = anchor == HAlign::Right ? x - w : x;
    const Rect r = round_rect({left, cy - h * 0.5f, w, h});
    c.fill_rounded_rect(r, r.h * 0.5f, fill);
    c.text({r.x + r.w * 0.5f, r.y + r.h * 0.5f}, text, ts);
    return r;
}

float draw_table(Canvas& c, Vec2 top_left, float width, const std::vector<TableColumn>& columns,
                 const std::vector<std::vector<TableCell>>& rows, const TableStyle& style) {
    const float u = unit_of(c);
    const TextStyle body = text_style(c, style.font, theme::text);
    const TextStyle bold = text_style(c, style.font, theme::text, render::FontFace::Bold);
    const TextStyle head = text_style(c, style.font, theme::text_secondary, render::FontFace::Bold);
    const TextStyle unit = text_style(c, style.font, theme::text_secondary);
    const float pad = style.padding * u, chip = 12 * u;
    const std::size_t n = columns.size();

    // Natural widths, then share the rest in proportion.
    std::vector<float> w(n, 0.0f);
    for (std::size_t j = 0; j < n; ++j) {
        w[j] = std::max({columns[j].min_width * u, c.text_width(columns[j].header, head),
                         c.text_width(columns[j].unit, unit)});
        for (const auto& row : rows) {
            if (j >= row.size()) continue;
            const TableCell& cell = row[j];
            TextStyle ms = cell.best || cell.bold || cell.shown ? bold : body;
            ms.subscripts = !cell.literal;
            float cw = c.text_width(cell.text, ms);
            if (cell.has_chip) cw += chip + 10 * u;
            w[j] = std::max(w[j], cw);
        }
        w[j] += 2 * pad;
    }
    float total = 0;
    for (float x : w) total += x;
    if (total < width && total > 0) {
        const float extra = width - total;
        for (float& x : w) x += extra * (x / total);
    } else if (total > width && total > 0) {
        // Too wide: give up padding first (down to a quarter), then squeeze evenly.
        const float spare_pad = 2 * pad * 0.75f * float(n);
        const float cut = std::min(total - width, spare_pad);
        for (float& x : w) x -= cut / float(n);
        total -= cut;
        if (total > width)
            for (float& x : w) x *= width / total;
    }
    std::vector<float> x0(n + 1, top_left.x);
    for (std::size_t j = 0; j < n; ++j) x0[j + 1] = std::round(x0[j] + w[j]);

    const float hh = std::round(style.header_height * u), rh = std::round(style.row_height * u);
    const float right = top_left.x + width;
    float y = std::round(top_left.y);
    // Header: name on the first line, unit on the second.
    const bool units = std::any_of(columns.begin(), columns.end(), [](const TableColumn& col) { return !col.unit.empty(); });
    for (std::size_t j = 0; j < n; ++j) {
        const TableColumn& col = columns[j];
        TextStyle hs = head, us = unit;
        hs.halign = us.halign = col.align;
        const float tx = col.align == HAlign::Left ? x0[j] + pad : (col.align == HAlign::Right ? x0[j + 1] - pad : (x0[j] + x0[j + 1]) * 0.5f);
        c.text({tx, y + (units ? hh * 0.42f : hh * 0.62f)}, col.header, hs);
        if (!col.unit.empty()) c.text({tx, y + hh * 0.82f}, col.unit, us);
    }
    y += hh;
    c.fill_rect({top_left.x, y, width, std::max(1.0f, std::round(2 * u))}, theme::text_secondary);
    y += std::max(1.0f, std::round(2 * u));
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (i % 2 == 1) c.fill_rect({top_left.x, y, width, rh}, theme::zebra);
        for (std::size_t j = 0; j < n && j < rows[i].size(); ++j) {
            const TableCell& cell = rows[i][j];
            const TableColumn& col = columns[j];
            const Rect mark{x0[j] + 4 * u, y + 4 * u, x0[j + 1] - x0[j] - 8 * u, rh - 8 * u};
            if (cell.best) c.fill_rounded_rect(mark, 6 * u, highlight::best_fill);
            if (cell.shown) c.stroke_rect(round_rect(mark), std::max(1.0f, std::round(2 * u)), highlight::shown_outline);
            TextStyle ts = cell.best || cell.bold || cell.shown ? bold : body;
            if (cell.best) ts.color = highlight::best_text;
            if (cell.has_color) ts.color = cell.color;
            ts.valign = VAlign::Middle;
            ts.halign = col.align;
            ts.subscripts = !cell.literal;
            float tx = col.align == HAlign::Left ? x0[j] + pad : (col.align == HAlign::Right ? x0[j + 1] - pad : (x0[j] + x0[j + 1]) * 0.5f);
            const float cy = y + rh * 0.5f;
            if (cell.has_chip) {
                c.fill_rounded_rect({std::round(x0[j] + pad), std::round(cy - chip * 0.5f), chip, chip}, 3 * u, cell.chip);
                if (col.align == HAlign::Left) tx += chip + 10 * u;
            }
            c.text({tx, cy}, cell.text, ts);
        }
        y += rh;
        c.fill_rect({top_left.x, y - std::max(1.0f, std::round(u)), right - top_left.x, std::max(1.0f, std::round(u))}, theme::rule);
    }
    return y - top_left.y;
}

std::string fixed(double value, int decimals) {
    if (!std::isfinite(value)) return "\xE2\x80\x94";  // em dash
    return render::format_number(value, decimals);
}

std::vector<std::string> without_common_prefix(std::vector<std::string> names) {
    if (names.size() < 2) return names;
    std::size_t cut = names.front().rfind('-') == std::string::npos ? 0 : names.front().rfind('-') + 1;
    for (const auto& n : names)
        while (cut > 0 && n.compare(0, cut, names.front(), 0, cut) != 0)
            cut = cut >= 2 ? names.front().rfind('-', cut - 2) + 1 : 0;  // npos + 1 = 0: no prefix
    for (const auto& n : names)
        if (n.size() <= cut) return names;  // a name would vanish
    for (auto& n : names) n = n.substr(cut);
    return names;
}

std::string sig(double value, int digits) {
    if (!std::isfinite(value)) return "\xE2\x80\x94";  // em dash
    const double a = std::abs(value);
    if (a == 0) return "0";
    digits = std::max(digits, 1);
    if (a < 1e-3 || a >= 1e4) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.*e", digits - 1, a);
        std::string s = buf;  // "6.71e+07"
        const auto e = s.find('e');
        std::string exponent = std::to_string(std::atoi(s.c_str() + e + 1));
        if (exponent[0] == '-') exponent.replace(0, 1, "\xE2\x88\x92");
        s = s.substr(0, e) + "e" + exponent;
        return value < 0 ? "\xE2\x88\x92" + s : s;
    }
    return render::format_number(value, sig_decimals(a, digits));
}

double sig_round(double value, int digits) {
    const double a = std::abs(value);
    if (!std::isfinite(a) || a == 0) return value;
    digits = std::max(digits, 1);
    if (a < 1e-3 || a >= 1e4) {
        const double p = std::pow(10.0, digits - 1 - static_cast<int>(std::floor(std::log10(a))));
        return std::round(value * p) / p;
    }
    const double p = std::pow(10.0, sig_decimals(a, digits));
    return std::round(value * p) / p;
}

std::string sig_trimmed(double value, int digits) {
    std::string s = sig(value, digits);
    const auto e = s.find('e');
    std::string mantissa = s.substr(0, e), exponent = e == std::string::npos ? "" : s.substr(e);
    if (mantissa.find('.') != std::string::npos) {
        while (mantissa.back() == '0') mantissa.pop_back();
        if (mantissa.back() == '.') mantissa.pop_back();
    }
    return mantissa + exponent;
}

int sig_decimals(double value, int digits) {
    const double a = std::abs(value);
    if (!std::isfinite(a) || a == 0) return 0;
    // The rounded value decides: 9.996 to three figures is 10.0, not 9.996.
    int magnitude = static_cast<int>(std::floor(std::log10(a)));
    if (std::round(a * std::pow(10.0, digits - 1 - magnitude)) >= std::pow(10.0, digits)) ++magnitude;
    return std::clamp(digits - 1 - magnitude, 0, 6);
}

NiceAxis string_torque_scale(const std::vector<ScenarioRuns>& runs) {
    double lo = 0, hi = 0;
    const auto extend = [&](const std::vector<double>& v) {
        for (double x : v)
            if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
    };
    for (const ScenarioRuns& r : runs)
        for (const RunResult& run : r.runs) {
            extend(run.trace.T_t);
            extend(run.trace.string.element_torque);
        }
    return render::nice_axis(lo, hi, 3);
}

std::string run_start_words(const Scenario& s) {
    // A bit that cuts rock finds the bottom by itself: it starts on it or above it.
    if (s.bit_rock) {
        const double above = s.bit_rock->start.off_bottom_m;
        return above > 0.0 ? "from rest " + render::format_number(above, 2) + " m off bottom" : "from rest on bottom";
    }
    const double tag = s.W_ob_schedule.empty() ? -1.0 : s.W_ob_schedule.first_rise_from_zero();
    if (tag < 0.0) return s.plant.W_ob == 0.0 ? "off bottom" : "from rest on bottom";
    return "spinning up off bottom, tagging bottom at " + render::format_number(tag, 0) + " s";
}

}  // namespace stickslip::report
