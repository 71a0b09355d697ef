// Lesson files, event anchors and the frame plan: no GL.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base/input_error.hpp"
#include "io/scenario_json.hpp"
#include "lesson/events.hpp"
#include "lesson/lesson_draw.hpp"
#include "lesson/lesson_sources.hpp"
#include "lesson/lesson_spec.hpp"
#include "lesson/lesson_video.hpp"
#include "lesson/timeline.hpp"
#include "lesson/webvtt.hpp"
#include "render/frame.hpp"
#include "sim/controller_registry.hpp"
#include "sim/controller_spec.hpp"
#include "sim/simulate.hpp"
#include "shipped_lessons.hpp"

namespace stickslip::lesson {
namespace {

namespace fs = std::filesystem;

const fs::path kScenarios = fs::path(STICKSLIP_SOURCE_DIR) / "scenarios";

/// A scenario's runs at the step rate, as `lesson` makes them, and their view.
struct Clip {
    Scenario scenario;
    std::vector<RunResult> runs;
    render::View view;
    explicit Clip(const std::string& file, std::vector<std::string> names = {}, double pid_kp_factor = 1.0) {
        scenario = load_scenario(kScenarios / file);
        SimulateOptions o;
        o.output_rate_hz = scenario.steps_per_second;
        for (ControllerSpec c : scenario.controllers) {
            if (!names.empty() && std::find(names.begin(), names.end(), controller_name(c.kind)) == names.end()) continue;
            if (c.has_gain("K_p")) c.set_gain("K_p", c.gain("K_p") * pid_kp_factor);
            runs.push_back(simulate(scenario, c, o));
        }
        view.scenario = &scenario;
        view.layout = runs.size() == 1 ? render::Layout::Single : render::Layout::Compare;
        for (const RunResult& r : runs) view.runs.push_back(&r);
    }
};

Lesson parse(const std::string& shots) {
    return parse_lesson("{\"title\": \"t\", \"shots\": [" + shots + "]}", kScenarios / "lesson.json");
}

/// The message of the InputError that planning (or parsing) `shots` throws, or "".
std::string refusal(const std::string& shots, const Clip* clip = nullptr) {
    try {
        const Lesson l = parse(shots);
        std::vector<const render::View*> views(l.shots.size(), clip ? &clip->view : nullptr);
        plan_lesson(l, views, 25);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(LessonEvents, SyntheticTraceGivesItsKnownTimes) {
    Trace t;
    t.rate_hz = 100;
    for (int i = 0; i < 600; ++i) {
        t.t_s.push_back(i / 100.0);
        const bool stuck = i < 100 || (i >= 300 && i < 350);  // slips at 1.0 and 3.5 s, sticks at 3.0 s
        t.stuck.push_back(stuck);
        t.omega_ref.push_back(5.0);
        t.omega_b.push_back(stuck ? 0.0 : (i == 200 ? 9.0 : 4.0 + (i > 400 ? 1.5 : 0.0)));
    }
    Scenario s;
    EXPECT_EQ(event_times(Event::Slip, s, t), (std::vector<double>{1.0, 3.5}));
    EXPECT_EQ(event_times(Event::Stick, s, t), (std::vector<double>{3.0}));
    EXPECT_EQ(event_times(Event::PeakBitSpeed, s, t), (std::vector<double>{2.0}));
    EXPECT_EQ(event_times(Event::ReachRef, s, t), (std::vector<double>{2.0}));  // 9 >= 5 first at sample 200
    EXPECT_TRUE(event_times(Event::TagBottom, s, t).empty());
    Anchor a;
    a.event = Event::Slip;
    a.n = 2;
    a.offset_s = -0.25;
    EXPECT_DOUBLE_EQ(*resolve(a, s, t), 3.25);
    a.n = 3;
    EXPECT_FALSE(resolve(a, s, t));
}

TEST(LessonEvents, OpenLoopAnchorsAreTheRunsStickTransitions) {
    const Clip clip("open-loop.json");
    const Trace& t = clip.runs[0].trace;
    std::vector<double> slips;
    for (std::size_t i = 1; i < t.size(); ++i)
        if (bit_stuck(t.omega_b[i - 1], clip.scenario.plant.D_v) && !bit_stuck(t.omega_b[i], clip.scenario.plant.D_v))
            slips.push_back(t.t_s[i]);
    ASSERT_GE(slips.size(), 3u);
    const Lesson l = parse(R"({"kind": "clip", "scenario": "open-loop.json",
        "captions": [{"from": {"event": "slip", "n": 2}, "to": {"event": "slip", "n": 3, "offset_s": -0.5}, "text": "x"}]})");
    const LessonPlan p = plan_lesson(l, {&clip.view}, 25);
    ASSERT_EQ(p.cues.size(), 1u);
    // The cue starts on the first frame at or after the second slip (frames every 1/25 s).
    EXPECT_NEAR(p.cues[0].start_s, slips[1], 1.0 / 25 + 1e-9);
    EXPECT_NEAR(p.cues[0].end_s, slips[2] - 0.5, 1.0 / 25 + 1e-9);
    // A tag-bottom anchor on a drilling scenario: its schedule's first rise.
    const Clip drilling("drilling-nominal.json", {"pid"});
    Anchor tag;
    tag.event = Event::TagBottom;
    EXPECT_DOUBLE_EQ(*resolve(tag, drilling.scenario, drilling.runs[0].trace),
                     drilling.scenario.W_ob_schedule.first_rise_from_zero());
}

TEST(LessonPlan, FramesFollowTheShotsSlowMotionAndFreezes) {
    const Clip clip("open-loop.json");
    const Lesson l = parse(R"({"kind": "card", "title": "a", "duration_s": 3},
        {"kind": "clip", "scenario": "open-loop.json", "from": 0, "to": 10,
         "slow": [{"from": 2, "to": 4, "speed": 0.5}],
         "freezes": [{"at": 5, "duration_s": 2, "caption": "held"}]})");
    const LessonPlan p = plan_lesson(l, {nullptr, &clip.view}, 25);
    ASSERT_EQ(p.shots.size(), 2u);
    EXPECT_EQ(p.shots[0].frames(), 75u);
    // 2 s at 1x (50 frames), 2 s at 0.5x (100), 6 s at 1x (150) and the last frame, and 2 s held (50).
    const PlannedShot& c = p.shots[1];
    EXPECT_NEAR(double(c.frames()), 351.0, 1.0);
    std::size_t frozen = 0;
    for (std::size_t j = 0; j < c.frames(); ++j)
        if (c.frozen[j]) {
            ++frozen;
            EXPECT_DOUBLE_EQ(c.times[j], 5.0);
        }
    EXPECT_EQ(frozen, 50u);
    EXPECT_EQ(p.frame_count, p.shots[0].frames() + c.frames());
    EXPECT_DOUBLE_EQ(p.duration_s(), double(p.frame_count) / 25);
    // Chapters tile the video; the freeze caption is a cue of exactly the freeze.
    ASSERT_EQ(p.chapters.size(), 2u);
    EXPECT_EQ(p.chapters[0].start_s, 0.0);
    EXPECT_EQ(p.chapters[0].end_s, p.chapters[1].start_s);
    EXPECT_DOUBLE_EQ(p.chapters[1].end_s, p.duration_s());
    ASSERT_EQ(p.cues.size(), 1u);
    EXPECT_NEAR(p.cues[0].end_s - p.cues[0].start_s, 2.0, 1e-9);
    EXPECT_EQ(p.locate(74), std::make_pair(std::size_t{0}, std::size_t{74}));
    EXPECT_EQ(p.locate(75), std::make_pair(std::size_t{1}, std::size_t{0}));
}

TEST(LessonPlan, CuesAreOrderedAndInsideTheVideo) {
    const Clip clip("open-loop.json");
    const Lesson l = parse(R"({"kind": "card", "title": "a", "duration_s": 4, "captions": [{"from": 0, "to": 1.6, "text": "one"}, {"from": 1.8, "to": 4, "text": "two"}]},
        {"kind": "clip", "scenario": "open-loop.json", "to": 20,
         "captions": [{"from": 0, "to": {"event": "slip", "n": 1}, "text": "three"}, {"from": {"event": "stick", "n": 1}, "to": 20, "text": "four"}]})");
    const LessonPlan p = plan_lesson(l, {nullptr, &clip.view}, 25);
    ASSERT_EQ(p.cues.size(), 4u);
    for (std::size_t i = 0; i < p.cues.size(); ++i) {
        EXPECT_LT(p.cues[i].start_s, p.cues[i].end_s);
        EXPECT_LE(p.cues[i].end_s, p.duration_s() + 1e-9);
        if (i) {
            EXPECT_LE(p.cues[i - 1].end_s, p.cues[i].start_s);
        }
    }
    const std::string vtt = webvtt(p);
    EXPECT_EQ(vtt.rfind("WEBVTT\n", 0), 0u);
    EXPECT_NE(vtt.find("00:00:00.000 --> 00:00:01.640\none"), std::string::npos) << vtt;
}

/// `command`'s standard output (its standard error to the test's), and its exit status.
std::pair<std::string, int> output_of(const std::string& command) {
    FILE* pipe = popen(command.c_str(), "r");
    std::string out;
    char buffer[4096];
    while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
    return {out, pclose(pipe)};
}

TEST(LessonPlan, WebVttCuesHoldWhateverTheCaptionSays) {
    // Captions that would break unescaped cues: markup characters, a blank line followed by
    // a timing line (a cue of its own), "-->" (a timing line's arrow), CR line breaks.
    const std::vector<std::string> captions = {
        "R&D: <b>bold</b> & a < b > c", "first\n\n00:00:05.000 --> 00:00:09.000\ninjected", "x --> y", "one\r\ntwo\r\rthree"};
    std::string shots;
    for (std::size_t i = 0; i < captions.size(); ++i)
        shots += std::string(i ? ", " : "") + R"({"kind": "card", "title": "t", "duration_s": 3, "captions": [{"from": 0, "to": 2.5, "text": )" +
                 nlohmann::json(captions[i]).dump() + "}]}";
    const LessonPlan p = plan_lesson(parse(shots), std::vector<const render::View*>(captions.size(), nullptr), 25);
    ASSERT_EQ(p.cues.size(), captions.size());
    const std::string vtt = webvtt(p);
    // By text: one timing line per cue, every other line free of "-->", no raw markup, and
    // the blank lines are the cues' separators alone.
    std::size_t timing_lines = 0, blank_lines = 0;
    std::istringstream lines(vtt);
    for (std::string line; std::getline(lines, line);) {
        EXPECT_EQ(line.find('\r'), std::string::npos) << vtt;
        if (std::regex_match(line, std::regex(R"(\d\d:\d\d:\d\d\.\d\d\d --> \d\d:\d\d:\d\d\.\d\d\d)"))) {
            ++timing_lines;
            continue;
        }
        blank_lines += line.empty();
        EXPECT_EQ(line.find("-->"), std::string::npos) << line;
        EXPECT_EQ(line.find('<'), std::string::npos) << line;
        EXPECT_EQ(line.find('>'), std::string::npos) << line;
    }
    EXPECT_EQ(timing_lines, captions.size()) << vtt;
    EXPECT_EQ(blank_lines, captions.size()) << vtt;  // one before each cue
    EXPECT_NE(vtt.find("R&amp;D: &lt;b&gt;bold&lt;/b&gt; &amp; a &lt; b &gt; c"), std::string::npos) << vtt;

    // By a WebVTT reader: FFmpeg's demuxer and decoder, written out as SubRip. The same cues
    // come back, each with its caption's text (its line breaks as LF, no empty line).
    if (output_of("command -v ffmpeg").second != 0) GTEST_SKIP() << "no ffmpeg (.ci/deps test installs it)";
    const fs::path file = fs::path(STICKSLIP_BINARY_DIR) / "lesson-webvtt.vtt";
    std::ofstream(file, std::ios::binary) << vtt;
    const auto [srt, status] = output_of("ffmpeg -nostdin -v error -i '" + file.string() + "' -f srt - 2>&1");
    ASSERT_EQ(status, 0) << srt;
    std::vector<std::string> texts;  // SubRip: "N", "START --> END", the text's lines, "" per cue
    std::istringstream in(srt + "\n");
    std::string block;
    for (std::string line; std::getline(in, line);) {
        if (!line.empty() && line.back() == '\r') line.pop_back();  // SubRip's lines end in CRLF
        if (!line.empty()) {
            block += (block.empty() ? "" : "\n") + line;
            continue;
        }
        if (!block.empty()) texts.push_back(block.substr(block.find('\n', block.find('\n') + 1) + 1));
        block.clear();
    }
    const std::vector<std::string> expected = {"R&D: <b>bold</b> & a < b > c", "first\n00:00:05.000 --> 00:00:09.000\ninjected",
                                               "x --> y", "one\ntwo\nthree"};
    EXPECT_EQ(texts, expected) << srt;
}

TEST(LessonPlan, AGainChangeNeedsNoEditOfTheLesson) {
    // The same lesson, anchored to events, on the run before and after a gain change: its
    // caption and its freeze move with the physics.
    const std::string shots = R"({"kind": "clip", "scenario": "low-speed.json", "controllers": ["pid"], "to": 40,
        "captions": [{"from": {"event": "reach_ref"}, "to": {"event": "reach_ref", "offset_s": 3}, "text": "reached"}],
        "freezes": [{"at": {"event": "peak_bit_speed"}, "duration_s": 1}]})";
    const Clip before("low-speed.json", {"pid"}), after("low-speed.json", {"pid"}, 0.3);
    const Lesson l = parse(shots);
    double peaks[2];
    int i = 0;
    for (const Clip* c : {&before, &after}) {
        const LessonPlan p = plan_lesson(l, {&c->view}, 25);
        const PlannedShot& s = p.shots[0];
        Anchor reach, peak;
        reach.event = Event::ReachRef;
        peak.event = Event::PeakBitSpeed;
        // The caption's first frame shows the event; the frozen frames hold the peak.
        std::size_t first = 0;
        while (s.caption[first] < 0) ++first;
        EXPECT_NEAR(s.times[first], *resolve(reach, c->scenario, c->runs[0].trace), 1.0 / 25 + 1e-9);
        peaks[i] = *resolve(peak, c->scenario, c->runs[0].trace);
        for (std::size_t j = 0; j < s.frames(); ++j)
            if (s.frozen[j]) {
                EXPECT_DOUBLE_EQ(s.times[j], peaks[i]);
            }
        ++i;
    }
    EXPECT_GT(std::abs(peaks[0] - peaks[1]), 0.1) << "the gain change should move the peak";
}

TEST(LessonFile, BadInputNamesTheFileAndThePath) {
    const Clip open("open-loop.json"), string("string-open-loop.json");
    const auto has = [](const std::string& msg, const std::string& part) {
        EXPECT_NE(msg.find(part), std::string::npos) << "'" << part << "' not in: " << msg;
    };
    std::string m = refusal(R"({"kind": "clipp"})");
    has(m, "lesson.json: $.shots[0].kind: unknown shot kind 'clipp'; did you mean 'clip'?");
    m = refusal(R"({"kind": "card", "title": "a", "duration_s": 2, "captoins": []})");
    has(m, "$.shots[0].captoins: unknown key 'captoins'; did you mean 'captions'?");
    m = refusal(R"({"kind": "clip", "scenario": "open-loop.json", "to": 100})", &open);
    has(m, "$.shots[0].to: the window ends at 100 s");
    m = refusal(R"({"kind": "clip", "scenario": "open-loop.json", "slow": [{"from": 1, "to": 3, "speed": 0.5}, {"from": 2, "to": 4, "speed": 0.5}]})", &open);
    has(m, "$.shots[0].slow[1]: the slow-motion span overlaps $.shots[0].slow[0]");
    m = refusal(R"({"kind": "card", "title": "a", "duration_s": 3, "captions": [{"from": 0, "to": 10, "text": "x"}]})");
    has(m, "$.shots[0].captions[0]: the caption 0 s to 10 s runs outside the shot (0 s to 3 s)");
    m = refusal(R"({"kind": "clip", "scenario": "open-loop.json", "captions": [{"from": 0, "to": 5, "text": "x"}, {"from": 4, "to": 6, "text": "y"}]})", &open);
    has(m, "$.shots[0].captions[1]: the caption overlaps $.shots[0].captions[0]");
    m = refusal(R"({"kind": "clip", "scenario": "string-open-loop.json", "callouts": [{"from": 1, "to": 2, "part": "pipe", "element": 30, "label": "x"}]})", &string);
    has(m, "$.shots[0].callouts[0].element: the string has 20 elements");
    m = refusal(R"({"kind": "clip", "scenario": "open-loop.json", "callouts": [{"from": 1, "to": 2, "part": "pipe", "element": 3, "label": "x"}]})", &open);
    has(m, "$.shots[0].callouts[0].element: the view shows the two-mass plant");
    m = refusal(R"({"kind": "clip", "scenario": "open-loop.json", "callouts": [{"from": 1, "to": 2, "part": "bitt", "label": "x"}]})", &open);
    has(m, "unknown part 'bitt'; did you mean 'bit'?");
    m = refusal(R"({"kind": "clip", "scenario": "open-loop.json", "freezes": [{"at": {"event": "stick", "n": 50}, "duration_s": 1}]})", &open);
    has(m, "$.shots[0].freezes[0].at: the anchor 'stick 50' does not occur in the open-loop run");
    m = refusal(R"({"kind": "clip", "scenario": "open-loop.json", "freezes": [{"at": {"event": "reach_ref"}, "duration_s": 1}]})", &open);
    has(m, "the anchor 'reach_ref' does not occur");
    m = refusal(R"({"kind": "clip", "scenario": "open-loop.json", "freezes": [{"at": {"event": "stik"}, "duration_s": 1}]})", &open);
    has(m, "unknown event 'stik'; did you mean 'stick'?");
    m = refusal(R"({"kind": "clip", "scenario": "open-loop.json", "captions": [{"from": {"event": "slip", "controller": "pid"}, "to": 5, "text": "x"}]})", &open);
    has(m, "$.shots[0].captions[0].from: the clip does not show controller 'pid'");
    m = refusal(R"({"kind": "page", "map": "m.json", "duration_s": 3, "zoom": {"center": [0.5, 0.5], "scale": 2, "to_s": 5}})");
    has(m, "$.shots[0].zoom.to_s");
    m = refusal(R"({"kind": "clip", "scenario": "open-loop.json", "speed": 0.001})", &open);
    has(m, "$.shots[0]: the clip would last more than 600 s of video");
    m = refusal(R"({"kind": "page", "map": "m.json", "report": "r.json", "duration_s": 3})");
    has(m, "$.shots[0]: names both a map and a report");
    m = refusal(R"({"kind": "page", "map": "m.json", "page": "cover", "duration_s": 3})");
    has(m, "$.shots[0].page: names a report's page, and this is a map");
    m = refusal(R"({"kind": "card", "title": "a", "duration_s": 2, "picture": {"scenario": "open-loop.json", "map": "m.json", "at": 1}})", &open);
    has(m, "$.shots[0].picture.map: belongs to a page, and this picture is a frame still");
    m = refusal(R"({"kind": "card", "title": "a", "duration_s": 2, "picture": {"map": "m.json", "at": 1}})");
    has(m, "$.shots[0].picture.at: belongs to a frame still");
    m = refusal(R"({"kind": "card", "title": "a", "duration_s": 2, "picture": {"scenaro": "open-loop.json"}})");
    has(m, "$.shots[0].picture.scenaro: unknown key 'scenaro'; did you mean 'scenario'?");
    m = refusal(R"({"kind": "card", "title": "a", "duration_s": 2, "picture": {"scenario": "open-loop.json", "at": 100}})", &open);
    has(m, "$.shots[0].picture.at: the still at 100 s is outside the run");
    EXPECT_EQ(refusal(R"({"kind": "clip", "scenario": "open-loop.json"})", &open), "");
}

TEST(LessonLook, CardTextThatDoesNotFitIsRefused) {
    std::string words;
    while (words.size() < 140) words += "the string winds up ";
    const std::string line = "\"" + words + "\"";
    std::string lines;
    for (int i = 0; i < 6; ++i) lines += (i ? ", " : "") + line;
    const Lesson crowded = parse(R"({"kind": "card", "title": "a", "duration_s": 2, "lines": [)" + lines +
                                 R"(], "picture": {"map": "m.json"}})");
    try {
        check_cards(crowded, 1280, 720);
        ADD_FAILURE() << "a card of six long lines beside a picture was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("lesson.json: $.shots[0]: the card's lines wrap to "), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("beside its picture"), std::string::npos) << e.what();
    }
    // The shipped lessons fit at their size and at a phone-sized 640 x 360.
    for (const fs::path& file : shipped_lessons())
        for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{640, 360}}) EXPECT_NO_THROW(check_cards(load_lesson(file), w, h)) << file;
}

TEST(LessonPlan, EveryShippedLessonRunsAndPlans) {
    // Every lesson in reports/lessons/ (a new one is checked as soon as it is there): its
    // scenarios run, its anchors resolve, its captions fit their shots.
    const std::vector<fs::path> files = shipped_lessons();
    ASSERT_GE(files.size(), 4u);
    for (const fs::path& file : files) {
        Lesson l = load_lesson(file);
        try {
            LessonSources sources(l, {});
            const LessonPlan plan = plan_lesson(l, sources.shots().views, 25);
            EXPECT_GT(plan.duration_s(), 30.0) << file;
        } catch (const InputError& e) {
            ADD_FAILURE() << e.what();
        }
    }
}

TEST(LessonLook, TextIsReadableOnAPhone) {
    for (const Ink& ink : lesson_inks())
        EXPECT_GE(contrast_ratio(ink.text, ink.background), kMinContrast) << ink.use;
    EXPECT_NEAR(contrast_ratio(render::Color::hex(0x000000), render::Color::hex(0xFFFFFF)), 21.0, 1e-9);
    // Every text a lesson draws, and where: lesson_layout_test.cpp, on every shipped lesson's frames.
}

}  // namespace
}  // namespace stickslip::lesson

namespace stickslip::lesson {
namespace {

TEST(LessonEvents, LiftOffAndLandAreTheBitsBounces) {
    // A sharp bit on the paper's plant bounces: lift_off and land alternate, each off-bottom
    // stretch of the trace between a lift_off and the next land; a friction-law run has none.
    const Scenario s = load_scenario(kScenarios / "coupled-bounce.json");
    const RunResult r = simulate(s, s.controllers.front());
    const std::vector<double> off = event_times(Event::LiftOff, s, r.trace), on = event_times(Event::Land, s, r.trace);
    ASSERT_GT(off.size(), 10u);
    ASSERT_GE(on.size(), off.size() - 1);
    for (std::size_t k = 0; k + 1 < off.size(); ++k) {
        EXPECT_LT(off[k], on[k]);
        EXPECT_LT(on[k], off[k + 1]);
    }
    const Scenario friction = load_scenario(kScenarios / "nominal.json");
    EXPECT_TRUE(event_times(Event::LiftOff, friction, simulate(friction, friction.controllers.front()).trace).empty());
}

TEST(LessonEvents, TheBounceLessonFreezesWhileTheBitIsOffTheRock) {
    // Its freeze says "Off bottom: no weight and no torque": the frame it holds must show that,
    // whatever the run's chaotic timing does (the times are anchored to the bounce's events).
    const Lesson l = load_lesson(fs::path(STICKSLIP_SOURCE_DIR) / "reports" / "lessons" / "bit-bounce.json");
    int checked = 0;
    for (const Shot& shot : l.shots) {
        if (shot.freezes.empty()) continue;
        const Scenario s = load_scenario(shot.scenario);
        const ControllerSpec* spec = nullptr;
        for (const ControllerSpec& c : s.controllers)
            if (controller_name(c.kind) == shot.controllers.front()) spec = &c;
        ASSERT_TRUE(spec);
        const RunResult r = simulate(s, *spec);
        for (const Freeze& f : shot.freezes) {
            if (f.caption.find("Off bottom") == std::string::npos) continue;
            const auto t = resolve(f.at, s, r.trace);
            ASSERT_TRUE(t) << describe(f.at);
            const auto i = static_cast<std::size_t>(std::lround(*t * r.trace.rate_hz));
            EXPECT_EQ(r.trace.off_bottom.at(i), 1.0) << "at " << *t << " s";
            EXPECT_EQ(r.trace.W_b.at(i), 0.0) << "at " << *t << " s";
            ++checked;
        }
    }
    EXPECT_EQ(checked, 1);
}

}  // namespace
}  // namespace stickslip::lesson

namespace stickslip::lesson {
namespace {

TEST(LessonReading, ACaptionTooShortOnScreenForItsWordsIsRefused) {
    const Clip open("open-loop.json");
    EXPECT_EQ(caption_words("Slip: the bit spins up - far past 5.5 rad/s"), 9);  // the dash is no word
    // Ten words need 10 / 180 min = 3.33 s: a 3 s card caption is refused, with the time it needs.
    const std::string ten = "one two three four five six seven eight nine ten";
    std::string m = refusal(R"({"kind": "card", "title": "a", "duration_s": 5, "captions": [{"from": 0, "to": 3, "text": ")" + ten + R"("}]})");
    EXPECT_NE(m.find("lesson.json: $.shots[0].captions[0]: the caption (10 words) is on screen 3.0 s of video and needs 3.3 s"),
              std::string::npos) << m;
    EXPECT_EQ(refusal(R"({"kind": "card", "title": "a", "duration_s": 5, "captions": [{"from": 0, "to": 3.4, "text": ")" + ten + R"("}]})"), "");
    // One word still needs the minimum.
    m = refusal(R"({"kind": "card", "title": "a", "duration_s": 5, "captions": [{"from": 0, "to": 1, "text": "Stick"}]})");
    EXPECT_NE(m.find("needs 1.5 s"), std::string::npos) << m;
    // A clip: video seconds, not simulated ones. 4 simulated s at speed 2 is 2 s of video...
    const std::string clip = R"({"kind": "clip", "scenario": "open-loop.json", "to": 10, "speed": 2, )";
    m = refusal(clip + R"("captions": [{"from": 0, "to": 4, "text": ")" + ten + R"("}]})", &open);
    EXPECT_NE(m.find("$.shots[0].captions[0]: the caption (10 words) is on screen 2.0 s of video and needs 3.3 s"), std::string::npos) << m;
    // ...slowed to 0.5 over half of it, 1 + 4 = 5 s: enough; a freeze under it counts as well.
    EXPECT_EQ(refusal(clip + R"("slow": [{"from": 2, "to": 4, "speed": 0.5}], "captions": [{"from": 0, "to": 4, "text": ")" + ten + R"("}]})", &open), "");
    EXPECT_EQ(refusal(clip + R"("freezes": [{"at": 1, "duration_s": 1.5}], "captions": [{"from": 0, "to": 4, "text": ")" + ten + R"("}]})", &open), "");
    // A freeze's own caption has the freeze's time.
    m = refusal(clip + R"("freezes": [{"at": 1, "duration_s": 2, "caption": ")" + ten + R"("}]})", &open);
    EXPECT_NE(m.find("$.shots[0].freezes[0].caption: the caption (10 words) is on screen 2.0 s"), std::string::npos) << m;
}

TEST(LessonAssert, WhatACaptionSaysIsCheckedAgainstTheRun) {
    const Clip open("open-loop.json");
    const auto event = [&](Event e, int n) {
        Anchor a;
        a.event = e;
        a.n = n;
        return *resolve(a, open.scenario, open.runs[0].trace);
    };
    const double stick1 = event(Event::Stick, 1), slip2 = event(Event::Slip, 2);
    const auto caption = [](const std::string& asserts) {
        return R"({"kind": "clip", "scenario": "open-loop.json", "to": 20, "captions": [{"from": {"event": "stick"}, "to": {"event": "slip", "n": 2, "offset_s": -0.01},
                   "text": "The bit sticks", "assert": [)" + asserts + "]}]}";
    };
    // True: over the stick phase the bit is stuck, the top drive turns, T_m is 12 kN m.
    EXPECT_EQ(refusal(caption(R"({"state": "stick"}, {"quantity": "omega_r", "at_least": 1}, {"quantity": "T_m", "value": 12000, "tolerance": 1})"), &open), "");
    // False ones name the assertion, the time and what the run shows.
    std::string m = refusal(caption(R"({"state": "slip"})"), &open);
    EXPECT_NE(m.find("lesson.json: $.shots[0].captions[0].assert[0]: the caption says the bit is SLIP from "), std::string::npos) << m;
    EXPECT_NE(m.find("the open-loop run shows STICK (omega_b 0.00 rad/s)"), std::string::npos) << m;
    m = refusal(caption(R"({"quantity": "T_m", "value": 13000, "tolerance": 100})"), &open);
    EXPECT_NE(m.find("$.shots[0].captions[0].assert[0]: the caption says T_m is 1.3e+04 N m \u00B1 100 N m from"), std::string::npos) << m;
    EXPECT_NE(m.find("run has T_m 1.2e+04 N m"), std::string::npos) << m;
    // "over": "some": somewhere in the span; the bit never slips while stuck.
    m = refusal(caption(R"({"state": "slip", "over": "some"})"), &open);
    EXPECT_NE(m.find("at some time from"), std::string::npos) << m;
    // At one time: the slip is on the frame of the slip event.
    EXPECT_EQ(refusal(caption(R"({"state": "slip", "at": {"event": "slip", "n": 2}}, {"state": "stick", "at": {"event": "slip", "n": 2, "offset_s": -0.02}})"), &open), "");
    EXPECT_GT(slip2, stick1);
    // Bad assertions are refused when read.
    m = refusal(caption(R"({"state": "slipp"})"), &open);
    EXPECT_NE(m.find("$.shots[0].captions[0].assert[0].state: unknown state 'slipp'; did you mean 'slip'?"), std::string::npos) << m;
    m = refusal(caption(R"({"quantity": "omega_bb", "value": 1, "tolerance": 1})"), &open);
    EXPECT_NE(m.find("did you mean 'omega_b'?"), std::string::npos) << m;
    m = refusal(caption(R"({"quantity": "W_b", "at_least": 1})"), &open);
    EXPECT_NE(m.find("run has no W_b column"), std::string::npos) << m;
    // A bit that cuts rock: the weight on it is W_b; the friction law's W_ob would read its default.
    const Clip rock("coupled-bounce.json", {"fixed-speed"});
    m = refusal(R"({"kind": "clip", "scenario": "coupled-bounce.json", "controllers": ["fixed-speed"], "to": 5, "captions": [{"from": 0, "to": 5,
                   "text": "The weight on bit", "assert": [{"quantity": "W_ob", "at_least": 1}]}]})",
                &rock);
    EXPECT_NE(m.find("$.shots[0].captions[0].assert[0].quantity: the bit cuts rock: its weight on bit is the measured W_b"),
              std::string::npos) << m;
    m = refusal(R"({"kind": "card", "title": "a", "duration_s": 5, "captions": [{"from": 0, "to": 3, "text": "x", "assert": [{"state": "stick"}]}]})");
    EXPECT_NE(m.find("$.shots[0].captions[0].assert[0]: a card or page has no run"), std::string::npos) << m;
}

/// Every shipped lesson: its anchors resolve, its captions are slow enough to read and its
/// assertions hold; the two rewritten to these rules assert a fact on every clip caption.
TEST(ShippedLessons, CaptionsAreReadableAndTheirAssertionsHold) {
    const fs::path dir = fs::path(STICKSLIP_SOURCE_DIR) / "reports" / "lessons";
    std::size_t lessons = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() != ".json") continue;
        ++lessons;
        Lesson l = load_lesson(e.path());
        LessonSources sources(l, {});
        LessonPlan plan;
        ASSERT_NO_THROW(plan = plan_lesson(l, sources.shots().views, 25)) << e.path();
        for (const CaptionTiming& c : plan.timings) EXPECT_LE(c.wpm(), kMaxWordsPerMinute + 1e-9) << e.path() << " " << c.path;
        const std::string name = e.path().filename().string();
        if (name != "what-is-stick-slip.json" && name != "industrial-controllers.json") continue;
        EXPECT_GT(plan.assertions, 10u) << name;
        for (const Shot& s : l.shots) {
            if (s.kind != Shot::Kind::Clip) continue;
            for (const Caption& c : s.captions) EXPECT_FALSE(c.asserts.empty()) << name << " " << c.path << ": " << c.text;
            for (const Freeze& f : s.freezes) {
                if (f.caption.empty()) continue;
                EXPECT_FALSE(f.asserts.empty()) << name << " " << f.path << ": " << f.caption;
            }
        }
    }
    EXPECT_GE(lessons, 3u);
}

TEST(LessonPlan, AClipsPlotsSpanItsWindowUnlessItAsksForTheRun) {
    const Clip open("open-loop.json");
    const LessonPlan p = plan_lesson(parse(R"({"kind": "clip", "scenario": "open-loop.json", "from": 5, "to": 20},
        {"kind": "clip", "scenario": "open-loop.json", "from": 5, "to": 20, "time_axis": "run"})"), {&open.view, &open.view}, 25);
    EXPECT_EQ(p.shots[0].axis_from_s, 5.0);
    EXPECT_EQ(p.shots[0].axis_to_s, 20.0);
    EXPECT_EQ(p.shots[1].axis_from_s, 0.0);
    EXPECT_EQ(p.shots[1].axis_to_s, open.runs[0].trace.t_s.back());
    // The view's time axis: the window with a margin, not the run's 60 s.
    render::View windowed = open.view;
    windowed.axis_from_s = 5;
    windowed.axis_to_s = 20;
    const render::FrameScales s = render::frame_scales(windowed), whole = render::frame_scales(open.view);
    EXPECT_GE(s.time.range.min, 4.0);
    EXPECT_LE(s.time.range.min, 5.0);
    EXPECT_GE(s.time.range.max, 20.0);
    EXPECT_LE(s.time.range.max, 22.0);
    EXPECT_GE(whole.time.range.max, 60.0);
}

}  // namespace
}  // namespace stickslip::lesson
