#pragma once
// A lesson planned frame by frame: which shot and which instant every video frame shows, the
// caption over it, the callouts of each clip, and the chapters and subtitle cues, with every
// anchor resolved against the clip's runs. Pure: no drawing.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "lesson/lesson_spec.hpp"
#include "render/frame_renderer.hpp"
#include "video/mp4_writer.hpp"

namespace stickslip::lesson {

/// A callout with its times resolved and its tile found.
struct PlannedCallout {
    double from_s = 0.0, to_s = 0.0;  ///< simulated time
    Part part = Part::Bit;
    int element = 0;
    std::size_t tile = 0;             ///< index into the view's runs
    std::string label;
    double at_s = -1.0;               ///< a trace: the point at this simulated time; < 0: its head, now
    std::string path;                 ///< JSON path, for messages
    std::optional<CellRef> cell;      ///< a page's callout (from_s, to_s: s from the shot's start)
};

struct PlannedShot {
    std::size_t first_frame = 0;      ///< the shot's first frame in the video
    std::vector<double> times;        ///< per frame: clips the simulated time, s; cards and pages s from the shot's start
    std::vector<int> caption;         ///< per frame: index into LessonPlan::texts, or -1
    std::vector<bool> frozen;         ///< per frame: a freeze frame
    std::vector<PlannedCallout> callouts;
    double still_s = -1.0;            ///< a card's frame still: its simulated time, s (-1: none)
    double axis_from_s = 0.0, axis_to_s = -1.0;  ///< a clip's plots' time axis, s (to < from: the whole run)
    std::size_t frames() const { return times.size(); }
};

/// How long a caption is on screen, for the reading-speed rule (kMaxWordsPerMinute).
struct CaptionTiming {
    std::string path;        ///< "$.shots[2].captions[1]", "$.shots[2].freezes[0].caption"
    int words = 0;
    double screen_s = 0.0;   ///< video seconds
    double wpm() const { return screen_s > 0 ? words * 60.0 / screen_s : 0.0; }
};

struct LessonPlan {
    int fps = 25;
    bool burn_in = true;              ///< captions drawn into the picture; false: the subtitle track only
    int fade_frames = 0;              ///< frames of cross-fade at the start of every shot but the first
    std::vector<PlannedShot> shots;
    std::vector<std::string> texts;   ///< the captions' texts
    std::vector<video::Mp4Writer::TimedText> chapters, cues;
    std::vector<CaptionTiming> timings;  ///< every caption, in file order of its shot
    std::size_t assertions = 0;       ///< caption assertions checked (all held)
    std::size_t frame_count = 0;
    double duration_s() const { return double(frame_count) / fps; }
    /// The shot of a video frame and the frame's index within it.
    std::pair<std::size_t, std::size_t> locate(std::size_t frame) const;
};

/// Plans `lesson` at `fps`. views[i] is the view of shot i when it shows a run (a clip, a card's
/// still; else unused).
/// InputError naming the file and the JSON path: an anchor that does not occur in the run, a
/// window outside the run, overlapping slow-motion spans or captions, a caption longer than
/// its shot, a callout on a part or a run the view does not show, a still outside its run, a
/// caption on screen for less time than its words need (caption_needs_s), a caption assertion
/// the run does not bear out (the time and the value seen named).
LessonPlan plan_lesson(const Lesson& lesson, const std::vector<const render::View*>& views, int fps);

}  // namespace stickslip::lesson
