#include "video/mp4_writer.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "video/mp4_reader.hpp"
#include "video_test_util.hpp"

namespace stickslip::video {
namespace {

namespace fs = std::filesystem;
using test::pattern;

class Mp4WriterTest : public test::ScratchDir {
protected:
    // Encodes `frames` frames of the test pattern and returns the output path.
    fs::path encode(const Mp4Writer::Settings& s, int frames, const std::string& name = "out.mp4") {
        const fs::path out = dir / name;
        Mp4Writer writer(out, s);
        for (int i = 0; i < frames; ++i) {
            const auto rgb = pattern(i, s.width, s.height);
            writer.write_frame(rgb.data(), std::ptrdiff_t{3} * s.width);
        }
        writer.finish();
        return out;
    }
};

Mp4Writer::Settings small() {
    Mp4Writer::Settings s;
    s.width = 320;
    s.height = 180;
    s.fps = 30;
    return s;  // crf 20, preset medium: the defaults
}

TEST_F(Mp4WriterTest, TwoSecondsAt30FpsDecodeBack) {
    const fs::path out = encode(small(), 60);
    EXPECT_EQ(entries(), std::vector<std::string>{"out.mp4"});  // temp file renamed away

    const Mp4Reader video(out);
    EXPECT_EQ(video.codec(), "h264");
    EXPECT_EQ(video.width(), 320);
    EXPECT_EQ(video.height(), 180);
    EXPECT_EQ(video.pixel_format(), "yuv420p");
    EXPECT_DOUBLE_EQ(video.fps(), 30.0);
    EXPECT_NEAR(video.duration_seconds(), 2.0, 1e-9);  // pts = index, last frame has a duration
    EXPECT_EQ(video.container_frame_count(), 60);
    EXPECT_EQ(video.color_primaries(), "bt709");
    EXPECT_EQ(video.color_transfer(), "bt709");
    EXPECT_EQ(video.color_space(), "bt709");
    EXPECT_EQ(video.color_range(), "tv");

    // Every decoded frame is close to its source (BT.709 both ways, crf 20).
    int decoded = 0;
    video.for_each_frame([&](int i, const std::vector<std::uint8_t>& rgb) {
        EXPECT_GT(test::psnr(rgb, pattern(i, 320, 180)), 35.0) << "frame " << i;
        ++decoded;
    });
    EXPECT_EQ(decoded, 60);
    EXPECT_GT(test::psnr(video.frame_rgb(59), pattern(59, 320, 180)), 35.0);
    EXPECT_THROW(video.frame_rgb(60), std::out_of_range);
}

TEST_F(Mp4WriterTest, ConvertsWithTheBt709LimitedRangeMatrix) {
    // Flat colour bars; the stored Y'CbCr must be BT.709's, not BT.601's (a
    // round trip through RGB would hide a matrix used wrongly both ways).
    // BT.709 limited: Y = 16 + 219*(0.2126 R + 0.7152 G + 0.0722 B), etc.
    struct Bar {
        std::uint8_t r, g, b;
        int y, cb, cr;
    };
    const Bar bars[] = {{255, 0, 0, 63, 102, 240},   // red (BT.601 would give Y 81)
                        {0, 255, 0, 173, 42, 26},    // green
                        {0, 0, 255, 32, 240, 118},   // blue
                        {255, 255, 255, 235, 128, 128},
                        {0, 0, 0, 16, 128, 128}};
    const int w = 320, h = 180, bar_w = 64;
    std::vector<std::uint8_t> rgb(w * h * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const Bar& c = bars[x / bar_w];
            std::uint8_t* p = &rgb[(y * w + x) * 3];
            p[0] = c.r, p[1] = c.g, p[2] = c.b;
        }
    Mp4Writer::Settings s = small();
    s.crf = 0;  // lossless x264: what is read back is what the converter produced
    s.preset = "ultrafast";
    {
        Mp4Writer writer(dir / "bars.mp4", s);
        writer.write_frame(rgb.data(), 3 * w);
        writer.finish();
    }
    const auto yuv = Mp4Reader(dir / "bars.mp4").frame_yuv420p(0);
    const std::size_t cb_plane = w * h, cr_plane = cb_plane + (w / 2) * (h / 2);
    for (int i = 0; i < 5; ++i) {
        const int x = i * bar_w + bar_w / 2, y = h / 2;  // middle of a bar, away from edges
        const std::size_t chroma = (y / 2) * (w / 2) + x / 2;
        EXPECT_NEAR(yuv[y * w + x], bars[i].y, 1) << "bar " << i;
        EXPECT_NEAR(yuv[cb_plane + chroma], bars[i].cb, 1) << "bar " << i;
        EXPECT_NEAR(yuv[cr_plane + chroma], bars[i].cr, 1) << "bar " << i;
    }
}

TEST_F(Mp4WriterTest, IndexComesBeforeData) {
    const auto boxes = test::top_level_boxes(encode(small(), 10));
    const auto moov = std::find(boxes.begin(), boxes.end(), "moov");
    const auto mdat = std::find(boxes.begin(), boxes.end(), "mdat");
    ASSERT_NE(moov, boxes.end());
    ASSERT_NE(mdat, boxes.end());
    EXPECT_LT(moov, mdat) << "no faststart: moov after mdat";
}

TEST_F(Mp4WriterTest, Hd720Short) {
    Mp4Writer::Settings s;
    s.width = 1280;
    s.height = 720;
    s.fps = 25;
    s.preset = "veryfast";  // keeps the test quick; medium is covered above
    const Mp4Reader video(encode(s, 5));
    EXPECT_EQ(video.width(), 1280);
    EXPECT_EQ(video.height(), 720);
    EXPECT_EQ(video.count_frames(), 5);
    EXPECT_NEAR(video.duration_seconds(), 5.0 / 25.0, 1e-9);
    EXPECT_GT(test::psnr(video.frame_rgb(4), pattern(4, 1280, 720)), 35.0);
}

TEST_F(Mp4WriterTest, RefusesBadSettingsBeforeCreatingAFile) {
    auto refused = [&](Mp4Writer::Settings s) {
        EXPECT_THROW(Mp4Writer(dir / "bad.mp4", s), EncoderSettingsError);
        EXPECT_TRUE(entries().empty());
    };
    auto with = [](auto change) {
        Mp4Writer::Settings s = small();
        change(s);
        return s;
    };
    refused(with([](auto& s) { s.width = 321; }));
    refused(with([](auto& s) { s.height = 181; }));
    refused(with([](auto& s) { s.width = 14; }));
    refused(with([](auto& s) { s.width = 7682; }));
    refused(with([](auto& s) { s.height = 4322; }));
    refused(with([](auto& s) { s.fps = 0; }));
    refused(with([](auto& s) { s.fps = 241; }));
    refused(with([](auto& s) { s.crf = -1; }));
    refused(with([](auto& s) { s.crf = 52; }));
    refused(with([](auto& s) { s.preset = "medum"; }));
    refused(with([](auto& s) { s.threads = -1; }));
    // The message says what is wrong.
    try {
        Mp4Writer::validate(with([](auto& s) { s.preset = "medum"; }));
        FAIL();
    } catch (const EncoderSettingsError& e) {
        EXPECT_NE(std::string(e.what()).find("medum"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(Mp4Writer::validate(with([](auto& s) { s.width = 7680; s.height = 4320; })));
}

TEST_F(Mp4WriterTest, UnfinishedFileIsRemoved) {
    {
        Mp4Writer writer(dir / "out.mp4", small());
        const auto rgb = pattern(0, 320, 180);
        writer.write_frame(rgb.data(), 3 * 320);
        EXPECT_TRUE(fs::exists(writer.temporary_path()));
        EXPECT_EQ(writer.temporary_path().parent_path(), dir);
        EXPECT_FALSE(fs::exists(dir / "out.mp4"));
    }  // no finish(): as on an exception or an interrupt
    EXPECT_TRUE(entries().empty());
}

TEST_F(Mp4WriterTest, UnwritableFolderNamesTheFile) {
    try {
        Mp4Writer writer(dir / "missing" / "out.mp4", small());
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("out.mp4"), std::string::npos) << e.what();
    }
}

TEST_F(Mp4WriterTest, SameFramesGiveSameBytes) {
    // Same frames, same settings, same thread count, same process: same bytes.
    // The width is a multiple of 128: with other widths x264's AVX-512 code
    // reads uninitialised memory and the output varies (see Mp4Writer::Settings).
    Mp4Writer::Settings s = small();
    s.width = 384;
    s.height = 216;
    s.threads = 2;
    const auto first = test::read_bytes(encode(s, 30, "a.mp4"));
    const auto second = test::read_bytes(encode(s, 30, "b.mp4"));
    EXPECT_FALSE(first.empty());
    EXPECT_TRUE(first == second);
}

TEST_F(Mp4WriterTest, BottomUpRowsWithNegativeStride) {
    // Rows stored bottom-up (as glReadPixels gives them) and read with a
    // negative stride from the last row give the same video as top-down rows.
    Mp4Writer::Settings s = small();
    s.preset = "ultrafast";  // no B-frames: bytes comparable at 320 wide (see above)
    s.threads = 1;
    const fs::path top_down = encode(s, 5, "top.mp4");
    {
        Mp4Writer writer(dir / "bottom.mp4", s);
        const std::ptrdiff_t row = 3 * 320;
        for (int i = 0; i < 5; ++i) {
            const auto rgb = pattern(i, 320, 180);
            std::vector<std::uint8_t> flipped(rgb.size());
            for (int y = 0; y < 180; ++y)
                std::copy_n(rgb.begin() + y * row, row, flipped.begin() + (179 - y) * row);
            writer.write_frame(flipped.data() + 179 * row, -row);
        }
        writer.finish();
    }
    EXPECT_TRUE(test::read_bytes(top_down) == test::read_bytes(dir / "bottom.mp4"));
}

TEST_F(Mp4WriterTest, PicturesInTheVideoFormatGiveTheSameBytesAsRgb) {
    Mp4Writer::Settings s = small();
    s.preset = "ultrafast";  // no B-frames: bytes comparable at 320 wide (see above)
    s.threads = 1;
    const fs::path from_rgb = encode(s, 5, "rgb.mp4");
    {
        Mp4Writer writer(dir / "yuv.mp4", s);
        Yuv420Frame picture(320, 180);
        for (int i = 0; i < 5; ++i) {
            const auto rgb = pattern(i, 320, 180);
            rgb_to_yuv420(rgb.data(), 3, 3 * 320, 0, 180, picture.planes());
            writer.write_frame(picture);
        }
        EXPECT_THROW(writer.write_frame(Yuv420Frame(160, 90)), std::invalid_argument);
        writer.finish();
    }
    EXPECT_TRUE(test::read_bytes(from_rgb) == test::read_bytes(dir / "yuv.mp4"));
}

TEST_F(Mp4WriterTest, ReplacesAnExistingFile) {
    { std::ofstream(dir / "out.mp4") << "old"; }
    const Mp4Reader video(encode(small(), 3));
    EXPECT_EQ(video.count_frames(), 3);
}

}  // namespace
}  // namespace stickslip::video

namespace stickslip::video {
namespace {

// FFmpeg's MP4 muxer enables the first text track whatever its disposition says, and players
// show an enabled track unasked: the writer flags it default only when asked (captions not
// burned into the picture), as FFmpeg's own reader sees it.
TEST_F(Mp4WriterTest, TheSubtitleTrackIsDefaultOnlyWhenAsked) {
    Mp4Writer::Settings s = small();
    s.preset = "ultrafast";
    s.subtitles = {{0.0, 0.5, "one"}, {0.5, 1.0, "two"}};
    s.chapters = {{0.0, 1.0, "the chapter"}};  // the muxer adds a text track of its own for them
    const Mp4Reader off(encode(s, 30, "off.mp4"));
    EXPECT_EQ(off.subtitle_streams(), 1);
    EXPECT_FALSE(off.subtitles_default());
    EXPECT_EQ(off.count_frames(), 30);  // the file is intact after the flag is cleared
    s.subtitles_default = true;
    const Mp4Reader on(encode(s, 30, "on.mp4"));
    EXPECT_EQ(on.subtitle_streams(), 1);
    EXPECT_TRUE(on.subtitles_default());
    s.subtitles.clear();
    EXPECT_EQ(Mp4Reader(encode(s, 5, "none.mp4")).subtitle_streams(), 0);
}

}  // namespace
}  // namespace stickslip::video
