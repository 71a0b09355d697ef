// Check files: what is accepted, what it means, and every refusal naming the JSON path.
#include <gtest/gtest.h>
#include <unistd.h>

#include "check/check_spec.hpp"
#include "check_test_util.hpp"
#include "base/input_error.hpp"

namespace stickslip::check {
namespace {

namespace fs = std::filesystem;

fs::path fixture_dir() {
    static const fs::path dir = [] {
        // One folder per process: ctest runs these tests in parallel, each in its own process.
        const fs::path d = test::scratch("spec-" + std::to_string(::getpid()));
        test::write_text(d / "nominal.json", test::kNominal);
        test::write_text(d / "open-loop.json", test::kOpenLoop);
        return d;
    }();
    return dir;
}

CheckSpec parse(const std::string& text) { return parse_check(text, "check.json", fixture_dir()); }

/// The message of the refusal; fails the test if the text is accepted.
std::string refusal(const std::string& text) {
    try {
        parse(text);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "accepted: " << text;
    return "";
}

std::string one_scenario(const std::string& frames, const std::string& extra = "") {
    return R"({"scenarios": [{"scenario": "nominal.json", "frames": )" + frames + extra + "}]}";
}

TEST(CheckSpec, ShippedCheckFileReads) {
    const CheckSpec spec = load_check(fs::path(STICKSLIP_SOURCE_DIR) / "tests" / "check" / "paper.json");
    ASSERT_EQ(spec.scenarios.size(), 4u);
    for (const ScenarioCheck& s : spec.scenarios) {
        EXPECT_EQ(s.frames.size(), 3u) << s.scenario.name;
        ASSERT_EQ(s.pages.size(), 1u);
        EXPECT_EQ(s.pages[0].width, 960);
        EXPECT_EQ(s.pages[0].height, 540);
        for (const FrameItem& f : s.frames) EXPECT_EQ(f.width, 640);
    }
}

TEST(CheckSpec, FramesAndTheirViews) {
    const CheckSpec spec = parse(one_scenario(
        R"([{"time": 12.5, "size": "640x360"}, {"time": 30, "controller": "pid"}, {"time": 0, "view": "quad", "size": "320x180"}])"));
    const auto& f = spec.scenarios.at(0).frames;
    ASSERT_EQ(f.size(), 3u);
    EXPECT_EQ(f[0].layout, render::Layout::Quad);  // several controllers: the quad view, as `stickslip frame`
    EXPECT_EQ(f[0].name, "frame-t12.5s-quad-640x360.png");
    EXPECT_EQ(f[1].layout, render::Layout::Single);
    EXPECT_EQ(f[1].controller, ControllerKind::Pid);
    EXPECT_EQ(f[1].width, 1280);  // the frame command's default size
    EXPECT_EQ(f[1].name, "frame-t30s-pid-1280x720.png");
    EXPECT_EQ(f[2].name, "frame-t0s-quad-320x180.png");
}

TEST(CheckSpec, OpenLoopFramesShowItsOneRun) {
    const CheckSpec spec = parse(R"({"scenarios": [{"scenario": "open-loop.json", "frames": [{"time": 5}]}]})");
    EXPECT_EQ(spec.scenarios[0].frames[0].layout, render::Layout::Single);
    EXPECT_EQ(spec.scenarios[0].frames[0].name, "frame-t5s-open-loop-1280x720.png");
}

TEST(CheckSpec, EmptyFramesAllowedAndMetricsDefault) {
    const CheckSpec spec = parse(one_scenario("[]"));
    EXPECT_TRUE(spec.scenarios[0].frames.empty());
    EXPECT_TRUE(spec.scenarios[0].pages.empty());
    const auto defaults = default_tolerances();
    ASSERT_EQ(spec.scenarios[0].metrics.size(), metric_names().size());
    for (const auto& [name, t] : spec.scenarios[0].metrics) {
        EXPECT_TRUE(t.held) << name;
        EXPECT_EQ(t.abs, defaults.at(name).abs);
        EXPECT_EQ(t.rel, defaults.at(name).rel);
    }
    EXPECT_EQ(spec.image.channel_threshold, render::CompareTolerance{}.channel_threshold);
    EXPECT_EQ(spec.image.max_fraction_over, render::CompareTolerance{}.max_fraction_over);
}

TEST(CheckSpec, MetricTolerancesTopLevelThenPerScenario) {
    const CheckSpec spec = parse(R"({"metrics": {"ssi": {"rel": 0.01}, "itae": {"abs": 2}},
        "image_tolerance": {"channel_threshold": 8, "max_fraction_over": 0.001},
        "scenarios": [{"scenario": "nominal.json", "frames": [],
                       "metrics": {"itae": {"abs": 5, "rel": 0.1}, "observer_rmse_rad_s": "ignore"}}]})");
    const auto& m = spec.scenarios[0].metrics;
    EXPECT_EQ(m.at("ssi").rel, 0.01);
    EXPECT_EQ(m.at("ssi").abs, 0.0);  // an entry replaces the default: what it leaves out is 0
    EXPECT_EQ(m.at("itae").abs, 5.0);
    EXPECT_EQ(m.at("itae").rel, 0.1);
    EXPECT_FALSE(m.at("observer_rmse_rad_s").held);
    EXPECT_TRUE(m.at("p2p_rad_s").held);
    EXPECT_EQ(spec.image.channel_threshold, 8);
    EXPECT_EQ(spec.image.max_fraction_over, 0.001);
}

TEST(CheckSpec, PagesShorthandAndSize) {
    const CheckSpec spec = parse(one_scenario("[]", R"(, "pages": ["scenario", {"page": "scenario", "size": "960x540"}])"));
    ASSERT_EQ(spec.scenarios[0].pages.size(), 2u);
    EXPECT_EQ(spec.scenarios[0].pages[0].name, "page-scenario-1920x1080.png");
    EXPECT_EQ(spec.scenarios[0].pages[1].name, "page-scenario-960x540.png");
}

TEST(CheckSpec, UnknownKeysWithSuggestions) {
    std::string m = refusal(R"({"scenarioss": []})");
    EXPECT_NE(m.find("check.json: $.scenarioss"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'scenarios'"), std::string::npos) << m;
    m = refusal(one_scenario(R"([{"tim": 3}])"));
    EXPECT_NE(m.find("$.scenarios[0].frames[0].tim"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'time'"), std::string::npos) << m;
    m = refusal(one_scenario("[]", R"(, "metrics": {"sssi": {"abs": 1}})"));
    EXPECT_NE(m.find("$.scenarios[0].metrics.sssi"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'ssi'"), std::string::npos) << m;
    m = refusal(one_scenario("[]", R"(, "metrics": {"ssi": {"absolute": 1}})"));
    EXPECT_NE(m.find("$.scenarios[0].metrics.ssi.absolute"), std::string::npos) << m;
    m = refusal(one_scenario(R"([{"time": 3, "controller": "pdi"}])"));
    EXPECT_NE(m.find("$.scenarios[0].frames[0].controller"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'pid'"), std::string::npos) << m;
    m = refusal(one_scenario("[]", R"(, "pages": ["scenaro"])"));
    EXPECT_NE(m.find("$.scenarios[0].pages[0]"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'scenario'"), std::string::npos) << m;
    m = refusal(R"({"image_tolerance": {"treshold": 3}, "scenarios": []})");
    EXPECT_NE(m.find("$.image_tolerance.treshold"), std::string::npos) << m;
}

TEST(CheckSpec, TimesOutsideTheRun) {
    std::string m = refusal(one_scenario(R"([{"time": 60.5}])"));
    EXPECT_NE(m.find("$.scenarios[0].frames[0].time"), std::string::npos) << m;
    EXPECT_NE(m.find("<= 60"), std::string::npos) << m;
    m = refusal(one_scenario(R"([{"time": 1}, {"time": -1}])"));
    EXPECT_NE(m.find("$.scenarios[0].frames[1].time"), std::string::npos) << m;
    m = refusal(one_scenario(R"([{"size": "640x360"}])"));
    EXPECT_NE(m.find("$.scenarios[0].frames[0]"), std::string::npos) << m;
    EXPECT_NE(m.find("time"), std::string::npos) << m;
}

TEST(CheckSpec, SizesOutOfRange) {
    for (const char* size : {"32x32", "641x360", "9000x360", "640 by 360", "0x0"}) {
        const std::string m = refusal(one_scenario(std::string(R"([{"time": 1, "size": ")") + size + "\"}]"));
        EXPECT_NE(m.find("$.scenarios[0].frames[0].size"), std::string::npos) << size << ": " << m;
    }
    const std::string m = refusal(one_scenario("[]", R"(, "pages": [{"page": "scenario", "size": "640x640"}])"));
    EXPECT_NE(m.find("$.scenarios[0].pages[0].size"), std::string::npos) << m;
    EXPECT_NE(m.find("16:9"), std::string::npos) << m;
}

TEST(CheckSpec, NegativeTolerances) {
    std::string m = refusal(one_scenario("[]", R"(, "metrics": {"ssi": {"abs": -0.1}})"));
    EXPECT_NE(m.find("$.scenarios[0].metrics.ssi.abs"), std::string::npos) << m;
    EXPECT_NE(m.find(">= 0"), std::string::npos) << m;
    m = refusal(R"({"metrics": {"itae": {"rel": -1}}, "scenarios": [{"scenario": "nominal.json", "frames": []}]})");
    EXPECT_NE(m.find("$.metrics.itae.rel"), std::string::npos) << m;
    m = refusal(R"({"image_tolerance": {"channel_threshold": -1}, "scenarios": [{"scenario": "nominal.json", "frames": []}]})");
    EXPECT_NE(m.find("$.image_tolerance.channel_threshold"), std::string::npos) << m;
    m = refusal(R"({"image_tolerance": {"max_fraction_over": -0.01}, "scenarios": [{"scenario": "nominal.json", "frames": []}]})");
    EXPECT_NE(m.find("$.image_tolerance.max_fraction_over"), std::string::npos) << m;
    m = refusal(one_scenario("[]", R"(, "metrics": {"ssi": {}})"));
    EXPECT_NE(m.find("$.scenarios[0].metrics.ssi"), std::string::npos) << m;
}

TEST(CheckSpec, OtherRefusals) {
    // The contract: "frames" is required (an empty list is fine).
    std::string m = refusal(R"({"scenarios": [{"scenario": "nominal.json"}]})");
    EXPECT_NE(m.find("$.scenarios[0].frames"), std::string::npos) << m;
    m = refusal(R"({"scenarios": [{"scenario": "missing.json", "frames": []}]})");
    EXPECT_NE(m.find("$.scenarios[0].scenario"), std::string::npos) << m;
    EXPECT_NE(m.find("no such file"), std::string::npos) << m;
    m = refusal(R"({"scenarios": [{"scenario": "open-loop.json", "frames": [{"time": 1, "controller": "pid"}]}]})");
    EXPECT_NE(m.find("has no 'pid' controller"), std::string::npos) << m;
    m = refusal(one_scenario(R"([{"time": 1, "controller": "pid", "view": "quad"}])"));
    EXPECT_NE(m.find("$.scenarios[0].frames[0].view"), std::string::npos) << m;
    m = refusal(one_scenario(R"([{"time": 1, "view": "single"}])"));
    EXPECT_NE(m.find("which controller"), std::string::npos) << m;
    m = refusal(one_scenario(R"([{"time": 1}, {"time": 1}])"));
    EXPECT_NE(m.find("$.scenarios[0].frames[1]"), std::string::npos) << m;
    m = refusal(R"({"scenarios": [{"scenario": "nominal.json", "frames": []}, {"scenario": "./nominal.json", "frames": []}]})");
    EXPECT_NE(m.find("$.scenarios[1]"), std::string::npos) << m;
    m = refusal(R"({"scenarios": []})");
    EXPECT_NE(m.find("$.scenarios"), std::string::npos) << m;
    m = refusal(one_scenario("[]", R"(, "metrics": {"ssi": "ignor"})"));
    EXPECT_NE(m.find("did you mean 'ignore'"), std::string::npos) << m;
}

}  // namespace
}  // namespace stickslip::check
