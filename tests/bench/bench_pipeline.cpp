// The video pipeline against the encoder alone, on the same frames (issue 3's goal: the
// pipeline at least 0.8x the encoder alone, so rendering is never the bottleneck).
//
// The frames are those of `stickslip video` at its defaults (1280x720, 30 fps, crf 20, x264
// medium) for the first 10 s of the nominal scenario: single (TF-SMC-PID) and quad.
// Each iteration measures, side by side under the same machine load:
//   render_fps    rendering and converting to 4:2:0 only;
//   encode_fps    Mp4Writer alone on the same pictures, rendered beforehand and held in memory;
//   pipeline_fps  encode_video, rendering on this thread while the encoder runs on its own.
// pipeline_over_encode is their ratio; same_bytes is 1 when both videos are byte-identical
// (they must be: the frames are); *_cores is the process's CPU time over the wall time.
// Each on every GL back end (/egl: EGL surfaceless, /osmesa) and read path (/sync: read back
// after drawing, render_rows, which is what `stickslip video` does on llvmpipe; /ring: the
// next frame drawn before this one is read, through the pixel-buffer ring, render_rows_ahead
// with ReadBack::Ring, what it does on a GPU).
// Run: build/tests/bench/bench_pipeline --benchmark_enable_random_interleaving=true
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "io/scenario_json.hpp"
#include "render/frame_renderer.hpp"
#include "sim/simulate.hpp"
#include "video/mp4_writer.hpp"
#include "video/pipeline.hpp"
#include "video/yuv420.hpp"

namespace {

using namespace stickslip;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kWidth = 1280, kHeight = 720, kFps = 30;
constexpr double kSeconds = 10.0;

struct Runs {
    Scenario scenario;
    std::vector<RunResult> runs;
};

// The nominal scenario cut to 10 s, simulated as `stickslip video` does (a sample per step).
const Runs& nominal() {
    static const Runs r = [] {
        Runs out;
        out.scenario = load_scenario(STICKSLIP_SOURCE_DIR "/scenarios/nominal.json");
        out.scenario.duration_s = kSeconds;
        SimulateOptions options;
        options.output_rate_hz = out.scenario.steps_per_second;
        for (const ControllerSpec& c : out.scenario.controllers) out.runs.push_back(simulate(out.scenario, c, options));
        return out;
    }();
    return r;
}

render::View view_of(const Runs& r, render::Layout layout) {
    render::View v{&r.scenario, {}, layout};
    if (layout == render::Layout::Quad) {
        for (const RunResult& run : r.runs) v.runs.push_back(&run);
    } else {
        v.runs.push_back(&r.runs.back());  // TF-SMC-PID
    }
    return v;
}

int sample_of(int frame, double rate_hz) { return static_cast<int>(std::lround(frame * rate_hz / kFps)); }

enum class Variant { Sync, Ring };

void render_picture(render::FrameRenderer& renderer, const render::View& view, int frame, int frames, double rate_hz,
                    bool ring, video::Yuv420Frame& picture) {
    const video::Yuv420Planes planes = picture.planes();
    const auto sink = [&](const render::PixelRows& band) {
        video::rgb_to_yuv420(band.pixels, 4, band.stride, band.first_row, band.rows, planes);
    };
    if (!ring) return renderer.render_rows(view, sample_of(frame, rate_hz), sink);
    const std::optional<int> next = frame + 1 < frames ? std::optional(sample_of(frame + 1, rate_hz)) : std::nullopt;
    renderer.render_rows_ahead(view, sample_of(frame, rate_hz), next, sink);
}

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// CPU time of the whole process (every thread), s.
double process_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string file_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void BM_PipelineVsEncoder(benchmark::State& state, render::Layout layout, render::GlBackend gl, Variant variant) {
    const bool ring = variant == Variant::Ring;
    const Runs& r = nominal();
    const render::View view = view_of(r, layout);
    const double rate = r.runs.front().trace.rate_hz;
    const int frames = static_cast<int>(std::lround(kSeconds * kFps));
    video::Mp4Writer::Settings settings;  // the `video` defaults: crf 20, x264 medium
    settings.width = kWidth;
    settings.height = kHeight;
    settings.fps = kFps;
    const fs::path dir = fs::temp_directory_path() / ("stickslip-bench-pipeline-" + std::to_string(::getpid()));
    fs::create_directories(dir);

    render::FontAtlas fonts;  // each video its own, as in `stickslip video`'s process
    render::FrameRenderer renderer(kWidth, kHeight, fonts, render::GlRequest{gl, std::nullopt});
    renderer.set_read_back(render::FrameRenderer::ReadBack::Ring);
    state.SetLabel(renderer.gl_info().backend);
    std::vector<video::Yuv420Frame> pictures(frames, video::Yuv420Frame(kWidth, kHeight));
    for (int k = 0; k < frames; ++k) render_picture(renderer, view, k, frames, rate, ring, pictures[k]);

    double render_s = 0, encode_s = 0, pipeline_s = 0, encode_cpu = 0, pipeline_cpu = 0;
    bool same = true;
    for (auto _ : state) {
        auto start = Clock::now();
        video::Yuv420Frame scratch(kWidth, kHeight);
        for (int k = 0; k < frames; ++k) render_picture(renderer, view, k, frames, rate, ring, scratch);
        render_s += seconds_since(start);

        start = Clock::now();
        double cpu = process_cpu_seconds();
        {
            video::Mp4Writer writer(dir / "encoder.mp4", settings);
            for (const video::Yuv420Frame& p : pictures) writer.write_frame(p);
            writer.finish();
        }
        encode_s += seconds_since(start);
        encode_cpu += process_cpu_seconds() - cpu;

        start = Clock::now();
        cpu = process_cpu_seconds();
        video::encode_video(settings, dir / "pipeline.mp4", frames, [&](int k, video::Yuv420Frame& picture) {
            render_picture(renderer, view, k, frames, rate, ring, picture);
        });
        const double t = seconds_since(start);
        pipeline_s += t;
        pipeline_cpu += process_cpu_seconds() - cpu;
        state.SetIterationTime(t);
        same = same && file_bytes(dir / "encoder.mp4") == file_bytes(dir / "pipeline.mp4");
    }
    const double n = static_cast<double>(state.iterations()) * frames;
    state.counters["render_fps"] = n / render_s;
    state.counters["encode_fps"] = n / encode_s;
    state.counters["pipeline_fps"] = n / pipeline_s;
    state.counters["pipeline_over_encode"] = encode_s / pipeline_s;
    state.counters["same_bytes"] = same ? 1 : 0;
    // Cores kept busy on average: how well the threads fill the machine.
    state.counters["encode_cores"] = encode_cpu / encode_s;
    state.counters["pipeline_cores"] = pipeline_cpu / pipeline_s;
    fs::remove_all(dir);
}

// Manual time = the pipeline's wall time; one iteration is 300 frames of each kind.
const bool registered = [] {
    for (const auto& [layout_name, layout] : {std::pair{"single", render::Layout::Single}, std::pair{"quad", render::Layout::Quad}})
        for (const render::GlBackend gl : render::gl_backends_built())
            for (const auto& [variant_name, variant] :
                 {std::pair{"sync", Variant::Sync}, std::pair{"ring", Variant::Ring}}) {
                const std::string name = std::string("BM_PipelineVsEncoder/") + layout_name + "/" +
                                         render::gl_backend_name(gl) + "/" + variant_name;
                benchmark::RegisterBenchmark(name.c_str(), BM_PipelineVsEncoder, layout, gl, variant)
                    ->UseManualTime()->Iterations(1)->Repetitions(3)->Unit(benchmark::kSecond);
            }
    return true;
}();

}  // namespace
