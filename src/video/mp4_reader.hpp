#pragma once
// Minimal MP4 decoder for checking written videos (tests, report checks).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace stickslip::video {

/// Opens the first video stream of a file. Frames are decoded from the start on
/// each call: simple and meant for short files, not for playback.
/// Throws std::runtime_error (libav message and file name) on any failure.
class Mp4Reader {
public:
    explicit Mp4Reader(const std::filesystem::path& path);

    int width() const { return width_; }
    int height() const { return height_; }
    const std::string& pixel_format() const { return pixel_format_; } ///< e.g. "yuv420p"
    const std::string& codec() const { return codec_; }                 ///< e.g. "h264"
    double fps() const { return fps_; }                                 ///< average frame rate
    double duration_seconds() const { return duration_; }               ///< stream duration, else format's
    std::int64_t container_frame_count() const { return container_frames_; } ///< from the index; 0 if unknown

    /// Colour tags as libav names them ("bt709", "tv" for limited range, ...).
    const std::string& color_primaries() const { return primaries_; }
    const std::string& color_transfer() const { return transfer_; }
    const std::string& color_space() const { return space_; }
    const std::string& color_range() const { return range_; }

    /// The subtitle streams' count and whether the first is flagged default (players show
    /// it unasked).
    int subtitle_streams() const { return subtitle_streams_; }
    bool subtitles_default() const { return subtitles_default_; }

    /// Decodes every frame and counts them.
    int count_frames() const;

    /// Decodes frame `index` (0-based, presentation order) to RGB24, rows
    /// top-down, width*3 bytes apart. Throws std::out_of_range past the end.
    std::vector<std::uint8_t> frame_rgb(int index) const;

    /// Decodes frame `index` as stored: Y, then Cb, then Cr planes, tightly packed
    /// (yuv420p videos only). For checking the colour matrix without converting back.
    std::vector<std::uint8_t> frame_yuv420p(int index) const;

    /// Calls `on_frame(index, rgb)` for every frame in order, RGB24 as above.
    void for_each_frame(const std::function<void(int, const std::vector<std::uint8_t>&)>& on_frame) const;

private:
    std::filesystem::path path_;
    int width_ = 0;
    int height_ = 0;
    std::string pixel_format_, codec_;
    std::string primaries_, transfer_, space_, range_;
    double fps_ = 0;
    double duration_ = 0;
    std::int64_t container_frames_ = 0;
    int subtitle_streams_ = 0;
    bool subtitles_default_ = false;
};

}  // namespace stickslip::video
