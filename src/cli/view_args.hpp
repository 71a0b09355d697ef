#pragma once
// The view flags of `video` and `frame` as parsed (no renderer needed): the executable
// parses them, the drawing modules (draw_module.hpp) use them.
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace stickslip::cli {

struct ViewOptions {
    std::string scenario_file;
    /// The runs shown: one (single layout), two (compare layout: side by side, full height) or
    /// more (quad layout); empty: the scenario's.
    std::vector<std::string> controllers;
    bool quad = false;       ///< all runs of the scenario (quad layout)
    std::string size = "1280x720";
};

/// What a --size is for: a still image (the renderer's limits) or a video frame (the
/// encoder's limits too).
enum class SizeFor { Image, Video };
/// --size's help text, with the limits the size is checked against.
std::string size_help(SizeFor what);
/// --preset's help text: x264's preset names, each of which the encoder accepts.
std::string preset_help();

/// Adds the scenario argument, --controller, --quad and --size to a subcommand.
void add_view_options(CLI::App& cmd, ViewOptions& options, SizeFor size_for);

/// Adds --gl auto|egl|osmesa (the GL back end) to a subcommand that draws.
void add_gl_option(CLI::App& cmd, std::string& gl);
/// Puts a given --gl into STICKSLIP_GL, which every renderer of the process reads, on any
/// thread; called before the drawing module is opened, while there is one thread.
void use_gl_flag(const std::string& gl);

}  // namespace stickslip::cli
