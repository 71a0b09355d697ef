#pragma once
// H.264/MP4 writer: RGB24 or 4:2:0 frames in, a complete MP4 file out (or no file at all).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "base/input_error.hpp"
#include "video/yuv420.hpp"

namespace stickslip::video {

/// Refused encoder settings (size, fps, crf, preset). Thrown before any file is created.
/// x264 threads when Settings::threads is 0: fixed, so the bytes do not depend on the machine.
inline constexpr int kDefaultEncoderThreads = 2;

/// What Mp4Writer::validate accepts (encoder_settings.cpp), also for the report file's schema.
/// x264's preset names (x264_preset_names): a typo is refused before any file exists rather
/// than deep inside avcodec_open2.
inline constexpr std::array<std::string_view, 10> kX264Presets = {
    "ultrafast", "superfast", "veryfast", "faster", "fast",
    "medium",    "slow",      "slower",   "veryslow", "placebo"};
inline constexpr int kMinSide = 16, kMaxWidth = 7680, kMaxHeight = 4320;  ///< px
inline constexpr int kMaxFps = 240, kMaxCrf = 51, kMaxThreads = 64;

/// Bad input (exit code 2): the settings come from a flag or a report file.
struct EncoderSettingsError : InputError {
    using InputError::InputError;
};

/// Writes H.264 (libx264, yuv420p, BT.709 limited range, chroma left-sited) into MP4 with the index
/// at the front (faststart). Frame i has pts i in time base 1/fps, so a file of
/// N frames lasts exactly N/fps seconds.
///
/// The file is written under a temporary name in the destination folder and
/// renamed by finish(); destroying the writer without finish() deletes it, so
/// the final name only ever holds a complete file. Not thread-safe: use one
/// writer from one thread at a time.
///
/// Determinism: the same frames and settings give the same bytes on the same
/// machine and libav/x264 build, provided `threads` is the same (0 = auto picks
/// it from the core count) and, on CPUs with AVX-512, the width is a multiple
/// of 128 pixels (1280, 1920, 3840, ...): for other widths x264 0.164's AVX-512
/// lookahead code reads uninitialised memory and the output can change from run
/// to run (still a valid video). Different CPUs (SIMD paths) may give different bytes.
class Mp4Writer {
public:
    /// A span of the video with a text: a chapter (its title) or a subtitle cue.
    struct TimedText {
        double start_s = 0.0;
        double end_s = 0.0;
        std::string text;  ///< UTF-8; a cue may have line breaks
    };
    struct Settings {
        int width = 0;
        int height = 0;
        int fps = 30;
        int crf = 20;                  ///< x264 constant rate factor, 0..51 (lower = better)
        std::string preset = "medium"; ///< x264 preset name
        int threads = 0;               ///< x264 threads, 0 .. 64; 0 = kDefaultEncoderThreads
        /// Chapter markers (the MP4 'chpl' list players and ffprobe read), in time order.
        std::vector<TimedText> chapters;
        /// A mov_text subtitle stream, cues in time order and not overlapping.
        std::vector<TimedText> subtitles;
        /// The subtitle track flagged default (tkhd "enabled", players show it unasked): only
        /// when the picture has no captions of its own, else they would show twice.
        bool subtitles_default = false;
    };

    /// Throws EncoderSettingsError if `settings` cannot be encoded.
    static void validate(const Settings& settings);

    /// Validates, then opens `path`'s temporary file and the encoder.
    /// Throws EncoderSettingsError or std::runtime_error (libav message and file name).
    Mp4Writer(const std::filesystem::path& path, const Settings& settings);
    ~Mp4Writer();
    Mp4Writer(const Mp4Writer&) = delete;
    Mp4Writer& operator=(const Mp4Writer&) = delete;

    /// Encodes one frame: width*height RGB24 pixels, rows top-down, `stride` bytes
    /// apart (|stride| >= 3*width), converted with rgb_to_yuv420. For bottom-up memory
    /// pass the last row's address and a negative stride.
    void write_frame(const std::uint8_t* rgb, std::ptrdiff_t stride);
    /// Encodes one frame already in the video's format (the size must be the video's).
    void write_frame(const Yuv420Frame& picture);

    /// Flushes the encoder, writes the index and renames the file to its final name.
    void finish();

    const Settings& settings() const;
    const std::filesystem::path& path() const;          ///< final name
    const std::filesystem::path& temporary_path() const; ///< name while being written
    int frames_written() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace stickslip::video
