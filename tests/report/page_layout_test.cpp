// Every page of the paper report (reports/paper.json) against the page rules of
// report/page_check.hpp (docs/report.md, "Page rules"): no text on another or on a plot's data
// area (but a plot's own declared labels), every text at least 17 px at 1080 lines and 4.5:1
// against what it is on, every time axis titled with its unit. Drawn at 1920 x 1080 as
// `stickslip report` draws them, from the report's own scenarios and controllers, simulated
// (16 runs of 60 s); its maps' pages from made-up outcomes on the maps' real grids (a map's
// thousands of runs take minutes, and its page lays out the same whatever they find: the
// outcomes put a suppression boundary, diverged cells and the marks in every heatmap).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "map/map_files.hpp"
#include "report/page_check.hpp"
#include "report/page_kit.hpp"
#include "report/pages_detail.hpp"
#include "report/pages.hpp"
#include "report/report_spec.hpp"
#include "report/runs.hpp"
#include "sim/metrics.hpp"

namespace stickslip::report {
namespace {

namespace fs = std::filesystem;

/// A cell's outcome for controller `c`: suppressed above a speed that falls with the controller's
/// index and rises with the second axis (as the real maps do), a few diverged cells at the
/// low-speed edge, and under an uncertain plant a share of stick-slip samples that follows the same.
map::RunOutcome made_up_outcome(const map::MapSpec& spec, std::size_t job) {
    const std::size_t nc = spec.controllers.size(), cell = job / nc, c = job % nc;
    const bool two = spec.axes.size() == 2;
    const std::size_t ny = two ? static_cast<std::size_t>(spec.axes[1].count) : 1;
    const double fx = static_cast<double>(cell / ny) / std::max(1, spec.axes[0].count - 1);
    const double fy = two ? static_cast<double>(cell % ny) / std::max(1, spec.axes[1].count - 1) : 0.0;
    const double edge = 0.55 - 0.1 * static_cast<double>(c) + 0.3 * fy;  // suppressed right of it
    map::RunOutcome r;
    if (fx == 0.0 && cell % 7 == 3) {
        r.diverged_at_s = 12.5;
        r.error = "diverged";
        return r;
    }
    Metrics m;
    m.ssi = std::pow(10.0, 0.3 - 5.0 * (fx - edge + 0.3));
    m.suppressed = m.ssi < kSuppressedSsi;
    r.metrics = m;
    if (spec.uncertainty) {
        map::EnsembleCounts e;
        e.samples = spec.uncertainty->samples;
        e.stick_slip = static_cast<int>(std::lround(e.samples * std::clamp(0.5 - 3.0 * (fx - edge), 0.0, 1.0)));
        r.ensemble = e;
    }
    return r;
}

struct PaperPages {
    ReportSpec spec;
    std::vector<ScenarioRuns> runs;
    std::vector<MapRuns> maps;
    ReportContext ctx;
    std::vector<PagePlan> pages;
};

const PaperPages& paper() {
    static const PaperPages* f = [] {
        auto* x = new PaperPages;
        x->spec = load_report(fs::path(STICKSLIP_SOURCE_DIR) / "reports" / "paper.json");
        x->runs = simulate_report(x->spec);
        for (const MapEntry& m : x->spec.maps) {
            MapRuns mr{&m, {}};
            const std::size_t jobs = m.spec.cell_count() * m.spec.controllers.size();
            for (std::size_t j = 0; j < jobs; ++j) mr.runs.push_back(made_up_outcome(m.spec, j));
            x->maps.push_back(std::move(mr));
        }
        x->ctx = ReportContext{&x->spec, &x->runs, {}, &x->maps};
        x->ctx.envelopes = envelope_inputs(x->maps);
        x->ctx.claims = compute_claims(x->runs, x->ctx.envelopes);
        x->pages = plan_pages(x->ctx);
        return x;
    }();
    return *f;
}

/// The problems of page `i` drawn at `width` (16:9), one "FILE: problem" each.
std::vector<std::string> problems_of(const PaperPages& f, std::size_t i, float width,
                                     void (*plant)(render::Canvas&) = nullptr) {
    render::Canvas canvas(width, width * 9 / 16);
    draw_page(canvas, f.ctx, f.pages, i);
    if (plant) plant(canvas);
    std::vector<std::string> out;
    for (const std::string& p : page_layout_problems(canvas.list(), canvas.width(), canvas.height()))
        out.push_back(f.pages[i].file + ": " + p);
    return out;
}

TEST(PaperPageRules, EveryPageKeepsThem) {
    const PaperPages& f = paper();
    // Every kind of page the paper report has, maps included: not a test that passes on nothing.
    ASSERT_GE(f.pages.size(), 14u);
    std::size_t maps = 0, texts = 0, plots = 0;
    for (std::size_t i = 0; i < f.pages.size(); ++i) {
        maps += f.pages[i].kind == PageKind::Maps;
        for (const std::string& p : problems_of(f, i, 1920)) ADD_FAILURE() << p;
        render::Canvas canvas(1920, 1080);
        draw_page(canvas, f.ctx, f.pages, i);
        texts += canvas.list().texts.size();
        plots += canvas.list().plots.size();
        EXPECT_FALSE(canvas.list().texts.empty()) << f.pages[i].file;
    }
    EXPECT_EQ(maps, f.spec.maps.size());
    EXPECT_GT(plots, 40u);
    std::printf("checked %zu pages: %zu texts, %zu plots\n", f.pages.size(), texts, plots);
}

// ---- the check finds what it is for: a page with one thing planted ----

std::size_t page_of(const PaperPages& f, PageKind kind) {
    for (std::size_t i = 0; i < f.pages.size(); ++i)
        if (f.pages[i].kind == kind) return i;
    ADD_FAILURE() << "no such page";
    return 0;
}

/// Problems of the first scenario page with a closed loop, after `plant`, that mention `what`.
std::size_t planted(void (*plant)(render::Canvas&), const std::string& what) {
    const PaperPages& f = paper();
    const std::size_t page = page_of(f, PageKind::Scenarios) + 1;  // nominal: open-loop comes first
    std::size_t n = 0;
    for (const std::string& p : problems_of(f, page, 1920, plant)) {
        n += p.find(what) != std::string::npos;
        std::printf("  found: %s\n", p.c_str());
    }
    return n;
}

const render::DrawList::PlotArea& first_plot(const render::Canvas& c) { return c.list().plots.at(0); }

TEST(PaperPageRules, APlantedOverlapIsFound) {
    EXPECT_GE(planted(
                  [](render::Canvas& c) {  // on the page's title
                      const render::DrawList::TextRun t = c.list().texts.front();
                      c.text({t.bounds.x + 10, t.bounds.bottom() - 12}, "planted", text_style(c, 22));
                  },
                  "overlaps"),
              1u);
}

TEST(PaperPageRules, APlantedTextOnTheDataIsFound) {
    const auto plant = [](render::Canvas& c) {
        const Rect a = first_plot(c).area;
        c.text({a.x + a.w / 2, a.y + a.h / 2}, "planted", text_style(c, 22));
    };
    EXPECT_EQ(planted(plant, "lies on the data area of plot 1"), 1u);
    // Declared the plot's own label it may stay, but not across the data area's edge.
    EXPECT_EQ(planted(
                  [](render::Canvas& c) {
                      const Rect a = first_plot(c).area;
                      TextStyle s = text_style(c, 22);
                      s.in_plot = true;
                      c.text({a.x + a.w / 2, a.y + a.h / 2}, "planted", s);
                  },
                  "planted"),
              0u);
    EXPECT_EQ(planted(
                  [](render::Canvas& c) {
                      const Rect a = first_plot(c).area;
                      TextStyle s = text_style(c, 22);
                      s.in_plot = true;
                      s.halign = HAlign::Center;
                      c.text({a.x + a.w / 2, a.bottom() + 4}, "planted", s);
                  },
                  "crosses the edge of the data area of plot 1"),
              1u);
}

// A card's note too long for its card (as the summary's and the observer's were).
TEST(PaperPageRules, APlantedTextRunningPastItsCardIsFound) {
    EXPECT_EQ(planted(
                  [](render::Canvas& c) {
                      draw_card(c, {600, 900, 300, 100}, "Planted card", "a note far too long for the card it is in");
                  },
                  "runs past the edge of what it is drawn on"),
              1u);
}

TEST(PaperPageRules, APlantedSmallOrPaleTextIsFound) {
    EXPECT_EQ(planted(
                  [](render::Canvas& c) {  // 16 px: 6.5 pt printed on a landscape A4 page
                      TextStyle small = text_style(c, 17, theme::text);  // text_style keeps to the floor
                      small.size = 16;
                      c.text({900, 1040}, "planted", small);
                  },
                  "'planted' 16.0 px at 1080 lines"),
              1u);
    EXPECT_EQ(planted(
                  [](render::Canvas& c) {  // theme::muted on the page's grey: 3.2:1
                      c.text({900, 1040}, "planted", text_style(c, 18, theme::muted));
                  },
                  "'planted' contrast"),
              1u);
}

TEST(PaperPageRules, ATimeAxisWithoutItsUnitIsFound) {
    EXPECT_EQ(planted(
                  [](render::Canvas& c) {  // the speed plot's time axis, without the row of its title
                      render::DrawList::PlotArea a = first_plot(c);
                      ASSERT_EQ(a.x_unit, "s");
                      a.frame = a.area;
                      c.record_plot(a);
                  },
                  "time axis is not titled with its unit"),
              1u);
}

}  // namespace
}  // namespace stickslip::report
