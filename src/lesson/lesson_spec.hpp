#pragma once
// A training lesson as data: a list of shots (cards, clips of scenario runs, map and report pages)
// with captions, slow motion, freezes and callouts, whose times may be events of the run
// rather than clock times. load_lesson reads and checks a lesson file (format: docs/lessons.md).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/bit_state.hpp"

namespace stickslip::lesson {

namespace lesson_limits {
inline constexpr std::size_t max_shots = 200;
inline constexpr std::size_t max_items = 100;  ///< captions, spans, freezes or callouts of one shot
inline constexpr std::size_t max_lines = 6;    ///< lines of a card
inline constexpr std::size_t max_text = 160;   ///< bytes of a caption, label or card line
inline constexpr std::size_t max_path_length = 4096;  ///< a scenario, map or report path
inline constexpr double max_shot_s = 600.0;    ///< a card's or page's duration, s
inline constexpr double max_speed = 100.0;     ///< simulated s per video s
inline constexpr double max_freeze_s = 60.0;   ///< a freeze's hold, s of video
inline constexpr double max_offset_s = 600.0;  ///< an anchor's offset from its event, s
}  // namespace lesson_limits

/// The shot kinds' names in Shot::Kind order: "card", "clip", "page".
const std::vector<std::string>& shot_kind_names();

/// A clip's views in Shot::View order: "run" (the run's frames), "wave" (a break-away's wave).
const std::vector<std::string>& clip_view_names();

/// What a time in a clip can be anchored to (events of the run, docs/model.md §6).
enum class Event {
    Time,          ///< no event: `offset_s` is the simulated time itself
    Stick,         ///< the n-th time the bit sticks
    Slip,          ///< the n-th time a stuck bit breaks away
    ReachRef,      ///< the first time the bit speed reaches ω_ref
    PeakBitSpeed,  ///< the time of the highest bit speed
    TagBottom,     ///< the weight-on-bit schedule's tag bottom
    LiftOff,       ///< the n-th time a bit that cuts rock leaves it (bit bounce)
    Land,          ///< the n-th time it is back on the rock
};

/// The events that happen many times in a run: an anchor counts them with n.
inline bool counted(Event e) { return e == Event::Stick || e == Event::Slip || e == Event::LiftOff || e == Event::Land; }

/// The file names of the events, in Event order after Time ("stick", "slip", "reach_ref",
/// "peak_bit_speed", "tag_bottom", "lift_off", "land").
const std::vector<std::string>& event_names();
const char* event_name(Event event);

/// A time of a clip: an event of one of its runs plus an offset, or a plain time, s.
struct Anchor {
    Event event = Event::Time;
    int n = 1;               ///< Stick, Slip: which one (1 = the first)
    double offset_s = 0.0;   ///< s after the event (Time: the time itself)
    std::string controller;  ///< the run whose event it is; empty: the clip's first run
    std::string path;        ///< JSON path, for messages
};

/// A fact a caption states about the run under it, checked against the run when the lesson
/// is planned (docs/lessons.md, under assertions): the bit's state (sim/bit_state.hpp's rule,
/// the badge's), or a trace column's value within a tolerance or a bound.
struct Assertion {
    std::optional<BitState> state;   ///< the bit's state; or
    std::string quantity;            ///< a trace column (assertion_quantities()), SI units, with
    std::optional<double> value;     ///<   value ± tolerance,
    double tolerance = 0.0;
    std::optional<double> at_least, at_most;  ///<   or bounds
    std::optional<Anchor> at;        ///< at this time; none: over the caption's span
    bool somewhere = false;          ///< over the span: at some sample (default: at every one)
    std::string controller;          ///< the run; empty: every run of the clip
    std::string path;
};

/// The quantities an assertion may name: the trace's columns (but t_s) and W_ob, the
/// scenario's weight on bit at t (N).
const std::vector<std::string>& assertion_quantities();

/// A lower-third caption over [from, to].
struct Caption {
    Anchor from, to;  ///< clips: simulated time; cards and pages: s from the shot's start
    std::string text;
    std::vector<Assertion> asserts;  ///< clips only
    std::string path;
};

/// Reading speed (docs/lessons.md): a caption stays on screen, in video seconds (slow motion
/// and freezes count as they play), at least its words at this rate, and at least kMinCaptionS.
inline constexpr double kMaxWordsPerMinute = 180.0;
inline constexpr double kMinCaptionS = 1.5;
/// The words of a caption: its blank-separated pieces that hold a letter or a digit.
int caption_words(const std::string& text);
/// The video seconds a caption of `text` needs.
inline double caption_needs_s(const std::string& text) {
    const double s = caption_words(text) * 60.0 / kMaxWordsPerMinute;
    return s > kMinCaptionS ? s : kMinCaptionS;
}

/// A span played at another speed (slow motion).
struct SlowSpan {
    Anchor from, to;
    double speed = 0.25;  ///< simulated s per video s
    std::string path;
};

/// The frame at `at` held for `duration_s` of video, with a caption.
struct Freeze {
    Anchor at;
    double duration_s = 2.0;
    std::string caption;
    std::vector<Assertion> asserts;  ///< about the run at `at`
    std::string path;
};

/// What a callout can point at: a part of the rig, or a trace on its plot.
enum class Part { Bit, TopDrive, Pipe, BitSpeed, TopDriveSpeed, TopDriveTorque, BitTorque };
const std::vector<std::string>& part_names();  ///< "bit", "top_drive", "pipe", "omega_b", "omega_r", "T_m", "T_f"
/// Whether a callout on `part` points at a trace of a plot (omega_b ... T_f), not the rig.
inline bool is_trace(Part p) { return p >= Part::BitSpeed; }

/// An arrow and a label over [from, to], named in data terms: a rig part ("part": the bit, the
/// top drive, the pipe or one of its elements, where the scene draws it), or a trace ("trace")
/// at a time or an event ("at": the point the plot drew then) or, without "at", the trace's
/// head as the clip plays. The tool places the label where it covers nothing.
/// A map cell a page callout points at: the controller's panel and the cell's values on the
/// map's axes (SI units, as the map file gives them; y unused on a one-axis map).
struct CellRef {
    std::string controller;
    double x = 0, y = 0;
};

struct Callout {
    Anchor from, to;
    std::optional<CellRef> cell;  ///< a page's callout: the map cell it points at (then no part)
    Part part = Part::Bit;
    int element = 0;         ///< Pipe on a string: element 1..N (0: the middle of the pipe)
    std::optional<Anchor> at;  ///< a trace: the point at this time; none: the head at "now"
    std::string controller;  ///< the tile (compare, quad); empty: the first
    std::string label;
    std::string path;
};

/// A slow zoom onto a region of a page: from the whole page at from_s to `scale` x around
/// `center` at to_s.
struct Zoom {
    double center_x = 0.5, center_y = 0.5;  ///< fractions of the page's width and height
    double scale = 2.0;                     ///< magnification at the end, > 1
    double from_s = 0.0, to_s = 0.0;        ///< s from the shot's start
    /// Given instead of center and scale: the region [x0, y0, x1, y1] (fractions of the page)
    /// shown whole at the end, all else faded out as the zoom goes in (so no part of a
    /// neighbouring map shows at its edge). Empty: none.
    std::vector<double> region;
};

/// A page shown as a still: a map file's page (`stickslip map`'s picture) or one page of a
/// report file (`stickslip report`'s pages/NN-SLUG.png).
struct PageRef {
    std::filesystem::path map;     ///< a map file; or
    std::filesystem::path report;  ///< a report file, with
    std::string page;              ///< the slug of one of its pages: "cover", "summary", a scenario's name, "map-NAME"...
    std::string path;              ///< JSON path of the object that names it
    bool empty() const { return map.empty() && report.empty(); }
};

struct Shot {
    enum class Kind { Card, Clip, Page };
    Kind kind = Kind::Card;
    std::string path;     ///< "$.shots[2]"
    std::string chapter;  ///< the chapter title (default: the card title, scenario or map title)
    std::vector<Caption> captions;

    // Card: a title, up to six lines, and beside them optionally a page or a frame still (a
    // scenario's view at `still_at`, from `scenario` and `controllers` as a clip has them).
    std::string title;
    std::vector<std::string> lines;
    PageRef picture;                 ///< empty: none
    std::optional<Anchor> still_at;  ///< a frame still beside the text
    double duration_s = 0.0;         ///< cards and pages

    // Clip (and a card's still): a scenario's runs in the single, compare (two) or quad (more) view,
    // or a string run's break-away wave (wave_view.hpp).
    enum class View { Run, Wave };
    View view = View::Run;
    std::filesystem::path scenario;        ///< empty: the shot shows no run
    std::vector<std::string> controllers;  ///< empty: the scenario's own set
    std::string run_path;                  ///< JSON path of the object naming the scenario
    std::optional<Anchor> from, to;        ///< the window; default the whole run
    bool whole_run_axis = false;           ///< "time_axis": "run": the plots span the run, not the window
    double speed = 1.0;                    ///< simulated s per video s
    std::vector<SlowSpan> slow;
    std::vector<Freeze> freezes;
    std::vector<Callout> callouts;

    // Page: a map or report page, with an optional zoom.
    PageRef page;
    std::optional<Zoom> zoom;
};

struct Lesson {
    std::string file;
    std::string title;
    double fade_s = 0.5;  ///< the cross-fade between shots, s
    std::vector<Shot> shots;
};

/// Reads and checks a lesson file (paths resolved against its folder). InputError naming the
/// file and the JSON path, with a did-you-mean for unknown keys, kinds, events and parts.
Lesson load_lesson(const std::filesystem::path& file);
/// The same for text in memory, as if it were `file`.
Lesson parse_lesson(const std::string& text, const std::filesystem::path& file);

}  // namespace stickslip::lesson
