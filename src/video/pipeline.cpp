#include "video/pipeline.hpp"

#include <array>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

namespace stickslip::video {
namespace {

using Clock = std::chrono::steady_clock;

// Frame i always goes through buffer i % kBuffers, and a buffer is only
// rendered into once the encoder is done with it, so timing never changes a
// frame's bytes. Three buffers let one frame be rendered while one is encoded
// and one waits, without holding many large frames in memory.
constexpr int kBuffers = 3;

// A signal handler cannot notify a condition variable, so waits wake up this
// often to look at the cancel flag.
constexpr auto kCancelPoll = std::chrono::milliseconds(20);

// State shared by the render (calling) thread and the encoder thread.
struct Handoff {
    std::mutex mutex;
    std::condition_variable changed;
    int rendered = 0;  // frames 0 .. rendered-1 are ready to encode
    int encoded = 0;   // frames 0 .. encoded-1 are encoded; their buffers are free
    bool stop = false; // the render side gave up: the encoder must return
    std::exception_ptr encoder_error;
};

using Buffers = std::array<Yuv420Frame, kBuffers>;

void encode_frames(Handoff& h, Mp4Writer& writer, const Buffers& buffers, int frame_count) {
    try {
        for (int i = 0; i < frame_count; ++i) {
            {
                std::unique_lock lock(h.mutex);
                h.changed.wait(lock, [&] { return h.rendered > i || h.stop; });
                if (h.stop) return;
            }
            writer.write_frame(buffers[i % kBuffers]);
            {
                std::lock_guard lock(h.mutex);
                h.encoded = i + 1;
            }
            h.changed.notify_all();
        }
    } catch (...) {
        std::lock_guard lock(h.mutex);
        h.encoder_error = std::current_exception();
        h.changed.notify_all();
    }
}

// Stops and joins the encoder thread on every way out of encode_video, before
// the writer (declared earlier) is destroyed and removes its partial file.
struct JoinOnExit {
    Handoff& h;
    std::thread& worker;
    ~JoinOnExit() {
        {
            std::lock_guard lock(h.mutex);
            h.stop = true;
        }
        h.changed.notify_all();
        if (worker.joinable()) worker.join();
    }
};

}  // namespace

void encode_video(const Mp4Writer::Settings& settings, const std::filesystem::path& path,
                  int frame_count, const RenderFn& render, const ProgressFn& progress,
                  const std::atomic<bool>* cancel) {
    if (frame_count < 1)
        throw std::invalid_argument("video '" + path.string() + "': no frames to encode");
    if (!render) throw std::invalid_argument("encode_video: no render function");

    const auto start = Clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    auto check_cancel = [&] {
        if (cancel != nullptr && cancel->load())
            throw Interrupted("video '" + path.string() + "': interrupted");
    };
    Handoff h;
    // Waits until `ready` holds or the encoder failed; returns false on failure.
    auto wait_until = [&](std::unique_lock<std::mutex>& lock, auto ready) {
        while (!h.changed.wait_for(lock, kCancelPoll, [&] { return ready() || h.encoder_error; }))
            check_cancel();
        return !h.encoder_error;
    };

    check_cancel();
    Mp4Writer writer(path, settings);  // settings and file errors surface here, on this thread
    Buffers buffers;
    for (auto& b : buffers) b.resize(settings.width, settings.height);

    std::thread worker(encode_frames, std::ref(h), std::ref(writer), std::cref(buffers), frame_count);
    JoinOnExit join_on_exit{h, worker};

    bool encoder_ok = true;
    for (int i = 0; i < frame_count && encoder_ok; ++i) {
        check_cancel();
        int done = 0;
        {
            std::unique_lock lock(h.mutex);
            encoder_ok = wait_until(lock, [&] { return i - h.encoded < kBuffers; });
            done = h.encoded;
        }
        if (!encoder_ok) break;
        Yuv420Frame& picture = buffers[i % kBuffers];
        render(i, picture);
        if (picture.width() != settings.width || picture.height() != settings.height)
            throw std::logic_error("encode_video: the render function resized the picture");
        {
            std::lock_guard lock(h.mutex);
            h.rendered = i + 1;
        }
        h.changed.notify_all();
        if (progress) progress(done, frame_count, elapsed());
    }
    {
        std::unique_lock lock(h.mutex);
        encoder_ok = wait_until(lock, [&] { return h.encoded == frame_count; });
    }
    worker.join();
    if (!encoder_ok) std::rethrow_exception(h.encoder_error);
    check_cancel();
    writer.finish();  // flush: x264 still holds its lookahead frames
    if (progress) progress(frame_count, frame_count, elapsed());
}

}  // namespace stickslip::video
