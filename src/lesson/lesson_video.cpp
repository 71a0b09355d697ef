#include "lesson/lesson_video.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <system_error>

#include "io/atomic_file.hpp"
#include "base/input_error.hpp"
#include "base/interrupt.hpp"
#include "lesson/lesson_draw.hpp"
#include "lesson/webvtt.hpp"
#include "render/frame.hpp"
#include "render/image.hpp"
#include "video/yuv420.hpp"

namespace stickslip::lesson {
namespace {

namespace fs = std::filesystem;
using render::Canvas;
using render::Image;

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

/// Draws the plan's frames, keeping what consecutive frames share: the clip's frame plan
/// (for callouts) and the last frame of the shot before (for the cross-fade).
class Painter {
public:
    Painter(const Lesson& lesson, const LessonPlan& plan, const ShotSources& sources, render::FrameRenderer& renderer)
        : lesson_(lesson), plan_(plan), sources_(sources), renderer_(renderer),
          canvas_(float(renderer.width()), float(renderer.height())) {
        canvas_.set_record_text(false);
    }

    const Image& frame(std::size_t k) {
        const auto [s, j] = plan_.locate(k);
        const std::size_t fade = static_cast<std::size_t>(plan_.fade_frames);
        if (s > 0 && j < fade && previous_for_ != s) {
            draw(s - 1, plan_.shots[s - 1].frames() - 1, previous_);
            previous_for_ = s;
        }
        draw(s, j, current_);
        if (s > 0 && j < fade) blend(previous_, current_, float(j + 1) / float(fade + 1));
        if (j + 1 == plan_.shots[s].frames() && s + 1 < plan_.shots.size()) {
            previous_ = current_;
            previous_for_ = s + 1;
        }
        return current_;
    }

private:
    void draw(std::size_t s, std::size_t j, Image& out) {
        const Shot& shot = lesson_.shots[s];
        const PlannedShot& p = plan_.shots[s];
        const render::View* view = shot.kind == Shot::Kind::Clip ? &view_ : nullptr;
        if (layout_shot_ != s) {
            if (view) view_ = clip_view(sources_, p, s);
            // What the shot's texts must not cover and where its callouts go: once per shot.
            frame_plan_.reset();
            if (view) frame_plan_ = render::plan_frame(canvas_, *view);
            layout_ = view ? clip_layout(canvas_, lesson_, *view, *frame_plan_, p.callouts)
                      : shot.kind == Shot::Kind::Card ? card_layout(canvas_, lesson_, shot)
                                                      : page_layout(canvas_);
            layout_shot_ = s;
        }
        const Overlay overlay = overlay_at(canvas_, plan_, s, j, layout_, view, frame_plan_ ? &*frame_plan_ : nullptr);
        canvas_.clear();
        switch (shot.kind) {
            case Shot::Kind::Card: draw_card(canvas_, lesson_, shot, sources_.pages[s], p.still_s >= 0); break;
            case Shot::Kind::Page: draw_page(canvas_, *sources_.pages[s], shot, p.times[j]); break;
            case Shot::Kind::Clip: {
                draw_callouts(canvas_, p, overlay);
                if (p.frozen[j]) draw_freeze_mark(canvas_);
                if (overlay.caption && plan_.burn_in) draw_caption(canvas_, *overlay.caption);
                renderer_.render(*view, sample_at(*view, p.times[j]), canvas_, out);
                return;
            }
        }
        if (overlay.caption && plan_.burn_in) draw_caption(canvas_, *overlay.caption);
        renderer_.render(canvas_, out);
        if (shot.kind == Shot::Kind::Card && p.still_s >= 0) {
            const render::Rect area = card_picture_area(canvas_);
            render::paste(still(s), out, int(area.x), int(area.y));
        }
    }

    static int sample_at(const render::View& view, double t_s) {
        const Trace& trace = view.runs.front()->trace;
        const auto last = static_cast<long>(trace.size()) - 1;
        return static_cast<int>(std::clamp(std::lround(t_s * trace.rate_hz), 0L, last));
    }

    /// Card s's frame still, at its picture's size: rendered whole, then shrunk.
    const Image& still(std::size_t s) {
        if (still_for_ != s) {
            const render::View& view = *sources_.views[s];
            const render::Rect area = card_picture_area(canvas_);
            Image whole;
            renderer_.render(view, sample_at(view, plan_.shots[s].still_s), whole);
            still_ = render::shrink(whole, int(area.w), int(area.h));
            still_for_ = s;
        }
        return still_;
    }

    /// b = a + (b - a) * t, rounded: the cross-fade from the shot before.
    static void blend(const Image& a, Image& b, float t) {
        const int w = static_cast<int>(std::lround(t * 256.0f));
        for (std::size_t i = 0; i < b.rgb.size(); ++i) b.rgb[i] = std::uint8_t((a.rgb[i] * (256 - w) + b.rgb[i] * w + 128) >> 8);
    }

    const Lesson& lesson_;
    const LessonPlan& plan_;
    const ShotSources& sources_;
    render::FrameRenderer& renderer_;
    Canvas canvas_;
    std::optional<render::FramePlan> frame_plan_;
    ShotLayout layout_;
    std::size_t layout_shot_ = kNone;
    render::View view_;  // the clip's view, on its window (clip_view)
    Image current_, previous_, still_;
    std::size_t previous_for_ = kNone;  // the shot whose fade `previous_` serves
    std::size_t still_for_ = kNone;     // the card whose frame still `still_` is
};

}  // namespace

render::View clip_view(const ShotSources& sources, const PlannedShot& shot, std::size_t s) {
    render::View view = *sources.views[s];
    view.axis_from_s = shot.axis_from_s;
    view.axis_to_s = shot.axis_to_s;
    return view;
}

namespace {

fs::path with_extension(fs::path p, const char* ext) { return p.replace_extension(ext); }

}  // namespace

std::size_t poster_frame(const LessonPlan& plan) { return plan.shots.front().frames() / 2; }

Image lesson_frame(const Lesson& lesson, const LessonPlan& plan, const ShotSources& sources,
                   render::FrameRenderer& renderer, std::size_t frame) {
    Painter painter(lesson, plan, sources, renderer);
    return painter.frame(frame);
}

void render_lesson(const Lesson& lesson, const LessonPlan& plan, const ShotSources& sources,
                   video::Mp4Writer::Settings settings, const fs::path& out, const video::ProgressFn& progress,
                   const std::atomic<bool>* cancel) {
    settings.chapters = plan.chapters;
    settings.subtitles = plan.cues;
    // Flagged default only when the picture has no captions: else they would show twice.
    settings.subtitles_default = !plan.burn_in;
    video::Mp4Writer::validate(settings);
    // Text that would cover what a shot shows is refused before anything is written.
    check_layout(lesson, plan, sources, settings.width, settings.height);
    render::FrameRenderer renderer(settings.width, settings.height);
    Painter painter(lesson, plan, sources, renderer);
    const std::size_t poster = poster_frame(plan);
    const int w = settings.width, h = settings.height;
    // The captions and the poster go under temporary names first: the three files appear together.
    const fs::path vtt = with_extension(out, ".vtt"), png = with_extension(out, ".png");
    const fs::path png_partial = temporary_sibling(png);
    struct Remove {
        fs::path p;
        ~Remove() {
            std::error_code ignored;
            fs::remove(p, ignored);
        }
    } remove_partial{png_partial};
    const RemoveOnSignal remove_on_signal(png_partial.string());
    video::encode_video(settings, out, static_cast<int>(plan.frame_count),
                        [&](int k, video::Yuv420Frame& picture) {
                            const Image& image = painter.frame(std::size_t(k));
                            if (std::size_t(k) == poster) render::write_png(png_partial.string(), image);
                            video::rgb_to_yuv420(image.rgb.data(), 3, std::ptrdiff_t{w} * 3, 0, h, picture.planes());
                        },
                        progress, cancel);
    std::error_code ec;
    fs::rename(png_partial, png, ec);
    if (ec) throw RuntimeFailure("lesson poster " + png.string() + ": " + ec.message());
    write_file_atomically(vtt, webvtt(plan));
}

}  // namespace stickslip::lesson
