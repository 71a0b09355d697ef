#pragma once
// One scenario's video: the renderer's quad view of the compared controllers (the single view
// for an open-loop scenario), timed as every video (render/video_timing.hpp). Its frames are
// the renderer's (tile titles underlined in the controllers' colours by the frame itself).
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/frame_renderer.hpp"
#include "render/plot.hpp"
#include "report/pages.hpp"
#include "report/report_spec.hpp"
#include "report/runs.hpp"

namespace stickslip::report {

class VideoView {
public:
    /// `string_scale`: the report's one colour scale of the string torque (string_torque_scale);
    /// left out, the view's runs set it.
    VideoView(const VideoSettings& video, const ScenarioRuns& runs, const render::NiceAxis& string_scale = {0, 0});

    const render::View& view() const { return view_; }
    int frame_count() const { return frames_; }
    /// Trace sample shown by frame i.
    int sample_of(int frame) const;
    /// The still used as the video's poster and README preview: halfway through the run, so
    /// the plots show the whole transient.
    int poster_sample() const { return std::max(0, samples_ / 2); }
    /// Renders frame i into a width * height * 3 RGB buffer (the renderer's size).
    void render(render::FrameRenderer& renderer, int frame, std::uint8_t* rgb) const;
    /// The same for a trace sample (stills).
    void render_sample(render::FrameRenderer& renderer, int sample, std::uint8_t* rgb) const;

private:
    render::View view_;
    int frames_ = 0;
    render::VideoTiming timing_;
    double rate_hz_ = 1.0;
    int samples_ = 0;
};

/// Frames of a scenario's video.
int video_frames(const VideoSettings& video, const ScenarioRuns& runs);

/// README stills: quad-video.png (a quad frame at 960 x 540) and report-page.png (a scenario
/// page at 960 x 540), written atomically into `dir` (created if missing).
void write_previews(const ReportContext& ctx, const std::vector<PagePlan>& pages, const std::filesystem::path& dir);

}  // namespace stickslip::report
