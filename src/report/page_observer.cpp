// Observer: estimated against true bit speed and friction torque, the error, the design.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

#include "io/json_reader.hpp"
#include "render/scene.hpp"
#include "report/pages_detail.hpp"

namespace stickslip::report::detail {

namespace {



std::string pole_text(std::complex<double> p) {
    char buf[64];
    if (std::abs(p.imag()) < 1e-9 * std::max(1.0, std::abs(p.real())))
        std::snprintf(buf, sizeof buf, "%s", sig(p.real()).c_str());
    else
        std::snprintf(buf, sizeof buf, "%s \xC2\xB1 %sj", sig(p.real()).c_str(), sig(std::abs(p.imag())).c_str());
    return buf;
}

}  // namespace

void draw_observer(Canvas& c, const ReportContext& ctx, const Rect& content) {
    const float u = unit_of(c);
    const float gap = std::round(24 * u);
    const int si = find_scenario(*ctx.runs, ctx.spec->observer_scenario);
    const ScenarioRuns* sr = si >= 0 ? &(*ctx.runs)[static_cast<std::size_t>(si)] : nullptr;
    const RunResult* run = sr ? sr->find(ctx.spec->observer_controller) : nullptr;
    if (!run && !ctx.runs->empty()) {
        sr = &ctx.runs->front();
        run = &sr->runs.front();
    }
    if (!run) return;
    const Trace& t = run->trace;
    const Scenario& s = sr->scenario();
    const float left_w = std::round(content.w * 0.6f);
    const float h = std::floor((content.h - 2 * gap) / 3);
    const Rect speed_card{content.x, content.y, left_w, h};
    const Rect torque_card{content.x, content.y + h + gap, left_w, h};
    const Rect error_card{content.x, content.y + 2 * (h + gap), left_w, content.bottom() - (content.y + 2 * (h + gap))};
    const AxisSpec time = time_axis(s.duration_s);
    const std::string run_name = std::string(display_name(run->controller)) + " on " + s.name;

    double lo = 0, hi = 0;
    extend(lo, hi, t.omega_b);
    extend(lo, hi, t.omega_b_hat);
    double tlo = 0, thi = 0;
    extend(tlo, thi, t.T_f);
    extend(tlo, thi, t.T_f_hat);
    std::vector<double> error(t.size());
    double elo = 0, ehi = 0;
    for (std::size_t i = 0; i < t.size(); ++i) error[i] = t.omega_b_hat[i] - t.omega_b[i];
    extend(elo, ehi, error);
    const double emax = std::max(std::abs(elo), std::abs(ehi));
    const AxisSpec speed_axis = value_axis(lo, hi, "rad/s"), torque_axis = value_axis(tlo, thi, "kN m", true, 1000.0),
                   error_axis = value_axis(-emax, emax, "rad/s");
    const float margin = shared_left_margin(c, {speed_axis, torque_axis, error_axis});
    const std::vector<LegendEntry> speed_legend = {{"true \xCF\x89_b", {2.5f * u, render::palette::bit}, false},
                                                   {"observer estimate", {6 * u, theme::observer}, false}};
    const Plot sp = plot_card(c, speed_card, "Bit speed", run_name, time, speed_axis, speed_legend, margin);
    sp.draw_axes(c);
    sp.draw_series(c, t.t_s, t.omega_b_hat, {6 * u, theme::observer});
    sp.draw_series(c, t.t_s, t.omega_b, {2.5f * u, render::palette::bit});

    const std::vector<LegendEntry> torque_legend = {{"true T_f", {2.5f * u, render::palette::bit}, false},
                                                    {"observer estimate", {6 * u, theme::observer}, false}};
    const Plot tp = plot_card(c, torque_card, "Bit friction torque", "a slowly varying disturbance to the observer", time,
                              torque_axis, torque_legend, margin);
    tp.draw_axes(c);
    tp.draw_series(c, t.t_s, t.T_f_hat, {6 * u, theme::observer});
    tp.draw_series(c, t.t_s, t.T_f, {2.5f * u, render::palette::bit});

    char note[96];
    std::snprintf(note, sizeof note, "estimate \xE2\x88\x92 true; RMS %s rad/s over the run", sig(run->metrics.observer_rmse_rad_s).c_str());
    const Plot ep = plot_card(c, error_card, "Bit-speed estimation error", note, time, error_axis, {}, margin);
    ep.draw_axes(c);
    const std::vector<double> zx = {0.0, s.duration_s}, zy = {0.0, 0.0};
    ep.draw_series(c, zx, zy, {std::max(1.0f, u), theme::reference, 6 * u, 4 * u});
    ep.draw_series(c, t.t_s, error, {2 * u, render::palette::bit});

    // Right: the design and the error of every run.
    const float rx = content.x + left_w + gap, rw = content.right() - rx;
    const float design_h = std::round(content.h * 0.5f);
    const Rect design{rx, content.y, rw, design_h};
    const Rect table{rx, content.y + design_h + gap, rw, content.h - design_h - gap};
    const Rect din = draw_card(c, design, "Design", "damping optimum (docs/model.md section 2)");
    TextStyle body = text_style(c, type::body, theme::text_secondary);
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "Poles of A \xE2\x88\x92 K C placed on the damping-optimum polynomial with T_e = %s s, D_2 = %s, D_3 = %s, "
                  "D_4 = %s. Only \xCF\x89_r is measured; the observer starts at zero and runs in every run.",
                  shortest_number(s.observer.T_e).c_str(), shortest_number(s.observer.D_2).c_str(),
                  shortest_number(s.observer.D_3).c_str(), shortest_number(s.observer.D_4).c_str());
    float y = draw_wrapped(c, {din.x, din.y + 10 * u}, buf, body, din.w, 26 * u);
    // Poles, conjugate pairs once, repeated ones with their multiplicity.
    std::vector<std::pair<std::complex<double>, int>> poles;
    for (const auto& p : run->observer.poles) {
        if (p.imag() < -1e-9 * std::max(1.0, std::abs(p))) continue;
        bool merged = false;
        for (auto& q : poles)
            if (std::abs(q.first - p) <= 1e-3 * std::max(1.0, std::abs(p))) {
                ++q.second;
                merged = true;
            }
        if (!merged) poles.push_back({p, 1});
    }
    std::string pole_list;
    for (const auto& [p, n] : poles) {
        if (!pole_list.empty()) pole_list += ", ";
        pole_list += pole_text(p);
        if (n > 1) pole_list += " (" + std::to_string(n) + " pairs)";
    }
    TextStyle strong = text_style(c, type::body, theme::text, render::FontFace::Bold);
    y = draw_wrapped(c, {din.x, y + 6 * u}, "Poles: " + pole_list + " 1/s", strong, din.w, 26 * u);
    std::vector<TableColumn> cols = {{"Gain", "", HAlign::Left, 0}, {"Value", "", HAlign::Right, 0}, {"Unit", "", HAlign::Left, 0},
                                     {"Corrects", "", HAlign::Left, 0}};
    const char* acts[4] = {"top-drive speed estimate", "bit speed estimate", "twist estimate \xCE\x94\xCF\x86",
                           "friction torque estimate T_f"};
    const char* names[4] = {"K_1", "K_2", "K_3", "K_4"};
    const char* units[4] = {"1/s", "1/s", "\xE2\x80\x93", "N m/rad"};  // a Unit column's dash, as Table 1's
    std::vector<std::vector<TableCell>> rows;
    for (int i = 0; i < 4; ++i) {
        std::vector<TableCell> row(4);
        row[0].text = names[i];
        row[0].bold = true;
        row[1].text = sig(run->observer.gains[static_cast<std::size_t>(i)]);
        row[2].text = units[i];
        row[3].text = acts[i];
        rows.push_back(row);
    }
    TableStyle ts;
    ts.row_height = 40;
    ts.header_height = 40;
    draw_table(c, {din.x, y + 4 * u}, din.w, cols, rows, ts);

    // RMSE of every run: scenarios down, controllers across; past four controllers the other
    // way round (the columns would not fit the card's width).
    const Rect tin = draw_card(c, table, "Estimation error of every run", "RMS of estimate \xE2\x88\x92 true bit speed");
    std::vector<ControllerKind> kinds;
    bool any_open = false;
    for (const ScenarioRuns& r : *ctx.runs) any_open |= r.scenario().drive.open_loop;
    if (any_open) kinds.push_back(ControllerKind::OpenLoop);
    for (ControllerKind k : ctx.spec->controllers) kinds.push_back(k);
    const bool across = ctx.spec->controllers.size() <= 4;
    const auto cell = [&](const ScenarioRuns& r, ControllerKind k) {
        TableCell t;
        const RunResult* x = r.find(k);
        t.text = x ? sig(x->metrics.observer_rmse_rad_s) : "";
        t.shown = x && x == run;  // the run plotted on the left
        return t;
    };
    const auto head_cell = [](const std::string& text, bool literal) {
        TableCell t;
        t.text = text;
        t.bold = true;
        t.literal = literal;
        return t;
    };
    std::vector<TableColumn> rc = {{across ? "Scenario" : "Controller", "", HAlign::Left, 0}};
    std::vector<std::vector<TableCell>> rr;
    if (across) {
        for (ControllerKind k : kinds) rc.push_back({display_name(k), "rad/s", HAlign::Right, 0});
        for (const ScenarioRuns& r : *ctx.runs) {
            std::vector<TableCell> row = {head_cell(r.scenario().name, true)};
            for (ControllerKind k : kinds) row.push_back(cell(r, k));
            rr.push_back(row);
        }
    } else {
        std::vector<std::string> names;  // column heads: short ("nominal", not "string-nominal")
        for (const ScenarioRuns& r : *ctx.runs) names.push_back(r.scenario().name);
        for (const std::string& name : without_common_prefix(names)) rc.push_back({name, "rad/s", HAlign::Right, 0});
        for (ControllerKind k : kinds) {
            std::vector<TableCell> row = {head_cell(display_name(k), false)};
            row[0].has_chip = true;
            row[0].chip = controller_color(k);
            for (const ScenarioRuns& r : *ctx.runs) row.push_back(cell(r, k));
            rr.push_back(row);
        }
    }
    TableStyle rs;
    rs.row_height = across ? 40 : 28;
    rs.header_height = across ? 54 : 46;
    rs.font = type::table - (across ? 1 : 2);
    const float th = draw_table(c, {tin.x, tin.y}, tin.w, rc, rr, rs);
    TextStyle note2 = text_style(c, type::small, theme::text_secondary);
    draw_wrapped(c, {tin.x, tin.y + th + 30 * u}, "Outlined: the run plotted on the left. The open loop's observer sees the same plant without feedback.",
                 note2, tin.w, 22 * u);
}

}  // namespace stickslip::report::detail
