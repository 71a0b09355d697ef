// String runs (docs/model.md §8) drawn with GL: every element of the pipe takes its own torque colour,
// and golden images of the string views (single with the depth-time plot, quad).
#include <gtest/gtest.h>

#include "golden_util.hpp"
#include "io/scenario_json.hpp"
#include "render/frame_renderer.hpp"
#include "render/image_compare.hpp"
#include "synthetic_string.hpp"

namespace stickslip::render {
namespace {

constexpr int kStringW = 320, kStringH = 360;

// The scene alone, a ten-element string whose lower half carries `lower` and upper half `upper`.
Image pipe_image(double lower, double upper) {
    static FrameRenderer renderer(kStringW, kStringH);
    static const std::vector<double> depth = {0, 100, 200, 300, 400, 500, 600, 700, 800, 900, 1000};
    static const std::vector<double> twist(10, 0.0);
    static std::vector<double> torque(10);
    for (std::size_t e = 0; e < 10; ++e) torque[e] = e < 5 ? upper : lower;
    SceneState s;
    // The stripe (body angle 0) turned to the back, so the front of the pipe shows its colour.
    s.phi_b = s.phi_r = 62.0 * M_PI / 180.0 + M_PI;
    s.string = {10, twist.data(), torque.data(), depth.data()};
    SceneStyle style;
    style.torque_max_Nm = 10000;
    Canvas c(kStringW, kStringH);
    c.fill_rect(c.bounds(), Color::hex(0xFFFFFF));
    c.scene({0, 0, kStringW, kStringH}, s, style);
    return renderer.render(c);
}

// Red minus green at the front of the pipe at height y (scene units): large for crimson.
int redness(const Image& img, float y) {
    const auto cam = rig_camera(float(kStringW) / float(kStringH));
    const float a = 62.0f * float(M_PI) / 180.0f;
    const Vec2 p = project_to_viewport(cam, {0, 0, kStringW, kStringH}, 0.2f * std::cos(a), y, 0.2f * std::sin(a));
    const std::uint8_t* px = img.pixel(int(p.x), int(p.y));
    return int(px[0]) - int(px[1]);
}

TEST(StringScene, EachElementTakesItsOwnTorqueColour) {
    // Heights on plain pipe (the tool joints sit at 3.61, 4.87, 6.13 and 7.39).
    const float low_on_pipe = 3.0f, high_on_pipe = 8.0f;
    const Image bottom_loaded = pipe_image(10000, 0);
    const Image top_loaded = pipe_image(0, 10000);
    EXPECT_GT(redness(bottom_loaded, low_on_pipe), redness(bottom_loaded, high_on_pipe) + 60);
    EXPECT_GT(redness(top_loaded, high_on_pipe), redness(top_loaded, low_on_pipe) + 60);
    // Uniform torque: the same colour at both heights (only the lighting differs a little).
    const Image uniform = pipe_image(10000, 10000);
    EXPECT_NEAR(redness(uniform, low_on_pipe), redness(uniform, high_on_pipe), 15);
}

struct StringRuns {
    Scenario sc = test::synthetic_string_scenario(30.0, 20);
    std::vector<RunResult> runs = [this] {
        std::vector<RunResult> r;
        for (ControllerKind k : {ControllerKind::Pid, ControllerKind::Smc, ControllerKind::TfSmc, ControllerKind::TfSmcPid}) {
            r.push_back(test::synthetic_string_run(sc, k));
        }
        return r;
    }();
};

const StringRuns& string_runs() {
    static const StringRuns r;
    return r;
}

FrameRenderer& hd_renderer() {
    static FrameRenderer renderer(1280, 720);
    return renderer;
}

// At 9.4 s the bit of the PID run has just broken free: the torque drop runs up the pipe.
constexpr int kSample = 940;

TEST(Golden, StringSingleView) {
    const StringRuns& r = string_runs();
    const View view{&r.sc, {&r.runs[0]}, Layout::Single};
    test::expect_golden("string_single", downsample(hd_renderer().render(view, kSample), 2));
}

TEST(Golden, StringQuadView) {
    const StringRuns& r = string_runs();
    const View view{&r.sc, {&r.runs[0], &r.runs[1], &r.runs[2], &r.runs[3]}, Layout::Quad};
    test::expect_golden("string_quad", downsample(hd_renderer().render(view, kSample), 2));
}

// The drilling sequence (issue 18), simulated: the seven controllers at 30 s, the bit on bottom
// since 20 s (the tag-bottom line) with W_ob half built; textbook Z-Torque already rings. The
// shared torque axis stays readable: no step start, no spike.
TEST(Golden, DrillingSequenceSevenTiles) {
    const Scenario sc = load_scenario(STICKSLIP_SOURCE_DIR "/scenarios/string-drilling-nominal.json");
    ASSERT_EQ(sc.controllers.size(), 7u);
    std::vector<RunResult> runs;
    for (const ControllerSpec& c : sc.controllers) runs.push_back(simulate(sc, c));
    View view{&sc, {}, Layout::Quad};
    for (const RunResult& r : runs) view.runs.push_back(&r);
    FrameRenderer renderer(1280, 720);
    test::expect_golden("drilling_seven", downsample(renderer.render(view, 3000), 2));
}

}  // namespace
}  // namespace stickslip::render
