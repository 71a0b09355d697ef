// The GL back end chosen at run time, end to end through the built binary (each run is a
// fresh process, as the choice is made once per process): auto's order, a named back end that
// is missing (STICKSLIP_GL_HIDE stands for a machine without its library; an empty glvnd
// vendor list for one without Mesa's EGL), a bad device index, bad values, and the same
// frame from both back ends.
#ifdef STICKSLIP_HAVE_RENDER
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/image_compare.hpp"
#include "run_cli.hpp"

namespace fs = std::filesystem;
using stickslip::testing::Outcome;
using namespace stickslip::render;

namespace {

/// `env` (VAR=value ...) before the binary; the variables the tests change start unset.
Outcome run_env(const std::string& env, const std::string& args) {
    const std::string clean = "env -u STICKSLIP_GL -u STICKSLIP_EGL_DEVICE -u STICKSLIP_GL_HIDE " + env + " ";
    FILE* pipe = popen((clean + stickslip::testing::kCli + " " + args + " 2>&1").c_str(), "r");
    std::string out;
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

bool built(GlBackend b) {
    const auto all = gl_backends_built();
    return std::find(all.begin(), all.end(), b) != all.end();
}

/// The value of gl-info's line `key`.
std::string field(const std::string& out, const std::string& key) {
    const std::size_t at = out.find(key + " ");
    if (at == std::string::npos) return "";
    const std::size_t start = out.find_first_not_of(' ', at + key.size());
    return out.substr(start, out.find('\n', start) - start);
}

bool crashed(const Outcome& o) {
    return o.out.find("terminate called") != std::string::npos || o.out.find("Segmentation") != std::string::npos;
}

/// Whether EGL here lists a device that is not Mesa's software one (a GPU).
bool has_hardware_device(const std::string& gl_info) { return gl_info.find(" hardware ") != std::string::npos; }

/// The number of Mesa's software device in gl-info's device lines ("  N   software ..."), or -1.
int software_device(const std::string& gl_info) {
    std::size_t start = 0;
    while (start < gl_info.size()) {
        const std::size_t end = std::min(gl_info.find('\n', start), gl_info.size());
        const std::string line = gl_info.substr(start, end - start);
        if (line.rfind("  ", 0) == 0 && line.find(" software ") != std::string::npos) return std::stoi(line);
        start = end + 1;
    }
    return -1;
}

const std::string kScenario = STICKSLIP_SOURCE_DIR "/scenarios/nominal.json";

fs::path test_dir() {
    const fs::path d = fs::path(STICKSLIP_BINARY_DIR) / "test-gl-backend" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

TEST(GlBackendCli, AutoPrefersEglThenOsMesa) {
    const Outcome o = run_env("", "gl-info");
    ASSERT_EQ(o.exit_code, 0) << o.out;
    EXPECT_EQ(field(o.out, "request"), "auto");
    EXPECT_FALSE(field(o.out, "GL_RENDERER").empty()) << o.out;
    EXPECT_NE(field(o.out, "GL_VERSION").find("4."), std::string::npos) << o.out;  // 3.3 core asked, Mesa gives 4.5
    if (built(GlBackend::Egl)) {
        // 1. an EGL hardware device, 2. EGL surfaceless.
        const std::string expected = has_hardware_device(o.out) ? "EGL device" : "EGL surfaceless";
        EXPECT_EQ(field(o.out, "back end").rfind(expected, 0), 0u) << o.out;
        EXPECT_NE(o.out.find("EGL devices"), std::string::npos);
    }
    if (built(GlBackend::OsMesa)) {
        // 3. OSMesa, when EGL cannot start.
        const Outcome no_egl = run_env("STICKSLIP_GL_HIDE=egl", "gl-info");
        ASSERT_EQ(no_egl.exit_code, 0) << no_egl.out;
        EXPECT_EQ(field(no_egl.out, "back end"), "OSMesa") << no_egl.out;
        EXPECT_NE(field(no_egl.out, "GL_RENDERER").find("llvmpipe"), std::string::npos) << no_egl.out;
        const Outcome named = run_env("", "gl-info --gl osmesa");
        ASSERT_EQ(named.exit_code, 0) << named.out;
        EXPECT_EQ(field(named.out, "back end"), "OSMesa");
    }
}

TEST(GlBackendCli, NothingStartsExitsOneWithEveryReason) {
    const Outcome o = run_env("STICKSLIP_GL_HIDE=egl,osmesa", "gl-info");
    EXPECT_EQ(o.exit_code, 1) << o.out;
    EXPECT_NE(o.out.find("stickslip: failed: no GL back end could start"), std::string::npos) << o.out;
    if (built(GlBackend::Egl)) {
        EXPECT_NE(o.out.find("libEGL.so.1 cannot be opened (hidden by STICKSLIP_GL_HIDE"), std::string::npos) << o.out;
    }
    if (built(GlBackend::OsMesa)) {
        EXPECT_NE(o.out.find("OSMesa: libOSMesa.so.8 cannot be opened"), std::string::npos) << o.out;
    }
    EXPECT_FALSE(crashed(o)) << o.out;
}

TEST(GlBackendCli, NamedBackEndMissingExitsOneAndWritesNothing) {
    const fs::path dir = test_dir();
    // EGL named, its library hidden: no fall-back to OSMesa.
    const std::string png = (dir / "f.png").string();
    Outcome o = run_env("STICKSLIP_GL_HIDE=egl", "frame " + kScenario + " --time 5 --size 320x180 --gl egl --out " + png);
    EXPECT_EQ(o.exit_code, 1) << o.out;
    EXPECT_NE(o.out.find("the GL back end egl could not start"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("libEGL.so.1"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("libegl1"), std::string::npos) << o.out;  // the package to install
    EXPECT_FALSE(fs::exists(png));
    EXPECT_FALSE(crashed(o)) << o.out;
    // The same for OSMesa, named through the environment.
    o = run_env("STICKSLIP_GL=osmesa STICKSLIP_GL_HIDE=osmesa", "frame " + kScenario + " --time 5 --size 320x180 --out " + png);
    EXPECT_EQ(o.exit_code, 1) << o.out;
    EXPECT_NE(o.out.find("the GL back end osmesa could not start"), std::string::npos) << o.out;
    // The library it misses, or, in a build without it (CI's sanitizer build), that it has none.
    EXPECT_NE(o.out.find(built(GlBackend::OsMesa) ? "libOSMesa.so.8" : "this build has no OSMesa back end"),
              std::string::npos)
        << o.out;
    EXPECT_FALSE(fs::exists(png));
    // One line: the reason, no partial output, no crash.
    EXPECT_EQ(std::count(o.out.begin(), o.out.end(), '\n'), 1) << o.out;
}

TEST(GlBackendCli, MapFailsBeforeItsRunsWhenItCannotDraw) {
    // map.png comes after the runs: a back end that cannot start fails first, in no time.
    const fs::path dir = test_dir();
    const std::string map = STICKSLIP_SOURCE_DIR "/tests/map/fixtures/small.json";
    const Outcome o = run_env("STICKSLIP_GL_HIDE=egl,osmesa", "map " + map + " --out " + (dir / "m").string());
    EXPECT_EQ(o.exit_code, 1) << o.out;
    EXPECT_NE(o.out.find("no GL back end could start"), std::string::npos) << o.out;
    EXPECT_EQ(o.out.find("runs"), std::string::npos) << o.out;  // no progress, no runs
    EXPECT_FALSE(fs::exists(dir / "m"));
    // Its shards draw nothing and need no GL.
    const Outcome shard = run_env("STICKSLIP_GL_HIDE=egl,osmesa", "map " + map + " --out " + (dir / "s").string() + " --shard 0/4");
    EXPECT_EQ(shard.exit_code, 0) << shard.out;
}

TEST(GlBackendCli, EglWithoutMesaNamesTheMissingExtension) {
    if (!built(GlBackend::Egl)) GTEST_SKIP() << "no EGL back end in this build";
    // glvnd with no vendor library: EGL is there, Mesa's EGL is not.
    const Outcome o = run_env("__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json", "gl-info --gl egl");
    EXPECT_EQ(o.exit_code, 1) << o.out;
    EXPECT_NE(o.out.find("EGL lacks EGL_EXT_platform_base and EGL_MESA_platform_surfaceless"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("libegl-mesa0"), std::string::npos) << o.out;
    if (built(GlBackend::OsMesa)) {
        // auto goes on to OSMesa.
        const Outcome fallback = run_env("__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json", "gl-info");
        ASSERT_EQ(fallback.exit_code, 0) << fallback.out;
        EXPECT_EQ(field(fallback.out, "back end"), "OSMesa");
    }
}

TEST(GlBackendCli, DevicesByNumber) {
    if (!built(GlBackend::Egl)) GTEST_SKIP() << "no EGL back end in this build";
    const Outcome info = run_env("", "gl-info");
    ASSERT_EQ(info.exit_code, 0) << info.out;
    const int devices = std::stoi(field(info.out, "EGL devices"));
    ASSERT_GE(devices, 1) << info.out;  // Mesa always lists its software device
    // A device that does not exist: exit 1, with what EGL sees; also under auto (a device
    // asked for by number is never swapped for another).
    const std::string bad = std::to_string(devices + 3);
    for (const std::string gl : {"egl", "auto"}) {
        const Outcome o = run_env("STICKSLIP_EGL_DEVICE=" + bad, "gl-info --gl " + gl);
        EXPECT_EQ(o.exit_code, 1) << o.out;
        EXPECT_NE(o.out.find("EGL device " + bad + " does not exist: EGL sees " + std::to_string(devices)), std::string::npos)
            << o.out;
    }
    // Mesa's software device, by number.
    const int software = software_device(info.out);
    ASSERT_GE(software, 0) << info.out;
    const Outcome o = run_env("STICKSLIP_EGL_DEVICE=" + std::to_string(software), "gl-info --gl egl");
    ASSERT_EQ(o.exit_code, 0) << o.out;
    EXPECT_EQ(field(o.out, "back end"), "EGL device " + std::to_string(software) + " (software)") << o.out;
    EXPECT_NE(field(o.out, "GL_RENDERER").find("llvmpipe"), std::string::npos) << o.out;
}

TEST(GlBackendCli, BadValuesAreBadInput) {
    const fs::path dir = test_dir();
    const std::string png = (dir / "f.png").string();
    Outcome o = run_env("STICKSLIP_GL=vulkan", "frame " + kScenario + " --time 5 --size 320x180 --out " + png);
    EXPECT_EQ(o.exit_code, 2) << o.out;
    EXPECT_NE(o.out.find("STICKSLIP_GL=vulkan: expected auto, egl or osmesa"), std::string::npos) << o.out;
    o = run_env("", "frame " + kScenario + " --time 5 --size 320x180 --gl vulkan --out " + png);
    EXPECT_EQ(o.exit_code, 2) << o.out;
    EXPECT_NE(o.out.find("--gl"), std::string::npos) << o.out;
    for (const std::string dev : {"one", "-1", "2x"}) {
        o = run_env("STICKSLIP_EGL_DEVICE=" + dev, "gl-info");
        EXPECT_EQ(o.exit_code, 2) << dev << ": " << o.out;
        EXPECT_NE(o.out.find("STICKSLIP_EGL_DEVICE=" + dev + ": expected a device number"), std::string::npos) << o.out;
    }
    o = run_env("STICKSLIP_EGL_DEVICE=0", "gl-info --gl osmesa");
    EXPECT_EQ(o.exit_code, 2) << o.out;
    EXPECT_NE(o.out.find("names an EGL device, but the back end is osmesa"), std::string::npos) << o.out;
    EXPECT_FALSE(fs::exists(png));
    // The flag wins over the environment.
    if (built(GlBackend::OsMesa)) {
        o = run_env("STICKSLIP_GL=egl", "gl-info --gl osmesa");
        ASSERT_EQ(o.exit_code, 0) << o.out;
        EXPECT_EQ(field(o.out, "back end"), "OSMesa");
    }
}

TEST(GlBackendCli, SameFrameFromBothBackEnds) {
    if (!built(GlBackend::Egl) || !built(GlBackend::OsMesa)) GTEST_SKIP() << "one back end only in this build";
    const fs::path dir = test_dir();
    // Mesa's software device, so that a GPU on the machine does not draw the EGL frame.
    const int software = software_device(run_env("", "gl-info").out);
    ASSERT_GE(software, 0);
    const std::string device = std::to_string(software);
    const std::string args = "frame " + kScenario + " --time 21 --quad --size 640x360 --out ";
    const Outcome e = run_env("STICKSLIP_EGL_DEVICE=" + device, args + (dir / "egl.png").string() + " --gl egl");
    ASSERT_EQ(e.exit_code, 0) << e.out;
    const Outcome m = run_env("", args + (dir / "osmesa.png").string() + " --gl osmesa");
    ASSERT_EQ(m.exit_code, 0) << m.out;
    const CompareResult r = compare_images(read_png((dir / "egl.png").string()), read_png((dir / "osmesa.png").string()));
    std::printf("[gl] EGL against OSMesa, quad 640x360: %s\n", r.summary().c_str());
    EXPECT_TRUE(r.passed) << r.summary();
}

}  // namespace
#endif
