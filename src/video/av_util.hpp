#pragma once
// Internal helpers shared by the writer and the reader (not part of the public API).
#include <filesystem>
#include <string_view>

namespace stickslip::video {

/// Throws std::runtime_error naming `file`, `what` and av_strerror(err) when err < 0.
void av_check(int err, std::string_view what, const std::filesystem::path& file);

/// libav logs to stderr at info level (x264 prints banners and statistics);
/// keep only errors. Process-wide, done once.
void quiet_libav_logging();

}  // namespace stickslip::video
