// Cover: the rig model, Table 1 and the controllers with their gains.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/json_reader.hpp"
#include "render/scene.hpp"
#include "report/pages_detail.hpp"
#include "sim/sampled.hpp"

namespace stickslip::report::detail {

namespace {


/// The run whose still the cover shows: the open loop at its highest string torque in the
/// metrics window (mid stick-slip), else the first run at its end.
struct Still {
    const Scenario* scenario = nullptr;
    const Trace* trace = nullptr;
    std::size_t index = 0;
};

Still pick_still(const std::vector<ScenarioRuns>& all) {
    Still s;
    for (const ScenarioRuns& r : all) {
        if (!r.scenario().drive.open_loop || r.runs.empty()) continue;
        const Trace& t = r.runs.front().trace;
        if (t.size() == 0) continue;
        const std::size_t first = t.size() - std::min(t.size(), static_cast<std::size_t>(r.scenario().metrics_window_s * t.rate_hz));
        double best = -1e300;
        for (std::size_t i = first; i < t.size(); ++i) {
            const double tt = t.T_t[i];
            if (tt > best) {
                best = tt;
                s.index = i;
            }
        }
        s.scenario = &r.scenario();
        s.trace = &t;
        return s;
    }
    if (!all.empty() && !all.front().runs.empty()) {
        s.scenario = &all.front().scenario();
        s.trace = &all.front().runs.front().trace;
        s.index = s.trace->size() ? s.trace->size() - 1 : 0;
    }
    return s;
}

void draw_rig(Canvas& c, const ReportContext& ctx, const Rect& card) {
    const float u = unit_of(c);
    const Scenario& first = ctx.spec->scenarios.front().scenario;
    const std::string model = first.model->description();
    const Rect inner = draw_card(c, card, "The rig model", model.c_str());
    const Still still = pick_still(*ctx.runs);
    if (!still.trace || still.trace->size() == 0) return;
    // The report's one string-torque colour scale, the videos' too.
    const NiceAxis range = string_torque_scale(*ctx.runs);
    render::SceneStyle style;
    style.torque_min_Nm = range.min;
    style.torque_max_Nm = range.max;
    style.background = theme::card;
    const float caption_h = std::round(190 * u);
    // The rig on the left, its labels right of it.
    TextStyle part = text_style(c, type::body, theme::text_secondary);
    part.valign = VAlign::Middle;
    TextStyle detail = text_style(c, type::small, theme::text_secondary);
    detail.valign = VAlign::Middle;
    struct Label {
        const char* text;
        const char* detail;
        const float* point;
    };
    const Label labels[] = {{"Top drive", "J_r, driven by T_m", render::rig_points::top_drive},
                            {"Drill string", "stiffness k, damping c", render::rig_points::string_mid},
                            {"Bit", "J_b, friction T_f", render::rig_points::bit},
                            {"Rock", "W_{ob} presses the bit", render::rig_points::rock}};
    float label_w = 0;
    for (const Label& lb : labels) label_w = std::max({label_w, c.text_width(lb.text, part), c.text_width(lb.detail, detail)});
    const Rect scene{inner.x, inner.y, std::round(inner.w - label_w - 40 * u), inner.h - caption_h};
    const render::SceneState state = render::scene_state(*still.trace, still.index);
    c.scene(scene, state, style);

    // Part labels with leader lines.
    const auto cam = render::rig_camera(scene.w / scene.h, style.zoom);
    const float lx = scene.right() + 12 * u;
    for (const Label& lb : labels) {
        const Vec2 p = render::project_to_viewport(cam, scene, lb.point[0], lb.point[1], lb.point[2]);
        const float ly = std::round(p.y);
        c.line({p.x + 3 * u, ly + 0.5f}, {lx - 8 * u, ly + 0.5f}, {std::max(1.0f, u), theme::leader});
        c.fill_circle({p.x + 2 * u, ly + 0.5f}, 3 * u, theme::text_secondary);
        c.text({lx, ly - 10 * u}, lb.text, part);
        c.text({lx, ly + 12 * u}, lb.detail, detail);
    }

    // Colour bar of the string torque.
    const float bar_y = scene.bottom() + 22 * u;
    const Rect bar{inner.x + 4 * u, bar_y, inner.w - 8 * u, std::round(12 * u)};
    const int slices = std::max(8, static_cast<int>(bar.w / 3));
    for (int i = 0; i < slices; ++i) {
        const float x0 = bar.x + bar.w * float(i) / slices, x1 = bar.x + bar.w * float(i + 1) / slices;
        c.fill_rect({std::floor(x0), bar.y, std::ceil(x1) - std::floor(x0), bar.h}, render::torque_colormap((i + 0.5f) / slices));
    }
    TextStyle tick = text_style(c, type::small, theme::text_secondary);
    tick.halign = HAlign::Center;
    tick.valign = VAlign::Top;
    for (double v : range.ticks) {
        const float x = bar.x + float((v - range.min) / (range.max - range.min)) * bar.w;
        c.text({x, bar.bottom() + 6 * u}, render::format_number(v / 1000.0, range.step >= 1000 ? 0 : 1), tick);
    }
    TextStyle bt = text_style(c, type::small, theme::text_secondary);
    c.text({bar.x, bar.y - 8 * u}, "String torque T_t (kN m): the pipe's colour", bt);
    TextStyle cap = text_style(c, type::small, theme::text_secondary);
    cap.subscripts = false;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "Still: %s at t = %.1f s. The string is shortened (real ones are km long); the stripe's helix shows "
                  "the twist \xCE\x94\xCF\x86 to scale.",
                  still.scenario->name.c_str(), state.time_s);
    draw_wrapped(c, {inner.x, bar.bottom() + 58 * u}, buf, cap, inner.w, 22 * u);
}

void draw_parameters(Canvas& c, const ReportContext& ctx, const Rect& card) {
    const float u = unit_of(c);
    const auto& entries = ctx.spec->scenarios;
    const Scenario& first = entries.front().scenario;
    const PlantTable table = first.model->parameters(first);
    const Rect inner = draw_card(c, card, table.title.c_str(), table.note.c_str());
    std::vector<TableColumn> cols = {{"Symbol", "", HAlign::Left, 0},
                                     {"Quantity", "", HAlign::Left, 0},
                                     {"Value", "", HAlign::Right, 0},
                                     {"Unit", "", HAlign::Left, 0}};
    std::vector<std::vector<TableCell>> rows;
    std::vector<std::pair<std::string, std::string>> changed;  // scenario, "J_b = 405 kg m², ..."
    std::vector<PlantTable> tables;  // of every scenario with the first one's plant (a mixed report: the first kind's table)
    for (const auto& e : entries)
        if (e.scenario.model->name() == first.model->name()) tables.push_back(e.scenario.model->parameters(e.scenario));
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        const PlantParameter& prm = table.rows[r];
        std::vector<TableCell> row(4);
        row[0].text = prm.symbol;
        row[0].bold = true;
        row[1].text = prm.quantity;
        row[2].text = prm.value;
        row[3].text = prm.unit;
        std::size_t k = 0;
        for (const auto& e : entries) {
            if (e.scenario.model->name() != first.model->name()) continue;
            const std::string& v = tables[k++].rows.at(r).value;
            if (v == row[2].text) continue;
            auto it = std::find_if(changed.begin(), changed.end(), [&](const auto& c) { return c.first == e.scenario.name; });
            if (it == changed.end()) it = changed.insert(changed.end(), {e.scenario.name, ""});
            it->second += (it->second.empty() ? "" : ", ") + prm.symbol + " = " + v + " " + prm.unit;
        }
        rows.push_back(row);
    }
    std::string differences;
    for (const auto& [name, what] : changed) differences += (differences.empty() ? "" : "; ") + name + ": " + what;
    TableStyle ts;
    ts.row_height = table.rows.size() > 13 ? 31 : 36;  // the string's 14 rows fit the card
    ts.header_height = 40;
    const float h = draw_table(c, {inner.x, inner.y}, inner.w, cols, rows, ts);
    TextStyle note = text_style(c, type::small, theme::text_secondary);
    float y = inner.y + h + 32 * u;
    const Scenario& s0 = entries.front().scenario;
    char buf[400];
    std::snprintf(buf, sizeof buf, "%s", differences.empty() ? "Every scenario uses these values."
                                                              : ("Every scenario uses these values, except " + differences + ".").c_str());
    y = draw_wrapped(c, {inner.x, y}, buf, note, inner.w, 22 * u);
    // Scenarios whose bit cuts rock do not use the friction rows: say which, and where their bit is.
    std::string rock;
    for (const auto& e : entries)
        if (e.scenario.bit_rock) rock += (rock.empty() ? "" : ", ") + e.scenario.name;
    if (!rock.empty())
        y = draw_wrapped(c, {inner.x, y + 4 * u},
                         "The bit cuts rock in " + rock + ": the Detournay law and the bit's axial motion replace the friction "
                         "law's rows (their pages give the bit's parameters).",
                         note, inner.w, 22 * u);
    // The step most scenarios use, and the ones that differ (a 1 ms controller filter needs a finer one).
    int common = s0.steps_per_second;
    std::size_t most = 0;
    for (const auto& e : entries) {
        const auto n = static_cast<std::size_t>(std::count_if(entries.begin(), entries.end(), [&](const auto& o) {
            return o.scenario.steps_per_second == e.scenario.steps_per_second;
        }));
        if (n > most) most = n, common = e.scenario.steps_per_second;
    }
    std::string steps = "1/" + std::to_string(common) + " s", others;
    for (const auto& e : entries)
        if (e.scenario.steps_per_second != common)
            others += (others.empty() ? "" : ", ") + e.scenario.name + ": 1/" + std::to_string(e.scenario.steps_per_second) + " s";
    if (!others.empty()) steps += " (" + others + ")";
    std::snprintf(buf, sizeof buf,
                  "Integrator step %s (Karnopp band kept), traces at %g Hz, start from rest unless a scenario says "
                  "otherwise.",
                  steps.c_str(), s0.output_rate_hz);
    y = draw_wrapped(c, {inner.x, y + 4 * u}, buf, note, inner.w, 22 * u);

    // The observer every run carries.
    const ScenarioRuns* closed = nullptr;
    for (const ScenarioRuns& r : *ctx.runs)
        if (!r.scenario().drive.open_loop) {
            closed = &r;
            break;
        }
    const ScenarioRuns& any = closed ? *closed : ctx.runs->front();
    const Scenario& so = any.scenario();
    const ObserverDesign& d = any.runs.front().observer;
    TextStyle head = text_style(c, type::body, theme::text, render::FontFace::Bold);
    y += 16 * u;
    c.fill_rect({inner.x, std::round(y - 22 * u), inner.w, std::max(1.0f, std::round(u))}, theme::rule);
    y += 8 * u;
    c.text({inner.x, y}, "Bit-speed observer (every run)", head);
    y += 28 * u;
    std::snprintf(buf, sizeof buf,
                  "PI observer from \xCF\x89_r and T_m, poles on the damping optimum: T_e = %s s, D_2 = D_3 = D_4 = %s; "
                  "K_1 = %s 1/s, K_2 = %s 1/s, K_3 = %s, K_4 = %s N m/rad.",
                  shortest_number(so.observer.T_e).c_str(), shortest_number(so.observer.D_2).c_str(), sig(d.gains[0]).c_str(),
                  sig(d.gains[1]).c_str(), sig(d.gains[2]).c_str(), sig(d.gains[3]).c_str());
    draw_wrapped(c, {inner.x, y}, buf, note, inner.w, 22 * u);
}

/// "pipe_torque" -> "pipe torque": a choice's key as words (no subscript).
std::string spaced(std::string key) {
    std::replace(key.begin(), key.end(), '_', ' ');
    return key;
}

/// A gain to three significant figures at most (29637.02751328663 -> 2.96e4; a given 1 stays
/// 1, not 1.00); data/metrics.json has them in full.
std::string gain_text(double v) { return sig_trimmed(v); }

/// The cover lines of a spec's gains, as its registry entry lays them out: on each line its
/// choices ("paper form"), then its gains ("λ = 0.5 1/s"), joined by middle dots.
std::vector<std::string> gain_lines(const ControllerSpec& spec) {
    const ControllerEntry& e = controller_entry(spec.kind);
    int last = -1;
    for (const ChoiceSpec& ch : e.choices) last = std::max(last, ch.cover_line);
    for (const GainSpec& g : e.gains) last = std::max(last, g.cover_line);
    std::vector<std::string> lines;
    for (int line = 0; line <= last; ++line) {
        std::string text;
        const auto add = [&](const std::string& item) { text += (text.empty() ? "" : kMiddleDot) + item; };
        for (std::size_t i = 0; i < e.choices.size(); ++i)
            if (e.choices[i].cover_line == line) add(spec.choices.at(i) + " " + spaced(e.choices[i].name));
        for (std::size_t i = 0; i < e.gains.size(); ++i)
            if (e.gains[i].cover_line == line && !e.gains[i].symbol.empty())
                add(e.gains[i].symbol + " = " + gain_text(spec.gains.at(i)) + " " + e.gains[i].display_unit);
        if (!text.empty()) lines.push_back(text);
    }
    return lines;
}

/// A user's law: where its code comes from (a plugin's path and SHA-256) and its rate; "" for
/// a built-in kind. Plain text: a path's '_' is not a subscript.
std::string law_line(const ControllerSpec& spec) {
    if (!spec.sampled) return {};
    std::string origin;
    for (const auto& [key, value] : spec.sampled->provenance()) origin += (origin.empty() ? "" : kMiddleDot) + key + " " + value;
    return origin + kMiddleDot + "sampled at " + shortest_number(spec.sampled->sample_rate_hz()) + " Hz";
}

bool same_gains(const ControllerSpec& a, const ControllerSpec& b) { return a == b; }

/// More controllers than the paper's four: the Controllers card takes the whole column and
/// each entry is tighter (name and what it measures on one line, then blurb and gains).
bool compact_cover(const ReportContext& ctx) { return ctx.spec->controllers.size() > 4; }

void draw_controllers(Canvas& c, const ReportContext& ctx, const Rect& card) {
    const float u = unit_of(c);
    const bool compact = compact_cover(ctx);
    const ScenarioRuns* closed = nullptr;
    for (const ScenarioRuns& r : *ctx.runs)
        if (!r.scenario().drive.open_loop) {
            closed = &r;
            break;
        }
    bool one_set = true;
    if (closed)
        for (const ScenarioRuns& r : *ctx.runs)
            for (const ControllerSpec& other : r.specs)
                for (const ControllerSpec& mine : closed->specs)
                    if (other.kind == mine.kind && !same_gains(other, mine)) one_set = false;
    std::string note = "gains as run";
    if (closed && one_set && !closed->scenario().gain_set.empty()) note += " (" + closed->scenario().gain_set + ")";
    if (one_set) note += "; one set serves every scenario";
    const Rect inner = draw_card(c, card, "Controllers", note);
    // The entries at scale f; with `draw` false only measured. When they do not fit the type
    // shrinks (in steps, to 75 %) until every entry fits the card.
    const auto layout = [&](float f, bool draw) {
        TextStyle name = text_style(c, (compact ? type::body : type::body + 2) * f, theme::text, render::FontFace::Bold);
        TextStyle blurb = text_style(c, (compact ? type::small : type::body) * f, theme::text_secondary);
        TextStyle gains = text_style(c, (compact ? type::small : type::small) * f, theme::text_secondary);
        TextStyle measures = text_style(c, type::small * f, theme::text_secondary);
        float y = inner.y + (compact ? 8 : 14) * u * f;
        const float text_x = inner.x + 28 * u;
        const float step = std::round((compact ? 24 : 30) * u * f);
        // Lines never closer than their type (which keeps to the page's floor as f shrinks).
        const float blurb_line = std::max((compact ? 21 : 26) * u * f, 1.2f * blurb.size);
        const float gain_line = std::max((compact ? 19 : 24) * u * f, 1.15f * gains.size);
        TextStyle law = gains;
        law.subscripts = false;
        // Wrapped text from its first baseline; returns the baseline after it.
        const auto text = [&](Vec2 at, const std::string& t, const TextStyle& st, float line) {
            if (draw) return draw_wrapped(c, at, t, st, inner.w - 28 * u, line);
            return at.y + float(wrap_text(c, t, st, inner.w - 28 * u).size()) * line;
        };
        std::vector<ControllerKind> named;  // an abbreviation is spelled out once
        const auto entry = [&](ControllerKind kind, const std::vector<std::string>& lines, const std::string& origin = {}) {
            // An abbreviation's words once, beside it: "SMC  sliding-mode control".
            const bool first = std::find(named.begin(), named.end(), kind) == named.end();
            named.push_back(kind);
            const std::string full = first ? controller_entry(kind).full_name : std::string();
            if (draw) {
                c.fill_rounded_rect({inner.x, std::round(y - 16 * u * f), 14 * u * f, 14 * u * f}, 3 * u, controller_color(kind));
                c.text({text_x, y}, display_name(kind), name);
                if (!compact && !full.empty())
                    c.text({text_x + c.text_width(display_name(kind), name) + 12 * u, y}, full, measures);
            }
            if (compact) {
                // Its words and what it measures: beside the name if they fit, else on a line of their own.
                const std::string what = (full.empty() ? "" : full + kMiddleDot) + "measures " + controller_entry(kind).measures;
                const float beside = text_x + c.text_width(display_name(kind), name) + 12 * u;
                if (beside + c.text_width(what, measures) <= inner.right()) {
                    if (draw) c.text({beside, y}, what, measures);
                } else {
                    y = text({text_x, y + step}, what, measures, blurb_line) - step;
                }
            }
            y += step;
            y = text({text_x, y}, controller_blurb(kind), blurb, blurb_line);
            if (!origin.empty()) y = text({text_x, y}, origin, law, gain_line);
            for (const std::string& l : lines) y = text({text_x, y}, l, gains, gain_line);
            y += (compact ? 12 : 18) * u * f;
        };
        bool any_open = false;
        for (const ScenarioRuns& r : *ctx.runs) any_open |= r.scenario().drive.open_loop;
        if (any_open) {
            for (const ScenarioRuns& r : *ctx.runs)
                if (r.scenario().drive.open_loop) {
                    entry(ControllerKind::OpenLoop, {"T_m = " + shortest_number(r.scenario().drive.torque_Nm) + " N m (" + r.scenario().name + ")"});
                    break;
                }
        }
        if (!closed) return y;
        for (const ControllerSpec& spec : closed->specs) {
            std::vector<std::string> lines = gain_lines(spec);
            bool differs = false;
            for (const ScenarioRuns& r : *ctx.runs)
                for (const ControllerSpec& other : r.specs)
                    if (other.kind == spec.kind && !same_gains(other, spec)) differs = true;
            if (differs) lines.push_back("(" + closed->scenario().name + "; other scenarios use other gains: see data/metrics.json)");
            entry(spec.kind, lines, law_line(spec));
        }
        return y;
    };
    float f = 1.0f;
    if (closed)
        while (f > 0.76f && layout(f, false) > inner.bottom()) f -= 0.05f;
    layout(f, true);
}

void draw_scenario_list(Canvas& c, const ReportContext& ctx, const Rect& card) {
    const float u = unit_of(c);
    const Rect inner = draw_card(c, card, "Scenarios", "one page and one video each");
    const auto& all = *ctx.runs;
    const float rh = std::min(42 * u, std::floor(inner.h / static_cast<float>(std::max<std::size_t>(all.size(), 1))));
    TextStyle name = text_style(c, type::body * std::min(1.0f, rh / (42 * u)), theme::text, render::FontFace::Bold);
    TextStyle detail = text_style(c, type::small * std::min(1.0f, rh / (42 * u)), theme::text_secondary);
    name.valign = detail.valign = VAlign::Middle;
    name.subscripts = false;
    float name_w = 0;
    for (const ScenarioRuns& r : all) name_w = std::max(name_w, c.text_width(r.scenario().name, name));
    for (std::size_t i = 0; i < all.size(); ++i) {
        const float cy = inner.y + rh * (static_cast<float>(i) + 0.5f);
        c.text({inner.x, cy}, all[i].scenario().name, name);
        c.text({inner.x + name_w + 20 * u, cy}, scenario_summary(all[i].scenario(), false), detail);
        if (i + 1 < all.size())
            c.fill_rect({inner.x, std::round(inner.y + rh * static_cast<float>(i + 1)), inner.w, std::max(1.0f, std::round(u))}, theme::rule);
    }
}

}  // namespace

void draw_cover(Canvas& c, const ReportContext& ctx, const Rect& content) {
    const float u = unit_of(c);
    const float gap = std::round(24 * u);
    const float w1 = std::round(content.w * 0.27f), w2 = std::round(content.w * 0.325f);
    const Rect rig{content.x, content.y, w1, content.h};
    const Rect params{content.x + w1 + gap, content.y, w2, content.h};
    const float x3 = params.right() + gap, w3 = content.right() - x3;
    const float list_h = std::round(std::min(content.h * 0.36f, (58 + 20 + 42 * float(ctx.runs->size())) * u));
    const bool compact = compact_cover(ctx);
    const Rect ctrl{x3, content.y, w3, compact ? content.h : content.h - list_h - gap};
    const Rect list{x3, ctrl.bottom() + gap, w3, list_h};
    draw_rig(c, ctx, rig);
    draw_parameters(c, ctx, params);
    draw_controllers(c, ctx, ctrl);
    if (!compact) draw_scenario_list(c, ctx, list);  // compact: the summary page lists them
}

}  // namespace stickslip::report::detail
