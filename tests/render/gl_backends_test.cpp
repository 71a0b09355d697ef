// The two GL back ends in one process: the same frames and pages from EGL (Mesa's software
// device, llvmpipe) and OSMesa (llvmpipe), renderers of both interleaved on one thread; and
// the environment's request. Which back end starts when (auto's order, missing libraries)
// is tested through the binary, one process per choice (tests/cli/gl_backend_cli_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <thread>

#include "render/frame_renderer.hpp"
#include "render/gl_context.hpp"
#include "render/image_compare.hpp"
#include "synthetic_string.hpp"
#include "synthetic_trace.hpp"

namespace stickslip::render {
namespace {

bool built(GlBackend b) {
    const auto all = gl_backends_built();
    return std::find(all.begin(), all.end(), b) != all.end();
}

/// EGL on Mesa's software device (llvmpipe even where a GPU is), or nullopt.
std::optional<GlRequest> egl_software() {
    if (!built(GlBackend::Egl)) return std::nullopt;
    for (const EglDevice& d : survey_egl().devices)
        if (d.software) return GlRequest{GlBackend::Egl, d.index};
    return std::nullopt;
}

/// Sets an environment variable for one scope.
struct ScopedEnv {
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        if (value) ::setenv(name, value, 1);
        else ::unsetenv(name);
    }
    ~ScopedEnv() {
        if (old_) ::setenv(name_, old_->c_str(), 1);
        else ::unsetenv(name_);
    }
    const char* name_;
    std::optional<std::string> old_;
};

void expect_same(const Image& egl, const Image& osmesa, const std::string& what, int& identical) {
    const CompareResult r = compare_images(egl, osmesa);
    std::printf("[gl] EGL against OSMesa, %s: %s\n", what.c_str(), r.summary().c_str());
    EXPECT_TRUE(r.passed) << what << ": " << r.summary();
    identical += r.identical;
}

TEST(GlBackends, SameFramesAndPagesOnEglAndOsMesa) {
    const auto egl = egl_software();
    if (!egl || !built(GlBackend::OsMesa)) GTEST_SKIP() << "needs both back ends (EGL with Mesa's software device)";
    const Scenario sc = test::synthetic_scenario(30.0);
    const std::vector<RunResult> quad = test::synthetic_quad(sc);
    const View quad_view{&sc, {&quad[0], &quad[1], &quad[2], &quad[3]}, Layout::Quad};
    const Scenario ssc = test::synthetic_string_scenario(30.0);
    const RunResult string_run = test::synthetic_string_run(ssc, ControllerKind::Pid);
    const View string_view{&ssc, {&string_run}, Layout::Single};

    FontAtlas fonts_a, fonts_b;  // each renderer's own: the atlases grow alike
    FrameRenderer a(640, 360, fonts_a, *egl);
    FrameRenderer b(640, 360, fonts_b, GlRequest{GlBackend::OsMesa, std::nullopt});
    EXPECT_EQ(a.gl_info().backend.rfind("EGL device", 0), 0u) << a.gl_description();
    EXPECT_EQ(b.gl_info().backend, "OSMesa");
    EXPECT_TRUE(a.gl_info().software && b.gl_info().software);

    int identical = 0, compared = 0;
    Image ia, ib;
    // Frames one after the other on each (the incremental path), the two interleaved.
    for (const int sample : {0, 400, 1200, 2100, 2999}) {
        a.render(quad_view, sample, ia);
        b.render(quad_view, sample, ib);
        expect_same(ia, ib, "quad frame " + std::to_string(sample), identical);
        ++compared;
    }
    for (const int sample : {150, 1700}) {
        a.render(string_view, sample, ia);
        b.render(string_view, sample, ib);
        expect_same(ia, ib, "string frame " + std::to_string(sample), identical);
        ++compared;
    }
    Canvas page_a(640, 360, fonts_a), page_b(640, 360, fonts_b);
    for (Canvas* c : {&page_a, &page_b}) {
        c->fill_rect(c->bounds(), Color::hex(0xF4F1EA));
        c->text({20, 40}, "EGL and OSMesa: \xCF\x89_b 9.32 rad/s", TextStyle{});
        c->fill_rounded_rect({20, 80, 300, 200}, 12, Color::hex(0x1F5FA8, 200));
    }
    expect_same(a.render(page_a), b.render(page_b), "page", identical);
    ++compared;
    std::printf("[gl] %d of %d images byte-identical\n", identical, compared);
}

TEST(GlBackends, ContextsOfBothBackEndsTakeTurnsOnOneThread) {
    const auto egl = egl_software();
    if (!egl || !built(GlBackend::OsMesa)) GTEST_SKIP() << "needs both back ends";
    // A renderer made while the other back end's context is current, then each used after
    // the other: each call must draw with its own context (Mesa's dispatch is shared).
    const Scenario sc = test::synthetic_scenario(10.0);
    const RunResult run = test::synthetic_run(sc, ControllerKind::Pid);
    const View view{&sc, {&run}, Layout::Single};
    FrameRenderer first(320, 180, FontAtlas::shared(), GlRequest{GlBackend::OsMesa, std::nullopt});
    const Image before = first.render(view, 500);
    {
        FrameRenderer other(320, 180, FontAtlas::shared(), *egl);
        const Image e = other.render(view, 500);
        EXPECT_TRUE(compare_images(e, before).passed);
        EXPECT_TRUE(first.render(view, 500) == before);
        EXPECT_TRUE(compare_images(other.render(view, 500), before).passed);
    }
    EXPECT_TRUE(first.render(view, 500) == before);  // after the other context is gone
}

// Mesa 22.3's llvmpipe crashed inside its draws when two threads drew with contexts of one
// process at once (5 `report --jobs 4` in 165 on 2 loaded cores): software contexts take
// turns, a GPU's do not.
TEST(GlBackends, SoftwareContextsTakeTurnsAcrossThreads) {
    const std::unique_ptr<GlContext> a = create_gl_context();
    const std::unique_ptr<GlContext> b = create_gl_context();
    if (!a->info().software) GTEST_SKIP() << "a GPU's contexts draw at once: " << a->description();
    std::atomic<bool> b_drew{false};
    std::thread other;
    {
        const auto turn = a->software_turn();
        other = std::thread([&] {
            const auto own = b->software_turn();
            b_drew = true;
        });
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        EXPECT_FALSE(b_drew.load()) << "a second software context drew while the first held its turn";
    }
    other.join();
    EXPECT_TRUE(b_drew.load());
}

// Renderers on four threads at once draw what one draws alone.
TEST(GlBackends, RenderersOnSeveralThreadsDrawTheSameFrames) {
    const Scenario sc = test::synthetic_scenario(10.0);
    const RunResult run = test::synthetic_run(sc, ControllerKind::Pid);
    const View view{&sc, {&run}, Layout::Single};
    const std::vector<int> samples = {100, 200, 300, 400, 500, 600, 700, 800};
    std::vector<Image> alone;
    {
        FontAtlas fonts;
        FrameRenderer r(320, 180, fonts);
        for (int s : samples) alone.push_back(r.render(view, s));
    }
    std::vector<std::vector<Image>> drawn(4);
    std::vector<std::thread> threads;
    for (auto& out : drawn)
        threads.emplace_back([&] {
            FontAtlas fonts;  // each its own, as a report's video pipelines
            FrameRenderer r(320, 180, fonts);
            for (int s : samples) out.push_back(r.render(view, s));
        });
    for (std::thread& t : threads) t.join();
    for (const auto& out : drawn) {
        ASSERT_EQ(out.size(), alone.size());
        for (std::size_t i = 0; i < out.size(); ++i) EXPECT_TRUE(out[i] == alone[i]) << "sample " << samples[i];
    }
}

TEST(GlBackends, RequestFromTheEnvironment) {
    {
        ScopedEnv gl("STICKSLIP_GL", nullptr), dev("STICKSLIP_EGL_DEVICE", nullptr);
        EXPECT_EQ(gl_request_from_environment(), (GlRequest{GlBackend::Auto, std::nullopt}));
    }
    {
        ScopedEnv gl("STICKSLIP_GL", "egl"), dev("STICKSLIP_EGL_DEVICE", "2");
        EXPECT_EQ(gl_request_from_environment(), (GlRequest{GlBackend::Egl, 2}));
    }
    {
        ScopedEnv gl("STICKSLIP_GL", "osmesa"), dev("STICKSLIP_EGL_DEVICE", "");
        EXPECT_EQ(gl_request_from_environment(), (GlRequest{GlBackend::OsMesa, std::nullopt}));
    }
    for (const char* bad : {"EGL", "gpu", "osmesa "}) {
        ScopedEnv gl("STICKSLIP_GL", bad);
        EXPECT_THROW(gl_request_from_environment(), GlRequestError) << bad;
    }
    for (const char* bad : {"x", "-1", "1.5", "99999999999"}) {
        ScopedEnv gl("STICKSLIP_GL", nullptr), dev("STICKSLIP_EGL_DEVICE", bad);
        EXPECT_THROW(gl_request_from_environment(), GlRequestError) << bad;
    }
    EXPECT_EQ(parse_gl_backend("auto"), GlBackend::Auto);
    EXPECT_EQ(parse_gl_backend("egl"), GlBackend::Egl);
    EXPECT_EQ(parse_gl_backend("osmesa"), GlBackend::OsMesa);
    EXPECT_FALSE(parse_gl_backend("glx"));
    EXPECT_FALSE(gl_backends_built().empty());
}

TEST(GlBackends, ABackEndThatCannotStartSaysWhy) {
    if (!built(GlBackend::Egl)) GTEST_SKIP() << "no EGL back end in this build";
    // A device number past EGL's list: GlError naming it and what EGL sees.
    const int count = static_cast<int>(survey_egl().devices.size());
    try {
        create_gl_context(GlRequest{GlBackend::Egl, count + 5});
        ADD_FAILURE() << "a context on a device that does not exist";
    } catch (const GlError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("the GL back end egl could not start"), std::string::npos) << what;
        EXPECT_NE(what.find("EGL device " + std::to_string(count + 5) + " does not exist: EGL sees " + std::to_string(count)),
                  std::string::npos)
            << what;
    }
}

TEST(GlBackends, ABackEndLeftOutOfTheBuildSaysSo) {
    // A build with one back end (-DSTICKSLIP_OSMESA=OFF, or no libegl-dev) refuses the other
    // by name, and auto still starts.
    if (!built(GlBackend::OsMesa)) {
        try {
            create_gl_context(GlRequest{GlBackend::OsMesa, std::nullopt});
            ADD_FAILURE() << "an OSMesa context in a build without OSMesa";
        } catch (const GlError& e) {
            EXPECT_NE(std::string(e.what()).find("this build has no OSMesa back end"), std::string::npos) << e.what();
        }
    }
    if (!built(GlBackend::Egl)) {
        try {
            create_gl_context(GlRequest{GlBackend::Egl, std::nullopt});
            ADD_FAILURE() << "an EGL context in a build without EGL";
        } catch (const GlError& e) {
            EXPECT_NE(std::string(e.what()).find("not in this build"), std::string::npos) << e.what();
        }
    }
    EXPECT_NO_THROW(create_gl_context(GlRequest{}));
}

}  // namespace
}  // namespace stickslip::render
