#include "render/frame_renderer.hpp"

#include <malloc.h>

#include <deque>
#include <limits>
#include <optional>

#include "render/frame.hpp"
#include "render/frame_damage.hpp"
#include "render/gl_context.hpp"
#include "render/gl_renderer.hpp"
#include "render/theme.hpp"

namespace stickslip::render {

// Identifies a view's contents cheaply; a changed trace (other data at the same address)
// changes its size, data pointers or end values. Outside an anonymous namespace: Impl, a
// type with linkage, holds one.
struct ViewKey {
    const Scenario* scenario = nullptr;
    Layout layout = Layout::Single;
    float caption_band = 0.0f;
    std::vector<const void*> pointers;
    std::vector<double> values;

    static ViewKey of(const View& v) {
        ViewKey k;
        k.scenario = v.scenario;
        k.layout = v.layout;
        k.values = {v.string_torque_min_Nm, v.string_torque_max_Nm, v.axis_from_s, v.axis_to_s};
        k.caption_band = v.caption_band;
        for (const RunResult* r : v.runs) {
            k.pointers.push_back(r);
            if (!r) continue;
            const Trace& t = r->trace;
            k.pointers.push_back(t.t_s.data());
            k.pointers.push_back(t.omega_b.data());
            k.values.push_back(double(t.size()));
            if (t.size()) {
                k.values.push_back(t.t_s.back());
                k.values.push_back(t.omega_b.back());
                k.values.push_back(t.T_m.back());
            }
        }
        return k;
    }
    /// Same as of(v) == *this, without building a key (no allocation per frame).
    bool matches(const View& v) const {
        if (v.scenario != scenario || v.layout != layout || v.caption_band != caption_band) return false;
        if (values.size() < 4 || values[0] != v.string_torque_min_Nm || values[1] != v.string_torque_max_Nm ||
            values[2] != v.axis_from_s || values[3] != v.axis_to_s)
            return false;
        std::size_t p = 0, q = 4;
        for (const RunResult* r : v.runs) {
            if (p >= pointers.size() || pointers[p++] != r) return false;
            if (!r) continue;
            const Trace& t = r->trace;
            if (p + 2 > pointers.size() || pointers[p++] != t.t_s.data() || pointers[p++] != t.omega_b.data()) {
                return false;
            }
            if (q >= values.size() || values[q++] != double(t.size())) return false;
            if (t.size()) {
                if (q + 3 > values.size() || values[q++] != t.t_s.back() || values[q++] != t.omega_b.back() ||
                    values[q++] != t.T_m.back()) {
                    return false;
                }
            }
        }
        return p == pointers.size() && q == values.size();
    }
};

struct FrameRenderer::Impl {
    std::unique_ptr<GlContext> context;
    std::unique_ptr<GlRenderer> gl;
    // `clean` is the static layer with the plot lines' whole chunks; `frame` is clean with the
    // last frame's unfinished chunk and dynamic layer over it, inside the boxes `drawn_over`.
    // A later frame of the same view adds the chunks finished since to clean, restores
    // frame from clean where either changed, and draws its own overlay: the same triangles in
    // the same order as a redraw from scratch, so the same pixels, at a fraction of the cost.
    GlTarget frame, clean;
    GlBuffers static_buffers, series_buffers, dynamic_buffers, overlay_buffers;
    Canvas static_canvas, series_canvas, dynamic_canvas;
    std::optional<ViewKey> cached;
    std::optional<FramePlan> plan;
    bool frame_valid = false;  // frame holds the overlay of key last_key over clean
    int clean_chunks = 0;      // whole line chunks drawn into clean
    float last_key = 0;
    std::vector<PixelBox> drawn_over, restore;
    std::vector<LinePiece> pieces;
    // Frames drawn and being read into the ring's slots, oldest first: their samples, and
    // which view (views_prepared when drawn). The oldest is in slot `first_slot`.
    struct InFlight {
        int sample;
        std::uint64_t view;
    };
    std::deque<InFlight> in_flight;
    int first_slot = 0;
    std::uint64_t views_prepared = 0;

    FontAtlas& fonts;

    Impl(int w, int h, FontAtlas& atlas, const GlRequest& request)
        : static_canvas(float(w), float(h), atlas),
          series_canvas(float(w), float(h), atlas),
          dynamic_canvas(float(w), float(h), atlas),
          fonts(atlas) {
        context = create_gl_context(request);
        const auto turn = context->software_turn();
        gl = std::make_unique<GlRenderer>(*context, fonts);
        frame = gl->create_target(w, h);
        clean = gl->create_target(w, h);
        static_buffers = gl->create_buffers();
        series_buffers = gl->create_buffers();
        dynamic_buffers = gl->create_buffers();
        overlay_buffers = gl->create_buffers();
        dynamic_canvas.set_record_text(false);
    }
    ~Impl() {
        const auto turn = context->software_turn();  // let go before the context's own
        context->make_current();
        gl->destroy_target(frame);
        gl->destroy_target(clean);
        gl->destroy_buffers(static_buffers);
        gl->destroy_buffers(series_buffers);
        gl->destroy_buffers(dynamic_buffers);
        gl->destroy_buffers(overlay_buffers);
        gl.reset();
    }

    void prepare(const View& view) {
        if (cached && cached->matches(view)) return;
        ViewKey key = ViewKey::of(view);
        validate_view(view);
        plan.reset();
        cached.reset();
        frame_valid = false;
        plan = plan_frame(static_canvas, view);
        static_canvas.clear();
        draw_static_layer(static_canvas, view, *plan);
        series_canvas.clear();
        draw_series_layer(series_canvas, view, *plan);
        // Drawn into `clean` by the frame that starts from scratch; later frames keep it.
        gl->upload(static_canvas.list(), static_buffers);
        gl->upload(series_canvas.list(), series_buffers);
        cached = std::move(key);
        ++views_prepared;
    }

    /// Draws frame `sample_index` of the view into `frame` (read it back next), with
    /// `overlay` over it when given.
    void draw_frame(const View& view, int sample_index, const Canvas* overlay = nullptr);
};

FrameRenderer::FrameRenderer(int width, int height) : FrameRenderer(width, height, FontAtlas::shared()) {}

FrameRenderer::FrameRenderer(int width, int height, FontAtlas& fonts) : width_(width), height_(height) {
    check_frame_size(width, height);
    start(fonts, gl_request_from_environment());
}

FrameRenderer::FrameRenderer(int width, int height, FontAtlas& fonts, const GlRequest& gl) : width_(width), height_(height) {
    check_frame_size(width, height);
    start(fonts, gl);
}

void FrameRenderer::start(FontAtlas& fonts, const GlRequest& gl) {
    // llvmpipe allocates and frees its vertex buffers on every draw; with glibc's default
    // thresholds each frame then maps and faults in fresh pages (thousands of page faults a
    // frame, a third of the render time). Keep freed memory in the heap instead (process-wide;
    // it only changes when memory goes back to the kernel).
    static const bool tuned = [] {
        mallopt(M_MMAP_THRESHOLD, 32 << 20);
        mallopt(M_TRIM_THRESHOLD, 64 << 20);
        return true;
    }();
    (void)tuned;
    impl_ = std::make_unique<Impl>(width_, height_, fonts, gl);
}

FrameRenderer::~FrameRenderer() = default;

Image FrameRenderer::render(const View& view, int sample_index) {
    Image out;
    render(view, sample_index, out);
    return out;
}

void FrameRenderer::render(const View& view, int sample_index, Image& out) {
    out.width = width_;
    out.height = height_;
    out.rgb.resize(static_cast<std::size_t>(width_) * height_ * 3);
    render_rgb(view, sample_index, out.rgb.data());
}

void FrameRenderer::render_rgb(const View& view, int sample_index, std::uint8_t* rgb) {
    const auto turn = impl_->context->software_turn();
    impl_->draw_frame(view, sample_index);
    impl_->gl->read(impl_->frame, rgb);
}

void FrameRenderer::render_rows(const View& view, int sample_index, const RowSink& sink) {
    const auto turn = impl_->context->software_turn();
    impl_->draw_frame(view, sample_index);
    impl_->gl->read_rows(impl_->frame, sink);
}

void FrameRenderer::render_rows_ahead(const View& view, int sample_index, std::optional<int> next_sample,
                                      const RowSink& sink) {
    Impl& m = *impl_;
    const auto turn = m.context->software_turn();
    if (read_back_ == ReadBack::AtOnce || (read_back_ == ReadBack::Auto && m.context->info().software)) {
        m.in_flight.clear();
        m.draw_frame(view, sample_index);
        return m.gl->read_rows(m.frame, sink);
    }
    m.context->make_current();
    const auto queue = [&](int sample) {
        m.draw_frame(view, sample);
        const int slot = (m.first_slot + static_cast<int>(m.in_flight.size())) % GlRenderer::kReadSlots;
        m.gl->start_read(m.frame, slot);
        m.in_flight.push_back({sample, m.views_prepared});
    };
    const bool queued = !m.in_flight.empty() && m.in_flight.front().sample == sample_index && m.cached &&
                        m.cached->matches(view) && m.in_flight.front().view == m.views_prepared;
    if (!queued) {
        m.in_flight.clear();
        queue(sample_index);
    }
    if (next_sample && m.in_flight.size() < std::size_t{GlRenderer::kReadSlots}) queue(*next_sample);
    const int slot = m.first_slot;
    m.in_flight.pop_front();
    m.first_slot = (m.first_slot + 1) % GlRenderer::kReadSlots;
    m.gl->finish_read(slot, sink);
}

void FrameRenderer::render(const View& view, int sample_index, const Canvas& overlay, Image& out) {
    if (static_cast<int>(overlay.width()) != width_ || static_cast<int>(overlay.height()) != height_)
        throw std::invalid_argument("overlay size differs from the renderer's");
    if (&overlay.fonts() != &impl_->fonts) throw std::invalid_argument("overlay font atlas differs from the renderer's");
    out.width = width_;
    out.height = height_;
    out.rgb.resize(static_cast<std::size_t>(width_) * height_ * 3);
    const auto turn = impl_->context->software_turn();
    impl_->draw_frame(view, sample_index, &overlay);
    impl_->gl->read(impl_->frame, out.rgb.data());
}

void FrameRenderer::Impl::draw_frame(const View& view, int sample_index, const Canvas* overlay) {
    context->make_current();
    prepare(view);
    std::size_t longest = 0;
    for (const RunResult* r : view.runs) longest = std::max(longest, r->trace.size());
    if (sample_index < 0 || static_cast<std::size_t>(sample_index) >= longest) {
        throw std::out_of_range("sample index " + std::to_string(sample_index) + " outside the trace (0.." +
                                std::to_string(longest - 1) + ")");
    }
    const auto k = static_cast<std::size_t>(sample_index);
    const float key = reveal_key(view, k);
    const DrawList& lines = series_canvas.list();
    const int chunks = chunks_at(key);
    const int w = frame.width, h = frame.height;
    const bool incremental = frame_valid && key >= last_key;
    frame_valid = false;  // until this frame is complete
    pieces.clear();
    if (incremental) {
        chunk_pieces(lines, clean_chunks, chunks, pieces);
        gl->draw_pieces(clean, series_buffers, pieces);
        restore.assign(drawn_over.begin(), drawn_over.end());
        piece_boxes(lines, pieces, w, h, restore);
    } else {
        gl->clear(clean, theme::card);
        gl->draw(clean, static_canvas.list(), static_buffers, std::numeric_limits<float>::infinity());
        chunk_pieces(lines, 0, chunks, pieces);
        gl->draw_pieces(clean, series_buffers, pieces);
    }
    clean_chunks = chunks;
    dynamic_canvas.clear();
    draw_dynamic_layer(dynamic_canvas, view, *plan, k);
    const DrawList& dynamic = dynamic_canvas.list();
    // Outside the previous overlay and the new chunks, frame already equals clean.
    if (incremental) {
        gl->copy_boxes(clean, frame, restore);
    } else {
        gl->copy(clean, frame);
    }
    pieces.clear();
    line_pieces(lines, chunk_start(chunks), key, pieces);
    drawn_over.clear();
    piece_boxes(lines, pieces, w, h, drawn_over);
    list_boxes(dynamic, w, h, drawn_over);
    gl->draw_pieces(frame, series_buffers, pieces);
    gl->upload(dynamic, dynamic_buffers);
    gl->draw(frame, dynamic, dynamic_buffers, std::numeric_limits<float>::infinity());
    if (overlay) {
        // Restored from clean by the next frame, as the dynamic layer is.
        const DrawList& over = overlay->list();
        list_boxes(over, w, h, drawn_over);
        gl->upload(over, overlay_buffers);
        gl->draw(frame, over, overlay_buffers, std::numeric_limits<float>::infinity());
    }
    frame_valid = true;
    last_key = key;
}

Image FrameRenderer::render(const Canvas& canvas) {
    Image out;
    render(canvas, out);
    return out;
}

void FrameRenderer::render(const Canvas& canvas, Image& out) {
    if (static_cast<int>(canvas.width()) != width_ || static_cast<int>(canvas.height()) != height_) {
        throw std::invalid_argument("canvas size differs from the renderer's");
    }
    if (&canvas.fonts() != &impl_->fonts) throw std::invalid_argument("canvas font atlas differs from the renderer's");
    Impl& m = *impl_;
    const auto turn = m.context->software_turn();
    m.context->make_current();
    m.frame_valid = false;  // the page replaces the video frame's pixels
    m.gl->clear(m.frame, Color::hex(0xFFFFFF));
    m.gl->upload(canvas.list(), m.dynamic_buffers);
    m.gl->draw(m.frame, canvas.list(), m.dynamic_buffers, std::numeric_limits<float>::infinity());
    out.width = width_;
    out.height = height_;
    out.rgb.resize(static_cast<std::size_t>(width_) * height_ * 3);
    m.gl->read(m.frame, out.rgb.data());
}

void FrameRenderer::invalidate_cache() {
    impl_->in_flight.clear();
    impl_->cached.reset();
    impl_->plan.reset();
    impl_->frame_valid = false;
}

std::string FrameRenderer::gl_description() const { return impl_->context->description(); }

const GlInfo& FrameRenderer::gl_info() const { return impl_->context->info(); }

}  // namespace stickslip::render
