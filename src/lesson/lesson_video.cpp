#include "lesson/lesson_video.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <system_error>

#include "io/atomic_file.hpp"
#include "base/input_error.hpp"
#include "base/interrupt.hpp"
#include "lesson/lesson_draw.hpp"
#include "lesson/page_zoom.hpp"
#include "lesson/rig_card.hpp"
#include "lesson/wave_view.hpp"
#include "lesson/webvtt.hpp"
#include "render/frame.hpp"
#include "render/image.hpp"
#include "render/theme.hpp"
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
        if (layout_shot_ != s) {
            // What the shot's texts must not cover and where its callouts go: once per shot.
            laid_ = lay_out_shot(canvas_, lesson_, plan_, sources_, s);
            layout_shot_ = s;
        }
        const render::View* view = laid_.view_or_null();
        const Overlay overlay = overlay_at(canvas_, plan_, s, j, laid_.layout, view, laid_.plan_or_null());
        const bool caption = overlay.caption && plan_.burn_in;
        canvas_.clear();
        switch (shot.kind) {
            case Shot::Kind::Card: draw_card(canvas_, lesson_, shot, sources_.pages[s] ? &picture(s) : nullptr, p.still_s >= 0); break;
            case Shot::Kind::Page: {
                PageShot& page = page_shot(s);
                draw_zoomed_page(page, s, p.times[j]);
                draw_callouts(*page.canvas, p, overlay);
                if (caption) draw_caption(*page.canvas, *overlay.caption);
                page.renderer->render(*page.canvas, out);
                return;
            }
            case Shot::Kind::Clip: {
                if (shot.view == Shot::View::Wave) {
                    if (wave_shot_ != s) {
                        wave_plan_ = plan_wave(canvas_, *view, p.times.front(), p.times.back(), *sources_.waves[s]);
                        wave_shot_ = s;
                    }
                    draw_wave(canvas_, *view, *wave_plan_, p.times[j], p.frozen[j] ? 0.0 : speed_at(p, j));
                    if (p.frozen[j]) draw_freeze_mark(canvas_);
                    if (caption) draw_caption(canvas_, *overlay.caption);
                    renderer_.render(canvas_, out);
                    return;
                }
                draw_callouts(canvas_, p, overlay);
                if (p.frozen[j]) draw_freeze_mark(canvas_);
                if (caption) draw_caption(canvas_, *overlay.caption);
                renderer_.render(*view, sample_at(*view, p.times[j]), canvas_, out);
                return;
            }
        }
        if (shot.kind == Shot::Kind::Card && p.still_s >= 0) {
            // The card's picture: the rig of its run, drawn for the card.
            const render::View& still = *sources_.views[s];
            if (card_plan_for_ != s) {
                card_plan_ = render::plan_frame(canvas_, still);
                card_plan_for_ = s;
            }
            draw_rig_picture(canvas_, card_picture_area(canvas_), still, *card_plan_, p.still_s);
        }
        if (caption) draw_caption(canvas_, *overlay.caption);
        renderer_.render(canvas_, out);
    }

    /// A page shot's own glyph atlas, renderer and canvas: its page is laid out at up to three
    /// sizes, each a strike of every font size the page uses, and one atlas of the video's
    /// would run out of room over a lesson's zooms.
    struct PageShot {
        std::unique_ptr<render::FontAtlas> fonts = std::make_unique<render::FontAtlas>();
        std::unique_ptr<render::FrameRenderer> renderer;
        std::unique_ptr<Canvas> canvas;
        std::map<std::size_t, render::DrawList> levels;  // by zoom level
    };

    PageShot& page_shot(std::size_t s) {
        // Only this shot's and the one before (whose last frame a cross-fade may still draw).
        std::erase_if(page_shots_, [&](const auto& e) { return e.first != s && e.first + 1 != s; });
        PageShot& page = page_shots_[s];
        if (!page.renderer) {
            page.renderer = std::make_unique<render::FrameRenderer>(renderer_.width(), renderer_.height(), *page.fonts);
            page.canvas = std::make_unique<Canvas>(float(renderer_.width()), float(renderer_.height()), *page.fonts);
            page.canvas->set_record_text(false);
        }
        return page;
    }

    /// Page shot s at t s from its start: the page laid out at the zoom level nearest the
    /// zoom's scale now, scaled the rest of the way (1:1 at rest) and placed on whole pixels.
    void draw_zoomed_page(PageShot& page, std::size_t s, double t) {
        const Shot& shot = lesson_.shots[s];
        Canvas& c = *page.canvas;
        c.clear();
        const float W = c.width(), H = c.height();
        const PagePlacement at = place_page(shot, t, W, H, page_reserved(c, shot));
        auto it = page.levels.find(at.level);
        if (it == page.levels.end()) {
            Canvas laid(at.layout_w, at.layout_h, *page.fonts);
            sources_.draw_page(s, laid);
            it = page.levels.emplace(at.level, laid.list()).first;
        }
        c.fill_rect(c.bounds(), render::theme::card);
        c.push_clip(c.bounds());
        c.append(it->second, at.scale, {at.dx, at.dy});
        c.pop_clip();
        if (!shot.zoom || shot.zoom->region.empty() || at.zoom.progress <= 0) return;
        // A zoom onto a region fades out the rest of the page as it goes in.
        const render::Color veil = render::theme::page.with_alpha(float(at.zoom.progress));
        c.fill_rect({0, 0, W, std::max(0.0f, at.y0)}, veil);
        c.fill_rect({0, at.y1, W, std::max(0.0f, H - at.y1)}, veil);
        c.fill_rect({0, at.y0, std::max(0.0f, at.x0), at.y1 - at.y0}, veil);
        c.fill_rect({at.x1, at.y0, std::max(0.0f, W - at.x1), at.y1 - at.y0}, veil);
    }

    /// Card s's page picture, laid out at its mat's size.
    const render::DrawList& picture(std::size_t s) {
        if (picture_for_ != s) {
            const render::Rect area = card_picture_area(canvas_);
            Canvas page(area.w, area.h, canvas_.fonts());
            sources_.draw_page(s, page);
            picture_ = page.list();
            picture_for_ = s;
        }
        return picture_;
    }

    /// Simulated s per video s at frame j of a clip (from its neighbour's time).
    double speed_at(const PlannedShot& p, std::size_t j) const {
        if (p.frames() < 2) return 1.0;
        const std::size_t a = j + 1 < p.frames() ? j : j - 1;
        return (p.times[a + 1] - p.times[a]) * plan_.fps;
    }

    static int sample_at(const render::View& view, double t_s) {
        const Trace& trace = view.runs.front()->trace;
        const auto last = static_cast<long>(trace.size()) - 1;
        return static_cast<int>(std::clamp(std::lround(t_s * trace.rate_hz), 0L, last));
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
    LaidOutShot laid_;  // the shot being drawn: its view, frame plan and layout
    std::size_t layout_shot_ = kNone;
    std::optional<render::FramePlan> card_plan_;  // a card still's view's frame plan
    std::size_t card_plan_for_ = kNone;
    std::optional<WavePlan> wave_plan_;
    std::size_t wave_shot_ = kNone;
    Image current_, previous_;
    std::size_t previous_for_ = kNone;  // the shot whose fade `previous_` serves
    std::map<std::size_t, PageShot> page_shots_;  // by shot
    render::DrawList picture_;
    std::size_t picture_for_ = kNone;   // the card whose page `picture_` is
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
