// The image plug-in (io/image_codec.h): OpenImageIO behind a table of functions, built as
// libshutter_oiio.so and loaded by the program on first use.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <stdexcept>

#include "core/error.h"
#include "io/image_codec.h"

namespace shutter {

namespace {

// Encodes the pixels in memory, to be written by the program: OpenImageIO's PNG writer reports
// success on a short write, which on a full disk would leave a truncated frame under its name.
std::string encode(const std::string& path, int width, int height, const std::uint8_t* rgb) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw InputError("cannot write " + path + ": " + OIIO::geterror());
  OIIO::Filesystem::IOVecOutput encoded;
  if (!out->supports("ioproxy") || !out->set_ioproxy(&encoded)) {
    throw InputError("cannot write " + path + ": its format cannot be encoded in memory");
  }
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  // No wall-clock time in the file: an empty DateTime is left out. Identical renders give
  // identical files.
  spec.attribute("DateTime", "");
  bool ok = out->open(path, spec) && out->write_image(spec.format, rgb);
  ok = out->close() && ok;
  if (!ok) throw InputError("cannot write " + path + ": " + out->geterror());
  const auto& bytes = encoded.buffer();
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

std::unique_ptr<OIIO::ImageInput> open_input(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw InputError("cannot read " + path + ": " + OIIO::geterror());
  return in;
}

std::pair<int, int> read_size(const std::string& path) {
  const auto in = open_input(path);
  return {in->spec().width, in->spec().height};
}

DecodedPixels decode(const std::string& path, int max_side) {
  const auto in = open_input(path);
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels < 1) {
    throw InputError(path + ": not an image with pixels");
  }
  // The header's size is checked before anything is allocated for it: a 69-byte PNG can
  // declare 60000x60000 pixels.
  if (spec.width > max_side || spec.height > max_side) {
    throw InputError(path + ": declares " + std::to_string(spec.width) + "x" +
                     std::to_string(spec.height) + " pixels; images up to " +
                     std::to_string(max_side) + " on a side are read");
  }
  DecodedPixels pixels{.width = spec.width,
                       .height = spec.height,
                       .channels = std::min(spec.nchannels, 3),
                       .linear = spec.format.is_floating_point()};
  const std::size_t count =
      static_cast<std::size_t>(pixels.width) * pixels.height * pixels.channels;
  bool ok;
  if (pixels.linear) {
    pixels.floats.resize(count);
    ok = in->read_image(0, 0, 0, pixels.channels, OIIO::TypeDesc::FLOAT, pixels.floats.data());
  } else {
    pixels.bytes.resize(count);
    ok = in->read_image(0, 0, 0, pixels.channels, OIIO::TypeDesc::UINT8, pixels.bytes.data());
  }
  if (!ok) throw InputError("cannot read " + path + ": " + in->geterror());
  return pixels;
}

void draw_text(float* rgb, int width, int height, int x, int y, const std::string& text,
               int size, const float color[3], const std::string& font) {
  // The buffer wraps the caller's pixels, so OpenImageIO draws straight into them.
  OIIO::ImageBuf buffer(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT), rgb);
  if (!OIIO::ImageBufAlgo::render_text(buffer, x, y + size, text, size, font, color)) {
    throw std::runtime_error("drawing text: " + buffer.geterror());
  }
}

constexpr ImageCodec codec{.version = image_codec_version,
                           .encode = encode,
                           .read_size = read_size,
                           .decode = decode,
                           .draw_text = draw_text};

}  // namespace

}  // namespace shutter

extern "C" __attribute__((visibility("default"))) const shutter::ImageCodec* shutter_image_codec() {
  return &shutter::codec;
}
