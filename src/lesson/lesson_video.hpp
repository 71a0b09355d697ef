#pragma once
// Renders a planned lesson into one MP4 (H.264, chapters, a mov_text caption track), its
// WebVTT captions and its poster frame.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "lesson/lesson_spec.hpp"
#include "lesson/timeline.hpp"
#include "lesson/wave_front.hpp"
#include "render/canvas.hpp"
#include "render/frame_renderer.hpp"
#include "video/mp4_writer.hpp"
#include "video/pipeline.hpp"

namespace stickslip::lesson {

/// What the shots show, by shot index: a clip's view, a page's (or a card's picture's) page
/// recorded on a canvas of the video's size with the shared font atlas. Unused entries empty.
struct ShotSources {
    std::vector<const render::View*> views;
    std::vector<const render::DrawList*> pages;
    std::vector<const WaveFront*> waves;  ///< a wave clip's break-away front
    /// Draws shot i's page (a page shot's, a card's picture) laid out for `canvas`'s size.
    std::function<void(std::size_t shot, render::Canvas& canvas)> draw_page;
};

/// Clip s's view with its plots' time axis on the shot's window (PlannedShot::axis_from_s,
/// axis_to_s): what the frames draw and what the layout checks. Clips of one run share a view.
render::View clip_view(const ShotSources& sources, const PlannedShot& shot, std::size_t s);

/// The poster: the first shot's middle frame (a title card, faded in).
std::size_t poster_frame(const LessonPlan& plan);

/// Renders every frame of the plan (after check_layout). `settings` gives size, fps and x264 settings (its chapters
/// and subtitles are the plan's). Writes `out` (MP4), out with .vtt and with .png, each
/// complete or not at all. Throws as video::encode_video does (Interrupted on `cancel`).
void render_lesson(const Lesson& lesson, const LessonPlan& plan, const ShotSources& sources,
                   video::Mp4Writer::Settings settings, const std::filesystem::path& out,
                   const video::ProgressFn& progress = {}, const std::atomic<bool>* cancel = nullptr);

/// Frame `frame` of the plan as RGB (tests, stills): the same pixels render_lesson encodes.
render::Image lesson_frame(const Lesson& lesson, const LessonPlan& plan, const ShotSources& sources,
                           render::FrameRenderer& renderer, std::size_t frame);

}  // namespace stickslip::lesson
