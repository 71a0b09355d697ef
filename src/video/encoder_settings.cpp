// Mp4Writer::validate: the encoder settings check, apart from the writer so that input
// checks (the report loader, its fuzz target) need no libav.
#include <algorithm>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "base/names.hpp"
#include "video/mp4_writer.hpp"

namespace stickslip::video {
void Mp4Writer::validate(const Settings& s) {
    auto refuse = [](const std::string& why) {
        throw EncoderSettingsError("video settings: " + why);
    };
    const std::string size = std::to_string(s.width) + "x" + std::to_string(s.height);
    if (s.width < kMinSide || s.height < kMinSide || s.width > kMaxWidth || s.height > kMaxHeight)
        refuse("size " + size + " is outside 16x16 .. 7680x4320");
    // yuv420p halves chroma in both directions, so both sides must be even.
    if (s.width % 2 != 0 || s.height % 2 != 0) refuse("size " + size + " must have even sides");
    if (s.fps < 1 || s.fps > kMaxFps)
        refuse("fps " + std::to_string(s.fps) + " is outside 1 .. 240");
    if (s.crf < 0 || s.crf > kMaxCrf)
        refuse("crf " + std::to_string(s.crf) + " is outside 0 .. 51");
    if (std::find(kX264Presets.begin(), kX264Presets.end(), s.preset) == kX264Presets.end()) {
        const std::vector<std::string> presets(kX264Presets.begin(), kX264Presets.end());
        const auto near = nearest_name(s.preset, presets);
        refuse("unknown x264 preset '" + s.preset + "'" + (near ? "; did you mean '" + *near + "'?" : std::string()) +
               " (ultrafast, superfast, veryfast, faster, fast, medium, slow, slower, veryslow, placebo)");
    }
    if (s.threads < 0 || s.threads > kMaxThreads)
        refuse("threads " + std::to_string(s.threads) + " is outside 0 (auto) .. 64");
    // Chapters and cues: each a span of positive length, in time order, none overlapping the next.
    for (const auto* list : {&s.chapters, &s.subtitles}) {
        const char* what = list == &s.chapters ? "chapter" : "subtitle";
        for (std::size_t i = 0; i < list->size(); ++i) {
            const TimedText& t = (*list)[i];
            if (!(t.start_s >= 0.0 && t.end_s > t.start_s))
                refuse(std::string(what) + " " + std::to_string(i + 1) + " ('" + t.text + "') has no positive span");
            if (i > 0 && t.start_s < (*list)[i - 1].end_s)
                refuse(std::string(what) + " " + std::to_string(i + 1) + " ('" + t.text + "') starts before the one before it ends");
        }
    }
}

}  // namespace stickslip::video
