#include "video/mp4_reader.hpp"

#include <memory>
#include <stdexcept>

#include "video/av_util.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

namespace stickslip::video {
namespace {

namespace fs = std::filesystem;

struct FormatCloser {
    void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
};
struct CodecFreer {
    void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameFreer {
    void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketFreer {
    void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct ScalerFreer {
    void operator()(SwsContext* s) const { sws_freeContext(s); }
};
using Format = std::unique_ptr<AVFormatContext, FormatCloser>;

std::string or_unknown(const char* name) { return name != nullptr ? name : "unknown"; }

// Opens the file and finds its first video stream.
Format open_input(const fs::path& path, int& stream_index) {
    quiet_libav_logging();
    AVFormatContext* raw = nullptr;
    av_check(avformat_open_input(&raw, path.c_str(), nullptr, nullptr), "opening", path);
    Format format(raw);
    av_check(avformat_find_stream_info(format.get(), nullptr), "reading stream info", path);
    stream_index = av_find_best_stream(format.get(), AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    av_check(stream_index, "finding a video stream", path);
    return format;
}

// Decodes frames in presentation order; `on_frame` returns false to stop early.
// Returns the number of frames handed to `on_frame`.
int decode(const fs::path& path, const std::function<bool(int, const AVFrame&)>& on_frame) {
    int stream_index = -1;
    Format format = open_input(path, stream_index);
    const AVCodecParameters* par = format->streams[stream_index]->codecpar;
    const AVCodec* codec = avcodec_find_decoder(par->codec_id);
    if (codec == nullptr) av_check(AVERROR_DECODER_NOT_FOUND, "finding a decoder", path);
    std::unique_ptr<AVCodecContext, CodecFreer> decoder(avcodec_alloc_context3(codec));
    std::unique_ptr<AVFrame, FrameFreer> frame(av_frame_alloc());
    std::unique_ptr<AVPacket, PacketFreer> packet(av_packet_alloc());
    if (!decoder || !frame || !packet) av_check(AVERROR(ENOMEM), "allocating the decoder", path);
    av_check(avcodec_parameters_to_context(decoder.get(), par), "configuring the decoder", path);
    decoder->thread_count = 1;  // frames come out in order either way; keep it simple
    av_check(avcodec_open2(decoder.get(), codec, nullptr), "opening the decoder", path);

    int index = 0;
    bool more = true;
    // Drains decoded frames; returns false once the caller wants no more.
    auto drain = [&] {
        for (;;) {
            const int err = avcodec_receive_frame(decoder.get(), frame.get());
            if (err == AVERROR(EAGAIN) || err == AVERROR_EOF) return true;
            av_check(err, "decoding", path);
            const bool keep_going = on_frame(index++, *frame);
            av_frame_unref(frame.get());
            if (!keep_going) return false;
        }
    };
    while (more) {
        const int err = av_read_frame(format.get(), packet.get());
        if (err == AVERROR_EOF) break;
        av_check(err, "reading", path);
        if (packet->stream_index == stream_index) {
            const int sent = avcodec_send_packet(decoder.get(), packet.get());
            av_packet_unref(packet.get());
            av_check(sent, "decoding", path);
            more = drain();
        } else {
            av_packet_unref(packet.get());
        }
    }
    if (more) {
        av_check(avcodec_send_packet(decoder.get(), nullptr), "decoding", path);
        drain();
    }
    return index;
}

// Converts a decoded frame to RGB24 with the matrix and range it is tagged with.
std::vector<std::uint8_t> to_rgb(const AVFrame& frame, const fs::path& path) {
    const auto format = static_cast<AVPixelFormat>(frame.format);
    std::unique_ptr<SwsContext, ScalerFreer> scaler(sws_getContext(
        frame.width, frame.height, format, frame.width, frame.height, AV_PIX_FMT_RGB24,
        SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr, nullptr));
    if (!scaler) av_check(AVERROR(EINVAL), "creating the YUV to RGB converter", path);
    // SWS_CS_* share their numbers with AVColorSpace; unknown values fall back to BT.601.
    const int* matrix = sws_getCoefficients(
        frame.colorspace == AVCOL_SPC_UNSPECIFIED ? SWS_CS_DEFAULT : frame.colorspace);
    const int limited = frame.color_range != AVCOL_RANGE_JPEG;
    sws_setColorspaceDetails(scaler.get(), matrix, limited ? 0 : 1, matrix, 1, 0, 1 << 16, 1 << 16);

    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(frame.width) * frame.height * 3);
    std::uint8_t* const planes[1] = {rgb.data()};
    const int strides[1] = {frame.width * 3};
    sws_scale(scaler.get(), frame.data, frame.linesize, 0, frame.height, planes, strides);
    return rgb;
}

}  // namespace

Mp4Reader::Mp4Reader(const fs::path& path) : path_(path) {
    int stream_index = -1;
    Format format = open_input(path, stream_index);
    const AVStream* stream = format->streams[stream_index];
    const AVCodecParameters* par = stream->codecpar;
    width_ = par->width;
    height_ = par->height;
    pixel_format_ = or_unknown(av_get_pix_fmt_name(static_cast<AVPixelFormat>(par->format)));
    codec_ = or_unknown(avcodec_get_name(par->codec_id));
    primaries_ = or_unknown(av_color_primaries_name(par->color_primaries));
    transfer_ = or_unknown(av_color_transfer_name(par->color_trc));
    space_ = or_unknown(av_color_space_name(par->color_space));
    range_ = or_unknown(av_color_range_name(par->color_range));
    fps_ = stream->avg_frame_rate.den != 0 ? av_q2d(stream->avg_frame_rate) : 0.0;
    duration_ = stream->duration != AV_NOPTS_VALUE
                    ? static_cast<double>(stream->duration) * av_q2d(stream->time_base)
                    : (format->duration != AV_NOPTS_VALUE
                           ? static_cast<double>(format->duration) / AV_TIME_BASE
                           : 0.0);
    container_frames_ = stream->nb_frames;
    for (unsigned i = 0; i < format->nb_streams; ++i) {
        const AVStream* s = format->streams[i];
        if (s->codecpar->codec_type != AVMEDIA_TYPE_SUBTITLE) continue;
        if (subtitle_streams_++ == 0) subtitles_default_ = (s->disposition & AV_DISPOSITION_DEFAULT) != 0;
    }
}

int Mp4Reader::count_frames() const {
    return decode(path_, [](int, const AVFrame&) { return true; });
}

std::vector<std::uint8_t> Mp4Reader::frame_rgb(int index) const {
    if (index < 0) throw std::out_of_range("video '" + path_.string() + "': negative frame index");
    std::vector<std::uint8_t> rgb;
    decode(path_, [&](int i, const AVFrame& frame) {
        if (i < index) return true;
        rgb = to_rgb(frame, path_);
        return false;
    });
    if (rgb.empty())
        throw std::out_of_range("video '" + path_.string() + "': no frame " + std::to_string(index));
    return rgb;
}

std::vector<std::uint8_t> Mp4Reader::frame_yuv420p(int index) const {
    if (index < 0) throw std::out_of_range("video '" + path_.string() + "': negative frame index");
    std::vector<std::uint8_t> yuv;
    decode(path_, [&](int i, const AVFrame& frame) {
        if (i < index) return true;
        if (frame.format != AV_PIX_FMT_YUV420P)
            throw std::runtime_error("video '" + path_.string() + "': frames are not yuv420p");
        for (int plane = 0; plane < 3; ++plane) {
            const int w = plane == 0 ? frame.width : (frame.width + 1) / 2;
            const int h = plane == 0 ? frame.height : (frame.height + 1) / 2;
            for (int y = 0; y < h; ++y) {
                const std::uint8_t* row = frame.data[plane] + static_cast<std::ptrdiff_t>(y) * frame.linesize[plane];
                yuv.insert(yuv.end(), row, row + w);
            }
        }
        return false;
    });
    if (yuv.empty())
        throw std::out_of_range("video '" + path_.string() + "': no frame " + std::to_string(index));
    return yuv;
}

void Mp4Reader::for_each_frame(
    const std::function<void(int, const std::vector<std::uint8_t>&)>& on_frame) const {
    decode(path_, [&](int i, const AVFrame& frame) {
        on_frame(i, to_rgb(frame, path_));
        return true;
    });
}

}  // namespace stickslip::video
