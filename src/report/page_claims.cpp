// Claims C1-C4 and the envelope claims C3e/C4e: each claim's verdict with the checks and
// numbers behind it, in three columns that end level.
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

std::string measured_text(const std::vector<Measured>& ms, bool robust) {
    std::string out;
    for (const Measured& m : ms) {
        if (!out.empty()) out += kMiddleDot;
        out += measured_label(m) + " " + measured_value(m, robust);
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

/// Lays out (and with `draw`, draws) one claim card at font scale f; returns its height. A
/// robust twin (the same claim on the robust envelope) is stated in the same card, below.
float claim_card(Canvas& c, const ClaimResult& cl, const ClaimResult* robust, const Rect& card, float f,
                 bool with_statement, bool with_rules, bool draw) {
    const float u = unit_of(c);
    const float pad = 24 * u;
    const float w = card.w - 2 * pad;
    TextStyle id = text_style(c, 28 * f, theme::text, render::FontFace::Bold);
    TextStyle scen = text_style(c, type::body * f, theme::text_secondary);
    scen.subscripts = false;
    TextStyle statement = text_style(c, type::body * f, theme::text_secondary);
    TextStyle check = text_style(c, (type::body - 1) * f, theme::text, render::FontFace::Bold);
    TextStyle measured = text_style(c, type::small * f, theme::text);
    TextStyle rule = text_style(c, (type::small) * f, theme::text_secondary);
    // Lines as far apart as their type needs: the small type stays at the page's floor however
    // far f shrinks the rest.
    const float lh_body = std::max(23 * u * f, 1.25f * check.size), lh_small = std::max(19 * u * f, 1.2f * measured.size);
    if (draw) draw_card(c, card);
    float y = card.y + 42 * u * f;
    if (draw) {
        const float iw = c.text({card.x + pad, y}, cl.id, id);
        c.text({card.x + pad + iw + 14 * u, y}, claim_context(cl), scen);
        draw_badge(c, card.right() - pad, y - 9 * u * f, verdict_label(cl.verdict), verdict_color(cl.verdict), type::small * f);
    }
    y += 30 * u * f;
    // The claim as the paper states it (left out when the page is short of room: the checks
    // below spell it out).
    if (with_statement) {
        for (const auto& l : wrap_text(c, claim_statement(cl), statement, w)) {
            if (draw) c.text({card.x + pad, y}, l, statement);
            y += lh_body;
        }
    }
    const float mark_r = 10 * u * f;
    const float tx = card.x + pad + 2 * mark_r + 12 * u;
    const float tw = card.right() - pad - tx;
    const auto lines = [&](const std::string& text, const TextStyle& style, float x, float width, float lh) {
        for (const auto& l : wrap_text(c, text, style, width)) {
            if (draw) c.text({x, y}, l, style);
            y += lh;
        }
    };
    // A claim's reason for "not evaluated", then its checks: mark, title, numbers, rule.
    const auto checks = [&](const ClaimResult& r) {
        if (r.verdict == Verdict::NotEvaluated && !r.gaps.empty())
            lines("Not evaluated: " + claim_reason(r), check, card.x + pad, w, lh_body);
        y += 2 * u * f;
        for (const ClaimCheck& k : r.checks) {
            if (draw) c.fill_rect({card.x + pad, std::round(y - 4 * u), w, std::max(1.0f, std::round(u))}, theme::rule);
            y += 22 * u * f;
            if (draw) draw_mark(c, {card.x + pad + mark_r, y - 6 * u * f}, mark_r, k.passed);
            lines(check_title(k), check, tx, tw, lh_body);
            lines(measured_text(k.measured, r.robust), measured, tx, tw, lh_small);
            if (with_rules) lines("rule: " + check_rule(k, r.robust), rule, tx, tw, lh_small);
        }
    };
    checks(cl);
    if (robust) {
        // The robust twin: its own verdict badge, its check, and where the ranking holds.
        if (draw) c.fill_rect({card.x + pad, std::round(y + 2 * u), w, std::max(2.0f, std::round(2 * u))}, theme::rule);
        y += 30 * u * f;
        TextStyle head = text_style(c, type::body * f, theme::text, render::FontFace::Bold);
        if (draw) draw_badge(c, card.right() - pad, y - 7 * u * f, verdict_label(robust->verdict), verdict_color(robust->verdict),
                             type::small * f);
        const int samples = robust->ranking ? robust->ranking->samples : 0;
        lines("Robust envelope, " + std::to_string(samples) + " sampled plants a cell", head, card.x + pad, w * 0.62f, lh_body);
        checks(*robust);
        if (robust->ranking) {
            if (draw) c.fill_rect({card.x + pad, std::round(y - 4 * u), w, std::max(1.0f, std::round(u))}, theme::rule);
            y += 22 * u * f;
            lines(ranking_title(*robust->ranking), measured, card.x + pad, w, lh_small);
            if (with_rules) lines("rule: " + ranking_rule(*robust->ranking), rule, card.x + pad, w, lh_small);
        }
    }
    return y - card.y + 4 * u * f;
}

/// The robust twin of claim i (the same id and protocol), or nullptr.
const ClaimResult* robust_twin(const std::vector<ClaimResult>& claims, std::size_t i) {
    for (const ClaimResult& r : claims)
        if (r.robust && r.id == claims[i].id && r.protocol == claims[i].protocol) return &r;
    return nullptr;
}

}  // namespace

void draw_claims(Canvas& c, const ReportContext& ctx, const Rect& content, bool robust_page) {
    const float u = unit_of(c);
    const float gap = std::round(24 * u);
    const auto& claims = ctx.claims;
    if (claims.empty()) return;
    // Three columns of one width; each card goes to the column that is shortest so far, in
    // claim order, so the columns end level (at the page's smallest type the checks and their
    // rules need every line of the page).
    constexpr std::size_t kColumns = 3;
    const float col_w = std::floor((content.w - gap * float(kColumns - 1)) / float(kColumns));
    std::vector<Rect> col_rect;
    for (std::size_t ci = 0; ci < kColumns; ++ci)
        col_rect.push_back({content.x + float(ci) * (col_w + gap), content.y,
                            ci + 1 == kColumns ? content.right() - (content.x + float(ci) * (col_w + gap)) : col_w, content.h});
    std::vector<std::vector<std::size_t>> columns(kColumns);
    // The largest type that fits: first with the claims' statements, then without them.
    std::vector<float> needed(claims.size());
    bool rules = true;
    float bottom = content.bottom();  // of the cards
    const auto fits = [&](float scale, bool statements) {
        for (auto& col : columns) col.clear();
        std::vector<float> total(kColumns, 0.0f);
        for (std::size_t i = 0; i < claims.size(); ++i) {
            // The robust twins are drawn in their nominal claim's card, on the robust page only.
            if (claims[i].robust || (robust_page && !robust_twin(claims, i))) continue;
            const std::size_t ci = static_cast<std::size_t>(std::min_element(total.begin(), total.end()) - total.begin());
            needed[i] = claim_card(c, claims[i], robust_page ? robust_twin(claims, i) : nullptr, {0, 0, col_rect[ci].w, 0}, scale, statements,
                                   rules, false);
            total[ci] += needed[i] + (columns[ci].empty() ? 0 : gap);
            columns[ci].push_back(i);
        }
        return *std::max_element(total.begin(), total.end()) <= bottom - content.y;
    };
    float scale = 1.0f;
    bool statements = true;
    while (scale > 0.8f && !fits(scale, true)) scale -= 0.02f;
    if (!fits(scale, true)) {
        statements = false;
        scale = 1.0f;
        while (scale > 0.6f && !fits(scale, false)) scale -= 0.02f;
    }
    // Still too long at the page's smallest type: the checks without their rules, and a line
    // under the cards that says where each check's rule is.
    TextStyle where = text_style(c, type::small, theme::text_secondary);
    if (!fits(scale, statements)) {
        rules = false;
        bottom = content.bottom() - std::round(30 * u);
        c.text({content.x, content.bottom() - 6 * u},
               "Each check's rule, its threshold and how it is measured: data/metrics.json (\"rule\") and "
               "docs/model.md.",
               where);
        scale = 1.0f;
        while (scale > 0.6f && !fits(scale, false)) scale -= 0.02f;
    }
    fits(scale, statements);
    for (std::size_t ci = 0; ci < kColumns; ++ci) {
        const auto& col = columns[ci];
        float total = 0;
        for (std::size_t i : col) total += needed[i];
        const float spare = bottom - content.y - total - gap * float(col.empty() ? 0 : col.size() - 1);
        float y = content.y;
        for (std::size_t k = 0; k < col.size(); ++k) {
            const std::size_t i = col[k];
            // Spread the spare height over the cards so every column ends on the same line.
            const float h = k + 1 == col.size() ? bottom - y : std::round(needed[i] + spare * needed[i] / std::max(total, 1.0f));
            claim_card(c, claims[i], robust_page ? robust_twin(claims, i) : nullptr, {col_rect[ci].x, y, col_rect[ci].w, h}, scale,
                       statements, rules, true);
            y += h + gap;
        }
    }
}

}  // namespace stickslip::report::detail
