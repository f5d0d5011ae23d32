// The video plug-in's reader (io/video_library.h): libavformat demuxes, libavcodec decodes,
// libswscale converts YUV.
#include "libav_plugin/libav_video.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include "core/error.h"
#include "io/image_file.h"
#include "libav_plugin/libav_error.h"
#include "libav_plugin/libav_file_url.h"

namespace shutter {

namespace {

// libav's objects and the decoding's state, freed by a destructor of their own so that a
// constructor that throws halfway frees what it had made.
struct DecoderState {
  std::string path;
  AVFormatContext* format = nullptr;
  AVCodecContext* decoder = nullptr;
  AVPacket* packet = nullptr;
  AVFrame* frame = nullptr;
  SwsContext* scaler = nullptr;
  int stream = -1;
  bool draining = false;

  DecoderState() = default;
  DecoderState(const DecoderState&) = delete;
  DecoderState& operator=(const DecoderState&) = delete;
  ~DecoderState() {
    sws_freeContext(scaler);
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&decoder);
    avformat_close_input(&format);
  }

  Rgb8Image convert() {
    Rgb8Image out(frame->width, frame->height);
    if (frame->format == AV_PIX_FMT_BGR0) {  // lossless RGB: repack, never filter
      for (int y = 0; y < out.height; ++y) {
        const std::uint8_t* in = frame->data[0] + y * frame->linesize[0];
        std::uint8_t* o = out.row(y);
        for (int x = 0; x < out.width; ++x) {
          o[3 * x] = in[4 * x + 2];
          o[3 * x + 1] = in[4 * x + 1];
          o[3 * x + 2] = in[4 * x];
        }
      }
      return out;
    }
    scaler = sws_getCachedContext(
        scaler, frame->width, frame->height, static_cast<AVPixelFormat>(frame->format), out.width,
        out.height, AV_PIX_FMT_RGB24, SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr,
        nullptr, nullptr);
    if (!scaler) throw std::runtime_error(path + ": cannot convert its pixel format");
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    const int full = frame->color_range == AVCOL_RANGE_JPEG ? 1 : 0;
    sws_setColorspaceDetails(scaler, bt709, full, bt709, 1, 0, 1 << 16, 1 << 16);
    std::uint8_t* dst[1] = {out.pixels.data()};
    const int stride[1] = {3 * out.width};
    sws_scale(scaler, frame->data, frame->linesize, 0, frame->height, dst, stride);
    return out;
  }
};

class LibavVideoReader final : public VideoReader {
 public:
  explicit LibavVideoReader(const std::string& path);

  int width() const override { return s_.decoder->width; }
  int height() const override { return s_.decoder->height; }
  double fps() const override;
  std::string codec_name() const override { return s_.decoder->codec->name; }
  std::optional<DecodedFrame> next() override;

 private:
  DecoderState s_;
};

LibavVideoReader::LibavVideoReader(const std::string& path) {
  DecoderState& s = s_;
  quiet_libav_logs();
  s.path = path;
  const int opened = avformat_open_input(&s.format, libav_file_url(path).c_str(), nullptr, nullptr);
  if (opened < 0) throw InputError("cannot read video " + path + ": " + libav_error_text(opened));
  check_libav(avformat_find_stream_info(s.format, nullptr), "reading " + path);
  const AVCodec* codec = nullptr;
  s.stream = av_find_best_stream(s.format, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (s.stream < 0 || !codec) throw InputError(path + ": no decodable video stream");
  const AVCodecParameters* declared = s.format->streams[s.stream]->codecpar;
  if (declared->width > max_image_side || declared->height > max_image_side) {
    throw InputError(path + ": declares " + std::to_string(declared->width) + "x" +
                     std::to_string(declared->height) + " pixels; videos up to " +
                     std::to_string(max_image_side) + " on a side are read");
  }
  s.decoder = avcodec_alloc_context3(codec);
  check_libav(avcodec_parameters_to_context(s.decoder, s.format->streams[s.stream]->codecpar),
              "reading " + path);
  check_libav(avcodec_open2(s.decoder, codec, nullptr), "opening the decoder for " + path);
  s.packet = av_packet_alloc();
  s.frame = av_frame_alloc();
}

double LibavVideoReader::fps() const {
  // Matroska stores no average rate for short or fast streams (a 1000 fps FFV1 file reads back
  // as 0/0); the stream's base rate is then the rate it was written at.
  const AVStream* stream = s_.format->streams[s_.stream];
  const double average = av_q2d(stream->avg_frame_rate);
  return average > 0 ? average : av_q2d(stream->r_frame_rate);
}
std::optional<DecodedFrame> LibavVideoReader::next() {
  DecoderState& s = s_;
  for (;;) {
    const int r = avcodec_receive_frame(s.decoder, s.frame);
    if (r == 0) {
      const AVRational base = s.format->streams[s.stream]->time_base;
      DecodedFrame out{s.convert(),
                       static_cast<double>(s.frame->best_effort_timestamp) * av_q2d(base)};
      av_frame_unref(s.frame);
      return out;
    }
    if (r == AVERROR_EOF) return std::nullopt;
    if (r != AVERROR(EAGAIN)) check_libav(r, "decoding " + s.path);
    if (s.draining) return std::nullopt;
    // The decoder wants input: feed it the next packet of our stream, or start draining.
    for (;;) {
      const int read = av_read_frame(s.format, s.packet);
      if (read < 0) {
        s.draining = true;
        check_libav(avcodec_send_packet(s.decoder, nullptr), "decoding " + s.path);
        break;
      }
      const bool ours = s.packet->stream_index == s.stream;
      const int sent = ours ? avcodec_send_packet(s.decoder, s.packet) : 0;
      av_packet_unref(s.packet);
      check_libav(sent, "decoding " + s.path);
      if (ours) break;
    }
  }
}

}  // namespace

std::unique_ptr<VideoReader> open_libav_reader(const std::string& path) {
  return std::make_unique<LibavVideoReader>(path);
}

}  // namespace shutter
