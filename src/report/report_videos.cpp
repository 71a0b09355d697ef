#include "report/report_videos.hpp"

#include "report/page_kit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <optional>
#include <thread>

#include "render/font.hpp"
#include "render/frame_renderer.hpp"
#include "render/image.hpp"
#include "run/runner.hpp"
#include "report/data_files.hpp"
#include "report/video_view.hpp"
#include "video/pipeline.hpp"
#include "video/yuv420.hpp"

namespace stickslip::report {

namespace {

using Clock = std::chrono::steady_clock;

std::string format_duration(double s) {
    char buf[32];
    if (s >= 60)
        std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
    else
        std::snprintf(buf, sizeof buf, "%.0f s", std::ceil(s));
    return buf;
}

/// Thrown in a video when one of a lower index failed: that error is the one reported, so
/// this one stops at its next frame and its error is dropped.
struct Stopped {};

/// What the pipelines share. Per frame each touches only atomics; the mutex guards the
/// printing of a progress line.
struct Shared {
    explicit Shared(const VideoJobs& j) : jobs(j) {}
    const VideoJobs& jobs;
    video::Mp4Writer::Settings settings;
    std::atomic<int> frames_done{0};        // over all videos
    int total_frames = 0;
    std::atomic<std::size_t> lowest_failed{SIZE_MAX};  // index of the lowest failed video
    std::mutex mutex;
    Clock::time_point start = Clock::now();
    std::atomic<Clock::rep> last_line{0};   // Clock ticks of the last progress line

    void fail(std::size_t v) {
        std::size_t lowest = lowest_failed.load();
        while (v < lowest && !lowest_failed.compare_exchange_weak(lowest, v)) {}
    }
};

/// One pipeline, the state of a worker of the runner: the atlas and renderer of the video it
/// draws. Each video starts both afresh: where a glyph lands depends on what the atlas drew
/// before, so a video's bytes would otherwise depend on which pipeline took it.
struct Pipeline {
    std::optional<render::FontAtlas> fonts;
    std::optional<render::FrameRenderer> renderer;

    render::FrameRenderer& start_video(int width, int height) {
        renderer.reset();  // before its atlas
        fonts.emplace();
        return renderer.emplace(width, height, *fonts);
    }
};

/// One video, start to end, on the pipeline's thread, drawn as if it were the only video.
void render_one(Shared& s, Pipeline& pipeline, std::size_t v) {
    const VideoJobs& jobs = s.jobs;
    const ScenarioRuns& r = (*jobs.runs)[v];
    const VideoView vv(*jobs.video, r, string_torque_scale(*jobs.runs));  // the cover's colours
    render::FrameRenderer& renderer = pipeline.start_video(s.settings.width, s.settings.height);
    char head[160];
    std::snprintf(head, sizeof head, "video %zu/%zu %s (%s view)", v + 1, jobs.runs->size(), r.scenario().name.c_str(),
                  r.scenario().drive.open_loop ? "single" : "quad");
    int counted = 0;  // this video's frames already in s.frames_done
    video::encode_video(
        s.settings, jobs.dir / video_file(r.scenario()), vv.frame_count(),
        [&](int i, video::Yuv420Frame& picture) {
            // The path of `stickslip video`: the next frame drawn before this one is converted.
            const video::Yuv420Planes planes = picture.planes();
            const std::optional<int> next = i + 1 < vv.frame_count() ? std::optional(vv.sample_of(i + 1)) : std::nullopt;
            renderer.render_rows_ahead(vv.view(), vv.sample_of(i), next, [&](const render::PixelRows& band) {
                video::rgb_to_yuv420(band.pixels, 4, band.stride, band.first_row, band.rows, planes);
            });
        },
        [&](int done, int count, double) {
            if (s.lowest_failed.load() < v) throw Stopped{};
            const int all_done = s.frames_done.fetch_add(done - counted) + (done - counted);
            counted = done;
            if (!jobs.say) return;
            const Clock::rep now = Clock::now().time_since_epoch().count();
            Clock::rep last = s.last_line.load();
            const auto gap = std::chrono::duration_cast<Clock::duration>(std::chrono::milliseconds(200)).count();
            if (done != count && now - last < gap) return;
            if (!s.last_line.compare_exchange_strong(last, now)) return;  // another pipeline prints this one
            const double elapsed = std::chrono::duration<double>(Clock::now() - s.start).count();
            const double left = all_done > 0 ? elapsed / all_done * (s.total_frames - all_done) : 0.0;
            char line[400];
            std::snprintf(line, sizeof line, "%s: frame %d/%d%s, %s", head, done, count,
                          jobs.also ? jobs.also().c_str() : "",
                          all_done > 0 ? ("about " + format_duration(left) + " left").c_str() : "estimating time left");
            std::lock_guard lock(s.mutex);
            jobs.say(line);
        },
        jobs.cancel);
    // The poster index.html shows before playback: the same view halfway through.
    render::Image poster(s.settings.width, s.settings.height);
    vv.render_sample(renderer, vv.poster_sample(), poster.rgb.data());
    render::write_png((jobs.dir / poster_file(r.scenario())).string(), poster);
}

}  // namespace

int video_pipelines(int jobs, std::size_t videos) {
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const int wanted = jobs > 0 ? jobs : static_cast<int>(std::max(1u, cores / kCoresPerPipeline));
    return std::max(1, std::min(wanted, static_cast<int>(videos)));
}

int render_videos(const VideoJobs& jobs) {
    Shared s(jobs);
    s.settings = encoder_settings(*jobs.video);
    for (const ScenarioRuns& r : *jobs.runs) s.total_frames += video_frames(*jobs.video, r);
    run::Options options;
    options.threads = std::max(1, jobs.pipelines);
    options.cancel = jobs.cancel;
    // A pipeline is a worker of the shared runner; a cancel there is an Interrupted too.
    run::for_each_job_with_state(
        jobs.runs->size(), [] { return Pipeline{}; },
        [&](Pipeline& pipeline, std::size_t v) {
            try {
                render_one(s, pipeline, v);
            } catch (const Stopped&) {
                throw;
            } catch (...) {
                s.fail(v);  // the videos after this one stop at their next frame
                throw;
            }
        },
        options);
    return s.frames_done.load();
}

}  // namespace stickslip::report
