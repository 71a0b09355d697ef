// Claims C1-C4: each claim's verdict with the checks and numbers behind it.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "report/pages_detail.hpp"

namespace stickslip::report::detail {

namespace {

Color verdict_color(Verdict v) {
    switch (v) {
        case Verdict::Holds: return theme::pass;
        case Verdict::DoesNotHold: return theme::fail;
        case Verdict::NotEvaluated: return theme::not_evaluated;
    }
    return theme::not_evaluated;
}

/// Four significant digits, trailing zeros dropped.
std::string short_num(double v) {
    if (std::abs(v) < 1e-9) return "0";  // rounding noise of a difference, e.g. 8e-14 %
    std::string s = sig(v, 4);
    if (s.find('.') != std::string::npos && s.find('e') == std::string::npos) {
        while (!s.empty() && s.back() == '0') s.pop_back();
        if (!s.empty() && s.back() == '.') s.pop_back();
    }
    return s;
}

std::string measured_text(const std::vector<Measured>& ms) {
    std::string out;
    for (const Measured& m : ms) {
        if (!out.empty()) out += kMiddleDot;
        out += pretty(m.quantity) + " ";
        if (m.value) {
            out += short_num(*m.value);
            if (!m.unit.empty()) out += (m.unit == "%" ? " %" : " " + m.unit);
        } else {
            out += m.absent.empty() ? "\xE2\x80\x94" : m.absent;
        }
    }
    return out;
}

/// A pass (tick) or fail (cross) mark in a circle centred at p.
void draw_mark(Canvas& c, Vec2 p, float r, bool passed) {
    const float u = unit_of(c);
    c.fill_circle(p, r, passed ? theme::pass : theme::fail);
    const render::Stroke s{std::max(1.5f, 2.4f * u), Color::hex(0xFFFFFF)};
    if (passed) {
        const Vec2 pts[3] = {{p.x - r * 0.45f, p.y + r * 0.02f}, {p.x - r * 0.1f, p.y + r * 0.38f}, {p.x + r * 0.48f, p.y - r * 0.35f}};
        c.polyline(pts, s);
    } else {
        const float d = r * 0.38f;
        c.line({p.x - d, p.y - d}, {p.x + d, p.y + d}, s);
        c.line({p.x - d, p.y + d}, {p.x + d, p.y - d}, s);
    }
}

/// Lays out (and with `draw`, draws) one claim card at font scale f; returns its height.
float claim_card(Canvas& c, const ClaimResult& cl, const Rect& card, float f, bool with_statement, bool draw) {
    const float u = unit_of(c);
    const float pad = 24 * u;
    const float w = card.w - 2 * pad;
    TextStyle id = text_style(c, 28 * f, theme::text, render::FontFace::Bold);
    TextStyle scen = text_style(c, type::body * f, theme::muted);
    scen.subscripts = false;
    TextStyle statement = text_style(c, type::body * f, theme::text_secondary);
    statement.subscripts = false;
    TextStyle check = text_style(c, (type::body - 1) * f, theme::text, render::FontFace::Bold);
    TextStyle measured = text_style(c, type::small * f, theme::text);
    TextStyle rule = text_style(c, (type::small - 1) * f, theme::muted);
    const float lh_body = 23 * u * f, lh_small = 19 * u * f;
    if (draw) draw_card(c, card);
    float y = card.y + 42 * u * f;
    if (draw) {
        const float iw = c.text({card.x + pad, y}, cl.id, id);
        c.text({card.x + pad + iw + 14 * u, y}, "on " + cl.scenario, scen);
        draw_badge(c, card.right() - pad, y - 9 * u * f, verdict_label(cl.verdict), verdict_color(cl.verdict), type::small * f);
    }
    y += 30 * u * f;
    // The claim as the paper states it (left out when the page is short of room: the checks
    // below spell it out).
    if (with_statement) {
        std::string text = cl.statement;
        if (const auto colon = text.find(": "); colon != std::string::npos && colon < 24) text = text.substr(colon + 2);
        for (const auto& l : wrap_text(c, pretty(text), statement, w)) {
            if (draw) c.text({card.x + pad, y}, l, statement);
            y += lh_body;
        }
    }
    if (cl.verdict == Verdict::NotEvaluated && !cl.reason.empty()) {
        for (const auto& l : wrap_text(c, "Not evaluated: " + cl.reason, check, w)) {
            if (draw) c.text({card.x + pad, y}, l, check);
            y += lh_body;
        }
    }
    y += 2 * u * f;
    const float mark_r = 10 * u * f;
    const float tx = card.x + pad + 2 * mark_r + 12 * u;
    const float tw = card.right() - pad - tx;
    for (const ClaimCheck& k : cl.checks) {
        if (draw) c.fill_rect({card.x + pad, std::round(y - 4 * u), w, std::max(1.0f, std::round(u))}, theme::rule);
        y += 22 * u * f;
        if (draw) draw_mark(c, {card.x + pad + mark_r, y - 6 * u * f}, mark_r, k.passed);
        std::string name = pretty(k.name);
        if (!name.empty() && name[0] >= 'a' && name[0] <= 'z') name[0] = static_cast<char>(name[0] - 'a' + 'A');
        for (const auto& l : wrap_text(c, name, check, tw)) {
            if (draw) c.text({tx, y}, l, check);
            y += lh_body;
        }
        for (const auto& l : wrap_text(c, measured_text(k.measured), measured, tw)) {
            if (draw) c.text({tx, y}, l, measured);
            y += lh_small;
        }
        for (const auto& l : wrap_text(c, "rule: " + pretty(k.rule), rule, tw)) {
            if (draw) c.text({tx, y}, l, rule);
            y += lh_small;
        }
    }
    return y - card.y + 4 * u * f;
}

}  // namespace

void draw_claims(Canvas& c, const ReportContext& ctx, const Rect& content) {
    const float u = unit_of(c);
    const float gap = std::round(24 * u);
    const auto& claims = ctx.claims;
    if (claims.empty()) return;
    const float col_w = std::floor((content.w - gap) / 2);
    // Claims alternate between the columns (C1 C3 | C2 C4).
    std::vector<std::vector<std::size_t>> columns(2);
    for (std::size_t i = 0; i < claims.size(); ++i) columns[i % 2].push_back(i);
    // The largest type that fits: first with the claims' statements, then without them.
    std::vector<float> needed(claims.size());
    const auto fits = [&](float scale, bool statements) {
        bool ok = true;
        for (const auto& col : columns) {
            float total = 0;
            for (std::size_t i : col) {
                needed[i] = claim_card(c, claims[i], {0, 0, col_w, 0}, scale, statements, false);
                total += needed[i];
            }
            total += gap * float(col.size() > 0 ? col.size() - 1 : 0);
            ok = ok && total <= content.h;
        }
        return ok;
    };
    float scale = 1.0f;
    bool statements = true;
    if (!fits(1.0f, true)) {
        statements = false;
        while (scale > 0.6f && !fits(scale, false)) scale -= 0.02f;
    }
    fits(scale, statements);
    for (std::size_t ci = 0; ci < columns.size(); ++ci) {
        const auto& col = columns[ci];
        float total = 0;
        for (std::size_t i : col) total += needed[i];
        const float spare = content.h - total - gap * float(col.empty() ? 0 : col.size() - 1);
        float y = content.y;
        for (std::size_t k = 0; k < col.size(); ++k) {
            const std::size_t i = col[k];
            // Spread the spare height over the cards so both columns end on the same line.
            const float h = k + 1 == col.size() ? content.bottom() - y : std::round(needed[i] + spare * needed[i] / std::max(total, 1.0f));
            const Rect card{content.x + (col_w + gap) * float(ci), y, ci == 1 ? content.right() - (content.x + col_w + gap) : col_w, h};
            claim_card(c, claims[i], card, scale, statements, true);
            y += h + gap;
        }
    }
}

}  // namespace stickslip::report::detail
