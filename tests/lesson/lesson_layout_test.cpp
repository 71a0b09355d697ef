// The layout of every frame of every shipped lesson at 1280 x 720, computed without GL or an
// encoder: captions and callouts cover nothing a shot shows, each callout's arrow crosses
// nothing but what it points into and ends on the trace it names inside the plot's data area,
// every text is legible and every time axis says its unit.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <cstdio>
#include <set>

#include "base/input_error.hpp"
#include "lesson/lesson_draw.hpp"
#include "lesson/lesson_sources.hpp"
#include "lesson/lesson_spec.hpp"
#include "lesson/timeline.hpp"
#include "render/frame_boxes.hpp"
#include "render/legibility.hpp"
#include "report/lesson_pages.hpp"
#include "shipped_lessons.hpp"

namespace stickslip::lesson {
namespace {

namespace fs = std::filesystem;
using render::Rect;
using render::Vec2;

constexpr int kW = 1280, kH = 720;


/// How far p lies from the polyline through points a..b of the trace as its plot maps them, px.
float distance_to_trace(const render::Plot& plot, const Trace& t, const std::vector<double>& v, std::size_t a,
                        std::size_t b, Vec2 p) {
    float best = std::numeric_limits<float>::infinity();
    for (std::size_t i = a; i + 1 <= b && i + 1 < t.size(); ++i) {
        const Vec2 q0{plot.to_px_x(t.t_s[i]), plot.to_px_y(v[i])}, q1{plot.to_px_x(t.t_s[i + 1]), plot.to_px_y(v[i + 1])};
        const float dx = q1.x - q0.x, dy = q1.y - q0.y, len2 = dx * dx + dy * dy;
        const float f = len2 > 0 ? std::clamp(((p.x - q0.x) * dx + (p.y - q0.y) * dy) / len2, 0.0f, 1.0f) : 0.0f;
        best = std::min(best, std::hypot(p.x - (q0.x + f * dx), p.y - (q0.y + f * dy)));
    }
    return best;
}

const std::vector<double>& named_trace(const Trace& t, Part p) {
    switch (p) {
        case Part::BitSpeed: return t.omega_b;
        case Part::TopDriveSpeed: return t.omega_r;
        case Part::TopDriveTorque: return t.T_m;
        default: return t.T_b.empty() ? t.T_f : t.T_b;
    }
}

struct Counts {
    std::size_t frames = 0, captions = 0, arrows = 0, texts = 0, cells = 0;
};

Rect grown_by(const Rect& r, float d) { return {r.x - d, r.y - d, r.w + 2 * d, r.h + 2 * d}; }

/// Every frame of shot s: its caption and callouts against the shot's protected boxes.
void check_shot(const Lesson& l, const LessonPlan& plan, const ShotSources& sources, std::size_t s, Counts& n) {
    const render::Canvas c(kW, kH);
    const Shot& shot = l.shots[s];
    const PlannedShot& p = plan.shots[s];
    const LaidOutShot laid = lay_out_shot(c, l, plan, sources, s);  // as the painter lays it out
    const render::View* view = laid.view_or_null();
    const std::optional<render::FramePlan>& fp = laid.plan;
    const ShotLayout& layout = laid.layout;
    const Rect band = caption_band(c);
    for (std::size_t j = 0; j < p.frames(); ++j) {
        ++n.frames;
        const Overlay o = overlay_at(c, plan, s, j, layout, view, fp ? &*fp : nullptr);
        const std::string where = l.file + " " + shot.path + " frame " + std::to_string(j);
        if (o.caption) {
            ++n.captions;
            EXPECT_TRUE(band.contains(o.caption->box)) << where;
            EXPECT_LE(o.caption->lines.size(), 2u) << where;
            if (const render::Box* b = render::first_overlap(o.caption->box, layout.protect))
                ADD_FAILURE() << where << ": the caption covers " << b->what;
        }
        for (std::size_t a = 0; a < o.callouts.size(); ++a) {
            const Overlay::Arrow& arrow = o.callouts[a];
            const PlannedCallout& k = p.callouts[arrow.callout];
            ++n.arrows;
            if (const render::Box* b = render::first_overlap(arrow.box, layout.protect))
                ADD_FAILURE() << where << ": the callout '" << k.label << "' covers " << b->what;
            if (o.caption) {
                EXPECT_FALSE(arrow.box.intersects(o.caption->box)) << where << " " << k.label;
            }
            for (std::size_t b = a + 1; b < o.callouts.size(); ++b)
                EXPECT_FALSE(arrow.box.intersects(o.callouts[b].box)) << where << " " << k.label;
            // The arrow, from the label's edge nearest the tip, crosses nothing but what it points into.
            if (const render::Box* b = render::first_crossed(arrow_start(arrow.box, arrow.tip), arrow.tip, layout.protect))
                ADD_FAILURE() << where << ": the arrow of '" << k.label << "' crosses " << b->what;
            if (!fp) {  // a page's callout: on its map cell's ring, the cell within what the page shows
                ASSERT_TRUE(arrow.ring.has_value()) << where << " " << k.label;
                EXPECT_TRUE(grown_by(*arrow.ring, 0.5f).contains(arrow.tip)) << where << " " << k.label;
                EXPECT_TRUE(layout.protect.front().rect.contains(*arrow.ring)) << where << " " << k.label;
                ++n.cells;
                continue;
            }
            const render::Plot* plot = callout_plot(*fp, k);
            if (!plot) continue;
            // On the named trace, at its time (or "now"), inside the data area.
            EXPECT_TRUE(plot->area().contains(arrow.tip)) << where << " " << k.label;
            const Trace& t = view->runs[k.tile]->trace;
            const double at = k.at_s >= 0 ? k.at_s : p.times[j];
            const auto i = static_cast<std::size_t>(std::lround(at * t.rate_hz));
            const std::size_t span = static_cast<std::size_t>(t.rate_hz);  // a second either side
            const float d = distance_to_trace(*plot, t, named_trace(t, k.part), i > span ? i - span : 0, i + span, arrow.tip);
            EXPECT_LE(d, 3.0f) << where << " " << k.label << " is " << d << " px off its trace";
            EXPECT_LE(std::abs(arrow.tip.x - plot->to_px_x(at)), 3.0f) << where << " " << k.label;
        }
    }
}

/// Frames j of shot s drawn as the lesson draws them (without the pictures of pages): every text
/// at least 14 px at 720 lines and 4.5:1 against what it is on; every time axis with its unit.
void check_legible(const Lesson& l, const LessonPlan& plan, const ShotSources& sources, std::size_t s, Counts& n) {
    render::Canvas c(kW, kH);
    const Shot& shot = l.shots[s];
    const PlannedShot& p = plan.shots[s];
    const LaidOutShot laid = lay_out_shot(c, l, plan, sources, s);
    const render::View* view = laid.view_or_null();
    const std::optional<render::FramePlan>& fp = laid.plan;
    const ShotLayout& layout = laid.layout;
    std::set<std::size_t> frames = {0, p.frames() / 2, p.frames() - 1};
    for (std::size_t j = 1; j < p.frames(); ++j)
        if (p.caption[j] != p.caption[j - 1] || (view && p.frozen[j])) frames.insert(j);
    for (std::size_t j : frames) {
        c.clear();
        const Overlay o = overlay_at(c, plan, s, j, layout, view, fp ? &*fp : nullptr);
        if (view) {
            render::draw_static_layer(c, *view, *fp);
            const Trace& t = view->runs.front()->trace;
            render::draw_dynamic_layer(c, *view, *fp, std::size_t(std::lround(p.times[j] * t.rate_hz)));
            draw_callouts(c, p, o);
            if (p.frozen[j]) draw_freeze_mark(c);
        } else if (shot.kind == Shot::Kind::Card) {
            draw_card(c, l, shot, nullptr, false);
        } else {
            c.fill_rect(c.bounds(), render::theme::card);  // the page itself is the report's
        }
        if (o.caption) draw_caption(c, *o.caption);
        n.texts += c.list().texts.size();
        for (const std::string& problem : render::legibility_problems(c.list(), kH))
            ADD_FAILURE() << l.file << " " << shot.path << " frame " << j << ": " << problem;
    }
    if (!view) return;
    // Every tile's lowest time axis is labelled with its unit, s, as drawn.
    c.clear();
    render::draw_static_layer(c, *view, *fp);
    std::vector<const render::Plot*> plots;
    for (const auto* group : {&fp->speed_plots, &fp->torque_plots, &fp->depth_plots, &fp->wob_plots, &fp->rop_plots})
        for (const render::Plot& q : *group) plots.push_back(&q);
    std::size_t labelled = 0;
    for (const render::Plot* q : plots) {
        if (!q->x_axis().tick_labels) continue;
        EXPECT_EQ(q->x_axis().unit, "s") << l.file << " " << shot.path;
        const Rect below{q->frame().x, q->area().bottom(), q->frame().w, q->frame().bottom() - q->area().bottom() + 1};
        const bool found = std::any_of(c.list().texts.begin(), c.list().texts.end(), [&](const auto& t) {
            return below.intersects(t.bounds) && (t.text == "time (s)" || t.text == "s");
        });
        EXPECT_TRUE(found) << l.file << " " << shot.path << ": a time axis without its unit";
        labelled += found;
    }
    EXPECT_GE(labelled, fp->layout.tiles.size()) << l.file << " " << shot.path;
}

TEST(LessonLayout, NoTextCoversWhatTheShippedLessonsShow) {
    Counts n;
    for (const fs::path& file : shipped_lessons()) {
        SCOPED_TRACE(file.filename().string());
        Lesson l = load_lesson(file);
        check_cards(l, kW, kH);
        LessonSources sources(l, {});
        const LessonPlan plan = plan_lesson(l, sources.shots().views, 25);
        sources.draw_pages(l, kW, kH, report::LessonPages{}, {});  // a page's callouts find their cells on it
        EXPECT_NO_THROW(check_layout(l, plan, sources.shots(), kW, kH));
        for (std::size_t s = 0; s < l.shots.size(); ++s) {
            check_shot(l, plan, sources.shots(), s, n);
            check_legible(l, plan, sources.shots(), s, n);
        }
    }
    // The lessons are all there and show something: not a test that passes on nothing.
    EXPECT_GE(shipped_lessons().size(), 3u);
    EXPECT_GT(n.frames, 5000u);
    EXPECT_GT(n.captions, 2000u);
    EXPECT_GT(n.arrows, 500u);
    EXPECT_GT(n.texts, 1000u);
    EXPECT_GT(n.cells, 100u);  // frames with a callout on a map page's cell
    std::printf("checked %zu frames, %zu with a caption, %zu callout arrows, %zu texts\n", n.frames, n.captions, n.arrows,
                n.texts);
}

/// A one-page lesson on a small map of PID and TF-SMC-PID (7 x 5 cells), with `callout` on the
/// page zoomed onto PID's panel.
std::string page_callout_refusal(const std::string& callout, const std::string& zoom = R"("region": [0.02, 0.1, 0.49, 0.9], "to_s": 2)") {
    const fs::path dir = fs::path(STICKSLIP_BINARY_DIR) / "page-callout";
    fs::create_directories(dir);
    std::ofstream(dir / "map.json") << R"({"title": "t", "scenario": ")" STICKSLIP_SOURCE_DIR R"(/scenarios/nominal.json",
        "controllers": ["pid", "tf-smc-pid"], "axes": [{"key": "drive.omega_ref", "from": 4, "to": 7, "count": 7},
        {"key": "plant.W_ob", "from": 80000, "to": 120000, "count": 5}]})";
    const fs::path file = dir / "lesson.json";
    try {
        Lesson l = parse_lesson(R"({"title": "t", "shots": [{"kind": "page", "map": "map.json", "duration_s": 6,
            "zoom": {)" + zoom + R"(}, "captions": [{"from": 0, "to": 6, "text": "a cell"}], "callouts": [)" + callout + "]}]}",
                                file);
        LessonSources sources(l, {});
        const LessonPlan plan = plan_lesson(l, sources.shots().views, 25);
        sources.draw_pages(l, kW, kH, report::LessonPages{}, {});
        check_layout(l, plan, sources.shots(), kW, kH);
        const LaidOutShot laid = lay_out_shot(render::Canvas(kW, kH), l, plan, sources.shots(), 0);
        EXPECT_EQ(laid.layout.cells.size(), 1u);
        return "";
    } catch (const InputError& e) {
        return e.what();
    }
}

TEST(LessonLayout, APageCalloutFindsItsMapCellOrIsRefused) {
    EXPECT_EQ(page_callout_refusal(R"({"from": 2, "to": 6, "cell": {"controller": "pid", "x": 5.5, "y": 100000}, "label": "here"})"), "");
    std::string m = page_callout_refusal(R"({"from": 2, "to": 6, "cell": {"controller": "pid", "x": 5.25, "y": 100000}, "label": "here"})");
    EXPECT_NE(m.find("$.shots[0].callouts[0].cell: the page has no map cell of pid at x = 5.25, y = 100000 (its panels: pid, tf-smc-pid)"),
              std::string::npos) << m;
    m = page_callout_refusal(R"({"from": 2, "to": 6, "cell": {"controller": "smc", "x": 5.5, "y": 100000}, "label": "here"})");
    EXPECT_NE(m.find("no map cell of smc"), std::string::npos) << m;
    m = page_callout_refusal(R"({"from": 1, "to": 6, "cell": {"controller": "pid", "x": 5.5, "y": 100000}, "label": "here"})");
    EXPECT_NE(m.find("$.shots[0].callouts[0].from: is before the zoom ends (2 s)"), std::string::npos) << m;
    // Outside the zoom's region: TF-SMC-PID's panel is faded out.
    m = page_callout_refusal(R"({"from": 2, "to": 6, "cell": {"controller": "tf-smc-pid", "x": 5.5, "y": 100000}, "label": "here"})");
    EXPECT_NE(m.find("the cell lies outside what the page shows"), std::string::npos) << m;
    // The whole page leaves no room beside it for a long label.
    m = page_callout_refusal(
        R"({"from": 2, "to": 6, "cell": {"controller": "pid", "x": 5.5, "y": 100000}, "label": "a label far too long to stand beside the page"})",
        R"("center": [0.5, 0.5], "scale": 1, "to_s": 2)");
    EXPECT_NE(m.find("no room beside the page for the label"), std::string::npos) << m;
}

TEST(LessonLayout, ALabelWithNoRoomIsRefused) {
    const fs::path dir = fs::path(STICKSLIP_SOURCE_DIR) / "scenarios";
    std::string callouts;
    for (int i = 0; i < 40; ++i)
        callouts += std::string(i ? "," : "") +
                    R"({"from": 1, "to": 5, "trace": "omega_b", "label": "a label long enough to need its own wide place )" +
                    std::to_string(i) + "\"}";
    Lesson l = parse_lesson(R"({"title": "t", "shots": [{"kind": "clip", "scenario": "open-loop.json", "to": 6, "callouts": [)" +
                                callouts + "]}]}",
                            dir / "lesson.json");
    LessonSources sources(l, {});
    const LessonPlan plan = plan_lesson(l, sources.shots().views, 25);
    try {
        check_layout(l, plan, sources.shots(), kW, kH);
        ADD_FAILURE() << "forty wide labels at once were placed";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("lesson.json: $.shots[0].callouts["), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("no room in the view for the label"), std::string::npos) << e.what();
    }
}

TEST(LessonLayout, ATraceCalloutFollowsItsPointOrTheHead) {
    const fs::path dir = fs::path(STICKSLIP_SOURCE_DIR) / "scenarios";
    Lesson l = parse_lesson(R"({"title": "t", "shots": [{"kind": "clip", "scenario": "open-loop.json", "to": 8, "callouts": [
        {"from": 2, "to": 8, "trace": "omega_b", "at": 2, "label": "here"},
        {"from": 2, "to": 8, "trace": "T_m", "label": "now"}]}]})",
                            dir / "lesson.json");
    LessonSources sources(l, {});
    const LessonPlan plan = plan_lesson(l, sources.shots().views, 25);
    const render::Canvas c(kW, kH);
    const render::View& view = *sources.shots().views[0];
    const render::FramePlan fp = render::plan_frame(c, view);
    const PlannedShot& p = plan.shots[0];
    const ShotLayout layout = clip_layout(c, l, view, fp, p.callouts);
    std::vector<float> here_x, now_x;
    for (std::size_t j = 0; j < p.frames(); ++j) {
        const Overlay o = overlay_at(c, plan, 0, j, layout, &view, &fp);
        for (const Overlay::Arrow& a : o.callouts) (a.callout == 0 ? here_x : now_x).push_back(a.tip.x);
    }
    ASSERT_GT(here_x.size(), 100u);
    EXPECT_EQ(*std::min_element(here_x.begin(), here_x.end()), *std::max_element(here_x.begin(), here_x.end()));
    EXPECT_NEAR(here_x.front(), fp.speed_plots[0].to_px_x(2.0), 1.0);
    // The head moves with the clip: from 2 s to 8 s.
    EXPECT_NEAR(now_x.front(), fp.torque_plots[0].to_px_x(2.0), 1.0);
    EXPECT_NEAR(now_x.back(), fp.torque_plots[0].to_px_x(8.0), 1.0);
    // A point the plot has not drawn when the arrow appears is refused.
    Lesson early = parse_lesson(R"({"title": "t", "shots": [{"kind": "clip", "scenario": "open-loop.json", "to": 8, "callouts": [
        {"from": 2, "to": 8, "trace": "omega_b", "at": 5, "label": "later"}]}]})",
                                dir / "lesson.json");
    LessonSources early_sources(early, {});
    try {
        plan_lesson(early, early_sources.shots().views, 25);
        ADD_FAILURE() << "a callout at a point not yet drawn was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("$.shots[0].callouts[0].at: the callout points at 5 s"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace stickslip::lesson
