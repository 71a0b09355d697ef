#pragma once
// Internal to the page drawing code: one function per page kind and shared helpers.
#include <optional>
#include <string>
#include <vector>

#include "sim/metric_columns.hpp"
#include "render/plot.hpp"
#include "report/page_kit.hpp"
#include "report/pages.hpp"

namespace stickslip::report::detail {

using render::AxisSpec;
using render::LegendEntry;
using render::NiceAxis;
using render::Plot;
using render::PlotStyle;
using render::Stroke;

void draw_cover(Canvas& c, const ReportContext& ctx, const Rect& content);
void draw_scenario(Canvas& c, const ReportContext& ctx, const ScenarioRuns& runs, const Rect& content);
void draw_open_loop(Canvas& c, const ReportContext& ctx, const ScenarioRuns& runs, const Rect& content);
void draw_summary(Canvas& c, const ReportContext& ctx, const Rect& content);
/// The claims page: every nominal claim; with `robust`, the page of each envelope claim that
/// has a robust twin, drawn in one card with it (a page of its own: at the page's smallest
/// type the twelve do not fit on one).
void draw_claims(Canvas& c, const ReportContext& ctx, const Rect& content, bool robust = false);
void draw_observer(Canvas& c, const ReportContext& ctx, const Rect& content);
void draw_bit_law(Canvas& c, const ReportContext& ctx, const Rect& content);

/// Plot style at the page's scale.
PlotStyle plot_style(const Canvas& c);
/// A card with a title, a legend at the right of its title row and a plot below.
Plot plot_card(Canvas& c, const Rect& card, const std::string& title, const std::string& note, const AxisSpec& x,
               const AxisSpec& y, const std::vector<LegendEntry>& legend, float margin_left = -1);
/// Time axis 0 .. duration, s.
AxisSpec time_axis(double duration_s);
/// A value axis over [lo, hi] (0 included when `with_zero`).
AxisSpec value_axis(double lo, double hi, const std::string& unit, bool with_zero = true, double scale = 1.0,
                    int ticks = 5);
/// min and max of the finite values in v.
void extend(double& lo, double& hi, const std::vector<double>& v);

/// Shades the metrics window (the last `window_s`) of a time plot and labels it.
/// The left margin that aligns the data areas of stacked plots with these y axes.
float shared_left_margin(const Canvas& c, const std::vector<AxisSpec>& y_axes);

void draw_window_band(Canvas& c, const Plot& p, double end_s, double window_s, bool label = true);


struct ShownMetric;
/// The metrics table of runs (docs/model.md §6), one row per run, in `columns`; returns its height, px.
float draw_metrics_table(Canvas& c, Vec2 at, float width, const std::vector<const RunResult*>& runs, float row_height,
                         const std::vector<ShownMetric>& columns);

/// A run's peak |T_m| where the scenario page's torque plot marks it: the table's peak, at
/// the trace sample where it is (a step's spike at t = 0 sits on the y axis, where a line is
/// hidden, so the plot marks it).
struct TorquePeak {
    ControllerKind controller;
    double t_s = 0.0, torque_Nm = 0.0;  ///< signed: where T_m is
};
std::vector<TorquePeak> torque_peaks(const ScenarioRuns& runs);

/// Controller display name ("TF-SMC-PID").
const char* display_name(ControllerKind kind);
using render::symbol_subscripts;  // render/font.hpp
/// A dashed line where the scenario tags bottom (its weight schedule rises from 0), labelled.
void draw_tag_bottom(Canvas& c, const Plot& p, const Scenario& s, bool label = true);
/// Draws user text with symbol subscripts if it has only those, else literally.
void draw_literal_or_symbols(Canvas& c, Vec2 at, const std::string& text, TextStyle style);
/// "ω_ref = 9.32 rad/s · W_ob = 97.5 kN · ..." for a scenario; with `bit_law`, the bit law first
/// (a report whose scenarios do not all use the friction law), and a bit that cuts rock's load
/// instead of W_ob.
std::string scenario_summary(const Scenario& s, bool with_window = true, bool bit_law = false);
/// Whether any scenario of the report has a bit that cuts rock: its captions then name every
/// scenario's bit law.
bool mixed_bit_laws(const ReportContext& ctx);

/// A metric as the scenario pages' table shows it (the metric itself: kMetricColumns).
struct ShownMetric {
    const stickslip::MetricColumn* metric;
    std::string header, unit;  ///< unit "" for a ratio or count (no "–": a journal's tables leave it out)
    double scale;  ///< shown value = value / scale
    bool lower_is_better;
    bool ranked = true;  ///< the best value marked (not for a quantity with no better side, the mean WOB)
};
const std::vector<ShownMetric>& metric_columns();
/// The columns a scenario's table shows: metric_columns(), or for a bit that cuts rock the
/// torsional ones that matter there beside the drillers' (ROP, MSE, WOB, off bottom, axially stuck).
const std::vector<ShownMetric>& metric_columns_for(const Scenario& s);
/// Value of a column for a run (NaN when absent; a time never reached, settling "never", is +inf).
double metric_value(const Metrics& m, const ShownMetric& column);
/// Text of a column for a run: three significant figures (page_kit's sig), a count whole.
std::string metric_text(const Metrics& m, const ShownMetric& column);
/// The value as the text shows it (rounded the same way), for ranking the best of a column.
double shown_value(double value, const stickslip::MetricColumn& metric);

inline constexpr const char* kMiddleDot = " \xC2\xB7 ";

}  // namespace stickslip::report::detail
