#pragma once
// What `video` and `frame` share: which runs to show, at what size, and the mapping from
// video time to trace samples (so a still is the very frame the video has at that time).
#include <memory>
#include <string>
#include <vector>

#include "cli/view_args.hpp"
#include "render/frame_renderer.hpp"
#include "sim/scenario.hpp"
#include "sim/simulate.hpp"

namespace stickslip::cli {

/// Parses "WxH" and checks it with the renderer (even sizes, 64..8192): InputError otherwise.
std::pair<int, int> parse_size(const std::string& text);

/// A loaded scenario, its runs at the step rate (one trace sample per step) and the view.
struct PreparedView {
    Scenario scenario;
    std::vector<RunResult> runs;
    render::View view;
    double trace_rate_hz() const { return runs.front().trace.rate_hz; }
};

/// Loads and simulates what the options ask for. Without --controller or --quad: the quad
/// view when the scenario has several controllers, else its single run.
std::unique_ptr<PreparedView> prepare_view(const ViewOptions& options);

/// Trace sample shown by video frame `frame` at `fps` frames/s and `speed` simulated seconds
/// per video second.


}  // namespace stickslip::cli
