#pragma once
// Check files (`stickslip check`): JSON -> validated CheckSpec. A check file names scenario
// files and, per scenario, the frames and report pages to hold as golden images and the
// tolerances of the metrics to hold. Validated like scenarios and report files: the first
// problem is an InputError (exit code 2) naming the file and JSON path; nothing is run or
// written before the whole file was read. Format: docs/check.md.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "check/metric_compare.hpp"
#include "render/frame_renderer.hpp"
#include "render/image_compare.hpp"
#include "sim/scenario.hpp"

namespace stickslip::check {

/// One still as `stickslip frame SCENARIO --time T [--controller C | --quad] --size WxH` draws it.
struct FrameItem {
    double time_s = 0.0;                      ///< simulated time, s (0 .. the scenario's duration)
    int width = 1280, height = 720;           ///< px
    render::Layout layout = render::Layout::Quad;
    std::optional<ControllerKind> controller; ///< the single view's run; nullopt for the quad view
    std::string name;                         ///< baseline file name, "frame-t20s-quad-640x360.png"
};

/// The scenario's page of the comparison report (`stickslip report`'s pages/NN-<name>.png).
struct PageItem {
    int width = 1920, height = 1080;          ///< px, 16:9
    std::string name;                         ///< "page-scenario-960x540.png"
};

struct ScenarioCheck {
    std::filesystem::path file;               ///< as resolved against the check file's folder
    std::string file_text;                    ///< as written in the check file, for messages
    std::string json_path;                    ///< "$.scenarios[2]", for messages
    Scenario scenario;
    std::vector<FrameItem> frames;            ///< in file order
    std::vector<PageItem> pages;              ///< in file order
    MetricTolerances metrics;                 ///< every metric's tolerance (defaults filled in)
};

struct CheckSpec {
    std::filesystem::path file;               ///< the check file
    std::vector<ScenarioCheck> scenarios;     ///< in file order; names are unique
    render::CompareTolerance image;           ///< golden-image rule (exact, then this)
};

namespace check_limits {
inline constexpr std::size_t max_scenarios = 64;
inline constexpr std::size_t max_frames = 64;  ///< per scenario
inline constexpr std::size_t max_pages = 4;    ///< per scenario
inline constexpr std::size_t max_path_length = 4096;  ///< a scenario path, the editors' "$schema"
}  // namespace check_limits

/// The names a check file may give: a frame's "view", a page's "page", a metric's tolerance
/// "ignore" (each list's default first).
inline const std::vector<std::string>& frame_views() {
    static const std::vector<std::string> names = {"single", "quad"};
    return names;
}
inline const std::vector<std::string>& check_pages() {
    static const std::vector<std::string> names = {"scenario"};
    return names;
}
inline const std::vector<std::string>& tolerance_words() {
    static const std::vector<std::string> names = {"ignore"};
    return names;
}

/// Reads and validates a check file and every scenario file it names.
CheckSpec load_check(const std::filesystem::path& file);

/// The same for text in memory; scenario paths are resolved against `base_dir`.
CheckSpec parse_check(std::string_view text, std::string_view file_name, const std::filesystem::path& base_dir);

}  // namespace stickslip::check
