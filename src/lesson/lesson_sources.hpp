#pragma once
// What a lesson's shots show, made ready: each clip's scenario run with its controllers (one
// trace sample per step, as `video` runs them) and each map page drawn once. Shared by
// `stickslip lesson` and the report's lessons.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "lesson/lesson_spec.hpp"
#include "lesson/lesson_video.hpp"
#include "map/map_run.hpp"
#include "render/canvas.hpp"
#include "run/runner.hpp"
#include "sim/scenario.hpp"
#include "sim/simulate.hpp"

namespace stickslip::lesson {

class LessonSources {
public:
    /// Runs every clip's scenario (each scenario and controller set once). InputError naming
    /// the lesson file and the shot's JSON path for a missing or bad scenario, or a controller
    /// it does not have. Fills in the chapter titles of map pages that have none.
    LessonSources(Lesson& lesson, const run::Options& options);

    /// Draws a map's page (the report's map page) on a canvas.
    using MapPageFn = std::function<void(render::Canvas&, const map::MapSpec&, const std::vector<map::RunOutcome>&)>;

    /// Draws every map page the lesson shows at this size with `draw` (each map run once, on
    /// the shared runner). Call after plan_lesson, so that bad anchors fail before the maps run.
    void draw_pages(const Lesson& lesson, int width, int height, const MapPageFn& draw, const run::Options& options);

    const ShotSources& shots() const { return shots_; }

private:
    struct Clip {
        Scenario scenario;
        std::vector<RunResult> runs;
        render::View view;
    };
    std::map<std::pair<std::string, std::vector<std::string>>, std::unique_ptr<Clip>> clips_;
    std::map<std::string, render::DrawList> pages_;
    ShotSources shots_;
};

}  // namespace stickslip::lesson
