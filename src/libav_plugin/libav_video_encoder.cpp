// The video plug-in's encoder (io/video_library.h): libavcodec's libx264 or FFV1, muxed by
// libavformat.
#include <string>

#include "libav_plugin/libav_video.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "core/error.h"
#include "libav_plugin/libav_error.h"
#include "libav_plugin/libav_file_url.h"

namespace shutter {

namespace {

// libav's objects, freed by a destructor of their own so that a constructor that throws halfway
// frees what it had made.
struct EncoderContexts {
  AVFormatContext* format = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;  // the format's
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scaler = nullptr;

  EncoderContexts() = default;
  EncoderContexts(const EncoderContexts&) = delete;
  EncoderContexts& operator=(const EncoderContexts&) = delete;
  ~EncoderContexts() {
    sws_freeContext(scaler);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&encoder);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }
};

class LibavVideoEncoder final : public VideoEncoder {
 public:
  LibavVideoEncoder(const std::string& path, const std::string& shown_as, VideoCodec codec,
                    const VideoSettings& settings);

  void encode(const Rgb8Image& rgb) override;
  void finish() override;

 private:
  void open_codec(VideoCodec codec, const VideoSettings& settings);
  void open_file(const std::string& path, const VideoSettings& settings);
  // Sends one frame (or nullptr to flush) and writes every packet the encoder returns.
  void send(AVFrame* input);

  std::string shown_as_;
  VideoCodec codec_;
  EncoderContexts c_;
  std::int64_t next_pts_ = 0;
};

LibavVideoEncoder::LibavVideoEncoder(const std::string& path, const std::string& shown_as,
                                     VideoCodec codec, const VideoSettings& settings)
    : shown_as_(shown_as), codec_(codec) {
  quiet_libav_logs();
  if (codec == VideoCodec::H264 && (settings.width % 2 || settings.height % 2)) {
    throw InputError(shown_as + ": H.264 (yuv420p) needs an even width and height, not " +
                     std::to_string(settings.width) + "x" + std::to_string(settings.height));
  }
  // FFV1 cuts a frame into slices, which need two pixels each way.
  if (codec == VideoCodec::Ffv1 && (settings.width < 2 || settings.height < 2)) {
    throw InputError(shown_as + ": FFV1 needs at least 2x2 pixels, not " +
                     std::to_string(settings.width) + "x" + std::to_string(settings.height));
  }
  const AVOutputFormat* container = av_guess_format(nullptr, shown_as.c_str(), nullptr);
  if (!container) throw InputError(shown_as + ": no video container for this file name");
  check_libav(avformat_alloc_output_context2(&c_.format, container, nullptr, path.c_str()),
              "creating " + shown_as);
  open_codec(codec, settings);
  open_file(path, settings);
}

void LibavVideoEncoder::open_codec(VideoCodec codec, const VideoSettings& settings) {
  const AVCodec* found = codec == VideoCodec::H264 ? avcodec_find_encoder_by_name("libx264")
                                                   : avcodec_find_encoder(AV_CODEC_ID_FFV1);
  if (!found && codec == VideoCodec::H264) found = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (!found) throw std::runtime_error(shown_as_ + ": this libavcodec has no encoder for it");
  c_.encoder = avcodec_alloc_context3(found);
  const AVRational rate = av_d2q(settings.fps, 1 << 16);
  c_.encoder->width = settings.width;
  c_.encoder->height = settings.height;
  c_.encoder->time_base = av_inv_q(rate);
  c_.encoder->framerate = rate;
  if (codec == VideoCodec::H264) {
    c_.encoder->pix_fmt = AV_PIX_FMT_YUV420P;
    c_.encoder->color_range = AVCOL_RANGE_MPEG;
    c_.encoder->colorspace = AVCOL_SPC_BT709;
    c_.encoder->color_primaries = AVCOL_PRI_BT709;
    c_.encoder->color_trc = AVCOL_TRC_IEC61966_2_1;
    c_.encoder->gop_size = 48;
    av_opt_set(c_.encoder->priv_data, "crf", std::to_string(settings.crf).c_str(), 0);
    if (av_opt_set(c_.encoder->priv_data, "preset", settings.preset.c_str(), 0) < 0) {
      throw InputError(shown_as_ + ": the H.264 encoder has no preset \"" + settings.preset + "\"");
    }
  } else {
    c_.encoder->pix_fmt = AV_PIX_FMT_BGR0;  // FFV1's 8-bit RGB: coded losslessly with its RCT
    c_.encoder->level = 3;
  }
  // Bit-exact: no encoder version tag, creation time or random segment id in the file, so that
  // identical renders give identical files (a farm caches and deduplicates by content).
  c_.format->flags |= AVFMT_FLAG_BITEXACT;
  c_.encoder->flags |= AV_CODEC_FLAG_BITEXACT;
  if (c_.format->oformat->flags & AVFMT_GLOBALHEADER) {
    c_.encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  }
  check_libav(avcodec_open2(c_.encoder, found, nullptr), "opening the encoder for " + shown_as_);
  c_.stream = avformat_new_stream(c_.format, nullptr);
  if (!c_.stream) throw std::runtime_error(shown_as_ + ": cannot add a video stream");
  check_libav(avcodec_parameters_from_context(c_.stream->codecpar, c_.encoder), shown_as_);
  c_.stream->time_base = c_.encoder->time_base;
  c_.stream->avg_frame_rate = rate;
}

void LibavVideoEncoder::open_file(const std::string& path, const VideoSettings& settings) {
  const int opened = avio_open(&c_.format->pb, libav_file_url(path).c_str(), AVIO_FLAG_WRITE);
  if (opened < 0) throw InputError("cannot write " + shown_as_ + ": " + libav_error_text(opened));
  check_libav_write(avformat_write_header(c_.format, nullptr), shown_as_);
  c_.frame = av_frame_alloc();
  c_.packet = av_packet_alloc();
  c_.frame->format = c_.encoder->pix_fmt;
  c_.frame->width = settings.width;
  c_.frame->height = settings.height;
  check_libav(av_frame_get_buffer(c_.frame, 0), shown_as_);
  if (codec_ == VideoCodec::H264) {
    c_.scaler = sws_getContext(settings.width, settings.height, AV_PIX_FMT_RGB24, settings.width,
                               settings.height, AV_PIX_FMT_YUV420P,
                               SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INP, nullptr,
                               nullptr, nullptr);
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(c_.scaler, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  }
}

void LibavVideoEncoder::encode(const Rgb8Image& rgb) {
  check_libav(av_frame_make_writable(c_.frame), shown_as_);
  if (codec_ == VideoCodec::H264) {
    const std::uint8_t* src[1] = {rgb.pixels.data()};
    const int stride[1] = {3 * rgb.width};
    sws_scale(c_.scaler, src, stride, 0, rgb.height, c_.frame->data, c_.frame->linesize);
  } else {
    for (int y = 0; y < rgb.height; ++y) {
      const std::uint8_t* in = rgb.row(y);
      std::uint8_t* out = c_.frame->data[0] + y * c_.frame->linesize[0];
      for (int x = 0; x < rgb.width; ++x) {
        out[4 * x] = in[3 * x + 2];
        out[4 * x + 1] = in[3 * x + 1];
        out[4 * x + 2] = in[3 * x];
        out[4 * x + 3] = 0;
      }
    }
  }
  c_.frame->pts = next_pts_++;
  send(c_.frame);
}

void LibavVideoEncoder::send(AVFrame* input) {
  check_libav(avcodec_send_frame(c_.encoder, input), "encoding " + shown_as_);
  for (;;) {
    const int r = avcodec_receive_packet(c_.encoder, c_.packet);
    if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
    check_libav(r, "encoding " + shown_as_);
    av_packet_rescale_ts(c_.packet, c_.encoder->time_base, c_.stream->time_base);
    c_.packet->stream_index = c_.stream->index;
    check_libav_write(av_interleaved_write_frame(c_.format, c_.packet), shown_as_);
  }
}

void LibavVideoEncoder::finish() {
  send(nullptr);
  check_libav_write(av_write_trailer(c_.format), shown_as_);
  check_libav_write(avio_closep(&c_.format->pb), shown_as_);
}

}  // namespace

std::unique_ptr<VideoEncoder> open_libav_encoder(const std::string& path,
                                                 const std::string& shown_as, VideoCodec codec,
                                                 const VideoSettings& settings) {
  return std::make_unique<LibavVideoEncoder>(path, shown_as, codec, settings);
}

}  // namespace shutter
