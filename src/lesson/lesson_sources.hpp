#pragma once
// What a lesson's shots show, made ready: each clip's (and card still's) scenario run with
// its controllers (one trace sample per step, as `video` runs them) and each page drawn once.
// Shared by `stickslip lesson` and the report's lessons.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "lesson/lesson_spec.hpp"
#include "lesson/lesson_video.hpp"
#include "render/canvas.hpp"
#include "run/runner.hpp"
#include "sim/scenario.hpp"
#include "sim/simulate.hpp"

namespace stickslip::lesson {

class LessonSources {
public:
    /// Runs every clip's and card still's scenario (each scenario and controller set once).
    /// InputError naming the lesson file and the shot's JSON path for a missing or bad
    /// scenario, or a controller it does not have. Fills in the chapter titles of pages that
    /// have none.
    LessonSources(Lesson& lesson, const run::Options& options);

    /// Draws a page the lesson names on a canvas. The report library gives it (the lesson
    /// library sits below it); it refuses a bad file or page with refuse_page.
    using PageFn = std::function<void(render::Canvas&, const Lesson&, const PageRef&, const run::Options&)>;

    /// Draws every page the lesson shows (page shots, card pictures) at this size with `draw`,
    /// each once (which reads and runs what they need, and refuses a bad one), and keeps `draw`
    /// for ShotSources::draw_page, which lays a page out again at the size it is shown. Call
    /// after plan_lesson, so that bad anchors fail before the maps run. `lesson` must outlive
    /// the sources.
    void draw_pages(const Lesson& lesson, int width, int height, const PageFn& draw, const run::Options& options);

    const ShotSources& shots() const { return shots_; }

private:
    struct Clip {
        Scenario scenario;
        std::vector<RunResult> runs;
        render::View view;
    };
    std::map<std::pair<std::string, std::vector<std::string>>, std::unique_ptr<Clip>> clips_;
    std::map<std::pair<std::string, std::string>, render::DrawList> pages_;
    std::map<std::size_t, WaveFront> waves_;  // by shot
    ShotSources shots_;
};

/// An InputError "LESSON: PATH.KEY: what" for a page the lesson names under `ref` (key: "map",
/// "report" or "page").
[[noreturn]] void refuse_page(const Lesson& lesson, const PageRef& ref, std::string_view key, const std::string& what);

}  // namespace stickslip::lesson
