// Summary: grouped bars of five metrics, scenarios as groups and controllers as bars.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "report/pages_detail.hpp"
#include "sim/metrics.hpp"

namespace stickslip::report::detail {

namespace {

struct Chart {
    const char* title;
    const char* note;
    std::string unit;
    double scale;
    double (*value)(const Metrics&);  ///< NaN: no value; +inf: "never"
    double threshold;                 ///< drawn as a dashed line when > 0
    std::string threshold_label;
    bool rock_only = false;           ///< a metric of a bit that cuts rock: its scenarios alone are groups
    double cap = 0.0;                 ///< > 0: the axis ends here; taller bars are cut and their value written on top
};

/// "0.05": the shortest %g form.
std::string compact(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

double ssi_of(const Metrics& m) { return m.ssi; }
double settling_of(const Metrics& m) {
    return m.settling_time_s ? *m.settling_time_s : std::numeric_limits<double>::infinity();
}
double overshoot_of(const Metrics& m) { return m.overshoot_pct; }
double p2p_of(const Metrics& m) { return m.p2p_rad_s; }
double torque_of(const Metrics& m) { return m.torque_max_Nm; }
double torque_rms_of(const Metrics& m) { return m.torque_rms_Nm; }
double rop_of(const Metrics& m) { return m.rop_m_per_h.value_or(NAN); }
double mse_of(const Metrics& m) { return m.mse_MPa.value_or(NAN); }
double axial_stuck_of(const Metrics& m) { return m.axial_stuck_share.value_or(NAN); }

void bar_chart(Canvas& c, const Rect& card, const Chart& chart, std::vector<const ScenarioRuns*> groups,
               const std::vector<ControllerKind>& controllers) {
    const float u = unit_of(c);
    if (chart.rock_only) std::erase_if(groups, [](const ScenarioRuns* g) { return !g->scenario().bit_rock; });
    const Rect inner = draw_card(c, card, chart.title, chart.note);
    double hi = 0.0;
    for (const ScenarioRuns* g : groups)
        for (const RunResult& r : g->runs) {
            const double v = chart.value(r.metrics);
            if (std::isfinite(v)) hi = std::max(hi, v);
        }
    // The threshold sets the scale only when a value comes near it; otherwise the bars would
    // vanish under it and a note says where it is.
    if (chart.cap > 0) hi = std::min(hi, chart.cap);
    const bool threshold_on_scale = chart.threshold > 0 && hi > chart.threshold * 0.5;
    if (threshold_on_scale) hi = std::max(hi, chart.threshold * 1.2);
    AxisSpec y = value_axis(0, hi > 0 ? hi : 1.0, chart.unit, true, chart.scale, 4);
    std::vector<std::string> labels;
    std::vector<std::vector<double>> values;
    std::vector<Color> colors;
    for (ControllerKind k : controllers) colors.push_back(controller_color(k));
    for (const ScenarioRuns* g : groups) {
        labels.push_back(g->scenario().name);
        std::vector<double> row;
        for (ControllerKind k : controllers) {
            const RunResult* r = g->find(k);
            const double v = r ? chart.value(r->metrics) : std::numeric_limits<double>::quiet_NaN();
            row.push_back(std::isfinite(v) ? (chart.cap > 0 ? std::min(v, y.range.max) : v) : 0.0);  // absent values are drawn below
        }
        values.push_back(std::move(row));
    }
    PlotStyle style = plot_style(c);
    style.grid_x = false;
    style.margin_bottom = std::round(34 * u);
    const Plot p(c, {inner.x - 8 * u, inner.y - 4 * u, inner.w + 8 * u, inner.h + 8 * u}, Plot::bar_axis(static_cast<int>(groups.size())),
                 y, style);
    p.draw_axes(c);
    // Group labels are scenario names, drawn here without subscripts ("weak_pid").
    p.draw_bar_groups(c, std::vector<std::string>(labels.size()), values, colors);
    TextStyle gl = text_style(c, type::tick, theme::text_secondary);
    gl.subscripts = false;
    gl.halign = HAlign::Center;
    gl.valign = VAlign::Top;
    // Names wider than their group ("string-low-speed" five times over) lose the prefix they
    // share ("string-"), then alternate between two rows.
    const float group_w = p.to_px_x(1.0) - p.to_px_x(0.0);
    const auto too_wide = [&] {
        for (const auto& l : labels)
            if (c.text_width(l, gl) > group_w - 6 * u) return true;
        return false;
    };
    if (too_wide()) labels = without_common_prefix(labels);
    const bool stagger = too_wide();
    for (std::size_t g = 0; g < labels.size(); ++g)
        c.text({p.to_px_x(double(g) + 0.5), p.area().bottom() + style.tick_length + 3 + (stagger && g % 2 ? 16 * u : 0)},
               labels[g], gl);
    // "Never" (settling) as a hollow full-height bar with ∞ over it; no value as "n/a".
    const float group_fill = 0.75f;
    TextStyle mark = text_style(c, type::small, theme::text_secondary, render::FontFace::Bold);
    mark.halign = HAlign::Center;
    mark.valign = VAlign::Bottom;
    mark.in_plot = true;  // a bar's own mark
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
        const float x0 = p.to_px_x(double(gi) + (1.0 - group_fill) * 0.5);
        const float x1 = p.to_px_x(double(gi) + 1.0 - (1.0 - group_fill) * 0.5);
        const float bar = (x1 - x0) / float(controllers.size());
        for (std::size_t s = 0; s < controllers.size(); ++s) {
            const RunResult* r = groups[gi]->find(controllers[s]);
            const double v = r ? chart.value(r->metrics) : std::numeric_limits<double>::quiet_NaN();
            if (std::isfinite(v) && chart.cap > 0 && v > y.range.max) {
                // Cut at the axis: its value over it.
                c.text({x0 + bar * (float(s) + 0.5f), p.area().y - 2 * u}, sig(v / chart.scale), mark);
                continue;
            }
            if (std::isfinite(v)) continue;
            const Rect b{std::round(x0 + bar * s) + 1, p.area().y + 24 * u, std::round(bar) - 2, p.area().h - 24 * u - 1};
            if (std::isinf(v)) {
                c.stroke_rect(b.inset(std::max(1.0f, u)), std::max(1.5f, 2 * u), colors[s]);
                c.text({b.x + b.w * 0.5f, b.y - 2 * u}, "\xE2\x88\x9E", mark);
            } else {
                c.text({b.x + b.w * 0.5f, p.area().bottom() - 4 * u}, "n/a", mark);
            }
        }
    }
    if (chart.threshold > 0 && !threshold_on_scale) {
        TextStyle tl = text_style(c, type::small, theme::pass, render::FontFace::Bold);
        tl.halign = HAlign::Right;
        tl.valign = VAlign::Top;
        tl.in_plot = true;  // the threshold's note, in the chart it speaks of
        char buf[96];
        std::snprintf(buf, sizeof buf, "every run below %g: all suppressed", chart.threshold);
        c.text({p.area().right() - 4 * u, p.area().y + 4 * u}, buf, tl);
    }
    if (threshold_on_scale) {
        const float ty = std::floor(p.to_px_y(chart.threshold)) + 0.5f;
        c.line({p.area().x, ty}, {p.area().right(), ty}, {std::max(1.0f, 2 * u), theme::fail, 6 * u, 4 * u});
        TextStyle tl = text_style(c, type::small, theme::fail);
        tl.halign = HAlign::Right;
        tl.valign = VAlign::Bottom;
        tl.in_plot = true;  // names the threshold line under it
        c.text({p.area().right() - 4 * u, ty - 5 * u}, chart.threshold_label, tl);
    }
}

}  // namespace

void draw_summary(Canvas& c, const ReportContext& ctx, const Rect& content) {
    const float u = unit_of(c);
    std::vector<const ScenarioRuns*> groups;
    const ScenarioRuns* open = nullptr;
    for (const ScenarioRuns& r : *ctx.runs) {
        if (r.scenario().drive.open_loop) {
            if (!open) open = &r;
        } else {
            groups.push_back(&r);
        }
    }
    const auto& controllers = ctx.spec->controllers;
    const Chart paper[] = {
        {"Stick-slip severity SSI", "over the metrics window", "", 1, ssi_of, kSuppressedSsi,
         "suppressed below " + compact(kSuppressedSsi)},
        {"Settling time", "5 % band, to the end", "s", 1, settling_of, 0, ""},
        {"Bit-speed overshoot", "over \xCF\x89_{ref}", "%", 1, overshoot_of, 0, ""},
        {"Bit-speed peak-to-peak", "over the metrics window", "rad/s", 1, p2p_of, 0, ""},
        {"Peak top-drive torque", "max |T_m|, t = 0 included", "kN m", 1000, torque_of, 0, ""},
    };
    // Scenarios whose bit cuts rock: the drillers' figures of those scenarios (the friction
    // law's have none), and the RMS torque (an ideal speed source's start-up peak is meganewton
    // metres: a peak chart would flatten every other bar).
    const Chart rock[] = {
        {"Stick-slip severity SSI", "dimensionless, over the window; cut at 2", "", 1, ssi_of, kSuppressedSsi,
         "suppressed below " + compact(kSuppressedSsi), false, 2.0},
        {"Rate of penetration", "over the window", "m/h", 1, rop_of, 0, "", true},
        {"Mechanical specific energy", "Teale, over the window", "MPa", 1, mse_of, 0, "", true},
        {"Axially stuck", "share of the window", "%", 0.01, axial_stuck_of, 0, "", true},
        {"RMS top-drive torque", "RMS of T_m over the run", "kN m", 1000, torque_rms_of, 0, ""},
    };
    const Chart* charts = mixed_bit_laws(ctx) ? rock : paper;
    const float gap = std::round(24 * u);
    const float w = std::floor((content.w - 2 * gap) / 3), h = std::floor((content.h - gap) / 2);
    for (int i = 0; i < 6; ++i) {
        const Rect card{content.x + (w + gap) * float(i % 3), content.y + (h + gap) * float(i / 3), i % 3 == 2 ? content.right() - (content.x + (w + gap) * 2) : w, h};
        if (i < 5) {
            if (groups.empty()) {
                const Rect in = draw_card(c, card, charts[i].title);
                c.text({in.x, in.y + 30 * u}, "no closed-loop scenario in this report", text_style(c, type::body, theme::text_secondary));
            } else {
                bar_chart(c, card, charts[i], groups, controllers);
            }
            continue;
        }
        // Legend and reading notes.
        const Rect in = draw_card(c, card, "How to read");
        TextStyle name = text_style(c, type::body, theme::text, render::FontFace::Bold);
        name.valign = VAlign::Middle;
        float y = in.y + 14 * u;
        // One column of names; two past four controllers (the notes below need the room).
        const std::size_t per_column = controllers.size() > 4 ? (controllers.size() + 1) / 2 : controllers.size();
        for (std::size_t i = 0; i < controllers.size(); ++i) {
            const float x = in.x + float(i / per_column) * std::round(in.w * 0.5f);
            const float row_y = y + float(i % per_column) * 34 * u;
            c.fill_rounded_rect({x, std::round(row_y - 9 * u), 18 * u, 18 * u}, 3 * u, controller_color(controllers[i]));
            c.text({x + 30 * u, row_y}, display_name(controllers[i]), name);
        }
        y += float(per_column) * 34 * u;
        TextStyle note = text_style(c, type::small, theme::text_secondary);
        y += 14 * u;
        y = draw_wrapped(c, {in.x, y},
                         "Groups are scenarios, bars are controllers. \xE2\x88\x9E over a hollow bar: the bit speed never "
                         "stays inside the 5 % band (no settling time).",
                         note, in.w, 23 * u);
        if (open && !open->runs.empty()) {
            const Metrics& m = open->runs.front().metrics;
            char buf[200];
            std::snprintf(buf, sizeof buf,
                          "For reference, the open loop (%s): SSI %s, peak-to-peak %s rad/s, peak torque %s kN m.",
                          open->scenario().name.c_str(), sig(m.ssi).c_str(), sig(m.p2p_rad_s).c_str(),
                          sig(m.torque_max_Nm / 1000).c_str());
            y = draw_wrapped(c, {in.x, y + 6 * u}, buf, note, in.w, 23 * u);
        }
        draw_wrapped(c, {in.x, y + 6 * u}, "Exact values: the tables on the scenario pages and data/metrics.json.", note, in.w, 23 * u);
    }
}

}  // namespace stickslip::report::detail
