// The wave view: the front a break-away sends up a string, measured off the trace, against the
// model's L/c; the view's refusals; what it draws (no text under 18 px, clear of the caption
// band) and the page shots drawn at the size they are shown.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base/input_error.hpp"
#include "io/scenario_json.hpp"
#include "lesson/events.hpp"
#include "lesson/lesson_sources.hpp"
#include "lesson/lesson_spec.hpp"
#include "lesson/page_zoom.hpp"
#include "lesson/wave_front.hpp"
#include "lesson/wave_view.hpp"
#include "plants/string/drill_string.hpp"
#include "plants/string/string_plant.hpp"
#include "sim/controller_spec.hpp"
#include "sim/simulate.hpp"

namespace stickslip::lesson {
namespace {

namespace fs = std::filesystem;
const fs::path kWaveScenarios = fs::path(STICKSLIP_SOURCE_DIR) / "scenarios";

std::string test_text(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

struct StringRun {
    Scenario scenario;
    RunResult run;
    render::View view;
    explicit StringRun(const fs::path& file) : scenario(load_scenario(kWaveScenarios / file)) {
        SimulateOptions o;
        o.output_rate_hz = scenario.steps_per_second;  // as a lesson runs it
        run = simulate(scenario, scenario.controllers.front(), o);
        view.scenario = &scenario;
        view.runs = {&run};
    }
};

struct Transit {
    double ratio;  ///< bit element to top element over L/c
    double speed;  ///< up the lower two-thirds over c
};

/// The front of every break-away of the run's limit cycle (from the third on: the first two
/// start from rest).
std::vector<Transit> transits(const StringRun& r, double window_s) {
    std::vector<Transit> out;
    const std::vector<double> slips = event_times(Event::Slip, r.scenario, r.run.trace);
    for (std::size_t n = 2; n < slips.size(); ++n) {
        const WaveFront f = measure_wave_front(r.scenario, r.run.trace, slips[n], window_s);
        EXPECT_TRUE(f.reached_top()) << "slip " << n + 1;
        if (!f.reached_top()) continue;
        for (std::size_t e = 0; e + 1 < f.arrival_s.size(); ++e) EXPECT_LE(f.arrival_s[e + 1], f.arrival_s[e]) << "element " << e + 1;
        out.push_back({f.transit_s() / f.expected_s(), f.front_speed_m_s() / f.speed_m_s});
    }
    return out;
}

TEST(WaveFront, TheBreakAwaysFrontClimbsAtTheWaveSpeed) {
    // The 20-element open-loop string: c = sqrt(G/rho) = 3178 m/s, L = 1991.5 m, L/c = 0.627 s.
    // On every break-away of the limit cycle the front climbs the lower two-thirds of the
    // string at c within 10 %, and reaches the top element (0.95 L above the bit element) in
    // 0.8 +- 0.1 L/c: the top drive's end departs from its trend early (docs/lessons.md).
    const StringRun r("string-open-loop.json");
    const WaveFront f = measure_wave_front(r.scenario, r.run.trace, event_times(Event::Slip, r.scenario, r.run.trace)[2], 2.0);
    EXPECT_NEAR(f.length_m, 1991.5, 1e-6);
    EXPECT_NEAR(f.speed_m_s, std::sqrt(79.3e9 / 7850.0), 1e-9);
    EXPECT_NEAR(f.expected_s(), 0.6266, 1e-4);
    const std::vector<Transit> all = transits(r, 2.0);
    ASSERT_GE(all.size(), 5u);
    for (const Transit& t : all) {
        EXPECT_NEAR(t.speed, 1.0, 0.1);
        EXPECT_NEAR(t.ratio, 0.8, 0.1);
    }
}

TEST(WaveFront, ALongerStringTakesLonger) {
    // The same rig with 3000 m of pipe in 30 elements: the front climbs at c within 10 % (it is
    // the string's wave, not the plot's), and takes longer to reach the top.
    nlohmann::json j = nlohmann::json::parse(test_text(kWaveScenarios / "string-open-loop.json"));
    j["plant"]["sections"][0]["length_m"] = 3000;
    j["plant"]["elements"] = 30;
    const fs::path file = fs::path(STICKSLIP_BINARY_DIR) / "wave-3000m.json";
    std::ofstream(file) << j.dump();
    const StringRun r(file);
    const std::vector<Transit> all = transits(r, 3.0);
    ASSERT_GE(all.size(), 3u);
    for (const Transit& t : all) {
        EXPECT_NEAR(t.speed, 1.0, 0.1);
        EXPECT_GT(t.ratio * 3000, 0.9 * 1991.5);
    }
}

Lesson wave_lesson(const std::string& clip, const std::string& view = R"("view": "wave", )") {
    return parse_lesson(R"({"title": "t", "shots": [{"kind": "clip", )" + view + clip + "}]}", kWaveScenarios / "lesson.json");
}

std::string wave_refusal(const std::string& clip) {
    try {
        Lesson l = wave_lesson(clip);
        LessonSources sources(l, {});
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(WaveView, NeedsOneStringRunWithABreakAwayInAFewSeconds) {
    EXPECT_NE(wave_refusal(R"("scenario": "open-loop.json", "from": 1, "to": 4)").find("$.shots[0].view: the wave view needs a string plant"),
              std::string::npos);
    EXPECT_NE(wave_refusal(R"("scenario": "string-open-loop.json", "from": 0, "to": 30)").find("at most 10 s"), std::string::npos);
    EXPECT_NE(wave_refusal(R"("scenario": "string-open-loop.json", "from": 0, "to": 0.5)").find("needs a break-away (a slip event) between 0 s and 0.5 s"),
              std::string::npos);
    EXPECT_NE(wave_refusal(R"("scenario": "string-open-loop.json", "from": {"event": "slip", "n": 2, "offset_s": -0.2}, "to": {"event": "slip", "n": 2, "offset_s": 0.3})")
                  .find("has not reached the top by"),
              std::string::npos);
    EXPECT_NE(wave_refusal(R"("scenario": "string-open-loop.json", "from": {"event": "slip", "n": 2, "offset_s": -0.2}, "to": {"event": "slip", "n": 2, "offset_s": 1.5},
                         "callouts": [{"from": 0, "to": 1, "part": "bit", "label": "x"}])")
                  .find("$.shots[0].callouts: the wave view marks the front itself"),
              std::string::npos);
    try {
        wave_lesson(R"("scenario": "string-open-loop.json", "view": "wav")", "");
        ADD_FAILURE() << "a typo in the view was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown view 'wav'; did you mean 'wave'?"), std::string::npos) << e.what();
    }
    EXPECT_EQ(wave_refusal(R"("scenario": "string-open-loop.json", "from": {"event": "slip", "n": 2, "offset_s": -0.2}, "to": {"event": "slip", "n": 2, "offset_s": 1.5})"),
              "");
}

TEST(WaveView, TextIsLargeAndClearOfTheCaptionBand) {
    const StringRun r("string-open-loop.json");
    const double slip = event_times(Event::Slip, r.scenario, r.run.trace)[1];
    render::Canvas c(1280, 720);
    const WavePlan plan = plan_wave(c, r.view, slip - 0.2, slip + 1.5, measure_wave_front(r.scenario, r.run.trace, slip, 1.7));
    // The plot spans the window only: the transit is a good part of its width, not a sliver.
    const float transit_px = plan.plot->to_px_x(slip + plan.front.expected_s()) - plan.plot->to_px_x(slip);
    EXPECT_GT(transit_px / plan.plot->area().w, 0.3f);
    for (double t : {slip - 0.1, slip + 0.3, slip + 1.4}) {
        c.clear();
        draw_wave(c, r.view, plan, t, 0.1);
        ASSERT_GE(c.list().texts.size(), 10u);
        for (const auto& text : c.list().texts) {
            EXPECT_GE(text.bounds.h, kWaveMinTextPx * 1.1f) << text.text;
            EXPECT_TRUE(c.bounds().contains(text.bounds)) << text.text;
            EXPECT_LE(text.bounds.bottom(), 575.0f) << text.text << ": in the caption band";
        }
    }
}

TEST(PageZoom, LevelsAreFewAndTheRestIsDrawnOneToOne) {
    Shot shot;
    shot.kind = Shot::Kind::Page;
    shot.zoom = Zoom{0.3, 0.6, 1.9, 4, 9, {}};
    const std::vector<double> levels = zoom_levels(shot, 1280, 720, 0);
    ASSERT_EQ(levels.size(), 2u);
    EXPECT_EQ(levels.back(), 1.9);
    // At rest, before and after the move, the page is drawn at its level exactly.
    EXPECT_EQ(page_zoom(shot, 2, 1280, 720, 0).scale, 1.0);
    EXPECT_EQ(levels[nearest_level(levels, page_zoom(shot, 2, 1280, 720, 0).scale)], 1.0);
    EXPECT_EQ(page_zoom(shot, 12, 1280, 720, 0).scale, 1.9);
    EXPECT_EQ(levels[nearest_level(levels, page_zoom(shot, 12, 1280, 720, 0).scale)], 1.9);
    // A deeper zoom is laid out at kMaxLayout and scaled from there.
    shot.zoom->scale = 6;
    EXPECT_EQ(zoom_levels(shot, 1280, 720, 0), (std::vector<double>{1.0, kMaxLayout}));
    // A region ends whole above the caption band, centred in what is left of the frame.
    shot.zoom = Zoom{0.3, 0.4, 1, 4, 9, {0.1, 0.2, 0.5, 0.6}};
    const PageZoom end = page_zoom(shot, 12, 1280, 720, 150);
    EXPECT_NEAR(end.scale, 0.96 * 570.0 / (0.4 * 720), 0.5 / 1280);
    EXPECT_EQ(end.scale * 1280, std::round(end.scale * 1280));  // a whole number of pixels wide: 1:1
    EXPECT_NEAR(0.1 * 1280 * end.scale + end.dx + 0.5 * 0.4 * 1280 * end.scale, 640.0, 1e-6);
    EXPECT_NEAR(0.2 * 720 * end.scale + end.dy + 0.5 * 0.4 * 720 * end.scale, 285.0, 1e-6);
    // At rest with captions the whole page stands above the band (84 px), centred across.
    for (const double t : {0.0, 4.0}) {
        const PageZoom rest = page_zoom(shot, t, 1280, 720, 84);
        EXPECT_EQ(rest.scale * 1280, std::round(rest.scale * 1280)) << t;
        EXPECT_LE(rest.dy + std::round(rest.scale * 720), 636.0) << t;  // the page is laid out that tall
        EXPECT_GT(rest.dy + rest.scale * 720, 634.0) << t;
        EXPECT_NEAR(rest.dx + rest.scale * 1280 / 2, 640.0, 0.5) << t;
    }
    EXPECT_EQ(zoom_levels(shot, 1280, 720, 84).front(), page_zoom(shot, 0, 1280, 720, 84).scale);
}

}  // namespace
}  // namespace stickslip::lesson

namespace stickslip::lesson {
namespace {

TEST(PageZoom, ARegionGivesTheCentreAndTheScale) {
    const auto page = [](const std::string& zoom) {
        return parse_lesson(R"({"title": "t", "shots": [{"kind": "page", "map": "m.json", "duration_s": 4, "zoom": )" + zoom + "}]}",
                            kWaveScenarios / "lesson.json");
    };
    const Lesson l = page(R"({"region": [0.1, 0.2, 0.5, 0.6], "from_s": 1, "to_s": 3})");
    const Zoom& z = *l.shots[0].zoom;
    EXPECT_DOUBLE_EQ(z.center_x, 0.3);
    EXPECT_DOUBLE_EQ(z.center_y, 0.4);
    EXPECT_DOUBLE_EQ(z.scale, 0.96 / 0.4);  // the region whole, with a 4 % margin
    for (const auto& [zoom, message] :
         {std::pair{R"({"region": [0.1, 0.2, 0.5, 0.6], "scale": 2})", "$.shots[0].zoom.scale: comes from the region"},
          std::pair{R"({"region": [0.5, 0.2, 0.1, 0.6]})", "$.shots[0].zoom.region: must have x1 > x0 and y1 > y0"},
          std::pair{R"({"region": [0.1, 0.2, 0.11, 0.21]})", "is too small: it would be magnified more than 8x"}}) {
        try {
            page(zoom);
            ADD_FAILURE() << zoom << " was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace stickslip::lesson
