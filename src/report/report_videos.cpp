#include "report/report_videos.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "render/font.hpp"
#include "render/frame_renderer.hpp"
#include "render/image.hpp"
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

/// Thrown in a pipeline when another one failed: it stops there and its error is dropped.
struct Stopped {};

/// What the pipelines share. Per frame each touches only atomics; the mutex guards the first
/// error and the printing of a progress line.
struct Shared {
    explicit Shared(const VideoJobs& j) : jobs(j) {}
    const VideoJobs& jobs;
    video::Mp4Writer::Settings settings;
    std::atomic<std::size_t> next{0};       // index of the next video to take
    std::atomic<int> frames_done{0};        // over all videos
    int total_frames = 0;
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex mutex;
    Clock::time_point start = Clock::now();
    std::atomic<Clock::rep> last_line{0};   // Clock ticks of the last progress line
    std::atomic<int> videos_done{0};

    void fail(std::exception_ptr e) {
        std::lock_guard lock(mutex);
        if (!error) error = std::move(e);
        failed = true;
    }
};

/// One video, start to end, on the calling thread: a fresh atlas and renderer, so its frames
/// are drawn as if it were the only video.
void render_one(Shared& s, std::size_t v) {
    const VideoJobs& jobs = s.jobs;
    const ScenarioRuns& r = (*jobs.runs)[v];
    const VideoView vv(*jobs.video, r);
    render::FontAtlas fonts;
    render::FrameRenderer renderer(s.settings.width, s.settings.height, fonts);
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
            if (s.failed.load()) throw Stopped{};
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
    ++s.videos_done;
}

void pipeline(Shared& s) {
    try {
        for (std::size_t v = s.next++; v < s.jobs.runs->size() && !s.failed.load(); v = s.next++) render_one(s, v);
    } catch (const Stopped&) {
    } catch (...) {
        s.fail(std::current_exception());
    }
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
    std::vector<std::thread> threads;
    for (int i = 0; i < std::max(1, jobs.pipelines); ++i) {
        try {
            threads.emplace_back([&s] { pipeline(s); });
        } catch (...) {  // no thread to be had: the others stop too
            s.fail(std::current_exception());
            break;
        }
    }
    for (std::thread& t : threads) t.join();
    if (s.error) std::rethrow_exception(s.error);
    return s.frames_done.load();
}

}  // namespace stickslip::report
