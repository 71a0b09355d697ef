#include "report/pages.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <cctype>
#include <cstring>
#include <limits>
#include <optional>

#include "render/frame.hpp"
#include "report/bit_law.hpp"
#include "report/page_map.hpp"
#include "report/pages_detail.hpp"

namespace stickslip::report {

namespace detail {

PlotStyle plot_style(const Canvas& c) {
    const float u = unit_of(c);
    PlotStyle s;
    s.tick_font_size = text_px(c, type::tick);
    s.label_font_size = s.tick_font_size;
    s.tick_length = std::round(5 * u);
    s.line_width = std::max(1.0f, std::round(u));
    s.margin_top = std::round(26 * u);
    s.margin_right = std::round(16 * u);
    s.text = theme::text_secondary;
    s.muted = theme::text_secondary;  // tick labels: grey under 4.5:1 is not for a page
    return s;
}

namespace {

// Entries in order, as many to a row as fit `width`.
std::vector<std::vector<LegendEntry>> legend_rows(const Canvas& c, const std::vector<LegendEntry>& legend, float font,
                                                  float width) {
    std::vector<std::vector<LegendEntry>> rows(1);
    for (const LegendEntry& e : legend) {
        rows.back().push_back(e);
        if (rows.back().size() > 1 && Plot::legend_width(c, rows.back(), font) > width) {
            rows.back().pop_back();
            rows.push_back({e});
        }
    }
    return rows;
}

}  // namespace

// A card with a title, a legend at the right of its title row and a plot below.
Plot plot_card(Canvas& c, const Rect& card, const std::string& title, const std::string& note, const AxisSpec& x,
               const AxisSpec& y, const std::vector<LegendEntry>& legend, float margin_left) {
    const float u = unit_of(c);
    const Rect inner = draw_card(c, card, title, note);
    const float font = text_px(c, type::legend);
    float top = inner.y;  // of the plot
    if (!legend.empty()) {
        float title_w = c.text_width(title, text_style(c, type::card_title, theme::text, render::FontFace::Bold));
        if (!note.empty()) title_w += 12 * u + c.text_width(note, text_style(c, type::small, theme::text_secondary));
        if (Plot::legend_width(c, legend, font) <= card.w - 48 * u - title_w - 24 * u) {
            Plot::draw_legend(c, {card.right() - 24 * u, card.y + 33 * u}, legend, font, theme::text_secondary, HAlign::Right);
        } else {
            // Too many entries (seven or eight controllers) for the title row: rows of their
            // own above the plot.
            for (const auto& row : legend_rows(c, legend, font, inner.w)) {
                Plot::draw_legend(c, {inner.x, std::round(top + 8 * u)}, row, font, theme::text_secondary, HAlign::Left);
                top += std::round(26 * u);
            }
        }
    }
    PlotStyle style = plot_style(c);
    style.margin_left = margin_left;
    if (y.secondary_factor > 0.0) style.margin_right = std::max(style.margin_right, render::secondary_margin(c, style.tick_font_size));
    return Plot(c, {inner.x - 8 * u, top - 4 * u, inner.w + 8 * u, inner.bottom() - top + 8 * u}, x, y, style);
}

AxisSpec time_axis(double duration_s) {
    AxisSpec a;
    a.range = render::nice_axis(0.0, duration_s, 6);
    a.unit = "s";
    a.label = "time";
    return a;
}

AxisSpec value_axis(double lo, double hi, const std::string& unit, bool with_zero, double scale, int ticks) {
    if (with_zero) {
        lo = std::min(lo, 0.0);
        hi = std::max(hi, 0.0);
    }
    AxisSpec a;
    a.range = render::nice_axis(lo, hi, ticks);
    a.unit = unit;
    a.scale = scale;
    return a;
}

void extend(double& lo, double& hi, const std::vector<double>& v) {
    for (double x : v) {
        if (!std::isfinite(x)) continue;
        lo = std::min(lo, x);
        hi = std::max(hi, x);
    }
}

void draw_window_band(Canvas& c, const Plot& p, double end_s, double window_s, bool label) {
    const float u = unit_of(c);
    const Rect& a = p.area();
    const float x0 = std::round(p.to_px_x(end_s - window_s));
    const float x1 = std::round(p.to_px_x(end_s));
    c.fill_rect({x0, a.y, x1 - x0, a.h}, Color::hex(0xF1F4F8));
    c.line({x0 + 0.5f, a.y}, {x0 + 0.5f, a.bottom()}, {std::max(1.0f, u), Color::hex(0xC3CCD6), 4 * u, 4 * u});
    if (!label) return;
    TextStyle ts = text_style(c, type::small, theme::text_secondary);
    ts.halign = HAlign::Right;
    ts.valign = VAlign::Top;
    ts.in_plot = true;  // names the band it sits in
    char buf[64];
    std::snprintf(buf, sizeof buf, "metrics window W: last %g s", window_s);
    c.text({x1 - 8 * u, a.y + 6 * u}, buf, ts);
}

void draw_tag_bottom(Canvas& c, const Plot& p, const Scenario& s, bool label) {
    const double tag = s.W_ob_schedule.empty() ? -1.0 : s.W_ob_schedule.first_rise_from_zero();
    if (tag < 0.0) return;
    const float u = unit_of(c);
    const Rect& a = p.area();
    const float x = std::round(p.to_px_x(tag)) + 0.5f;
    c.line({x, a.y}, {x, a.bottom()}, {std::max(1.0f, u), theme::leader, 5 * u, 4 * u});
    if (!label) return;
    TextStyle ts = text_style(c, type::small, theme::text_secondary);
    ts.valign = VAlign::Top;
    ts.in_plot = true;  // names the line beside it
    c.text({x + 6 * u, a.y + 6 * u}, "tag bottom", ts);
}

float shared_left_margin(const Canvas& c, const std::vector<AxisSpec>& y_axes) {
    const PlotStyle style = plot_style(c);
    float m = 0;
    for (const AxisSpec& a : y_axes) m = std::max(m, Plot::left_margin_for(c, a, style));
    return m;
}


void draw_literal_or_symbols(Canvas& c, Vec2 at, const std::string& text, TextStyle style) {
    if (const auto conv = symbol_subscripts(text)) {
        style.subscripts = true;
        c.text(at, *conv, style);
    } else {
        style.subscripts = false;
        c.text(at, text, style);
    }
}

const char* display_name(ControllerKind kind) { return render::controller_display_name(kind); }

bool mixed_bit_laws(const ReportContext& ctx) {
    return std::any_of(ctx.spec->scenarios.begin(), ctx.spec->scenarios.end(),
                       [](const ScenarioEntry& e) { return e.scenario.bit_rock.has_value(); });
}

std::string scenario_summary(const Scenario& s, bool with_window, bool bit_law) {
    char buf[96];
    std::string out;
    if (bit_law) out += std::string(s.bit_rock ? "bit cuts rock (Detournay)" : "friction law (Karnopp)") + kMiddleDot;
    if (s.drive.open_loop) {
        std::snprintf(buf, sizeof buf, "T_m = %.1f kN m constant", s.drive.torque_Nm / 1000.0);
    } else {
        // rpm beside rad/s: the driller's unit.
        std::snprintf(buf, sizeof buf, "\xCF\x89_{ref} = %.2f rad/s (%.0f rpm)", s.drive.omega_ref,
                      s.drive.omega_ref * 60.0 / (2.0 * std::numbers::pi));
    }
    out += buf;
    if (s.bit_rock) {
        // The load that presses the bit down, as the videos' subtitle says it ("W_{0} 97.5 kN").
        const std::string load = render::coupled_load_text(s);
        out += kMiddleDot;
        out += symbol_subscripts(load).value_or(load);
    } else {
        if (s.plant.W_ob == 0.0) std::snprintf(buf, sizeof buf, "off bottom (W_{ob} = 0)");
        else if (s.plant.W_ob < 100.0) std::snprintf(buf, sizeof buf, "W_{ob} = %g N", s.plant.W_ob);
        else std::snprintf(buf, sizeof buf, "W_{ob} = %.1f kN", s.plant.W_ob / 1000.0);
        out += kMiddleDot;
        out += buf;
    }
    // How it starts: in full on a scenario's own page; in the lists only a drilling sequence's.
    const double tag = s.W_ob_schedule.empty() ? -1.0 : s.W_ob_schedule.first_rise_from_zero();
    if (with_window && (s.plant.W_ob != 0.0 || s.bit_rock)) {
        out += kMiddleDot;
        out += run_start_words(s);
    } else if (tag >= 0.0) {
        out += kMiddleDot;
        out += "tags bottom at " + render::format_number(tag, 0) + " s";
    }
    std::snprintf(buf, sizeof buf, "%g s simulated", s.duration_s);
    out += kMiddleDot;
    out += buf;
    if (!with_window) return out;
    std::snprintf(buf, sizeof buf, "metrics over the last %g s", s.metrics_window_s);
    out += kMiddleDot;
    out += buf;
    return out;
}

/// The metrics table's column of that name (a page's columns name only metrics it has).
static const MetricColumn* metric_named(const char* name) {
    const MetricColumn* c = find_metric(name);
    if (!c) throw std::logic_error(std::string("no metric ") + name);
    return c;
}

const std::vector<ShownMetric>& metric_columns() {
    static const std::vector<ShownMetric> cols = {
        {metric_named("ssi"), "SSI", "", 1, true},
        {metric_named("p2p_rad_s"), "Peak-to-peak", "rad/s", 1, true},
        {metric_named("overshoot_pct"), "Overshoot", "%", 1, true},
        {metric_named("settling_time_s"), "Settling time", "s", 1, true},
        {metric_named("stick_fraction"), "Stick fraction", "", 1, true},
        {metric_named("stick_events"), "Stick events", "", 1, true},
        {metric_named("torque_max_Nm"), "Peak |T_m|", "kN m", 1000, true},
        {metric_named("torque_rms_Nm"), "RMS T_m", "kN m", 1000, true},
        {metric_named("itae"), "ITAE", "rad s", 1, true},
        {metric_named("observer_rmse_rad_s"), "Observer RMSE", "rad/s", 1, true},
    };
    return cols;
}

const std::vector<ShownMetric>& metric_columns_for(const Scenario& s) {
    if (!s.bit_rock) return metric_columns();
    // The torsional figures that still tell (SSI, stick, torque), then the drillers'.
    static const std::vector<ShownMetric> cols = {
        {metric_named("ssi"), "SSI", "", 1, true},
        {metric_named("stick_fraction"), "Stick fraction", "", 1, true},
        {metric_named("torque_max_Nm"), "Peak |T_m|", "kN m", 1000, true},
        {metric_named("torque_rms_Nm"), "RMS T_m", "kN m", 1000, true},
        {metric_named("rop_m_per_h"), "ROP", "m/h", 1, false},
        {metric_named("mse_MPa"), "MSE", "MPa", 1, true},
        {metric_named("W_b_mean_N"), "WOB mean", "kN", 1000, true, false},
        {metric_named("W_b_std_N"), "WOB sd", "kN", 1000, true},
        {metric_named("off_bottom_share"), "Off bottom", "%", 0.01, true},
        {metric_named("axial_stuck_share"), "Axially stuck", "%", 0.01, true},
    };
    return cols;
}

double metric_value(const Metrics& m, const ShownMetric& col) {
    const MetricColumn& c = *col.metric;
    const std::optional<double> v = c.get(m);
    if (v) return *v;
    // The only metric without a value is a time never reached: it ranks last.
    return std::string_view(c.name) == "settling_time_s" ? std::numeric_limits<double>::infinity()
                                                         : std::numeric_limits<double>::quiet_NaN();
}

double shown_value(double v, const MetricColumn& metric) {
    return metric.kind == MetricKind::Real ? sig_round(v) : std::round(v);
}

std::string metric_text(const Metrics& m, const ShownMetric& col) {
    if (!col.metric->get(m)) return std::string_view(col.metric->name) == "settling_time_s" ? "never" : "\xE2\x80\x94";
    const double v = metric_value(m, col);
    if (!std::isfinite(v)) return "\xE2\x80\x94";
    // Each value its three figures: a column spans decades (SSI 0.000196 beside 1.05), and
    // one count of decimals would show the small ones as 0.00.
    return col.metric->kind == MetricKind::Real ? sig(v / col.scale) : fixed(v / col.scale, 0);
}

}  // namespace detail

using namespace detail;

std::vector<ClaimResult> compute_claims(const std::vector<ScenarioRuns>& runs,
                                        const std::vector<paper::EnvelopeInputs>& envelopes) {
    paper::ClaimInputs in;
    for (const ScenarioRuns& s : runs) in.runs[s.scenario().name] = s.runs;
    std::vector<ClaimResult> claims = paper::evaluate_claims(in);
    for (ClaimResult& c : paper::evaluate_envelope_claims(envelopes)) claims.push_back(std::move(c));
    return claims;
}

const char* verdict_label(Verdict v) {
    switch (v) {
        case Verdict::Holds: return "REPRODUCED";
        case Verdict::DoesNotHold: return "NOT REPRODUCED";
        case Verdict::NotEvaluated: return "NOT EVALUATED";
    }
    return "?";
}

namespace {
std::string map_caption(const MapEntry& m) {
    const map::MapSpec& s = m.spec;
    std::string what = std::to_string(s.cell_count()) + " cells x " + std::to_string(s.controllers.size()) +
                       " controllers, one " + render::format_number(s.base.duration_s, 0) + " s run " +
                       run_start_words(s.base) + " each, at the gains of " + s.base.name;
    if (!m.protocol.empty()) what += " (" + m.protocol + " protocol)";
    if (s.uncertainty)  // the probability page (docs/maps.md): say whose design meets the sampled plants
        what += "; P(stick-slip) over " + std::to_string(s.uncertainty->samples) +
                " sampled plants, designed on the nominal one";
    return what;
}
}  // namespace

std::vector<PagePlan> plan_pages(const ReportContext& ctx) {
    std::vector<PagePlan> pages;
    const auto add = [&](PageKind kind, int scenario, const std::string& slug, std::string title, std::string caption) {
        PagePlan p;
        p.kind = kind;
        p.scenario = scenario;
        char num[16];
        std::snprintf(num, sizeof num, "%02d", static_cast<int>(pages.size()) + 1);
        p.file = std::string("pages/") + num + "-" + slug + ".png";
        p.title = std::move(title);
        p.caption = std::move(caption);
        pages.push_back(std::move(p));
    };
    const auto& all = *ctx.runs;
    for (PageKind kind : ctx.spec->pages) {
        switch (kind) {
            case PageKind::Cover:
                add(kind, -1, "cover", ctx.spec->title,
                    "Cover: the rig model, its parameters (Table 1) and the controllers with their gains.");
                break;
            case PageKind::Scenarios:
                for (std::size_t i = 0; i < all.size(); ++i) {
                    const Scenario& s = all[i].scenario();
                    const std::string title = s.title.empty() ? s.name : s.title;
                    std::string caption =
                        s.drive.open_loop
                            ? title + ": the stick-slip limit cycle the controllers are up against, with its metrics."
                        : s.bit_rock
                            ? title + ": bit speed, weight on bit and top-drive torque of each controller, and their metrics."
                            : title + ": bit speed, top-drive speed and torque of each controller, and their metrics.";
                    if (mixed_bit_laws(ctx)) caption += " Bit law: " + bit_law_words(s) + ".";
                    add(kind, static_cast<int>(i), s.name, title, caption);
                }
                break;
            case PageKind::Summary:
                add(kind, -1, "summary", "Summary",
                    "Summary: SSI, settling time, overshoot, peak-to-peak and peak torque per controller and scenario.");
                break;
            case PageKind::Maps:
                for (std::size_t i = 0; ctx.maps && i < ctx.maps->size(); ++i) {
                    const MapEntry& m = *(*ctx.maps)[i].entry;
                    add(kind, -1, "map-" + m.spec.name, m.spec.title, map_caption(m));
                    pages.back().map = static_cast<int>(i);
                }
                break;
            case PageKind::Claims:
                add(kind, -1, "claims", "Claims",
                    "The paper's claims C1\xE2\x80\x93" "C4 and their envelope forms C3e, C4e per gain protocol, tested "
                    "against the metrics: " + claims_summary(ctx.claims) + ".");
                if (std::any_of(ctx.claims.begin(), ctx.claims.end(), [](const ClaimResult& cl) { return cl.robust; })) {
                    add(kind, -1, "claims-robust", "Robust envelope claims",
                        "The envelope claims C3e, C4e read on the robust envelopes of the uncertain maps (P(stick-slip) "
                        "â¤ 5 %, the interval's upper end below 10 %), and where the controllers' ranking holds.");
                    pages.back().robust = true;
                }
                break;
            case PageKind::Observer:
                add(kind, -1, "observer", "Observer",
                    "Observer: estimated against true bit speed and friction torque, and the estimation error.");
                break;
            case PageKind::BitLaw: {
                const BitLawFindings f = bit_law_findings(all);
                add(kind, -1, "bit-law", "What changes when the bit cuts rock",
                    "What changes when the bit cuts rock: " + std::to_string(f.twins.size()) +
                        " pairs of scenarios that differ only in the bit law, side by side per controller, and " +
                        std::to_string(f.findings.size()) + " findings computed from the metrics.");
                break;
            }
        }
    }
    return pages;
}

void draw_page(Canvas& c, const ReportContext& ctx, const std::vector<PagePlan>& pages, std::size_t index) {
    const PagePlan& p = pages.at(index);
    PageHeader h;
    h.number = static_cast<int>(index) + 1;
    h.count = static_cast<int>(pages.size());
    h.report_title = ctx.spec->title;
    h.footer = "stickslip report" + std::string(kMiddleDot) + ctx.spec->file.filename().string() + kMiddleDot + p.file;
    const auto& all = *ctx.runs;
    switch (p.kind) {
        case PageKind::Cover: {
            h.title = ctx.spec->title;
            if (ctx.spec->subtitle.empty()) {
                char buf[160];
                std::snprintf(buf, sizeof buf, "%zu scenario%s, %zu controller%s compared", ctx.spec->scenarios.size(),
                              ctx.spec->scenarios.size() == 1 ? "" : "s", ctx.spec->controllers.size(),
                              ctx.spec->controllers.size() == 1 ? "" : "s");
                h.subtitle = buf;
            } else {
                h.subtitle = ctx.spec->subtitle;
            }
            h.subtitle_subscripts = false;
            if (!ctx.gl.renderer.empty()) h.footer += std::string(kMiddleDot) + "drawn by " + ctx.gl.renderer;
            const Rect content = draw_page_frame(c, h);
            draw_cover(c, ctx, content);
            break;
        }
        case PageKind::Scenarios: {
            const ScenarioRuns& r = all.at(static_cast<std::size_t>(p.scenario));
            const auto symbols = symbol_subscripts(p.title);
            h.title = symbols.value_or(p.title);
            h.title_subscripts = symbols.has_value();
            h.subtitle = scenario_summary(r.scenario(), true, mixed_bit_laws(ctx));
            const Rect content = draw_page_frame(c, h);
            if (r.scenario().drive.open_loop)
                draw_open_loop(c, ctx, r, content);
            else
                draw_scenario(c, ctx, r, content);
            break;
        }
        case PageKind::Summary: {
            h.title = "Summary: every controller on every closed-loop scenario";
            h.subtitle = "Metrics of the true plant states (docs/model.md, section 6)" + std::string(kMiddleDot) +
                         (mixed_bit_laws(ctx) ? "lower is better in every chart but the rate of penetration"
                                              : "lower is better in every chart");
            const Rect content = draw_page_frame(c, h);
            draw_summary(c, ctx, content);
            break;
        }
        case PageKind::Maps: {
            const MapRuns& m = ctx.maps->at(static_cast<std::size_t>(p.map));
            h.title = m.entry->spec.title;
            h.title_subscripts = true;
            h.subtitle = map_caption(*m.entry);
            draw_map_page(c, m.entry->spec, m.runs, h);
            break;
        }
        case PageKind::Claims: {
            h.title = "The paper's claims, tested";
            // Which start every verdict assumes: above omega* stick-slip is hard-excited, so a bit
            // that tags bottom already turning can tell another story (the drilling-sequence map).
            h.subtitle = claims_summary(ctx.claims);
            const bool any = std::any_of(ctx.claims.begin(), ctx.claims.end(),
                                         [](const ClaimResult& cl) { return cl.verdict != Verdict::NotEvaluated; });
            if (any)  // what the verdicts assume, when there are any
                h.subtitle += kMiddleDot + std::string("every run starts from rest on bottom, \xCF\x89_{ref} stepped, as "
                                                       "the paper's") + kMiddleDot + "verdicts computed, not written";
            if (p.robust) h.title = "The envelope claims under an uncertain plant";
            const Rect content = draw_page_frame(c, h);
            draw_claims(c, ctx, content, p.robust);
            break;
        }
        case PageKind::BitLaw: {
            h.title = "What changes when the bit cuts rock";
            h.subtitle = "The friction law (Karnopp, Stribeck) against the Detournay bit\xE2\x80\x93rock law" +
                         std::string(kMiddleDot) + "the same controllers at the same gains" + kMiddleDot +
                         "findings computed, not written";
            const Rect content = draw_page_frame(c, h);
            draw_bit_law(c, ctx, content);
            break;
        }
        case PageKind::Observer: {
            h.title = "Bit-speed observer: estimates against the true states";
            h.subtitle = "PI observer of (\xCF\x89_r, \xCF\x89_b, \xCE\x94\xCF\x86, T_f) from the measured top-drive "
                         "speed \xCF\x89_r and the torque T_m only (eq 13)";
            const Rect content = draw_page_frame(c, h);
            draw_observer(c, ctx, content);
            break;
        }
    }
}

}  // namespace stickslip::report
