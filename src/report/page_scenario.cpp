// Scenario pages: the closed-loop comparison and the open-loop limit cycle.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "paper/limit_cycle.hpp"
#include "render/scene.hpp"
#include "report/pages_detail.hpp"
#include "sim/metrics.hpp"

namespace stickslip::report::detail {

namespace {

constexpr float kGap = 24;  // between cards, design px
// Metrics table: the card's title row and the table's two-line header, then one row per run;
// rows tighten past four runs so seven or eight still leave the plots room.
constexpr float kTableChrome = 124, kRowHeight = 44, kDenseRowHeight = 36;  // design px

std::vector<LegendEntry> controller_legend(const Canvas& c, const ScenarioRuns& r, bool reference) {
    const float u = unit_of(c);
    std::vector<LegendEntry> e;
    for (const RunResult& run : r.runs) e.push_back({display_name(run.controller), {3 * u, controller_color(run.controller)}, false});
    if (reference) e.push_back({"reference \xCF\x89_{ref}", {2 * u, theme::reference, 7 * u, 5 * u}, false});
    return e;
}


/// Best-per-column marks: the lowest displayed value, when it beats at least one other. A run
/// whose bit never turns (SSI undefined) has no speed to be good at and takes no marks.
std::vector<std::vector<bool>> best_marks(const std::vector<const Metrics*>& rows, const std::vector<ShownMetric>& cols) {
    std::vector<std::vector<bool>> best(rows.size(), std::vector<bool>(cols.size(), false));
    if (rows.size() < 2) return best;
    for (std::size_t j = 0; j < cols.size(); ++j) {
        std::vector<double> shown;
        for (const Metrics* m : rows) {
            const double v = std::isfinite(m->ssi) ? metric_value(*m, cols[j]) : std::numeric_limits<double>::quiet_NaN();
            shown.push_back(std::isfinite(v) ? shown_value(v / cols[j].scale, *cols[j].metric)
                                             : (std::isinf(v) ? std::numeric_limits<double>::infinity()
                                                              : std::numeric_limits<double>::quiet_NaN()));
        }
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (double v : shown) {
            if (std::isnan(v)) continue;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        if (!cols[j].ranked || !(lo < hi) || !std::isfinite(lo)) continue;  // all equal: nothing to mark
        if (!cols[j].lower_is_better && !std::isfinite(hi)) continue;
        for (std::size_t i = 0; i < rows.size(); ++i) best[i][j] = shown[i] == (cols[j].lower_is_better ? lo : hi);
    }
    return best;
}

/// The table's peaks on the torque plot: a dot in the run's colour, or at the edge a triangle
/// with the value when the axis leaves the peak out.
void draw_torque_peaks(Canvas& c, const Plot& tq, const ScenarioRuns& r, double duration_s) {
    const float u = unit_of(c);
    std::vector<render::Excursion> outside;
    const NiceAxis& y = tq.y_axis().range;
    for (const TorquePeak& p : torque_peaks(r)) {
        if (p.torque_Nm > y.max || p.torque_Nm < y.min) {
            const RunResult& run = *r.find(p.controller);
            render::find_excursions(run.trace.t_s, run.trace.T_m, y.min, y.max, outside);
            continue;
        }
        tq.draw_marker(c, p.t_s, p.torque_Nm, theme::card, 6.5f * u);
        tq.draw_marker(c, p.t_s, p.torque_Nm, controller_color(p.controller), 4.5f * u);
    }
    if (!outside.empty()) tq.draw_excursions(c, outside, duration_s, 1000.0, "kN m", text_px(c, type::small));
}

}  // namespace

std::vector<TorquePeak> torque_peaks(const ScenarioRuns& r) {
    std::vector<TorquePeak> peaks;
    for (const RunResult& run : r.runs) {
        const std::vector<double>& tm = run.trace.T_m;
        if (tm.empty()) continue;
        std::size_t at = 0;
        for (std::size_t i = 1; i < tm.size(); ++i)
            if (std::abs(tm[i]) > std::abs(tm[at])) at = i;
        if (std::isfinite(tm[at])) peaks.push_back({run.controller, run.trace.t_s[at], tm[at]});
    }
    return peaks;
}

/// The metrics table of runs (docs/model.md §6), one row per run; returns its height.
float draw_metrics_table(Canvas& c, Vec2 at, float width, const std::vector<const RunResult*>& runs, float row_height,
                         const std::vector<ShownMetric>& cols) {
    std::vector<TableColumn> columns;
    columns.push_back({"Controller", "", HAlign::Left, 150});
    for (const auto& mc : cols) columns.push_back({mc.header, mc.unit, HAlign::Right, 0});
    char rule[32];
    std::snprintf(rule, sizeof rule, "SSI %s %g, stuck", "\xE2\x89\xA5", kSuppressedSsi);
    columns.push_back({"Stick-slip", rule, HAlign::Left, 0});
    // A bit that cuts rock: the axial verdict too (docs/model.md §12).
    const bool axial = std::any_of(runs.begin(), runs.end(), [](const RunResult* r) { return r->metrics.coupled; });
    if (axial) columns.push_back({"Axial", "off bottom, stuck > 1 %", HAlign::Left, 0});
    std::vector<const Metrics*> ms;
    for (const RunResult* r : runs) ms.push_back(&r->metrics);
    const auto best = best_marks(ms, cols);
    std::vector<std::vector<TableCell>> rows;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        std::vector<TableCell> row;
        TableCell name;
        name.text = display_name(runs[i]->controller);
        name.bold = true;
        name.has_chip = true;
        name.chip = controller_color(runs[i]->controller);
        row.push_back(name);
        for (std::size_t j = 0; j < cols.size(); ++j) {
            TableCell cell;
            cell.text = metric_text(runs[i]->metrics, cols[j]);
            cell.best = best[i][j];
            row.push_back(cell);
        }
        TableCell s;
        const Vibration v = vibration_of(runs[i]->metrics);
        s.text = v == Vibration::TorsionalOscillation ? "oscillation" : v == Vibration::StickSlip ? "present" : "suppressed";
        s.has_color = true;
        s.color = v == Vibration::Suppressed ? theme::pass : v == Vibration::StickSlip ? theme::fail : theme::partial;
        s.bold = true;
        row.push_back(s);
        if (axial) {
            TableCell a;
            const AxialVibration av = axial_vibration_of(runs[i]->metrics);
            a.text = av == AxialVibration::None ? "none" : axial_vibration_name(av);
            a.has_color = true;
            a.color = av == AxialVibration::None ? theme::pass : av == AxialVibration::BitBounce ? theme::fail : theme::partial;
            a.bold = true;
            row.push_back(a);
        }
        rows.push_back(std::move(row));
    }
    TableStyle style;
    style.row_height = row_height;
    return draw_table(c, at, width, columns, rows, style);
}

void draw_scenario(Canvas& c, const ReportContext&, const ScenarioRuns& r, const Rect& content) {
    const float u = unit_of(c);
    const Scenario& s = r.scenario();
    const float gap = std::round(kGap * u);
    const std::size_t rows = std::max<std::size_t>(r.runs.size(), 4);
    const float row_h = rows > 4 ? kDenseRowHeight : kRowHeight;
    const float table_h = std::round((kTableChrome + float(rows) * row_h) * u);
    const float plots_h = content.h - table_h - gap;
    const float left_w = std::round(content.w * 0.6f);
    const Rect big{content.x, content.y, left_w, plots_h};
    const float right_x = content.x + left_w + gap, right_w = content.right() - right_x;
    const float small_h = std::floor((plots_h - gap) * 0.5f);
    const Rect top_card{right_x, content.y, right_w, small_h};
    const Rect torque_card{right_x, content.y + small_h + gap, right_w, plots_h - small_h - gap};
    const Rect table_card{content.x, content.y + plots_h + gap, content.w, table_h};

    // A bit that cuts rock: the weight on bit where the top-drive speed goes (kN).
    const bool rock = s.bit_rock.has_value();
    double speed_lo = 0, speed_hi = 0, top_lo = 0, top_hi = 0, torque_lo = 0, torque_hi = 0;
    for (const RunResult& run : r.runs) {
        extend(speed_lo, speed_hi, run.trace.omega_b);
        extend(speed_lo, speed_hi, run.trace.omega_ref);
        extend(top_lo, top_hi, rock ? run.trace.W_b : run.trace.omega_r);
        if (!rock) extend(top_lo, top_hi, run.trace.omega_ref);
        extend(torque_lo, torque_hi, run.trace.T_m);
    }
    const AxisSpec time = time_axis(s.duration_s);
    const double end = r.runs.front().trace.t_s.back();
    const float main_w = 2.5f * u;

    AxisSpec bit_axis = value_axis(speed_lo, speed_hi, "rad/s");
    bit_axis.secondary_factor = 60.0 / (2.0 * std::numbers::pi);  // rpm beside rad/s: the driller's unit
    bit_axis.secondary_unit = "rpm";
    const Plot bit = plot_card(c, big, "Bit speed \xCF\x89_b", "", time, bit_axis, controller_legend(c, r, true));
    draw_window_band(c, bit, end, s.metrics_window_s);
    draw_tag_bottom(c, bit, s);
    bit.draw_axes(c);
    bit.draw_series(c, r.runs.front().trace.t_s, r.runs.front().trace.omega_ref,
                    {2 * u, theme::reference, 7 * u, 5 * u});
    for (const RunResult& run : r.runs) bit.draw_series(c, run.trace.t_s, run.trace.omega_b, {main_w, controller_color(run.controller)});

    // The small plots shorten under a long table: fewer y ticks keep their labels apart.
    const int small_ticks = rows > 4 ? 3 : 5;
    const AxisSpec top_axis = rock ? value_axis(top_lo, top_hi, "kN", true, 1000.0, small_ticks)
                                  : value_axis(top_lo, top_hi, "rad/s", true, 1.0, small_ticks);
    // Several controllers on one axis: a step's spike at t = 0 is clipped and marked, not scaled to.
    std::vector<const std::vector<double>*> torques;
    for (const RunResult& run : r.runs) torques.push_back(&run.trace.T_m);
    const render::ValueRange torque_range = render::range_without_spikes(torques);
    if (torque_range.clipped) torque_lo = torque_range.lo, torque_hi = torque_range.hi;
    const AxisSpec torque_axis = value_axis(torque_lo, torque_hi, "kN m", true, 1000.0, small_ticks);
    const float right_margin = shared_left_margin(c, {top_axis, torque_axis});
    const Plot top = rock ? plot_card(c, top_card, "Weight on bit W_b", "0 while off bottom", time, top_axis, {}, right_margin)
                         : plot_card(c, top_card, "Top-drive speed \xCF\x89_r", "measured", time, top_axis, {}, right_margin);
    draw_window_band(c, top, end, s.metrics_window_s, false);
    draw_tag_bottom(c, top, s, false);
    top.draw_axes(c);
    if (!rock)
        top.draw_series(c, r.runs.front().trace.t_s, r.runs.front().trace.omega_ref, {1.5f * u, theme::reference, 6 * u, 4 * u});
    // The weight on bit of many controllers at once: thinner lines, so each stays readable.
    for (const RunResult& run : r.runs)
        top.draw_series(c, run.trace.t_s, rock ? run.trace.W_b : run.trace.omega_r,
                        {(rock ? 1.5f : 2.0f) * u, controller_color(run.controller)});

    const Plot tq = plot_card(c, torque_card, "Top-drive torque T_m", "\xE2\x97\x8F each run's peak |T_m|, the table's",
                              time, torque_axis, {}, right_margin);
    draw_window_band(c, tq, end, s.metrics_window_s, false);
    draw_tag_bottom(c, tq, s, false);
    tq.draw_axes(c);
    for (const RunResult& run : r.runs) tq.draw_series(c, run.trace.t_s, run.trace.T_m, {2 * u, controller_color(run.controller)});
    draw_torque_peaks(c, tq, r, s.duration_s);

    char note[400];
    if (rock) {
        // Which bit: its parameters, and what presses it down.
        const DetournayBit& b = s.bit_rock->bit;
        std::snprintf(note, sizeof note,
                      "docs/model.md sections 6 and 12; over the last %g s; best value per column bold on blue; Detournay bit: "
                      "n = %d, a = %g m, \xCE\xB5 = %g MPa, \xCE\xB6 = %g, \xCF\x83 = %g MPa, wear flats %g mm, "
                      "\xCE\xBC = %g, \xCE\xB3 = %g",
                      s.metrics_window_s, b.blades, b.radius_m, b.epsilon_Pa / 1e6, b.zeta, b.sigma_Pa / 1e6,
                      b.wearflat_m * 1000.0, b.mu, b.gamma);
    } else {
        std::snprintf(note, sizeof note,
                      "docs/model.md section 6; speed metrics over the last %g s; settling: 5 %% band; torques over the whole "
                      "run, t = 0 included; best value per column bold on blue",
                      s.metrics_window_s);
    }
    const Rect inner = draw_card(c, table_card, "Metrics", note);
    std::vector<const RunResult*> runs;
    for (const RunResult& run : r.runs) runs.push_back(&run);
    draw_metrics_table(c, {inner.x, inner.y}, inner.w, runs, row_h, metric_columns_for(s));
}

void draw_open_loop(Canvas& c, const ReportContext&, const ScenarioRuns& r, const Rect& content) {
    const float u = unit_of(c);
    const Scenario& s = r.scenario();
    const RunResult& run = r.runs.front();
    const Trace& t = run.trace;
    const float gap = std::round(kGap * u);
    const float left_w = std::round(content.w * 0.6f);
    const float top_h = std::round(content.h * 0.56f);
    const Rect speed_card{content.x, content.y, left_w, top_h};
    const Rect torque_card{content.x, content.y + top_h + gap, left_w, content.h - top_h - gap};
    const float right_x = content.x + left_w + gap, right_w = content.right() - right_x;
    const Rect cycle_card{right_x, content.y, right_w, top_h};
    const Rect figures_card{right_x, content.y + top_h + gap, right_w, content.h - top_h - gap};

    const paper::LimitCycle lc = paper::analyse_limit_cycle(t, s.metrics_window_s);
    const double end = t.t_s.back();
    const AxisSpec time = time_axis(s.duration_s);
    double lo = 0, hi = 0;
    extend(lo, hi, t.omega_b);
    extend(lo, hi, t.omega_r);
    const std::vector<LegendEntry> speed_legend = {
        {"bit \xCF\x89_b", {3 * u, render::palette::bit}, false},
        {"top drive \xCF\x89_r", {3 * u, render::palette::top_drive}, false},
        {"mean bit speed over W", {2 * u, theme::reference, 7 * u, 5 * u}, false}};
    const std::vector<double>& string_torque = t.T_t;
    double tlo = 0, thi = 0;
    extend(tlo, thi, t.T_m);
    extend(tlo, thi, t.T_f);
    extend(tlo, thi, string_torque);
    const AxisSpec speed_axis = value_axis(lo, hi, "rad/s");
    const AxisSpec torque_axis = value_axis(tlo, thi, "kN m", true, 1000.0);
    const float left_margin = shared_left_margin(c, {speed_axis, torque_axis});
    const Plot sp = plot_card(c, speed_card, "Speeds", "open loop, no feedback", time, speed_axis, speed_legend, left_margin);
    draw_window_band(c, sp, end, s.metrics_window_s);
    sp.draw_axes(c);
    const std::vector<double> mean_x = {end - s.metrics_window_s, end}, mean_y = {lc.bit_mean, lc.bit_mean};
    sp.draw_series(c, t.t_s, t.omega_r, {2.5f * u, render::palette::top_drive});
    sp.draw_series(c, t.t_s, t.omega_b, {2.5f * u, render::palette::bit});
    sp.draw_series(c, mean_x, mean_y, {2 * u, theme::reference, 7 * u, 5 * u});

    // Torques: the constant drive, the string's torque and the bit's friction.
    const Color string_color = render::torque_colormap(0.85f);
    const std::vector<LegendEntry> torque_legend = {{"top drive T_m", {3 * u, render::palette::top_drive}, false},
                                                    {"string T_t", {3 * u, string_color}, false},
                                                    {"bit friction T_f", {3 * u, render::palette::bit}, false}};
    const Plot tp = plot_card(c, torque_card, "Torques", "", time, torque_axis, torque_legend, left_margin);
    draw_window_band(c, tp, end, s.metrics_window_s, false);
    tp.draw_axes(c);
    tp.draw_series(c, t.t_s, string_torque, {2 * u, string_color});
    tp.draw_series(c, t.t_s, t.T_f, {2 * u, render::palette::bit});
    tp.draw_series(c, t.t_s, t.T_m, {2.5f * u, render::palette::top_drive});

    // Phase portrait over the window: bit speed against string torque, one closed loop per cycle.
    const std::size_t first = t.size() - std::min(t.size(), static_cast<std::size_t>(std::lround(s.metrics_window_s * t.rate_hz)) + 1);
    double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (!std::isfinite(string_torque[i]) || !std::isfinite(t.omega_b[i])) continue;
        xlo = std::min(xlo, string_torque[i]);
        xhi = std::max(xhi, string_torque[i]);
        ylo = std::min(ylo, t.omega_b[i]);
        yhi = std::max(yhi, t.omega_b[i]);
    }
    const Rect inner = draw_card(c, cycle_card, "Limit cycle", "bit speed against string torque");
    PlotStyle ps = plot_style(c);
    AxisSpec xa = value_axis(xlo, xhi, "kN m", true, 1000.0, 5);
    xa.label = "string torque T_t";
    const Plot pp(c, {inner.x - 8 * u, inner.y - 4 * u, inner.w + 8 * u, inner.h + 8 * u}, xa, value_axis(ylo, yhi, "rad/s"), ps);
    pp.draw_axes(c);
    const auto to_px = [&](std::size_t i) { return Vec2{pp.to_px_x(string_torque[i]), pp.to_px_y(t.omega_b[i])}; };
    std::vector<Vec2> pts;
    c.push_clip(pp.area());
    // The approach from rest in grey, the settled cycle (window W) in the bit colour.
    for (std::size_t i = 0; i <= first && i < t.size(); ++i) pts.push_back(to_px(i));
    if (pts.size() >= 2) c.polyline(pts, {1.5f * u, Color::hex(0xB8C2CC)});
    pts.clear();
    for (std::size_t i = first; i < t.size(); ++i) pts.push_back(to_px(i));
    if (pts.size() >= 2) c.polyline(pts, {2.5f * u, render::palette::bit});
    c.pop_clip();
    const std::vector<LegendEntry> cycle_legend = {{"from rest", {2 * u, Color::hex(0xB8C2CC)}, false},
                                                   {"last 20 s", {3 * u, render::palette::bit}, false}};
    Plot::draw_legend(c, {cycle_card.right() - 24 * u, cycle_card.y + 33 * u}, cycle_legend,
                      std::round(type::legend * u * 2) / 2, theme::text_secondary, HAlign::Right);

    // Figures: what a controller has to remove.
    const Rect fin = draw_card(c, figures_card, "The limit cycle in numbers", "over the last 20 s");
    struct Row {
        std::string label, value;
    };
    char buf[96];
    std::vector<Row> rows;
    const auto add = [&](std::string label, std::string value) { rows.push_back({std::move(label), std::move(value)}); };
    // Every figure to three significant figures (page_kit's sig).
    if (lc.period_s) {
        add("Stick-slip period", sig(*lc.period_s) + " s (" + sig(1.0 / *lc.period_s) + " Hz)");
    } else {
        add("Stick-slip period", "\xE2\x80\x94 (fewer than 2 stick entries)");
    }
    add("Peak bit speed", sig(lc.bit_peak) + " rad/s = " + sig(lc.bit_mean > 0 ? lc.bit_peak / lc.bit_mean : 0.0) +
                              " \xC3\x97 its mean " + sig(lc.bit_mean) + " rad/s");
    add("Bit stuck", sig(lc.stick_share * 100.0) + " % of the time, " + std::to_string(lc.stick_entries) + " stick entries");
    add("Top-drive speed", sig(lc.top_mean) + " rad/s mean, swings \xC2\xB1" + sig(lc.top_swing * 100.0) + " %");
    std::snprintf(buf, sizeof buf, "%s (SSI = %s)", vibration_of(run.metrics) == Vibration::StickSlip ? "present" :
                  vibration_name(vibration_of(run.metrics)), sig(run.metrics.ssi).c_str());
    add("Stick-slip", buf);
    add("Top-drive torque", sig(run.metrics.torque_max_Nm / 1000) + " kN m peak, " + sig(run.metrics.torque_rms_Nm / 1000) +
                                " kN m RMS");
    add("Observer RMSE", sig(run.metrics.observer_rmse_rad_s) + " rad/s");
    const float rh = std::floor(fin.h / static_cast<float>(rows.size()));
    TextStyle label = text_style(c, type::body, theme::text_secondary);
    TextStyle value = text_style(c, type::body, theme::text, render::FontFace::Bold);
    label.valign = value.valign = VAlign::Middle;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const float cy = fin.y + rh * (static_cast<float>(i) + 0.5f);
        c.text({fin.x, cy}, rows[i].label, label);
        c.text({fin.x + 250 * u, cy}, rows[i].value, value);
        if (i + 1 < rows.size())
            c.fill_rect({fin.x, std::round(fin.y + rh * static_cast<float>(i + 1)), fin.w, std::max(1.0f, std::round(u))}, theme::rule);
    }
}

}  // namespace stickslip::report::detail
