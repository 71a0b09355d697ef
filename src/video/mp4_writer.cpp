#include "video/mp4_writer.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

#include <unistd.h>

#include "video/av_util.hpp"
#include "video/yuv420.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

namespace stickslip::video {
namespace {

namespace fs = std::filesystem;

// Big-endian box fields of an MP4 file in memory.
std::uint32_t be32(const std::string& b, std::size_t at) {
    return std::uint32_t(std::uint8_t(b[at])) << 24 | std::uint32_t(std::uint8_t(b[at + 1])) << 16 |
           std::uint32_t(std::uint8_t(b[at + 2])) << 8 | std::uint32_t(std::uint8_t(b[at + 3]));
}

/// The boxes [first, end) of `b` at one level: calls on_box(type, body start, box end).
template <class F>
void for_boxes(const std::string& b, std::size_t first, std::size_t end, F&& on_box) {
    for (std::size_t at = first; at + 8 <= end;) {
        const std::size_t size = be32(b, at);
        if (size < 8 || at + size > end) return;  // 64-bit sizes: only mdat has them, and it is last
        on_box(b.substr(at + 4, 4), at + 8, at + size);
        at += size;
    }
}

/// Clears the "enabled" flag of the subtitle track's tkhd. FFmpeg's MP4 muxer enables the
/// first track of each kind whatever its disposition says, and players show an enabled text
/// track unasked; with captions burned into the picture they would show twice.
void disable_text_track(const fs::path& file) {
    std::FILE* f = std::fopen(file.c_str(), "r+b");
    if (f == nullptr) throw std::runtime_error("video '" + file.string() + "': reopening to flag the subtitles");
    // The top-level boxes by their headers, until the index (moov), which is read whole.
    std::string moov;
    long moov_at = 0;
    for (long at = 0; moov.empty();) {
        std::string header(16, '\0');
        if (std::fseek(f, at, SEEK_SET) != 0 || std::fread(header.data(), 1, 16, f) < 8) break;
        std::uint64_t size = be32(header, 0);
        if (size == 1) size = std::uint64_t(be32(header, 8)) << 32 | be32(header, 12);  // a 64-bit size
        if (size < 8) break;
        if (header.compare(4, 4, "moov") == 0) {
            moov.resize(std::size_t(size));
            if (std::fseek(f, at, SEEK_SET) != 0 || std::fread(moov.data(), 1, moov.size(), f) != moov.size()) moov.clear();
            moov_at = at;
            break;
        }
        at += long(size);
    }
    std::optional<long> flags_at;
    for_boxes(moov, 8, moov.size(), [&](const std::string& t, std::size_t trak, std::size_t trak_end) {
        if (t != "trak") return;
        std::optional<std::size_t> tkhd;
        bool text = false;
        for_boxes(moov, trak, trak_end, [&](const std::string& u, std::size_t b, std::size_t e) {
            if (u == "tkhd") tkhd = b;
            if (u == "mdia")
                for_boxes(moov, b, e, [&](const std::string& v, std::size_t hb, std::size_t he) {
                    // hdlr: version and flags, pre_defined, then the handler type: "sbtl" for
                    // mov_text in MP4 ("text" is the chapter track the muxer adds).
                    if (v == "hdlr" && hb + 12 <= he && moov.compare(hb + 8, 4, "sbtl") == 0) text = true;
                });
        });
        if (text && tkhd) flags_at = moov_at + long(*tkhd) + 3;  // the low byte of the 24-bit flags
    });
    bool ok = flags_at.has_value();
    if (ok) {
        const auto flags = static_cast<unsigned char>(moov[std::size_t(*flags_at - moov_at)] & ~0x01);
        ok = std::fseek(f, *flags_at, SEEK_SET) == 0 && std::fputc(flags, f) != EOF;
    }
    ok = std::fclose(f) == 0 && ok;
    if (!ok) throw std::runtime_error("video '" + file.string() + "': could not clear the subtitle track's default flag");
}

fs::path temporary_name(const fs::path& path) {
    // Same folder, so the final rename is atomic; hidden and pid-tagged, so a
    // left-over file is recognisable and two processes never share one.
    std::string name = ".";  // appended, not "." + string: GCC 12 -Wrestrict false positive
    name += path.filename().string();
    name += ".partial-";
    name += std::to_string(::getpid());
    return path.parent_path() / name;
}

// The mov_text sample description (tx3g): centred at the bottom, white text, ffmpeg's
// default, which every player that reads mov_text accepts.
constexpr std::uint8_t kTextSampleEntry[] = {
    0x00, 0x00, 0x00, 0x00,              // display flags
    0x01, 0xFF,                          // horizontal: centre; vertical: bottom
    0x00, 0x00, 0x00, 0x00,              // background colour, RGBA
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // text box: top, left, bottom, right
    0x00, 0x00, 0x00, 0x00,              // style record: first and last character
    0x00, 0x01, 0x00, 0x12,              // font 1, plain, 18 px
    0xFF, 0xFF, 0xFF, 0xFF,              // text colour, RGBA
    0x00, 0x00, 0x00, 0x12, 'f', 't', 'a', 'b', 0x00, 0x01,  // font table: one entry
    0x00, 0x01, 0x05, 'S', 'e', 'r', 'i', 'f',
};

std::int64_t milliseconds(double seconds) { return static_cast<std::int64_t>(std::llround(seconds * 1000.0)); }

}  // namespace

struct Mp4Writer::Impl {
    Settings settings;
    fs::path path;
    fs::path temp_path;
    AVCodecContext* encoder = nullptr;
    AVFormatContext* format = nullptr;
    AVStream* stream = nullptr;
    AVStream* text_stream = nullptr;  // subtitles, when there are any
    std::size_t cues_written = 0;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    int frames = 0;
    bool file_created = false;
    bool finished = false;

    ~Impl() {
        release();
        if (file_created && !finished) {
            std::error_code ignored;
            fs::remove(temp_path, ignored);
        }
    }

    void release() {
        av_frame_free(&frame);
        av_packet_free(&packet);
        avcodec_free_context(&encoder);
        if (format != nullptr) {
            if (format->pb != nullptr) avio_closep(&format->pb);
            avformat_free_context(format);
            format = nullptr;
        }
    }

    void check(int err, std::string_view what) const { av_check(err, what, path); }

    void open_encoder() {
        const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
        if (codec == nullptr)
            throw std::runtime_error("video '" + path.string() +
                                     "': this libavcodec has no libx264 encoder");
        encoder = avcodec_alloc_context3(codec);
        if (encoder == nullptr) check(AVERROR(ENOMEM), "allocating the encoder");
        encoder->width = settings.width;
        encoder->height = settings.height;
        encoder->pix_fmt = AV_PIX_FMT_YUV420P;
        encoder->time_base = AVRational{1, settings.fps};
        encoder->framerate = AVRational{settings.fps, 1};
        encoder->sample_aspect_ratio = AVRational{1, 1};
        encoder->color_primaries = AVCOL_PRI_BT709;
        encoder->color_trc = AVCOL_TRC_BT709;
        encoder->colorspace = AVCOL_SPC_BT709;
        encoder->color_range = AVCOL_RANGE_MPEG;
        // Where rgb_to_yuv420 puts chroma (also what players assume when it is not tagged).
        encoder->chroma_sample_location = AVCHROMA_LOC_LEFT;
        // A fixed default thread count: x264's bytes depend on it, and "auto" would tie them
        // to the machine's core count.
        encoder->thread_count = settings.threads != 0 ? settings.threads : kDefaultEncoderThreads;
        // MP4 keeps SPS/PPS in the avcC box, not in the stream.
        encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;

        AVDictionary* options = nullptr;
        av_dict_set(&options, "preset", settings.preset.c_str(), 0);
        av_dict_set_int(&options, "crf", settings.crf, 0);
        // Memory: x264 holds rc-lookahead frames in flight, 6-10 MB each at 1080p, and the
        // presets' 40-60 (~250 MB at 1080p) buy little for plots and a slowly turning rig.
        // 10 up to 720p; 5 above, which keeps a 1080p quad video under 300 MB (376 -> 290 MB)
        // for 1.3 dB less PSNR (49.1 -> 47.9 dB). Sliced threads split each frame between the
        // threads rather than keeping a frame per thread in flight (another ~50 MB at 1080p),
        // at the same speed.
        const int lookahead = settings.width * settings.height > 1280 * 720 ? 5 : 10;
        const std::string x264_params = "rc-lookahead=" + std::to_string(lookahead) + ":sliced-threads=1";
        av_dict_set(&options, "x264-params", x264_params.c_str(), 0);
        const int err = avcodec_open2(encoder, codec, &options);
        av_dict_free(&options);
        check(err, "opening the libx264 encoder");
    }

    void open_frame() {
        frame = av_frame_alloc();
        packet = av_packet_alloc();
        if (frame == nullptr || packet == nullptr) check(AVERROR(ENOMEM), "allocating a frame");
        frame->format = AV_PIX_FMT_YUV420P;
        frame->width = settings.width;
        frame->height = settings.height;
        frame->color_primaries = encoder->color_primaries;
        frame->color_trc = encoder->color_trc;
        frame->colorspace = encoder->colorspace;
        frame->color_range = encoder->color_range;
        check(av_frame_get_buffer(frame, 0), "allocating a frame");
    }

    void open_file() {
        // The format is named explicitly: the temporary name does not end in .mp4.
        check(avformat_alloc_output_context2(&format, nullptr, "mp4", temp_path.c_str()),
              "creating the MP4 muxer");
        stream = avformat_new_stream(format, nullptr);
        if (stream == nullptr) check(AVERROR(ENOMEM), "creating the video stream");
        stream->time_base = encoder->time_base;
        stream->avg_frame_rate = encoder->framerate;
        check(avcodec_parameters_from_context(stream->codecpar, encoder),
              "copying the encoder parameters");

        if (!settings.subtitles.empty()) add_text_stream();
        add_chapters();

        check(avio_open(&format->pb, temp_path.c_str(), AVIO_FLAG_WRITE),
              "creating " + temp_path.string());
        file_created = true;

        // faststart: the muxer moves the index (moov) before the data at the
        // end, so a player can start before the whole file is read.
        AVDictionary* options = nullptr;
        av_dict_set(&options, "movflags", "+faststart", 0);
        const int err = avformat_write_header(format, &options);
        av_dict_free(&options);
        check(err, "writing the MP4 header");
    }

    void add_text_stream() {
        text_stream = avformat_new_stream(format, nullptr);
        if (text_stream == nullptr) check(AVERROR(ENOMEM), "creating the subtitle stream");
        text_stream->time_base = AVRational{1, 1000};
        AVCodecParameters* par = text_stream->codecpar;
        par->codec_type = AVMEDIA_TYPE_SUBTITLE;
        par->codec_id = AV_CODEC_ID_MOV_TEXT;
        par->extradata = static_cast<std::uint8_t*>(av_mallocz(sizeof kTextSampleEntry + AV_INPUT_BUFFER_PADDING_SIZE));
        if (par->extradata == nullptr) check(AVERROR(ENOMEM), "creating the subtitle stream");
        std::memcpy(par->extradata, kTextSampleEntry, sizeof kTextSampleEntry);
        par->extradata_size = sizeof kTextSampleEntry;
        av_dict_set(&text_stream->metadata, "language", "eng", 0);
        av_dict_set(&text_stream->metadata, "handler_name", "Captions", 0);
        text_stream->disposition = settings.subtitles_default ? AV_DISPOSITION_DEFAULT : 0;
    }

    void add_chapters() {
        if (settings.chapters.empty()) return;
        const std::size_t n = settings.chapters.size();
        format->chapters = static_cast<AVChapter**>(av_calloc(n, sizeof(AVChapter*)));
        if (format->chapters == nullptr) check(AVERROR(ENOMEM), "adding the chapters");
        for (std::size_t i = 0; i < n; ++i) {
            auto* ch = static_cast<AVChapter*>(av_mallocz(sizeof(AVChapter)));
            if (ch == nullptr) check(AVERROR(ENOMEM), "adding the chapters");
            format->chapters[i] = ch;
            format->nb_chapters = static_cast<unsigned>(i + 1);  // freed with the context from here on
            ch->id = static_cast<std::int64_t>(i);
            ch->time_base = AVRational{1, 1000};
            ch->start = milliseconds(settings.chapters[i].start_s);
            ch->end = milliseconds(settings.chapters[i].end_s);
            av_dict_set(&ch->metadata, "title", settings.chapters[i].text.c_str(), 0);
        }
    }

    // Writes the cues that start before `until_s` (the muxer interleaves them with the video).
    void write_cues(double until_s) {
        for (; text_stream && cues_written < settings.subtitles.size() &&
               settings.subtitles[cues_written].start_s < until_s;
             ++cues_written) {
            const TimedText& cue = settings.subtitles[cues_written];
            // A mov_text sample: the text's length (16 bits, big-endian), then the text.
            const std::size_t length = std::min<std::size_t>(cue.text.size(), 0xFFFF);
            check(av_new_packet(packet, static_cast<int>(length + 2)), "writing a subtitle");
            packet->data[0] = static_cast<std::uint8_t>(length >> 8);
            packet->data[1] = static_cast<std::uint8_t>(length & 0xFF);
            std::memcpy(packet->data + 2, cue.text.data(), length);
            packet->pts = packet->dts = milliseconds(cue.start_s);
            packet->duration = milliseconds(cue.end_s) - milliseconds(cue.start_s);
            packet->flags |= AV_PKT_FLAG_KEY;
            av_packet_rescale_ts(packet, AVRational{1, 1000}, text_stream->time_base);
            packet->stream_index = text_stream->index;
            check(av_interleaved_write_frame(format, packet), "writing a subtitle");
        }
    }

    // The encoder frame's planes, ready to be overwritten (the encoder may still hold a
    // reference to the previous picture).
    Yuv420Planes writable_planes() {
        check(av_frame_make_writable(frame), "allocating a frame");
        return {frame->data[0], frame->data[1], frame->data[2], frame->linesize[0], frame->linesize[1],
                settings.width, settings.height};
    }

    void send_picture() {
        write_cues(double(frames + 1) / settings.fps);
        frame->pts = frames;
        encode(frame);
        ++frames;
    }

    // Sends a frame (nullptr = flush) and writes every packet the encoder has ready.
    void encode(const AVFrame* input) {
        check(avcodec_send_frame(encoder, input), "encoding a frame");
        for (;;) {
            const int err = avcodec_receive_packet(encoder, packet);
            if (err == AVERROR(EAGAIN) || err == AVERROR_EOF) return;
            check(err, "encoding a frame");
            // Constant frame rate: every frame lasts one tick. Without this the
            // last frame has no duration and the file is one frame short.
            packet->duration = 1;
            av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
            packet->stream_index = stream->index;
            check(av_interleaved_write_frame(format, packet), "writing a frame");
        }
    }
};

Mp4Writer::Mp4Writer(const fs::path& path, const Settings& settings)
    : impl_(std::make_unique<Impl>()) {
    validate(settings);
    if (!path.has_filename())
        throw std::invalid_argument("video output '" + path.string() + "' is not a file name");
    quiet_libav_logging();
    impl_->settings = settings;
    impl_->path = path;
    impl_->temp_path = temporary_name(path);
    // Encoder first: whatever can fail without touching the disk fails first.
    impl_->open_encoder();
    impl_->open_frame();
    impl_->open_file();
}

Mp4Writer::~Mp4Writer() = default;

void Mp4Writer::write_frame(const std::uint8_t* rgb, std::ptrdiff_t stride) {
    Impl& m = *impl_;
    if (m.finished) throw std::logic_error("Mp4Writer::write_frame after finish");
    if (rgb == nullptr || std::abs(stride) < std::ptrdiff_t{3} * m.settings.width)
        throw std::invalid_argument("Mp4Writer::write_frame: null pixels or stride < 3*width");
    rgb_to_yuv420(rgb, 3, stride, 0, m.settings.height, m.writable_planes());
    m.send_picture();
}

void Mp4Writer::write_frame(const Yuv420Frame& picture) {
    Impl& m = *impl_;
    if (m.finished) throw std::logic_error("Mp4Writer::write_frame after finish");
    if (picture.width() != m.settings.width || picture.height() != m.settings.height)
        throw std::invalid_argument("Mp4Writer::write_frame: a " + std::to_string(picture.width()) + "x" +
                                    std::to_string(picture.height()) + " picture for a " +
                                    std::to_string(m.settings.width) + "x" + std::to_string(m.settings.height) +
                                    " video");
    const Yuv420Planes dst = m.writable_planes();
    const int w = m.settings.width, h = m.settings.height;
    for (int y = 0; y < h; ++y) std::memcpy(dst.y + y * dst.y_stride, picture.y() + std::ptrdiff_t{y} * w, w);
    for (int y = 0; y < h / 2; ++y) {
        std::memcpy(dst.u + y * dst.uv_stride, picture.u() + std::ptrdiff_t{y} * (w / 2), w / 2);
        std::memcpy(dst.v + y * dst.uv_stride, picture.v() + std::ptrdiff_t{y} * (w / 2), w / 2);
    }
    m.send_picture();
}

void Mp4Writer::finish() {
    Impl& m = *impl_;
    if (m.finished) throw std::logic_error("Mp4Writer::finish called twice");
    m.encode(nullptr);
    m.write_cues(std::numeric_limits<double>::infinity());
    m.check(av_write_trailer(m.format), "writing the MP4 index");
    m.check(avio_closep(&m.format->pb), "closing " + m.temp_path.string());
    if (m.text_stream && !m.settings.subtitles_default) disable_text_track(m.temp_path);
    std::error_code ec;
    fs::rename(m.temp_path, m.path, ec);
    if (ec)
        throw std::runtime_error("video '" + m.path.string() + "': renaming " +
                                 m.temp_path.string() + ": " + ec.message());
    m.finished = true;
    m.release();
}

const Mp4Writer::Settings& Mp4Writer::settings() const { return impl_->settings; }
const fs::path& Mp4Writer::path() const { return impl_->path; }
const fs::path& Mp4Writer::temporary_path() const { return impl_->temp_path; }
int Mp4Writer::frames_written() const { return impl_->frames; }

}  // namespace stickslip::video
