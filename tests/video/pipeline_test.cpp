#include "video/pipeline.hpp"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <thread>

#include "base/interrupt.hpp"
#include "video/mp4_reader.hpp"
#include "video_test_util.hpp"

namespace stickslip::video {
namespace {

namespace fs = std::filesystem;

// A width of 128*k pixels: x264's AVX-512 code makes other widths depend on
// uninitialised memory, which breaks the byte comparisons (see Mp4Writer::Settings).
constexpr int kWidth = 384;
constexpr int kHeight = 216;

class PipelineTest : public test::ScratchDir {};

Mp4Writer::Settings settings() {
    Mp4Writer::Settings s;
    s.width = kWidth;
    s.height = kHeight;
    s.fps = 30;
    s.preset = "veryfast";
    s.threads = 2;
    return s;
}

void render_pattern(int i, Yuv420Frame& picture) {
    const std::vector<std::uint8_t> rgb = test::pattern(i, kWidth, kHeight);
    rgb_to_yuv420(rgb.data(), 3, 3 * kWidth, 0, kHeight, picture.planes());
}

TEST_F(PipelineTest, EncodesAllFramesInOrder) {
    std::vector<int> done;
    encode_video(settings(), dir / "out.mp4", 60, render_pattern,
                 [&](int frames_done, int total, double elapsed) {
                     EXPECT_EQ(total, 60);
                     EXPECT_GE(elapsed, 0.0);
                     done.push_back(frames_done);
                 });
    EXPECT_EQ(entries(), std::vector<std::string>{"out.mp4"});
    ASSERT_FALSE(done.empty());
    EXPECT_TRUE(std::is_sorted(done.begin(), done.end()));
    EXPECT_EQ(done.back(), 60);

    const Mp4Reader video(dir / "out.mp4");
    EXPECT_EQ(video.count_frames(), 60);
    EXPECT_NEAR(video.duration_seconds(), 2.0, 1e-9);
    // Each decoded frame is the one rendered for its index (no reordering, no
    // buffer overwritten while it was being encoded).
    video.for_each_frame([](int i, const std::vector<std::uint8_t>& rgb) {
        EXPECT_GT(test::psnr(rgb, test::pattern(i, kWidth, kHeight)), 35.0) << "frame " << i;
    });
}

TEST_F(PipelineTest, SameBytesAsTheWriterWhateverTheTiming) {
    {
        Mp4Writer writer(dir / "direct.mp4", settings());
        for (int i = 0; i < 30; ++i) {
            const auto rgb = test::pattern(i, kWidth, kHeight);
            writer.write_frame(rgb.data(), 3 * kWidth);
        }
        writer.finish();
    }
    // A slow, uneven renderer changes the thread interleaving, not the output.
    encode_video(settings(), dir / "piped.mp4", 30, [](int i, Yuv420Frame& picture) {
        if (i % 7 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(15));
        render_pattern(i, picture);
    });
    EXPECT_TRUE(test::read_bytes(dir / "direct.mp4") == test::read_bytes(dir / "piped.mp4"));
}

TEST_F(PipelineTest, RenderExceptionLeavesNoFile) {
    struct RenderFailed {};
    EXPECT_THROW(encode_video(settings(), dir / "out.mp4", 60,
                              [](int i, Yuv420Frame& picture) {
                                  if (i == 20) throw RenderFailed{};
                                  render_pattern(i, picture);
                              }),
                 RenderFailed);
    EXPECT_TRUE(entries().empty());
}

TEST_F(PipelineTest, WriteErrorOnTheEncoderThreadLeavesNoFile) {
    // A 4 KB file size limit makes the muxer's writes fail (EFBIG) from its
    // second 32 KB buffer flush on (the first is cut short), which with 300
    // frames happens in write_frame on the encoder thread.
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit saved{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
    rlimit small = saved;
    small.rlim_cur = 4096;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    Mp4Writer::Settings s = settings();
    s.preset = "ultrafast";  // big packets, written as they come (no lookahead)
    std::string message;
    try {
        encode_video(s, dir / "out.mp4", 300, render_pattern);
    } catch (const std::runtime_error& e) {
        message = e.what();
    }
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, SIG_DFL);
    EXPECT_NE(message.find("out.mp4"), std::string::npos) << message;
    EXPECT_NE(message.find("writing a frame"), std::string::npos) << message;
    EXPECT_TRUE(entries().empty());
}

TEST_F(PipelineTest, ResizedPictureIsRefused) {
    EXPECT_THROW(encode_video(settings(), dir / "out.mp4", 5,
                              [](int, Yuv420Frame& picture) { picture.resize(16, 16); }),
                 std::logic_error);
    EXPECT_TRUE(entries().empty());
}

TEST_F(PipelineTest, CancelLeavesNoFile) {
    std::atomic<bool> cancel{false};
    EXPECT_THROW(encode_video(settings(), dir / "out.mp4", 60,
                              [&](int i, Yuv420Frame& picture) {
                                  if (i == 10) cancel = true;  // as a SIGINT handler would
                                  render_pattern(i, picture);
                              },
                              {}, &cancel),
                 Interrupted);
    EXPECT_TRUE(entries().empty());
}

TEST_F(PipelineTest, BadSettingsThrowOnTheCallingThread) {
    Mp4Writer::Settings s = settings();
    s.crf = 99;
    bool rendered = false;
    EXPECT_THROW(encode_video(s, dir / "out.mp4", 5,
                              [&](int, Yuv420Frame&) { rendered = true; }),
                 EncoderSettingsError);
    EXPECT_FALSE(rendered);
    EXPECT_TRUE(entries().empty());
}

TEST_F(PipelineTest, SigintSetsTheCancelFlag) {
    install_interrupt_handlers();
    const PolledInterrupts polled;
    clear_interrupt();
    std::raise(SIGINT);
    EXPECT_TRUE(interrupt_flag().load());
    EXPECT_THROW(encode_video(settings(), dir / "out.mp4", 5, render_pattern, {}, &interrupt_flag()),
                 Interrupted);
    EXPECT_TRUE(entries().empty());
    clear_interrupt();
}

TEST(InterruptDeathTest, SecondSigintExitsAt130) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(
        {
            install_interrupt_handlers();
            const PolledInterrupts polled;
            clear_interrupt();
            std::raise(SIGINT);
            std::raise(SIGINT);
            std::exit(0);  // not reached
        },
        ::testing::ExitedWithCode(130), "");
}

}  // namespace
}  // namespace stickslip::video
