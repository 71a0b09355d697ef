#include "video/av_util.hpp"

#include <mutex>
#include <stdexcept>
#include <string>

extern "C" {
#include <libavutil/error.h>
#include <libavutil/log.h>
}

namespace stickslip::video {

void av_check(int err, std::string_view what, const std::filesystem::path& file) {
    if (err >= 0) return;
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(err, text, sizeof text);
    throw std::runtime_error("video '" + file.string() + "': " + std::string(what) + ": " + text);
}

void quiet_libav_logging() {
    static std::once_flag once;
    std::call_once(once, [] { av_log_set_level(AV_LOG_ERROR); });
}

}  // namespace stickslip::video
