// stickslip lesson LESSON.json --out FILE.mp4 [--size WxH] [--fps N] [--crf N] [--preset P] [--threads N]
#include <cstdio>
#include <map>
#include <memory>

#include "cli/common.hpp"
#include "cli/draw_module.hpp"
#include "cli/view_options.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/interrupt.hpp"
#include "lesson/lesson_spec.hpp"
#include "lesson/lesson_video.hpp"
#include "lesson/timeline.hpp"
#include "map/map_run.hpp"
#include "map/map_spec.hpp"
#include "report/page_map.hpp"

namespace stickslip::cli {
namespace {

namespace fs = std::filesystem;

void print_progress(int done, int total, double elapsed) {
    const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
    const double left = rate > 0.0 ? (total - done) / rate : 0.0;
    std::fprintf(stderr, "\rlesson: frame %d/%d  %.0f frames/s  %.0f s left   ", done, total, rate, left);
    if (done == total) std::fputc('\n', stderr);
}

/// What the lesson's shots show, each scenario run and each map drawn once.
struct Sources {
    std::map<std::pair<std::string, std::vector<std::string>>, std::unique_ptr<PreparedView>> views;
    std::map<std::string, render::DrawList> pages;
    lesson::ShotSources shots;
};

/// An InputError from a file the lesson names, prefixed with where the lesson names it.
[[noreturn]] void refuse_in(const lesson::Lesson& l, const std::string& path, const InputError& e) {
    throw InputError(l.file + ": " + path + ": " + e.what());
}

const PreparedView& clip_view(Sources& s, const lesson::Lesson& l, const lesson::Shot& shot) {
    auto key = std::make_pair(shot.scenario.lexically_normal().string(), shot.controllers);
    auto& slot = s.views[key];
    if (!slot) {
        ViewOptions o;
        o.scenario_file = key.first;
        o.controllers = shot.controllers;
        try {
            if (!fs::exists(shot.scenario)) throw InputError(key.first + ": no such scenario file");
            slot = prepare_view(o);
        } catch (const InputError& e) {
            refuse_in(l, shot.path + (shot.controllers.empty() || !fs::exists(shot.scenario) ? ".scenario" : ".controllers"), e);
        }
    }
    return *slot;
}

const render::DrawList& map_page(Sources& s, const lesson::Lesson& l, const fs::path& file, const std::string& path,
                                 int width, int height) {
    const std::string key = file.lexically_normal().string();
    if (const auto it = s.pages.find(key); it != s.pages.end()) return it->second;
    map::MapSpec spec;
    try {
        if (!fs::exists(file)) throw InputError(key + ": no such map file");
        spec = map::load_map(file);
    } catch (const InputError& e) {
        refuse_in(l, path, e);
    }
    run::Options options;
    options.cancel = &interrupt_flag();
    const auto runs = map::run_map(spec, 0, spec.run_count(), options);
    render::Canvas canvas{float(width), float(height)};
    canvas.set_record_text(false);
    report::draw_map_page(canvas, spec, runs, report::map_page_header(spec));
    return s.pages.emplace(key, canvas.list()).first->second;
}

}  // namespace

int run_lesson(const LessonArgs& a) {
    const auto [width, height] = parse_size(a.size);
    video::Mp4Writer::Settings settings;
    settings.width = width;
    settings.height = height;
    settings.fps = a.fps;
    settings.crf = a.crf;
    settings.preset = a.preset;
    settings.threads = a.threads;
    video::Mp4Writer::validate(settings);
    check_output_path(a.out, "--out");
    if (fs::path(a.out).extension() != ".mp4") throw InputError("--out " + a.out + ": expected a file name ending in .mp4");
    lesson::Lesson lesson = lesson::load_lesson(a.lesson);
    remove_stale_partials(a.out);

    const PolledInterrupts polled;  // the encoder removes its partial file; the runs poll the flag
    start_gl_backend();
    Sources sources;
    sources.shots.views.resize(lesson.shots.size(), nullptr);
    sources.shots.pages.resize(lesson.shots.size(), nullptr);
    // The runs first and the plan (every anchor checked) before the maps, the slow part.
    for (std::size_t i = 0; i < lesson.shots.size(); ++i) {
        lesson::Shot& shot = lesson.shots[i];
        if (shot.kind == lesson::Shot::Kind::Clip) sources.shots.views[i] = &clip_view(sources, lesson, shot).view;
        if (shot.kind == lesson::Shot::Kind::Page && shot.chapter.empty()) shot.chapter = "Map: " + shot.map.stem().string();
        if (interrupt_flag().load()) throw Interrupted("lesson interrupted");
    }
    const lesson::LessonPlan plan = lesson::plan_lesson(lesson, sources.shots.views, a.fps);
    for (std::size_t i = 0; i < lesson.shots.size(); ++i) {
        const lesson::Shot& shot = lesson.shots[i];
        if (shot.kind == lesson::Shot::Kind::Page)
            sources.shots.pages[i] = &map_page(sources, lesson, shot.map, shot.path + ".map", width, height);
        else if (!shot.picture_map.empty())
            sources.shots.pages[i] = &map_page(sources, lesson, shot.picture_map, shot.path + ".picture_map", width, height);
    }
    video::ProgressFn progress;
    if (stderr_is_terminal()) progress = print_progress;
    lesson::render_lesson(lesson, plan, sources.shots, settings, a.out, progress, &interrupt_flag());
    std::fprintf(stderr, "wrote %s (%zu frames, %dx%d, %.1f s, %zu chapters, %zu captions) with its .vtt and .png\n",
                 a.out.c_str(), plan.frame_count, width, height, plan.duration_s(), plan.chapters.size(), plan.cues.size());
    return 0;
}

}  // namespace stickslip::cli
