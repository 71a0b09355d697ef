#pragma once
// Public entry point of the renderer: frames of a run (or several side by side) and canvas
// pages as RGB images.
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/canvas.hpp"
#include "render/frame_size.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "sim/scenario.hpp"
#include "sim/simulate.hpp"

namespace stickslip::render {

/// A view that cannot be drawn (no scenario, wrong number of runs, empty traces).
struct InvalidView : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

enum class Layout {
    Single,  ///< one run: rig scene on the left, speed and torque plots on the right
    Quad,    ///< runs of one scenario side by side, in sync, shared scales: 1-4 in 2x2, 5-8 in 4x2
    Compare, ///< two runs of one scenario side by side, full height, in sync, shared scales
};

/// Whether a layout shows runs as tiles (quad and compare: one header, shared legend).
constexpr bool is_tiled(Layout layout) { return layout != Layout::Single; }

/// What a video shows. The pointers must outlive the render calls; the renderer caches the
/// static parts (axes, labels, the plot lines' geometry) per view and rebuilds them when the
/// view changes.
struct View {
    const Scenario* scenario = nullptr;
    std::vector<const RunResult*> runs;  ///< Single: exactly one; Quad: one to eight (kMaxQuadRuns); Compare: two
    Layout layout = Layout::Single;
    /// The string torque's colour scale spans at least this, N m (a report's one scale for
    /// its cover and every video); 0, 0: the view's own runs alone.
    double string_torque_min_Nm = 0.0, string_torque_max_Nm = 0.0;
    /// The plots' time axis spans [axis_from_s, axis_to_s] with a margin (a lesson clip's
    /// window); axis_to_s <= axis_from_s: the whole run.
    double axis_from_s = 0.0, axis_to_s = -1.0;
    /// Design px (of 720) at the bottom kept empty for a lesson's captions: the cards end above
    /// it, so a caption there covers nothing (FrameLayout::caption_band).
    float caption_band = 0.0f;
};

/// Owns a GL context and renders into it. Not thread-safe: use one renderer per thread (each
/// call makes its context current on the calling thread). Renderers on several threads at
/// once are fine; each has its own context.
class FrameRenderer {
public:
    /// Throws InvalidFrameSize (before creating any context) or GlError. Text comes from
    /// FontAtlas::shared().
    FrameRenderer(int width, int height);
    /// The same with text from `fonts`, which must outlive the renderer. Where a glyph lands
    /// in an atlas depends on the order its font sizes were first asked for, so a video that
    /// must not depend on what other threads draw at the same time gets an atlas of its own.
    FrameRenderer(int width, int height, FontAtlas& fonts);
    /// The same on the GL back end `gl` asks for, rather than the environment's
    /// (STICKSLIP_GL, STICKSLIP_EGL_DEVICE).
    FrameRenderer(int width, int height, FontAtlas& fonts, const GlRequest& gl);
    ~FrameRenderer();
    FrameRenderer(const FrameRenderer&) = delete;
    FrameRenderer& operator=(const FrameRenderer&) = delete;

    int width() const { return width_; }
    int height() const { return height_; }

    /// Frame at trace sample `sample_index` (the same for every run of the view). Throws
    /// InvalidView, or std::out_of_range for an index outside the traces.
    Image render(const View& view, int sample_index);
    /// The same into an existing image (no allocation once it has the right size).
    void render(const View& view, int sample_index, Image& out);
    /// The same with `overlay` (a canvas of this renderer's size and font atlas) drawn over
    /// the frame: a lesson's captions and callouts.
    void render(const View& view, int sample_index, const Canvas& overlay, Image& out);
    /// The same into a caller's buffer of width * height * 3 bytes (RGB24, top row first).
    void render_rgb(const View& view, int sample_index, std::uint8_t* rgb);
    /// The same handed to `sink` band by band as RGBA (see PixelRows): a video converts each
    /// band while it is in cache, and no whole frame is copied.
    void render_rows(const View& view, int sample_index, const RowSink& sink);
    /// The same for a video's frames in order: before `sink` gets frame `sample_index`, frame
    /// `next_sample` (the next call's) is drawn and its read-back started (a ring of pixel
    /// buffers), so a GPU draws it while this one is converted. Each frame's pixels are those
    /// of render_rows. A call that does not ask for the frame queued last time (another view,
    /// another sample) drops it and draws its own.
    void render_rows_ahead(const View& view, int sample_index, std::optional<int> next_sample, const RowSink& sink);

    /// How render_rows_ahead reads frames back. Auto: the ring on a GPU, at once (as
    /// render_rows) on llvmpipe, which draws on the calling thread, so nothing overlaps, and
    /// whose copy into a pixel buffer costs more than reading into memory (tests/bench).
    enum class ReadBack { Auto, Ring, AtOnce };
    void set_read_back(ReadBack mode) { read_back_ = mode; }

    /// A page drawn on a canvas of this renderer's size (report pages, stills). Throws
    /// std::invalid_argument if the canvas size or its font atlas differs.
    Image render(const Canvas& canvas);
    void render(const Canvas& canvas, Image& out);

    /// Drops the cached static layer (also done automatically when the view changes).
    void invalidate_cache();

    /// The GL implementation in use, for logs.
    std::string gl_description() const;
    const GlInfo& gl_info() const;

private:
    void start(FontAtlas& fonts, const GlRequest& gl);
    struct Impl;
    int width_, height_;
    ReadBack read_back_ = ReadBack::Auto;
    std::unique_ptr<Impl> impl_;
};

}  // namespace stickslip::render
