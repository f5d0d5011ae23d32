#include "io/video_sink.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "core/error.h"
#include "core/srgb.h"
#include "io/libav_error.h"
#include "io/libav_file_url.h"
#include "io/pending_file.h"

namespace shutter {

struct VideoSink::State {
  PendingFile file;
  VideoCodec codec;
  AVFormatContext* format = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scaler = nullptr;
  std::int64_t next_pts = 0;
  bool finished = false;

  explicit State(const std::string& path, VideoCodec c) : file(path), codec(c) {}

  ~State() {
    sws_freeContext(scaler);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&encoder);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  // Sends one frame (or nullptr to flush) and writes every packet the encoder returns.
  void encode(AVFrame* input) {
    check_libav(avcodec_send_frame(encoder, input), "encoding " + file.final_path());
    for (;;) {
      const int r = avcodec_receive_packet(encoder, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      check_libav(r, "encoding " + file.final_path());
      av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check_libav_write(av_interleaved_write_frame(format, packet), file.final_path());
    }
  }
};

VideoSink::VideoSink(const std::string& path, VideoCodec codec, const VideoSettings& settings)
    : state_(std::make_unique<State>(path, codec)) {
  State& s = *state_;
  quiet_libav_logs();
  if (codec == VideoCodec::H264 && (settings.width % 2 || settings.height % 2)) {
    throw InputError(path + ": H.264 (yuv420p) needs an even width and height, not " +
                     std::to_string(settings.width) + "x" + std::to_string(settings.height));
  }
  // FFV1 cuts a frame into slices, which need two pixels each way.
  if (codec == VideoCodec::Ffv1 && (settings.width < 2 || settings.height < 2)) {
    throw InputError(path + ": FFV1 needs at least 2x2 pixels, not " +
                     std::to_string(settings.width) + "x" + std::to_string(settings.height));
  }
  const AVOutputFormat* container = av_guess_format(nullptr, path.c_str(), nullptr);
  if (!container) throw InputError(path + ": no video container for this file name");
  check_libav(
      avformat_alloc_output_context2(&s.format, container, nullptr, s.file.temp_path().c_str()),
      "creating " + path);

  const AVCodec* encoder = codec == VideoCodec::H264 ? avcodec_find_encoder_by_name("libx264")
                                                     : avcodec_find_encoder(AV_CODEC_ID_FFV1);
  if (!encoder && codec == VideoCodec::H264) encoder = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (!encoder) throw std::runtime_error(path + ": this libavcodec has no encoder for it");
  s.encoder = avcodec_alloc_context3(encoder);
  const AVRational rate = av_d2q(settings.fps, 1 << 16);
  s.encoder->width = settings.width;
  s.encoder->height = settings.height;
  s.encoder->time_base = av_inv_q(rate);
  s.encoder->framerate = rate;
  if (codec == VideoCodec::H264) {
    s.encoder->pix_fmt = AV_PIX_FMT_YUV420P;
    s.encoder->color_range = AVCOL_RANGE_MPEG;
    s.encoder->colorspace = AVCOL_SPC_BT709;
    s.encoder->color_primaries = AVCOL_PRI_BT709;
    s.encoder->color_trc = AVCOL_TRC_IEC61966_2_1;
    s.encoder->gop_size = 48;
    av_opt_set(s.encoder->priv_data, "crf", std::to_string(settings.crf).c_str(), 0);
    if (av_opt_set(s.encoder->priv_data, "preset", settings.preset.c_str(), 0) < 0) {
      throw InputError(path + ": the H.264 encoder has no preset \"" + settings.preset + "\"");
    }
  } else {
    s.encoder->pix_fmt = AV_PIX_FMT_BGR0;  // FFV1's 8-bit RGB: coded losslessly with its RCT
    s.encoder->level = 3;
  }
  // Bit-exact: no encoder version tag, creation time or random segment id in the file, so that
  // identical renders give identical files (a farm caches and deduplicates by content).
  s.format->flags |= AVFMT_FLAG_BITEXACT;
  s.encoder->flags |= AV_CODEC_FLAG_BITEXACT;
  if (s.format->oformat->flags & AVFMT_GLOBALHEADER) {
    s.encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  }
  check_libav(avcodec_open2(s.encoder, encoder, nullptr), "opening the encoder for " + path);

  s.stream = avformat_new_stream(s.format, nullptr);
  if (!s.stream) throw std::runtime_error(path + ": cannot add a video stream");
  check_libav(avcodec_parameters_from_context(s.stream->codecpar, s.encoder), path);
  s.stream->time_base = s.encoder->time_base;
  s.stream->avg_frame_rate = rate;

  const int opened =
      avio_open(&s.format->pb, libav_file_url(s.file.temp_path()).c_str(), AVIO_FLAG_WRITE);
  if (opened < 0) throw InputError("cannot write " + path + ": " + libav_error_text(opened));
  check_libav_write(avformat_write_header(s.format, nullptr), path);

  s.frame = av_frame_alloc();
  s.packet = av_packet_alloc();
  s.frame->format = s.encoder->pix_fmt;
  s.frame->width = settings.width;
  s.frame->height = settings.height;
  check_libav(av_frame_get_buffer(s.frame, 0), path);
  if (codec == VideoCodec::H264) {
    s.scaler = sws_getContext(settings.width, settings.height, AV_PIX_FMT_RGB24, settings.width,
                              settings.height, AV_PIX_FMT_YUV420P,
                              SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INP, nullptr, nullptr,
                              nullptr);
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(s.scaler, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  }
}

VideoSink::~VideoSink() = default;

void VideoSink::write(std::int64_t frame, const Image& image) {
  State& s = *state_;
  if (image.width() != s.encoder->width || image.height() != s.encoder->height) {
    throw InputError(s.file.final_path() + ": frame " + std::to_string(frame) + " is " +
                     std::to_string(image.width()) + "x" + std::to_string(image.height()) +
                     ", the video " + std::to_string(s.encoder->width) + "x" +
                     std::to_string(s.encoder->height));
  }
  check_libav(av_frame_make_writable(s.frame), s.file.final_path());
  const Rgb8Image rgb = to_srgb8(image);
  if (s.codec == VideoCodec::H264) {
    const std::uint8_t* src[1] = {rgb.pixels.data()};
    const int stride[1] = {3 * rgb.width};
    sws_scale(s.scaler, src, stride, 0, rgb.height, s.frame->data, s.frame->linesize);
  } else {
    for (int y = 0; y < rgb.height; ++y) {
      const std::uint8_t* in = rgb.row(y);
      std::uint8_t* out = s.frame->data[0] + y * s.frame->linesize[0];
      for (int x = 0; x < rgb.width; ++x) {
        out[4 * x] = in[3 * x + 2];
        out[4 * x + 1] = in[3 * x + 1];
        out[4 * x + 2] = in[3 * x];
        out[4 * x + 3] = 0;
      }
    }
  }
  s.frame->pts = s.next_pts++;
  s.encode(s.frame);
}

void VideoSink::finish() {
  State& s = *state_;
  if (s.finished) return;
  s.encode(nullptr);
  check_libav_write(av_write_trailer(s.format), s.file.final_path());
  check_libav_write(avio_closep(&s.format->pb), s.file.final_path());
  s.file.commit();
  s.finished = true;
}

}  // namespace shutter
