#include "lesson/lesson_sources.hpp"

#include <cstdio>
#include <filesystem>

#include "base/input_error.hpp"
#include "base/input_file.hpp"
#include "base/names.hpp"
#include "io/json_reader.hpp"
#include "io/scenario_json.hpp"
#include "lesson/events.hpp"
#include "lesson/lesson_draw.hpp"
#include "render/frame.hpp"
#include "sim/controller_spec.hpp"
#include "sim/sampled.hpp"

namespace stickslip::lesson {
namespace {

namespace fs = std::filesystem;

/// An InputError from a file the lesson names, prefixed with where the lesson names it.
[[noreturn]] void refuse_in(const Lesson& l, const std::string& path, const std::string& what) {
    throw InputError(l.file + ": " + path + ": " + what);
}

/// The scenario's controllers, or those the shot names, in the shot's order.
std::vector<ControllerSpec> chosen(const Lesson& l, const Shot& shot, const Scenario& scenario) {
    if (shot.controllers.empty()) return scenario.controllers;
    std::vector<ControllerSpec> out;
    std::string names;
    for (const ControllerSpec& c : scenario.controllers) names += (names.empty() ? "" : ", ") + std::string(controller_name(c.kind));
    for (std::size_t i = 0; i < shot.controllers.size(); ++i) {
        const std::string& name = shot.controllers[i];
        bool found = false;
        for (const ControllerSpec& c : scenario.controllers)
            if (name == controller_name(c.kind)) {
                out.push_back(c);
                found = true;
                break;
            }
        if (!found)
            refuse_in(l, shot.run_path + ".controllers[" + std::to_string(i) + "]",
                      shot.scenario.filename().string() + " has no controller '" + name + "' (it has: " + names + ")");
    }
    return out;
}

/// A wave clip's break-away and its front, or a refusal naming what the clip lacks: one run of
/// a string plant, no callouts, a slip in its window whose front reaches the top within it.
WaveFront wave_of(const Lesson& l, const Shot& shot, const Scenario& scenario, const std::vector<RunResult>& runs) {
    const std::string file = shot.scenario.filename().string();
    if (runs.size() != 1)
        refuse_in(l, shot.run_path + ".controllers", "the wave view shows one run, and " + file + " gives " +
                                                         std::to_string(runs.size()) + ": name one controller");
    const Trace& trace = runs.front().trace;
    if (!render::is_string_run(trace))
        refuse_in(l, shot.path + ".view", "the wave view needs a string plant (\"model\": \"string\", N elements), and " + file +
                                              " is a two-mass plant: its pipe is one spring, no wave travels along it");
    if (!shot.callouts.empty())
        refuse_in(l, shot.path + ".callouts", "the wave view marks the front itself; callouts belong to the run view");
    const auto at = [&](const std::optional<Anchor>& a, double fallback) {
        if (!a) return fallback;
        const auto t = resolve(*a, scenario, trace);
        if (!t) refuse_in(l, a->path, "the anchor '" + describe(*a) + "' does not occur in the " + scenario.name + " run");
        return *t;
    };
    const double from = at(shot.from, 0.0), to = at(shot.to, trace.t_s.back());
    constexpr double kMaxWindow = 10.0;
    if (to - from > kMaxWindow)
        refuse_in(l, shot.path + ".to", "the wave view shows a few seconds around a break-away (at most " +
                                            shortest_number(kMaxWindow) + " s), and this window is " + shortest_number(to - from) + " s");
    double slip = -1;
    for (double t : event_times(Event::Slip, scenario, trace))
        if (t >= from && t < to) {
            slip = t;
            break;
        }
    if (slip < 0)
        refuse_in(l, shot.path, "the wave view needs a break-away (a slip event) between " + shortest_number(from) + " s and " +
                                    shortest_number(to) + " s, and the " + scenario.name + " run has none there");
    WaveFront w = measure_wave_front(scenario, trace, slip, to - slip);
    if (!w.reached_top())
        refuse_in(l, shot.path + ".to", "the wave of the break-away at " + shortest_number(slip) +
                                            " s has not reached the top by " + shortest_number(to) + " s: end the window later");
    return w;
}

/// Refuses a zoom region that cuts through a text of its page (a tick label, a title): the
/// region shown whole must hold what it shows whole.
void check_region(const Lesson& l, const Shot& shot, int width, int height, const LessonSources::PageFn& draw,
                  const run::Options& options) {
    render::Canvas canvas{float(width), float(height)};
    draw(canvas, l, shot.page, options);
    const std::vector<double>& g = shot.zoom->region;
    const render::Rect region{float(g[0] * width), float(g[1] * height), float((g[2] - g[0]) * width), float((g[3] - g[1]) * height)};
    for (const auto& t : canvas.list().texts) {
        // A glyph's box reaches a little past its ink: half a pixel of slack.
        if (!t.bounds.inset(0.5f).intersects(region) || region.contains(t.bounds.inset(0.5f))) continue;
        char where[96];
        std::snprintf(where, sizeof where, " (at x %.3f to %.3f, y %.3f to %.3f of the page)", t.bounds.x / width,
                      t.bounds.right() / width, t.bounds.y / height, t.bounds.bottom() / height);
        json::fail_at(l.file, shot.path + ".zoom.region", "cuts through the text '" + t.text + "'" + where,
                      "a region that holds it whole or leaves it out");
    }
}

}  // namespace

LessonSources::LessonSources(Lesson& lesson, const run::Options& options) {
    shots_.views.assign(lesson.shots.size(), nullptr);
    shots_.pages.assign(lesson.shots.size(), nullptr);
    shots_.waves.assign(lesson.shots.size(), nullptr);
    for (std::size_t i = 0; i < lesson.shots.size(); ++i) {
        Shot& shot = lesson.shots[i];
        if (shot.kind == Shot::Kind::Page && shot.chapter.empty())
            shot.chapter = shot.page.map.empty() ? "Report: " + shot.page.page : "Map: " + shot.page.map.stem().string();
        if (shot.scenario.empty()) continue;
        auto key = std::make_pair(shot.scenario.lexically_normal().string(), shot.controllers);
        auto& clip = clips_[key];
        if (!clip) {
            clip = std::make_unique<Clip>();
            if (const auto problem = input_file_problem(shot.scenario))
                refuse_in(lesson, shot.run_path + ".scenario", "no scenario file " + key.first + " (" + *problem + ")");
            try {
                clip->scenario = load_scenario(shot.scenario);
            } catch (const InputError& e) {
                refuse_in(lesson, shot.run_path + ".scenario", e.what());
            }
            const std::vector<ControllerSpec> specs = chosen(lesson, shot, clip->scenario);
            if (specs.size() > std::size_t(render::kMaxQuadRuns))
                refuse_in(lesson, shot.run_path + ".controllers",
                          "a clip shows at most " + std::to_string(render::kMaxQuadRuns) + " controllers, the scenario has " +
                              std::to_string(specs.size()) + ": name some");
            // One trace sample per step: every frame time is on the sample grid.
            SimulateOptions so;
            so.output_rate_hz = clip->scenario.steps_per_second;
            run::Options ro = options;
            if (!runs_concurrently(specs)) ro.threads = 1;
            clip->runs = run::map_jobs<RunResult>(specs.size(), [&](std::size_t k) { return simulate(clip->scenario, specs[k], so); }, ro);
            clip->view.scenario = &clip->scenario;
            clip->view.caption_band = kCaptionBand;  // the caption goes under the view, not over it
            clip->view.layout = specs.size() == 1   ? render::Layout::Single
                                : specs.size() == 2 ? render::Layout::Compare
                                                    : render::Layout::Quad;
            for (const RunResult& r : clip->runs) clip->view.runs.push_back(&r);
        }
        shots_.views[i] = &clip->view;
        if (shot.kind == Shot::Kind::Clip && shot.view == Shot::View::Wave)
            shots_.waves[i] = &waves_.emplace(i, wave_of(lesson, shot, clip->scenario, clip->runs)).first->second;
    }
}

void LessonSources::draw_pages(const Lesson& lesson, int width, int height, const PageFn& draw,
                               const run::Options& options) {
    for (std::size_t i = 0; i < lesson.shots.size(); ++i) {
        const Shot& shot = lesson.shots[i];
        const PageRef& ref = shot.kind == Shot::Kind::Page ? shot.page : shot.picture;
        if (shot.kind == Shot::Kind::Clip || ref.empty()) continue;
        const auto key = std::make_pair((ref.map.empty() ? ref.report : ref.map).lexically_normal().string(), ref.page);
        auto it = pages_.find(key);
        if (it == pages_.end()) {
            render::Canvas canvas{float(width), float(height)};
            canvas.set_record_text(false);
            draw(canvas, lesson, ref, options);
            it = pages_.emplace(key, canvas.list()).first;
        }
        if (shot.zoom && !shot.zoom->region.empty()) check_region(lesson, shot, width, height, draw, options);
        shots_.pages[i] = &it->second;
    }
    shots_.draw_page = [&lesson, draw, options](std::size_t i, render::Canvas& canvas) {
        const Shot& shot = lesson.shots.at(i);
        canvas.set_record_text(false);
        draw(canvas, lesson, shot.kind == Shot::Kind::Page ? shot.page : shot.picture, options);
    };
}

void refuse_page(const Lesson& lesson, const PageRef& ref, std::string_view key, const std::string& what) {
    refuse_in(lesson, ref.path + "." + std::string(key), what);
}

}  // namespace stickslip::lesson
