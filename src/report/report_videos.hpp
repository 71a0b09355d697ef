#pragma once
// The report's videos, rendered and encoded on several pipelines at once. Each pipeline is a
// worker of the shared runner (run/runner.hpp) with its own renderer (GL context), buffers and
// encoder at the report's fixed x264 thread count, and each video gets a glyph atlas of its
// own: a video's bytes then depend neither on how many pipelines run nor on which pipeline
// takes it.
#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "report/report_spec.hpp"
#include "report/runs.hpp"

namespace stickslip::report {

/// Pipelines used for `videos` videos: `jobs` when positive, otherwise one per
/// kCoresPerPipeline cores (at least one); never more than there are videos.
int video_pipelines(int jobs, std::size_t videos);

/// Cores one pipeline keeps busy (x264's threads and the renderer), for the default above.
inline constexpr unsigned kCoresPerPipeline = 2;

struct VideoJobs {
    const VideoSettings* video = nullptr;
    const std::vector<ScenarioRuns>* runs = nullptr;
    std::filesystem::path dir;     ///< the report folder being built (videos/ exists)
    int pipelines = 1;
    const std::atomic<bool>* cancel = nullptr;
    /// Progress lines (at most every 0.2 s, from any pipeline); empty: quiet.
    std::function<void(const std::string&)> say;
    /// Appended to each progress line (the pages' progress), read when a line is made.
    std::function<std::string()> also;
};

/// Renders every scenario's video and poster (videos/<name>.mp4, .png) into jobs.dir; returns
/// the frames encoded. On a failure or Interrupted no video starts any more, the videos after
/// the failed one stop at their next frame, and the error of the lowest failing video is
/// rethrown, whatever the timing (partial videos are removed by the encoder).
int render_videos(const VideoJobs& jobs);

}  // namespace stickslip::report
