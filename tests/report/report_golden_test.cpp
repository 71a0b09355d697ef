// Report pages against golden images: each page drawn at 1920 x 1080 from the fixture report
// (the paper's scenarios with frozen gains), reduced 4x to 480 x 270 and compared with
// tests/golden/report/NN-<slug>.png. Regenerate with
//     STICKSLIP_UPDATE_GOLDEN=1 ctest --test-dir build -R Golden
// Also checks the layout through the canvas's text runs: nothing drawn off the page and no
// two strings overlapping.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "render/frame_renderer.hpp"
#include "render/image.hpp"
#include "report/pages.hpp"
#include "report/report_spec.hpp"
#include "report/runs.hpp"
#include "report_test_util.hpp"

namespace stickslip::report {
namespace {

struct Fixture {
    ReportSpec spec;
    std::vector<ScenarioRuns> runs;
    ReportContext ctx;
    std::vector<PagePlan> pages;
};

const Fixture& fixture() {
    static const Fixture* f = [] {
        auto* x = new Fixture;
        x->spec = load_report(test::fixtures() / "golden" / "report.json");
        x->runs = simulate_report(x->spec);
        x->ctx = ReportContext{&x->spec, &x->runs, compute_claims(x->runs), {}};
        x->pages = plan_pages(x->ctx);
        return x;
    }();
    return *f;
}

// The fixture with `n` compared controllers (the paper's four, then again from PID: only the
// page layout is under test, and the registry has four closed-loop laws). Kept for the process.
const Fixture& many_controllers(std::size_t n) {
    static std::map<std::size_t, Fixture> made;  // map nodes do not move: the pointers into them hold
    auto [it, fresh] = made.try_emplace(n);
    if (!fresh) return it->second;
    Fixture* x = &it->second;
    const Fixture& four = fixture();
    x->spec = four.spec;
    x->runs = four.runs;
    for (std::size_t c = 0; c + 4 < n; ++c) x->spec.controllers.push_back(four.spec.controllers[c]);
    for (std::size_t i = 0; i < x->runs.size(); ++i) {
        ScenarioRuns& r = x->runs[i];
        r.entry = &x->spec.scenarios[static_cast<std::size_t>(r.entry - four.spec.scenarios.data())];
        if (r.scenario().drive.open_loop) continue;
        for (std::size_t c = 0; c + 4 < n; ++c) {
            r.specs.push_back(r.specs[c]);
            r.runs.push_back(r.runs[c]);
        }
    }
    x->ctx = ReportContext{&x->spec, &x->runs, compute_claims(x->runs), {}};
    x->pages = plan_pages(x->ctx);
    return *x;
}

render::FrameRenderer& renderer() {
    static render::FrameRenderer r(1920, 1080);
    return r;
}

class ReportPagesGolden : public ::testing::TestWithParam<std::size_t> {};

TEST_P(ReportPagesGolden, MatchesBaseline) {
    const Fixture& f = fixture();
    const std::size_t i = GetParam();
    ASSERT_LT(i, f.pages.size());
    render::Canvas canvas(1920, 1080);
    draw_page(canvas, f.ctx, f.pages, i);
    const render::Image page = renderer().render(canvas);
    const render::Image small = render::downsample(page, 4);
    std::string name = f.pages[i].file.substr(6);  // "pages/01-cover.png" -> "01-cover"
    name = name.substr(0, name.size() - 4);
    const render::GoldenOutcome outcome = render::check_golden(name, small, test::report_golden_options());
    EXPECT_TRUE(outcome.passed) << outcome.message;
    std::printf("[golden] %s\n", outcome.message.c_str());
}

std::string page_test_name(const ::testing::TestParamInfo<std::size_t>& info) {
    static const char* const names[] = {"Cover", "OpenLoop", "Nominal", "LowSpeed", "HighWob", "Summary", "Claims", "Observer"};
    return names[info.param];
}

INSTANTIATE_TEST_SUITE_P(Pages, ReportPagesGolden, ::testing::Range<std::size_t>(0, 8), page_test_name);

TEST(ReportPagesLayout, PlanNamesPagesInOrder) {
    const Fixture& f = fixture();
    ASSERT_EQ(f.pages.size(), 8u);
    EXPECT_EQ(f.pages[0].file, "pages/01-cover.png");
    EXPECT_EQ(f.pages[1].file, "pages/02-open-loop.png");
    EXPECT_EQ(f.pages[4].file, "pages/05-high-wob.png");
    EXPECT_EQ(f.pages[7].file, "pages/08-observer.png");
}

void expect_clean_pages(const Fixture& f) {
    for (std::size_t i = 0; i < f.pages.size(); ++i) {
        for (const float width : {1920.0f, 960.0f}) {
            render::Canvas canvas(width, width * 9 / 16);
            draw_page(canvas, f.ctx, f.pages, i);
            const auto& texts = canvas.list().texts;
            for (std::size_t a = 0; a < texts.size(); ++a) {
                const render::Rect& r = texts[a].bounds;
                EXPECT_TRUE(canvas.bounds().contains(r)) << f.pages[i].file << " @" << width << ": '" << texts[a].text << "' off the page";
                for (std::size_t b = a + 1; b < texts.size(); ++b) {
                    // Shrunk by a pixel: touching boxes (ascent/descent) are fine.
                    const render::Rect x = r.inset(1), y = texts[b].bounds.inset(1);
                    EXPECT_FALSE(x.intersects(y)) << f.pages[i].file << " @" << width << ": '" << texts[a].text << "' overlaps '"
                                                  << texts[b].text << "'";
                }
            }
        }
    }
}

TEST(ReportPagesLayout, TextStaysOnThePageAndDoesNotOverlap) { expect_clean_pages(fixture()); }

// The renderer that drew a report goes in its cover's footer (the golden pages leave it out),
// and a long name still fits beside the right-hand note.
TEST(ReportPagesLayout, CoverFooterNamesTheRenderer) {
    Fixture f = fixture();  // a copy; its context points into the original, which lives on
    for (const std::string renderer : {std::string("llvmpipe (LLVM 15.0.6, 256 bits)"),
                                       std::string("NVIDIA GeForce RTX 4090 Laptop GPU/PCIe/SSE2")}) {
        f.ctx.gl.renderer = renderer;
        f.pages.resize(1);
        ASSERT_EQ(f.pages[0].kind, PageKind::Cover);
        expect_clean_pages(f);
        render::Canvas canvas(1920, 1080);
        draw_page(canvas, f.ctx, f.pages, 0);
        bool found = false;
        for (const auto& t : canvas.list().texts) found = found || t.text.ends_with("drawn by " + renderer);
        EXPECT_TRUE(found) << renderer;
    }
}

// The quad video holds up to eight controllers; every page must too.
TEST(ReportPagesLayout, SevenAndEightControllersFitEveryPage) {
    for (std::size_t n : {7u, 8u}) {
        const Fixture& f = many_controllers(n);
        ASSERT_EQ(f.spec.controllers.size(), n);
        ASSERT_EQ(f.runs[1].runs.size(), n);  // nominal
        expect_clean_pages(f);
    }
}

}  // namespace
}  // namespace stickslip::report
