#include "lesson/timeline.hpp"

#include <algorithm>
#include <cmath>

#include "base/input_error.hpp"
#include "io/json_reader.hpp"
#include "lesson/events.hpp"
#include "sim/controller_spec.hpp"

namespace stickslip::lesson {
namespace {

/// The longest shot, s of video (a card or page's duration_s has the same bound).
constexpr double kMaxShotVideoS = 600.0;

std::string seconds(double t) { return shortest_number(std::round(t * 1000.0) / 1000.0) + " s"; }

/// What one clip's anchors resolve against: its runs, by controller name.
struct ClipRuns {
    const Lesson& lesson;
    const render::View& view;

    std::size_t tile(const std::string& controller, const std::string& path) const {
        if (controller.empty()) return 0;
        std::string names;
        for (std::size_t i = 0; i < view.runs.size(); ++i) {
            const std::string name = controller_name(view.runs[i]->controller);
            if (name == controller) return i;
            names += (names.empty() ? "" : ", ") + name;
        }
        json::fail_at(lesson.file, path, "the clip does not show controller '" + controller + "'", "one of " + names);
    }

    double time(const Anchor& a) const {
        const std::size_t k = tile(a.controller, a.path);
        const Trace& trace = view.runs[k]->trace;
        const auto t = resolve(a, *view.scenario, trace);
        if (!t) {
            const auto all = event_times(a.event, *view.scenario, trace);
            const std::string who = controller_name(view.runs[k]->controller);
            json::fail_at(lesson.file, a.path,
                          "the anchor '" + describe(a) + "' does not occur in the " + who + " run (" +
                              std::to_string(all.size()) + " " + event_name(a.event) + " event" +
                              (all.size() == 1 ? "" : "s") + " in " + seconds(trace.t_s.back()) + ")");
        }
        return *t;
    }
};

struct Span {
    double from, to;
    std::string path;
    int text = -1;        ///< captions: index into LessonPlan::texts
    double speed = 1.0;   ///< slow-motion spans
};

/// Resolved [from, to] spans, checked to be inside [lo, hi], ordered and not overlapping.
void check_spans(const Lesson& lesson, std::vector<Span>& spans, double lo, double hi, std::string_view what,
                 std::string_view within) {
    for (const Span& s : spans) {
        if (!(s.to > s.from))
            json::fail_at(lesson.file, s.path, std::string(what) + " ends (" + seconds(s.to) + ") before it starts (" +
                                                   seconds(s.from) + ")");
        if (s.from < lo - 1e-9 || s.to > hi + 1e-9)
            json::fail_at(lesson.file, s.path,
                          std::string(what) + " " + seconds(s.from) + " to " + seconds(s.to) + " runs outside " +
                              std::string(within) + " (" + seconds(lo) + " to " + seconds(hi) + ")");
    }
    std::stable_sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.from < b.from; });
    for (std::size_t i = 1; i < spans.size(); ++i)
        if (spans[i].from < spans[i - 1].to)
            json::fail_at(lesson.file, spans[i].path,
                          std::string(what) + " overlaps " + spans[i - 1].path + " (" + seconds(spans[i].from) +
                              " is before " + seconds(spans[i - 1].to) + ")");
}

/// The caption text's index in plan.texts.
int text_index(LessonPlan& plan, const std::string& text) {
    const auto it = std::find(plan.texts.begin(), plan.texts.end(), text);
    if (it != plan.texts.end()) return static_cast<int>(it - plan.texts.begin());
    plan.texts.push_back(text);
    return static_cast<int>(plan.texts.size() - 1);
}

/// The caption over time t: the text of the span containing it, or -1.
int caption_at(const std::vector<Span>& spans, double t) {
    for (const Span& s : spans)
        if (t >= s.from - 1e-9 && t <= s.to + 1e-9) return s.text;
    return -1;
}

void plan_still(const Lesson& lesson, const Shot& shot, LessonPlan& plan, PlannedShot& out) {
    const int n = std::max(1, static_cast<int>(std::lround(shot.duration_s * plan.fps)));
    std::vector<Span> spans;
    for (const Caption& c : shot.captions) {
        if (c.from.event != Event::Time || c.to.event != Event::Time)
            json::fail_at(lesson.file, c.path, "a card or page has no run to take events from", "times in s from the shot's start");
        spans.push_back({c.from.offset_s, c.to.offset_s, c.path, text_index(plan, c.text)});
    }
    check_spans(lesson, spans, 0.0, shot.duration_s, "the caption", "the shot");
    for (int j = 0; j < n; ++j) {
        const double t = double(j) / plan.fps;
        out.times.push_back(t);
        out.caption.push_back(caption_at(spans, t));
        out.frozen.push_back(false);
    }
}

/// A card still's time: its anchor, within the run.
double still_time(const Lesson& lesson, const Anchor& at, const render::View& view) {
    const double t = ClipRuns{lesson, view}.time(at);
    const double end = view.runs.front()->trace.t_s.back();
    if (t < -1e-9 || t > end + 1e-9)
        json::fail_at(lesson.file, at.path, "the still at " + seconds(t) + " is outside the run (0 to " + seconds(end) + ")");
    return std::clamp(t, 0.0, end);
}

void plan_clip(const Lesson& lesson, const Shot& shot, const render::View& view, LessonPlan& plan, PlannedShot& out) {
    const ClipRuns runs{lesson, view};
    const double end = view.runs.front()->trace.t_s.back();
    const double from = shot.from ? runs.time(*shot.from) : 0.0;
    const double to = shot.to ? runs.time(*shot.to) : end;
    if (from < -1e-9 || from >= end)
        json::fail_at(lesson.file, shot.path + ".from", "the window starts at " + seconds(from) + ", outside the run (0 to " + seconds(end) + ")");
    if (to > end + 1e-9 || to <= from)
        json::fail_at(lesson.file, shot.path + ".to",
                      "the window ends at " + seconds(to) + ": it must be after its start (" + seconds(from) +
                          ") and within the run (0 to " + seconds(end) + ")");

    std::vector<Span> slow;
    for (const SlowSpan& s : shot.slow) slow.push_back({runs.time(s.from), runs.time(s.to), s.path, -1, s.speed});
    check_spans(lesson, slow, from, to, "the slow-motion span", "the clip's window");

    std::vector<Span> captions;
    for (const Caption& c : shot.captions)
        captions.push_back({runs.time(c.from), runs.time(c.to), c.path, text_index(plan, c.text)});
    check_spans(lesson, captions, from, to, "the caption", "the clip's window");

    struct Hold {
        double t;
        int frames;
        int caption;
    };
    std::vector<Hold> holds;
    for (const Freeze& f : shot.freezes) {
        const double t = runs.time(f.at);
        if (t < from - 1e-9 || t > to + 1e-9)
            json::fail_at(lesson.file, f.path + ".at", "the freeze at " + seconds(t) + " is outside the clip's window (" +
                                                           seconds(from) + " to " + seconds(to) + ")");
        holds.push_back({t, std::max(1, static_cast<int>(std::lround(f.duration_s * plan.fps))),
                         f.caption.empty() ? -2 : text_index(plan, f.caption)});
    }
    std::stable_sort(holds.begin(), holds.end(), [](const Hold& a, const Hold& b) { return a.t < b.t; });

    for (const Callout& c : shot.callouts) {
        PlannedCallout p{runs.time(c.from), runs.time(c.to), c.part, c.element, runs.tile(c.controller, c.path + ".controller"), c.label};
        p.path = c.path;
        std::vector<Span> one{{p.from_s, p.to_s, c.path}};
        check_spans(lesson, one, from, to, "the callout", "the clip's window");
        if (c.at) {
            // The plot draws a trace up to "now": the point must be drawn when the arrow appears.
            p.at_s = runs.time(*c.at);
            if (p.at_s > p.from_s + 1e-9)
                json::fail_at(lesson.file, c.path + ".at",
                              "the callout points at " + seconds(p.at_s) + ", which the plot has not drawn when it appears (" +
                                  seconds(p.from_s) + ")",
                              "a from at or after its at");
        }
        const Trace& trace = view.runs[p.tile]->trace;
        if (c.element > 0 && trace.string.elements == 0)
            json::fail_at(lesson.file, c.path + ".element",
                          "the view shows the two-mass plant, whose pipe has no elements", "no element for a two-mass pipe");
        if (c.element > trace.string.elements)
            json::fail_at(lesson.file, c.path + ".element",
                          "the string has " + std::to_string(trace.string.elements) + " elements",
                          "1 to " + std::to_string(trace.string.elements));
        out.callouts.push_back(p);
    }

    // Play from `from` to `to`, at the clip's speed or a span's, holding at each freeze.
    std::size_t next_hold = 0;
    const double step_eps = 1e-9;
    const auto emit = [&](double t, bool frozen, int caption) {
        if (out.times.size() >= std::size_t(kMaxShotVideoS * plan.fps))
            json::fail_at(lesson.file, shot.path,
                          "the clip would last more than " + shortest_number(kMaxShotVideoS) + " s of video at its speeds",
                          "a shorter window, or a higher speed");
        out.times.push_back(t);
        out.frozen.push_back(frozen);
        out.caption.push_back(caption);
    };
    for (double t = from;;) {
        for (; next_hold < holds.size() && holds[next_hold].t <= t + step_eps; ++next_hold) {
            const Hold& h = holds[next_hold];
            const int caption = h.caption == -2 ? caption_at(captions, h.t) : h.caption;
            for (int j = 0; j < h.frames; ++j) emit(h.t, true, caption);
        }
        if (t > to + step_eps) break;
        emit(t, false, caption_at(captions, t));
        double speed = shot.speed;
        for (const Span& w : slow)
            if (t >= w.from - step_eps && t < w.to - step_eps) speed = w.speed;
        t += speed / plan.fps;
    }
}

}  // namespace

std::pair<std::size_t, std::size_t> LessonPlan::locate(std::size_t frame) const {
    for (std::size_t i = shots.size(); i-- > 0;)
        if (frame >= shots[i].first_frame) return {i, frame - shots[i].first_frame};
    return {0, frame};
}

LessonPlan plan_lesson(const Lesson& lesson, const std::vector<const render::View*>& views, int fps) {
    LessonPlan plan;
    plan.fps = fps;
    for (std::size_t i = 0; i < lesson.shots.size(); ++i) {
        const Shot& shot = lesson.shots[i];
        PlannedShot out;
        out.first_frame = plan.frame_count;
        if (!shot.scenario.empty() && (i >= views.size() || views[i] == nullptr))
            throw std::logic_error("plan_lesson: no view for " + shot.run_path);
        if (shot.kind == Shot::Kind::Clip) {
            plan_clip(lesson, shot, *views[i], plan, out);
        } else {
            plan_still(lesson, shot, plan, out);
            if (shot.still_at) out.still_s = still_time(lesson, *shot.still_at, *views[i]);
        }
        std::string chapter = shot.chapter;
        if (chapter.empty() && shot.kind == Shot::Kind::Clip) chapter = views[i]->scenario->title;
        if (chapter.empty()) chapter = "Shot " + std::to_string(i + 1);
        const double start = double(out.first_frame) / fps;
        plan.frame_count += out.frames();
        plan.chapters.push_back({start, double(plan.frame_count) / fps, chapter});
        plan.shots.push_back(std::move(out));
    }
    // A cross-fade no longer than a third of the shorter shot it joins.
    std::size_t shortest = plan.frame_count;
    for (const PlannedShot& s : plan.shots) shortest = std::min(shortest, s.frames());
    plan.fade_frames = plan.shots.size() > 1
                           ? static_cast<int>(std::min<long>(std::lround(lesson.fade_s * fps), long(shortest / 3)))
                           : 0;
    // Cues: runs of frames under the same caption.
    int current = -1;
    std::size_t start = 0, frame = 0;
    const auto close = [&](std::size_t end) {
        if (current >= 0) plan.cues.push_back({double(start) / fps, double(end) / fps, plan.texts[std::size_t(current)]});
    };
    for (const PlannedShot& s : plan.shots)
        for (std::size_t j = 0; j < s.frames(); ++j, ++frame)
            if (s.caption[j] != current || j == 0) {
                close(frame);
                current = s.caption[j];
                start = frame;
            }
    close(frame);
    return plan;
}

}  // namespace stickslip::lesson
