#pragma once
// Running a check: every scenario's controllers simulated, the frames and pages rendered,
// each item compared with its baseline (images: the renderer's exact-then-tolerance rule;
// metrics: MetricTolerances), on the shared parallel runner. Items are independent: one
// failing (or its run diverging) fails that item only.
#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "check/check_spec.hpp"

namespace stickslip::check {

enum class ItemKind { Metrics, Frame, Page };

struct ItemResult {
    std::string scenario;          ///< the scenario's name (JUnit class name)
    std::string name;              ///< "frame-t20s-quad-640x360.png", "metrics pid"
    ItemKind kind = ItemKind::Frame;
    bool passed = false;
    bool missing = false;          ///< no baseline for it
    std::string figures;           ///< pass or fail figures, one line
    std::vector<std::string> files;  ///< actual, expected, diff written for a failure
    std::string diff_file;         ///< the amplified difference image, if written
    /// With update: "kept" (within tolerance of the old baseline) or "written".
    std::string update_note;

    /// "nominal/frame-t20s-quad-640x360.png"
    std::string id() const { return scenario + "/" + name; }
};

struct CheckOptions {
    std::filesystem::path baseline;  ///< baseline folder
    std::filesystem::path out;       ///< failure output folder (check only)
    bool update = false;             ///< write the actual results as the new baselines
    int threads = 0;                 ///< 0: every core; the results do not depend on it
    const std::atomic<bool>* cancel = nullptr;
    /// Progress lines for a terminal; empty: quiet.
    std::function<void(const std::string& line)> progress;
};

struct CheckSummary {
    std::vector<ItemResult> items;   ///< per scenario: metrics per controller, frames, pages
    int failed = 0;
    double seconds = 0.0;            ///< wall time
    /// The GL renderer that drew the images (GL_RENDERER; empty when none were drawn), and
    /// when the baselines' marker names another one, a line that says so.
    std::string renderer;
    std::string renderer_note;
};

/// Whether the check draws anything (frames or pages), so needs a GL back end.
bool draws_images(const CheckSpec& spec);

/// Runs the check (or the update) described by `spec`. Throws InputError for refused
/// folders (before any work), RuntimeFailure for I/O errors on the outputs, run::Cancelled.
CheckSummary run_check(const CheckSpec& spec, const CheckOptions& options);

/// Every `every`-th sample of a trace, as a trace at `rate_hz`: the same samples simulate()
/// records at that rate (a divisor of the step rate), so one run at the step rate serves
/// both the frames and the pages.
Trace decimate_trace(const Trace& trace, long every, double rate_hz);

/// The command that writes the baselines, for messages and the marker file.
std::string update_command(const CheckSpec& spec, const std::filesystem::path& baseline);

}  // namespace stickslip::check
