// stickslip lesson LESSON.json --out FILE.mp4 [--size WxH] [--fps N] [--crf N] [--preset P] [--jobs N] [--no-burn-in]
// stickslip lesson LESSON.json --check
#include <algorithm>
#include <cstdio>

#include "cli/common.hpp"
#include "cli/draw_module.hpp"
#include "cli/view_options.hpp"
#include "io/atomic_file.hpp"
#include "base/input_error.hpp"
#include "base/interrupt.hpp"
#include "lesson/lesson_draw.hpp"
#include "lesson/lesson_sources.hpp"
#include "lesson/lesson_spec.hpp"
#include "lesson/lesson_video.hpp"
#include "lesson/timeline.hpp"
#include "report/lesson_pages.hpp"

namespace stickslip::cli {

namespace {

/// --check: the plan's captions with their reading speed, and the assertions that held.
int report_check(const lesson::Lesson& lesson, const lesson::LessonPlan& plan) {
    double worst = 0.0;
    for (const lesson::CaptionTiming& c : plan.timings) {
        std::printf("%-40s %3d words %6.1f s %5.0f wpm\n", c.path.c_str(), c.words, c.screen_s, c.wpm());
        worst = std::max(worst, c.wpm());
    }
    std::printf("%s: %zu captions, at most %.0f words per minute (limit %.0f); %zu assertions hold; %.1f s of video\n",
                lesson.file.c_str(), plan.timings.size(), worst, lesson::kMaxWordsPerMinute, plan.assertions, plan.duration_s());
    return 0;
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
    if (a.check) {
        lesson::Lesson lesson = lesson::load_lesson(a.lesson);
        lesson::check_cards(lesson, width, height);
        const PolledInterrupts polled;
        run::Options options;
        options.cancel = &interrupt_flag();
        lesson::LessonSources sources(lesson, options);
        const lesson::LessonPlan plan = lesson::plan_lesson(lesson, sources.shots().views, a.fps);
        // The layout at the video's size, as rendering would check it (pages recorded, not drawn).
        sources.draw_pages(lesson, width, height, report::LessonPages{}, options);
        lesson::check_layout(lesson, plan, sources.shots(), width, height);
        return report_check(lesson, plan);
    }
    if (a.out.empty()) throw InputError("--out is required (or --check, to check the lesson without a video)");
    check_output_path(a.out, "--out");
    if (std::filesystem::path(a.out).extension() != ".mp4")
        throw InputError("--out " + a.out + ": expected a file name ending in .mp4 (the .vtt and .png go beside it)");
    lesson::Lesson lesson = lesson::load_lesson(a.lesson);
    lesson::check_cards(lesson, width, height);
    remove_stale_partials(a.out);

    const PolledInterrupts polled;  // the runs poll the flag; the encoder removes its partial file
    start_gl_backend();
    run::Options options;
    options.cancel = &interrupt_flag();
    // The runs first and the plan (every anchor checked) before the maps, the slow part.
    lesson::LessonSources sources(lesson, options);
    lesson::LessonPlan plan = lesson::plan_lesson(lesson, sources.shots().views, a.fps);
    plan.burn_in = !a.no_burn_in;
    sources.draw_pages(lesson, width, height, report::LessonPages{}, options);
    video::ProgressFn progress;
    if (stderr_is_terminal()) progress = [](int done, int total, double s) { print_frame_progress("lesson", done, total, s); };
    lesson::render_lesson(lesson, plan, sources.shots(), settings, a.out, progress, &interrupt_flag());
    std::fprintf(stderr, "wrote %s (%zu frames, %dx%d, %.1f s, %zu chapters, %zu captions) with its .vtt and .png\n",
                 a.out.c_str(), plan.frame_count, width, height, plan.duration_s(), plan.chapters.size(), plan.cues.size());
    return 0;
}

}  // namespace stickslip::cli
