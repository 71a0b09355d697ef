#include "lesson/timeline.hpp"

#include <algorithm>
#include <cmath>

#include "base/input_error.hpp"
#include "io/json_reader.hpp"
#include "lesson/events.hpp"
#include "sim/bit_state.hpp"
#include "sim/controller_spec.hpp"
#include "sim/trace.hpp"

namespace stickslip::lesson {
namespace {

/// The longest shot, s of video (a card or page's duration_s has the same bound).
constexpr double kMaxShotVideoS = 600.0;

std::string seconds(double t) { return shortest_number(std::round(t * 1000.0) / 1000.0) + " s"; }

/// What one clip's anchors resolve against: its runs, by controller name.
struct ClipRuns {
    const Lesson& lesson;
    const render::View& view;
    mutable std::vector<std::vector<BitState>> states = {};  // per run, filled when first asked for

    const std::vector<BitState>& states_of(std::size_t k) const {
        if (states.empty()) states.resize(view.runs.size());
        if (states[k].empty()) states[k] = bit_states(*view.scenario, *view.runs[k]);
        return states[k];
    }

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

/// The span containing time t (its index), or -1.
int span_at(const std::vector<Span>& spans, double t) {
    for (std::size_t i = 0; i < spans.size(); ++i)
        if (t >= spans[i].from - 1e-9 && t <= spans[i].to + 1e-9) return static_cast<int>(i);
    return -1;
}

/// The value of an assertion's quantity at sample i of run k, and its unit.
double quantity_at(const ClipRuns& runs, std::size_t k, const Assertion& a, std::size_t i, const char*& unit) {
    const Trace& trace = runs.view.runs[k]->trace;
    const Scenario& sc = *runs.view.scenario;
    if (a.quantity == "W_ob") {
        // A bit that cuts rock carries the load it measures (W_b); the friction law's W_ob is not it.
        if (trace.W_b.size() == trace.size())
            json::fail_at(runs.lesson.file, a.path + ".quantity",
                          "the bit cuts rock: its weight on bit is the measured W_b, not the friction law's W_ob",
                          "\"quantity\": \"W_b\"");
        unit = "N";
        return friction_W_ob(sc, trace.t_s[i]);
    }
    for (const TraceColumn& c : kTraceColumns)
        if (a.quantity == c.name) {
            unit = c.unit;
            const std::vector<double>& v = trace.*c.values;
            if (v.size() != trace.size())
                json::fail_at(runs.lesson.file, a.path + ".quantity",
                              std::string("the ") + controller_name(runs.view.runs[k]->controller) + " run has no " + a.quantity +
                                  " column (only a bit that cuts rock has it)");
            return v[i];
        }
    throw std::logic_error("quantity_at: " + a.quantity);
}

std::string value_text(double v, const char* unit) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return std::string(buf) + (*unit ? " " : "") + unit;
}

/// Checks a caption's (or a freeze's) assertions against the clip's runs over [from, to]
/// (to == from: one instant); an InputError naming the assertion, the time and the value seen.
void check_assertions(const ClipRuns& runs, const std::vector<Assertion>& asserts, double from, double to, LessonPlan& plan) {
    for (const Assertion& a : asserts) {
        const double lo = a.at ? runs.time(*a.at) : from, hi = a.at ? lo : to;
        std::vector<std::size_t> tiles;
        if (a.controller.empty())
            for (std::size_t k = 0; k < runs.view.runs.size(); ++k) tiles.push_back(k);
        else
            tiles.push_back(runs.tile(a.controller, a.path + ".controller"));
        for (const std::size_t k : tiles) {
            const Trace& trace = runs.view.runs[k]->trace;
            const std::string who = controller_name(runs.view.runs[k]->controller);
            // The samples in [lo, hi]; one instant: its nearest sample.
            std::size_t first = std::size_t(std::lower_bound(trace.t_s.begin(), trace.t_s.end(), lo - 1e-9) - trace.t_s.begin());
            std::size_t last = std::size_t(std::upper_bound(trace.t_s.begin(), trace.t_s.end(), hi + 1e-9) - trace.t_s.begin());
            if (first >= trace.size() || last <= first) {
                first = std::min(trace.size() - 1, std::size_t(std::max(0L, std::lround(lo * trace.rate_hz))));
                last = first + 1;
            }
            std::string claim, seen;
            std::optional<std::size_t> bad, good;
            for (std::size_t i = first; i < last; ++i) {
                bool holds;
                const char* unit = "";
                if (a.state) {
                    const BitState got = runs.states_of(k)[i];
                    holds = got == *a.state;
                    claim = std::string("the bit is ") + bit_state_label(*a.state);
                    if (!holds && !bad) {
                        char buf[64];
                        std::snprintf(buf, sizeof buf, " (omega_b %.2f rad/s)", trace.omega_b[i]);
                        seen = std::string("shows ") + bit_state_label(got) + buf;
                    }
                } else {
                    const double v = quantity_at(runs, k, a, i, unit);
                    holds = (!a.value || std::abs(v - *a.value) <= a.tolerance) && (!a.at_least || v >= *a.at_least) &&
                            (!a.at_most || v <= *a.at_most);
                    claim = a.quantity + (a.value ? " is " + value_text(*a.value, unit) + " \u00B1 " + value_text(a.tolerance, unit)
                                          : a.at_least && a.at_most ? " is between " + value_text(*a.at_least, unit) + " and " + value_text(*a.at_most, unit)
                                          : a.at_least            ? " is at least " + value_text(*a.at_least, unit)
                                                                  : " is at most " + value_text(*a.at_most, unit));
                    if (!holds && !bad) seen = "has " + a.quantity + " " + value_text(v, unit);
                }
                if (holds && !good) good = i;
                if (!holds && !bad) bad = i;
            }
            const bool ok = a.somewhere ? good.has_value() : !bad.has_value();
            if (ok) continue;
            const std::string span = hi > lo ? " from " + seconds(lo) + " to " + seconds(hi) : " at " + seconds(lo);
            if (a.somewhere)
                json::fail_at(runs.lesson.file, a.path,
                              "the caption says " + claim + " at some time" + span + ", and the " + who + " run never does (at " +
                                  seconds(trace.t_s[first]) + " it " + seen + ")");
            json::fail_at(runs.lesson.file, a.path,
                          "the caption says " + claim + span + ", but at " + seconds(trace.t_s[*bad]) + " the " + who + " run " + seen);
        }
        ++plan.assertions;
    }
}

/// Refuses a caption on screen for less video time than its words need.
void check_reading_speed(const Lesson& lesson, const std::string& path, const std::string& text, std::size_t frames, LessonPlan& plan) {
    const double shown = double(frames) / plan.fps, needs = caption_needs_s(text);
    plan.timings.push_back({path, caption_words(text), shown});
    if (shown + 0.5 / plan.fps < needs) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "the caption (%d words) is on screen %.1f s of video and needs %.1f s (at most %.0f words per minute, "
                      "at least %.1f s)",
                      caption_words(text), shown, needs, kMaxWordsPerMinute, kMinCaptionS);
        json::fail_at(lesson.file, path, buf, "a longer span, slower motion or fewer words");
    }
}

void plan_still(const Lesson& lesson, const Shot& shot, LessonPlan& plan, PlannedShot& out) {
    const int n = std::max(1, static_cast<int>(std::lround(shot.duration_s * plan.fps)));
    std::vector<Span> spans;
    for (const Caption& c : shot.captions) {
        if (c.from.event != Event::Time || c.to.event != Event::Time)
            json::fail_at(lesson.file, c.path, "a card or page has no run to take events from", "times in s from the shot's start");
        if (!c.asserts.empty())
            json::fail_at(lesson.file, c.asserts.front().path, "a card or page has no run to check an assertion against",
                          "assertions on a clip's captions");
        spans.push_back({c.from.offset_s, c.to.offset_s, c.path, text_index(plan, c.text)});
    }
    check_spans(lesson, spans, 0.0, shot.duration_s, "the caption", "the shot");
    for (const Callout& k : shot.callouts)  // a page's, on a map cell
        out.callouts.push_back({.from_s = k.from.offset_s, .to_s = k.to.offset_s, .label = k.label, .path = k.path, .cell = k.cell});
    std::vector<std::size_t> frames(spans.size(), 0);
    for (int j = 0; j < n; ++j) {
        const double t = double(j) / plan.fps;
        const int k = span_at(spans, t);
        out.times.push_back(t);
        out.caption.push_back(k < 0 ? -1 : spans[std::size_t(k)].text);
        out.frozen.push_back(false);
        if (k >= 0) ++frames[std::size_t(k)];
    }
    for (std::size_t k = 0; k < spans.size(); ++k) check_reading_speed(lesson, spans[k].path, plan.texts[std::size_t(spans[k].text)], frames[k], plan);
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

    out.axis_from_s = shot.whole_run_axis ? 0.0 : from;
    out.axis_to_s = shot.whole_run_axis ? end : to;

    std::vector<Span> captions;
    for (const Caption& c : shot.captions)
        captions.push_back({runs.time(c.from), runs.time(c.to), c.path, text_index(plan, c.text)});
    check_spans(lesson, captions, from, to, "the caption", "the clip's window");
    for (const Caption& c : shot.captions) check_assertions(runs, c.asserts, runs.time(c.from), runs.time(c.to), plan);

    struct Hold {
        double t;
        int frames;
        int caption;       // text index; -2: the caption under it, if any
        std::string path;  // of its own caption
    };
    std::vector<Hold> holds;
    for (const Freeze& f : shot.freezes) {
        const double t = runs.time(f.at);
        if (t < from - 1e-9 || t > to + 1e-9)
            json::fail_at(lesson.file, f.path + ".at", "the freeze at " + seconds(t) + " is outside the clip's window (" +
                                                           seconds(from) + " to " + seconds(to) + ")");
        if (!f.asserts.empty() && f.caption.empty())
            json::fail_at(lesson.file, f.asserts.front().path, "the freeze has no caption to make the assertion",
                          "a caption, or the assertion on the caption under it");
        check_assertions(runs, f.asserts, t, t, plan);
        holds.push_back({t, std::max(1, static_cast<int>(std::lround(f.duration_s * plan.fps))),
                         f.caption.empty() ? -2 : text_index(plan, f.caption), f.path + ".caption"});
    }
    std::stable_sort(holds.begin(), holds.end(), [](const Hold& a, const Hold& b) { return a.t < b.t; });

    for (const Callout& c : shot.callouts) {
        PlannedCallout p{.from_s = runs.time(c.from), .to_s = runs.time(c.to), .part = c.part, .element = c.element,
                         .tile = runs.tile(c.controller, c.path + ".controller"), .label = c.label, .path = c.path, .cell = std::nullopt};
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
    std::vector<std::size_t> frames(captions.size(), 0);  // video frames under each caption span
    const auto caption_at = [&](double t) {
        const int k = span_at(captions, t);
        return k < 0 ? -1 : captions[std::size_t(k)].text;
    };
    const auto count = [&](double t, int n) {
        const int k = span_at(captions, t);
        if (k >= 0) frames[std::size_t(k)] += std::size_t(n);
    };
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
            const int caption = h.caption == -2 ? caption_at(h.t) : h.caption;
            for (int j = 0; j < h.frames; ++j) emit(h.t, true, caption);
            // A freeze's own caption is read on its own; one it keeps from under it counts for that one.
            if (h.caption == -2) count(h.t, h.frames);
            else check_reading_speed(lesson, h.path, plan.texts[std::size_t(h.caption)], std::size_t(h.frames), plan);
        }
        if (t > to + step_eps) break;
        emit(t, false, caption_at(t));
        count(t, 1);
        double speed = shot.speed;
        for (const Span& w : slow)
            if (t >= w.from - step_eps && t < w.to - step_eps) speed = w.speed;
        t += speed / plan.fps;
    }
    for (std::size_t k = 0; k < captions.size(); ++k)
        check_reading_speed(lesson, captions[k].path, plan.texts[std::size_t(captions[k].text)], frames[k], plan);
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
