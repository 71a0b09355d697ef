// Lesson frames (goldens of a card, a caption, a callout and the compare view) and the
// `stickslip lesson` command: chapters, caption track, WebVTT, frame count, same bytes, bad input.
#include <gtest/gtest.h>

#include <regex>

#include "../render/golden_util.hpp"
#include "base/input_error.hpp"
#include "../report/report_test_util.hpp"
#include "lesson/lesson_draw.hpp"
#include "lesson/lesson_sources.hpp"
#include "lesson/lesson_spec.hpp"
#include "lesson/lesson_video.hpp"
#include "lesson/rig_card.hpp"
#include "lesson/timeline.hpp"
#include "render/frame_renderer.hpp"
#include "report/lesson_pages.hpp"
#include "video/mp4_reader.hpp"

namespace stickslip::lesson {
namespace {

namespace fs = std::filesystem;

const fs::path kLesson = test::fixtures() / "small" / "lesson" / "lesson.json";

struct Prepared {
    Lesson lesson = load_lesson(kLesson);
    LessonSources sources{lesson, {}};
    LessonPlan plan = plan_lesson(lesson, sources.shots().views, 10);
    Prepared(int w, int h) { sources.draw_pages(lesson, w, h, report::LessonPages{}, {}); }
};

render::Image frame_at(const Prepared& p, render::FrameRenderer& r, std::size_t shot, std::size_t j) {
    EXPECT_LT(j, p.plan.shots[shot].frames()) << "frame " << j << " is not in shot " << shot;
    return lesson_frame(p.lesson, p.plan, p.sources.shots(), r, p.plan.shots[shot].first_frame + j);
}

TEST(LessonGolden, Frames) {
    const Prepared p(640, 360);
    render::FrameRenderer r(640, 360);
    test::expect_golden("lesson_card", frame_at(p, r, 0, 10));      // the card with its caption
    test::expect_golden("lesson_caption", frame_at(p, r, 1, 6));    // a clip under a caption, the bit called out
    test::expect_golden("lesson_callout", frame_at(p, r, 2, 15));   // the compare view, a plot line called out
    test::expect_golden("lesson_page", frame_at(p, r, 3, 19));      // the map page zoomed in
    test::expect_golden("lesson_still", frame_at(p, r, 4, 10));     // a card with a frame still beside it
    test::expect_golden("lesson_report_page", frame_at(p, r, 5, 10));  // a report's page
}

TEST(LessonGolden, CardStillIsTheRigAtItsAnchorDrawnForTheCard) {
    const Prepared p(640, 360);
    const PlannedShot& still = p.plan.shots[4];
    const render::View& view = *p.sources.shots().views[4];
    // The PID run's first sample at or above the reference.
    const RunResult& pid = *view.runs.front();
    std::size_t k = 0;
    while (pid.trace.omega_b[k] < view.scenario->drive.omega_ref) ++k;
    EXPECT_NEAR(still.still_s, pid.trace.t_s[k], 1e-9);
    // The card draws the rig at that instant on its mat, with its parts named at a size read
    // at 720 lines (not the video's dashboard shrunk: its labels were 5 px high).
    render::Canvas c(1280, 720);
    const render::Rect mat = card_picture_area(c);
    draw_rig_picture(c, mat, view, render::plan_frame(c, view), still.still_s);
    ASSERT_EQ(c.list().scenes.size(), 1u);
    EXPECT_NEAR(c.list().scenes[0].state.time_s, pid.trace.t_s[k], 1e-9);
    EXPECT_TRUE(mat.contains(c.list().scenes[0].viewport));
    ASSERT_GE(c.list().texts.size(), 9u);
    for (const auto& t : c.list().texts) {
        EXPECT_GE(t.bounds.h, render::kMinTextPx * 1.1f) << t.text;
        EXPECT_TRUE(mat.contains(t.bounds)) << t.text;
    }
}

TEST(LessonGolden, CrossFadeBlendsTheShotBefore) {
    const Prepared p(320, 180);
    render::FrameRenderer r(320, 180);
    ASSERT_GT(p.plan.fade_frames, 0);
    const render::Image last = frame_at(p, r, 0, p.plan.shots[0].frames() - 1);
    const render::Image after = frame_at(p, r, 1, std::size_t(p.plan.fade_frames));  // past the fade
    const render::Image mid = frame_at(p, r, 1, 0);
    // The first frame of a shot lies between the shot before's last frame and its own.
    std::size_t between = 0, differ = 0;
    for (std::size_t i = 0; i < mid.rgb.size(); ++i) {
        const int lo = std::min(last.rgb[i], after.rgb[i]), hi = std::max(last.rgb[i], after.rgb[i]);
        if (hi - lo > 40) {
            ++differ;
            if (mid.rgb[i] > lo + 5 && mid.rgb[i] < hi - 5) ++between;
        }
    }
    ASSERT_GT(differ, 1000u);
    EXPECT_GT(between, differ * 9 / 10);
}

struct Probe {
    std::string json;
    int exit_code;
};

Probe ffprobe(const fs::path& file, const std::string& what) {
    const fs::path out = file.parent_path() / "probe.json";
    const int rc = std::system(("ffprobe -v error " + what + " -of json '" + file.string() + "' > '" + out.string() + "'").c_str());
    return {test::read_text(out), rc};
}

TEST(LessonCommand, ChaptersCaptionsAndPoster) {
    REQUIRE_CLI();
    const fs::path dir = test::scratch("lesson-cli");
    const fs::path mp4 = dir / "t.mp4";
    const auto r = test::run_cli({"lesson", kLesson.string(), "--out", mp4.string(), "--size", "320x180", "--fps", "10", "--preset", "ultrafast"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_TRUE(fs::exists(dir / "t.vtt"));
    ASSERT_TRUE(fs::exists(dir / "t.png"));
    // The plan this run followed, to compare with what ffprobe sees.
    const Prepared p(320, 180);
    const Probe chapters = ffprobe(mp4, "-show_chapters");
    ASSERT_EQ(chapters.exit_code, 0);
    const std::regex title("\"title\": \"([^\"]*)\"");
    std::vector<std::string> titles;
    for (auto it = std::sregex_iterator(chapters.json.begin(), chapters.json.end(), title); it != std::sregex_iterator(); ++it)
        titles.push_back((*it)[1]);
    ASSERT_EQ(titles.size(), p.plan.chapters.size()) << chapters.json;
    for (std::size_t i = 0; i < titles.size(); ++i) EXPECT_EQ(titles[i], p.plan.chapters[i].text);
    EXPECT_EQ(titles[0], "A short lesson");
    EXPECT_EQ(titles[1], "Open loop");
    const std::regex start("\"start_time\": \"([0-9.]+)\"");
    std::vector<double> starts;
    for (auto it = std::sregex_iterator(chapters.json.begin(), chapters.json.end(), start); it != std::sregex_iterator(); ++it)
        starts.push_back(std::stod((*it)[1]));
    ASSERT_EQ(starts.size(), p.plan.chapters.size());
    for (std::size_t i = 0; i < starts.size(); ++i) EXPECT_NEAR(starts[i], p.plan.chapters[i].start_s, 1e-3);

    const Probe streams = ffprobe(mp4, "-show_streams -count_frames");
    EXPECT_NE(streams.json.find("\"codec_name\": \"mov_text\""), std::string::npos) << streams.json;
    EXPECT_NE(streams.json.find("\"nb_read_frames\": \"" + std::to_string(p.plan.frame_count) + "\""), std::string::npos)
        << "expected " << p.plan.frame_count << " frames: " << streams.json;

    // The WebVTT parses: a header, then cues with increasing times inside the video.
    const std::string vtt = test::read_text(dir / "t.vtt");
    ASSERT_EQ(vtt.rfind("WEBVTT\n", 0), 0u);
    const std::regex cue(R"((\d\d):(\d\d):(\d\d)\.(\d\d\d) --> (\d\d):(\d\d):(\d\d)\.(\d\d\d)\n(.+)\n)");
    const auto secs = [](const std::smatch& m, int k) {
        return std::stoi(m[k]) * 3600.0 + std::stoi(m[k + 1]) * 60.0 + std::stoi(m[k + 2]) + std::stoi(m[k + 3]) / 1000.0;
    };
    double last_end = 0;
    std::size_t cues = 0;
    for (auto it = std::sregex_iterator(vtt.begin(), vtt.end(), cue); it != std::sregex_iterator(); ++it, ++cues) {
        const std::smatch& m = *it;
        EXPECT_GE(secs(m, 1), last_end);
        EXPECT_GT(secs(m, 5), secs(m, 1));
        EXPECT_LE(secs(m, 5), p.plan.duration_s() + 1e-3);
        last_end = secs(m, 5);
    }
    EXPECT_EQ(cues, p.plan.cues.size());
    EXPECT_GE(cues, 4u);

    // Same bytes on every run.
    const fs::path again = dir / "again.mp4";
    ASSERT_EQ(test::run_cli({"lesson", kLesson.string(), "--out", again.string(), "--size", "320x180", "--fps", "10", "--preset", "ultrafast"}).exit_code, 0);
    EXPECT_EQ(test::read_text(mp4), test::read_text(again));
    EXPECT_EQ(test::read_text(dir / "t.vtt"), test::read_text(dir / "again.vtt"));
    EXPECT_EQ(test::read_text(dir / "t.png"), test::read_text(dir / "again.png"));
}

TEST(LessonCommand, CaptionsBurnedInOrInTheDefaultSubtitleTrackOnly) {
    REQUIRE_CLI();
    const fs::path dir = test::scratch("lesson-burn-in");
    const std::vector<std::string> common = {"--size", "320x180", "--fps", "10", "--preset", "ultrafast"};
    const auto render = [&](const std::string& name, bool burn_in) {
        std::vector<std::string> args = {"lesson", kLesson.string(), "--out", (dir / name).string()};
        args.insert(args.end(), common.begin(), common.end());
        if (!burn_in) args.push_back("--no-burn-in");
        const auto r = test::run_cli(args);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return video::Mp4Reader(dir / name);
    };
    // Burned in: the track is there for players' menus, not shown unasked (it would show twice).
    const video::Mp4Reader burned = render("burned.mp4", true), clean = render("clean.mp4", false);
    EXPECT_EQ(burned.subtitle_streams(), 1);
    EXPECT_FALSE(burned.subtitles_default());
    EXPECT_EQ(clean.subtitle_streams(), 1);
    EXPECT_TRUE(clean.subtitles_default());
    // The card's caption (0.3 to 1.9 s) is in one picture only: frame 10 differs in its band,
    // frame 0 (no caption yet) does not.
    const auto band_diff = [&](int frame) {
        const auto a = burned.frame_rgb(frame), b = clean.frame_rgb(frame);
        long diff = 0;
        for (std::size_t i = std::size_t(320 * 3 * 130); i < a.size(); ++i) diff += std::abs(int(a[i]) - int(b[i]));
        return double(diff) / double(a.size() - std::size_t(320 * 3 * 130));
    };
    const double with_caption = band_diff(10), without = band_diff(0);
    EXPECT_GT(with_caption, 1.0);
    EXPECT_LT(without, 0.2) << with_caption;
    EXPECT_EQ(test::read_text(dir / "burned.vtt"), test::read_text(dir / "clean.vtt"));
}

TEST(LessonCommand, CheckPlansWithoutAVideoAndRefusesAFalseCaption) {
    REQUIRE_CLI();
    const fs::path dir = test::scratch("lesson-check");
    auto r = test::run_cli({"lesson", kLesson.string(), "--check"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("$.shots[0].captions[0]"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("captions, at most"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::is_empty(dir));
    const std::string scenario = (test::fixtures() / "small" / "open-loop.json").string();
    const fs::path lesson = dir / "false.json";
    test::write_text(lesson, R"({"title": "t", "shots": [{"kind": "clip", "scenario": ")" + scenario + R"(", "to": 20,
        "captions": [{"from": {"event": "stick"}, "to": {"event": "slip", "n": 2, "offset_s": -0.1}, "text": "The bit slips", "assert": [{"state": "slip"}]}]}]})");
    r = test::run_cli({"lesson", lesson.string(), "--check"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(lesson.string() + ": $.shots[0].captions[0].assert[0]: the caption says the bit is SLIP from "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("run shows STICK"), std::string::npos) << r.err;
    // The layout too: a label with no room beside its page.
    const fs::path map = fs::path(STICKSLIP_SOURCE_DIR) / "reports" / "lessons" / "maps" / "pid-and-tf-smc-pid.json";
    test::write_text(dir / "no-room.json", R"({"title": "t", "shots": [{"kind": "page", "map": ")" + map.string() + R"(", "duration_s": 4,
        "callouts": [{"from": 1, "to": 4, "cell": {"controller": "pid", "x": 5.5, "y": 100000}, "label": "a label far too long to stand beside the page"}]}]})");
    r = test::run_cli({"lesson", (dir / "no-room.json").string(), "--check"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("$.shots[0].callouts[0].label: no room beside the page"), std::string::npos) << r.err;
    r = test::run_cli({"lesson", kLesson.string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--out is required (or --check"), std::string::npos) << r.err;
}

TEST(LessonCommand, BadInputExitsTwoAndWritesNothing) {
    REQUIRE_CLI();
    const fs::path dir = test::scratch("lesson-bad");
    const fs::path lesson = dir / "bad.json";
    const auto refused = [&](const std::string& text, const std::string& part) {
        test::write_text(lesson, text);
        const auto r = test::run_cli({"lesson", lesson.string(), "--out", (dir / "out.mp4").string()});
        EXPECT_EQ(r.exit_code, 2) << r.err;
        EXPECT_NE(r.err.find("stickslip: error: " + lesson.string() + ": " + part), std::string::npos) << r.err;
        std::size_t files = 0;
        for (const auto& e : fs::directory_iterator(dir)) files += e.path() != lesson;
        EXPECT_EQ(files, 0u) << "something was written for: " << text;
    };
    const std::string scenario = (test::fixtures() / "small" / "open-loop.json").string();
    refused(R"({"title": "t", "shots": [{"kind": "cart"}]})", "$.shots[0].kind: unknown shot kind 'cart'; did you mean 'card'?");
    refused(R"({"title": "t", "shots": [{"kind": "clip", "scenario": ")" + scenario + R"(", "to": 30}]})", "$.shots[0].to:");
    refused(R"({"title": "t", "shots": [{"kind": "clip", "scenario": ")" + scenario + R"(", "controllers": ["pid"]}]})",
            "$.shots[0].controllers[0]: open-loop.json has no controller 'pid'");
    refused(R"({"title": "t", "shots": [{"kind": "clip", "scenario": "missing.json"}]})", "$.shots[0].scenario:");
    refused(R"({"title": "t", "shots": [{"kind": "page", "map": "missing.json", "duration_s": 2}]})", "$.shots[0].map:");
    const std::string report = (test::fixtures() / "small" / "report.json").string();
    refused(R"({"title": "t", "shots": [{"kind": "page", "report": ")" + report + R"(", "page": "sumary", "duration_s": 2}]})",
            "$.shots[0].page: report.json has no page 'sumary'; did you mean 'summary'?");
    refused(R"({"title": "t", "shots": [{"kind": "card", "title": "a", "duration_s": 2, "picture": {"report": "missing.json", "page": "cover"}}]})",
            "$.shots[0].picture.report: ");
    refused(R"({"title": "t", "shots": [{"kind": "card", "title": "a", "duration_s": 2, "picture": {"scenario": ")" + scenario +
                R"(", "at": {"event": "reach_ref"}}}]})",
            "$.shots[0].picture.at: the anchor 'reach_ref' does not occur in the open-loop run");
    const auto r = test::run_cli({"lesson", kLesson.string(), "--out", (dir / "out.webm").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("expected a file name ending in .mp4"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace stickslip::lesson

namespace stickslip::lesson {
namespace {

TEST(LessonPages, AReportPageKeepsTheReportsPageNumber) {
    // paper.json has 14 pages, six of them maps; a lesson showing its low-speed page does not
    // run the maps, and the page still reads "page 4 of 14" (it read "page 4 of 8").
    const Lesson lesson = parse_lesson(R"({"title": "t", "shots": [{"kind": "page", "report": "paper.json", "page": "low-speed", "duration_s": 2}]})",
                                       fs::path(STICKSLIP_SOURCE_DIR) / "reports" / "lesson.json");
    render::Canvas c(1280, 720);
    report::LessonPages{}(c, lesson, lesson.shots[0].page, {});
    std::vector<std::string> numbers;
    for (const auto& t : c.list().texts)
        if (t.text.starts_with("page ")) numbers.push_back(t.text);
    EXPECT_EQ(numbers, std::vector<std::string>{"page 4 of 14"});
    bool footer = false;
    for (const auto& t : c.list().texts) footer |= t.text.find("pages/04-low-speed.png") != std::string::npos;
    EXPECT_TRUE(footer);
}

}  // namespace
}  // namespace stickslip::lesson

namespace stickslip::lesson {
namespace {

std::string region_refusal(const std::string& region) {
    try {
        Lesson l = parse_lesson(R"({"title": "t", "shots": [{"kind": "page", "map": "map.json", "duration_s": 4,
                                     "zoom": {"region": )" + region + R"(, "from_s": 1, "to_s": 3}}]})",
                                kLesson);
        LessonSources sources(l, {});
        sources.draw_pages(l, 640, 360, report::LessonPages{}, {});
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(LessonPages, AZoomRegionMayNotCutThroughText) {
    // The whole left half of the map page holds its texts whole; a region whose left edge
    // runs through the y tick labels is refused, the text named.
    EXPECT_EQ(region_refusal("[0.0, 0.0, 0.5, 1.0]"), "");
    const std::string m = region_refusal("[0.04, 0.1, 0.5, 0.95]");
    EXPECT_NE(m.find("lesson.json: $.shots[0].zoom.region: cuts through the text '"), std::string::npos) << m;
}

}  // namespace
}  // namespace stickslip::lesson
