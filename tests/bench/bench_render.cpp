// Render-only frame rate of the video frames (no encoding): single and quad layouts at
// 1280x720 and 1920x1080, frames advancing through a synthetic 60 s run as a video would, on
// each GL back end (/egl: EGL surfaceless, /osmesa). Compare them in one run, interleaved:
//     LP_NUM_THREADS=0 bench_render --benchmark_repetitions=3 --benchmark_enable_random_interleaving=true
// Link: stickslip_render benchmark::benchmark_main (the tests/ include dir for the synthetic
// traces: target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR}/tests)).
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <ctime>
#include <string>

#include "render/frame_renderer.hpp"
#include "render/synthetic_trace.hpp"

namespace {

using namespace stickslip;

struct Data {
    Scenario scenario = test::synthetic_scenario(60.0);
    std::vector<RunResult> runs = test::synthetic_quad(scenario);
};

const Data& data() {
    static const Data d;
    return d;
}

void render_frames(benchmark::State& state, render::Layout layout, int width, int height, render::GlBackend gl) {
    const Data& d = data();
    render::View view{&d.scenario, {&d.runs[0]}, layout};
    if (layout == render::Layout::Quad) view.runs = {&d.runs[0], &d.runs[1], &d.runs[2], &d.runs[3]};
    render::FrameRenderer renderer(width, height, render::FontAtlas::shared(), render::GlRequest{gl, std::nullopt});
    state.SetLabel(renderer.gl_info().backend);
    render::Image frame;
    const int samples = static_cast<int>(d.runs[0].trace.size());
    // 30 fps at real speed: every 100 Hz sample / 30 fps -> 3.33 samples per frame.
    int k = 0;
    renderer.render(view, 0, frame);  // builds the static layer once, as a video's first frame does
    const std::clock_t cpu_start = std::clock();
    for (auto _ : state) {
        const int sample = static_cast<int>((static_cast<long long>(k) * 100 / 30) % samples);
        renderer.render(view, sample, frame);
        benchmark::DoNotOptimize(frame.rgb.data());
        ++k;
    }
    state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    // All threads (llvmpipe's rasterisers included): the share of the machine a frame takes.
    state.counters["cpu_ms_per_frame"] = double(std::clock() - cpu_start) / CLOCKS_PER_SEC * 1000.0 /
                                         double(std::max<benchmark::IterationCount>(state.iterations(), 1));
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}

void BM_RenderSingle720(benchmark::State& s, render::GlBackend gl) { render_frames(s, render::Layout::Single, 1280, 720, gl); }
void BM_RenderQuad720(benchmark::State& s, render::GlBackend gl) { render_frames(s, render::Layout::Quad, 1280, 720, gl); }
void BM_RenderSingle1080(benchmark::State& s, render::GlBackend gl) { render_frames(s, render::Layout::Single, 1920, 1080, gl); }
void BM_RenderQuad1080(benchmark::State& s, render::GlBackend gl) { render_frames(s, render::Layout::Quad, 1920, 1080, gl); }

// Each on every back end this build has. Wall time: llvmpipe may render on its own threads.
const bool registered = [] {
    for (const render::GlBackend gl : render::gl_backends_built()) {
        const std::string b = render::gl_backend_name(gl);
        const auto add = [&](const char* name, void (*fn)(benchmark::State&, render::GlBackend)) {
            benchmark::RegisterBenchmark((std::string(name) + "/" + b).c_str(), fn, gl)
                ->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
        };
        add("BM_RenderSingle720", BM_RenderSingle720);
        add("BM_RenderQuad720", BM_RenderQuad720);
        add("BM_RenderSingle1080", BM_RenderSingle1080);
        add("BM_RenderQuad1080", BM_RenderQuad1080);
    }
    return true;
}();

}  // namespace
