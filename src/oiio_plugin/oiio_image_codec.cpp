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

bool stores_floats(const std::string& path) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw InputError("cannot write " + path + ": " + OIIO::geterror());
  return std::string(out->format_name()) == "openexr";
}

// Encodes the pixels in memory as `spec` says, to be written by the program: OpenImageIO's
// PNG writer reports success on a short write, which on a full disk would leave a truncated
// frame under its name.
std::string encode_spec(const std::string& path, OIIO::ImageSpec spec, const void* pixels) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw InputError("cannot write " + path + ": " + OIIO::geterror());
  OIIO::Filesystem::IOVecOutput encoded;
  if (!out->supports("ioproxy") || !out->set_ioproxy(&encoded)) {
    throw InputError("cannot write " + path + ": its format cannot be encoded in memory");
  }
  const bool linear = std::string(out->format_name()) == "openexr";
  spec.attribute("oiio:ColorSpace", linear ? "Linear" : "sRGB");
  if (linear) spec.attribute("compression", "zip");
  // No wall-clock time in the file: OpenImageIO stamps EXRs with the time of writing unless
  // DateTime is set, and an empty one is left out. Identical renders give identical files.
  spec.attribute("DateTime", "");
  bool ok = out->open(path, spec) && out->write_image(spec.format, pixels);
  ok = out->close() && ok;
  if (!ok) throw InputError("cannot write " + path + ": " + out->geterror());
  const auto& bytes = encoded.buffer();
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

std::string encode(const std::string& path, int width, int height, const void* rgb) {
  const OIIO::TypeDesc type =
      stores_floats(path) ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
  return encode_spec(path, OIIO::ImageSpec(width, height, 3, type), rgb);
}

std::string encode_layers(const std::string& path, const LayeredPixels& pixels) {
  if (!stores_floats(path)) {
    throw InputError("cannot write " + path + ": passes need an EXR file (.exr)");
  }
  OIIO::ImageSpec spec(pixels.width, pixels.height, static_cast<int>(pixels.channels.size()),
                       OIIO::TypeDesc::FLOAT);
  spec.channelnames = pixels.channels;
  spec.alpha_channel = -1;  // the default spec took a fourth channel for alpha
  spec.z_channel = -1;
  for (const auto& [name, value] : pixels.attributes) spec.attribute(name, value);
  return encode_spec(path, spec, pixels.values.data());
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
                           .stores_floats = stores_floats,
                           .encode = encode,
                           .encode_layers = encode_layers,
                           .read_size = read_size,
                           .decode = decode,
                           .draw_text = draw_text};

}  // namespace

}  // namespace shutter

extern "C" __attribute__((visibility("default"))) const shutter::ImageCodec* shutter_image_codec() {
  return &shutter::codec;
}
