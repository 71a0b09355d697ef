#include "cli/view_args.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>

// Constants only (header-only): the executable checks no size itself, but says the limits.
#include "render/frame_size.hpp"
#include "video/mp4_writer.hpp"

namespace stickslip::cli {

std::string size_help(SizeFor what) {
    using namespace render;
    std::string limits;
    if (what == SizeFor::Image) {
        limits = std::to_string(kMinFrameSize) + " to " + std::to_string(kMaxFrameSize) + " each way";
    } else {  // both the renderer's and the encoder's limits
        const std::string min = std::to_string(std::max(kMinFrameSize, video::kMinSide));
        limits = min + " to " + std::to_string(std::min(kMaxFrameSize, video::kMaxWidth)) + " wide and " + min + " to " +
                 std::to_string(std::min(kMaxFrameSize, video::kMaxHeight)) + " high";
    }
    return std::string(what == SizeFor::Image ? "Image" : "Frame") + " size WxH in pixels, even numbers, " + limits +
           " (default 1280x720)";
}

std::string preset_help() {
    std::string names;
    for (const std::string_view p : video::kX264Presets) names += (names.empty() ? "" : ", ") + std::string(p);
    return "x264 preset: " + names + " (default medium)";
}

void add_view_options(CLI::App& cmd, ViewOptions& o, SizeFor size_for) {
    cmd.add_option("scenario", o.scenario_file, "Scenario file (JSON)")->required();
    auto* one = cmd.add_option("--controller", o.controllers,
                               "Show this controller; once: alone (single layout), twice: the two side by side, full "
                               "height (compare layout), more: those in the quad layout")
                    ->allow_extra_args(false);
    auto* quad = cmd.add_flag("--quad", o.quad, "Show the scenario's controllers side by side, in sync (quad layout: up to 8, in 2 x 2 or 4 x 2)");
    one->excludes(quad);
    quad->excludes(one);
    cmd.add_option("--size", o.size, size_help(size_for));
}

void add_gl_option(CLI::App& cmd, std::string& gl) {
    cmd.add_option("--gl", gl,
                   "GL back end: auto (default: an EGL GPU, else EGL on the CPU, else OSMesa), egl or osmesa; "
                   "the same as STICKSLIP_GL, which it overrides")
        ->check(CLI::IsMember({"auto", "egl", "osmesa"}));
}

void use_gl_flag(const std::string& gl) {
    if (!gl.empty()) ::setenv("STICKSLIP_GL", gl.c_str(), 1);
}

}  // namespace stickslip::cli
