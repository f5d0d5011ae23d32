#include "io/image_file.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>

#include "core/error.h"
#include "core/srgb.h"
#include "io/whole_file.h"

namespace shutter {

namespace {

bool is_float_format(const std::string& format) { return format == "openexr"; }

}  // namespace

void write_image(const std::string& path, const Image& image) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw InputError("cannot write " + path + ": " + OIIO::geterror());
  // Encoded in memory, then written by us: OpenImageIO's PNG writer reports success on a
  // short write, which on a full disk would leave a truncated frame under its final name.
  OIIO::Filesystem::IOVecOutput encoded_file;
  if (!out->supports("ioproxy") || !out->set_ioproxy(&encoded_file)) {
    throw InputError("cannot write " + path + ": its format cannot be encoded in memory");
  }
  const bool linear = is_float_format(out->format_name());
  OIIO::ImageSpec spec(image.width(), image.height(), 3,
                       linear ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", linear ? "Linear" : "sRGB");
  if (linear) spec.attribute("compression", "zip");
  // No wall-clock time in the file: OpenImageIO stamps EXRs with the time of writing unless
  // DateTime is set, and an empty one is left out. Identical renders give identical files.
  spec.attribute("DateTime", "");
  bool ok = out->open(path, spec);
  if (ok && linear) {
    ok = out->write_image(OIIO::TypeDesc::FLOAT, image.data());
  } else if (ok) {
    const Rgb8Image encoded = to_srgb8(image);
    ok = out->write_image(OIIO::TypeDesc::UINT8, encoded.pixels.data());
  }
  ok = out->close() && ok;
  if (!ok) throw InputError("cannot write " + path + ": " + out->geterror());
  const auto& bytes = encoded_file.buffer();
  write_whole_file(path, {reinterpret_cast<const char*>(bytes.data()), bytes.size()});
}

std::pair<int, int> read_image_size(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw InputError("cannot read " + path + ": " + OIIO::geterror());
  return {in->spec().width, in->spec().height};
}

Image read_image(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw InputError("cannot read " + path + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels < 1) {
    throw InputError(path + ": not an image with pixels");
  }
  // The header's size is checked before anything is allocated for it: a 69-byte PNG can
  // declare 60000x60000 pixels.
  if (spec.width > max_image_side || spec.height > max_image_side) {
    throw InputError(path + ": declares " + std::to_string(spec.width) + "x" +
                     std::to_string(spec.height) + " pixels; images up to " +
                     std::to_string(max_image_side) + " on a side are read");
  }
  const int channels = std::min(spec.nchannels, 3);
  const bool linear = spec.format.is_floating_point();
  const std::size_t count = static_cast<std::size_t>(spec.width) * spec.height;
  Image image(spec.width, spec.height);
  bool ok;
  if (linear) {
    std::vector<float> buffer(count * channels);
    ok = in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, buffer.data());
    for (std::size_t i = 0; ok && i < count; ++i) {
      const float* p = &buffer[i * channels];
      image.data()[i] = channels == 3 ? Color{p[0], p[1], p[2]} : Color{p[0], p[0], p[0]};
    }
  } else {
    std::vector<std::uint8_t> buffer(count * channels);
    ok = in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, buffer.data());
    for (std::size_t i = 0; ok && i < count; ++i) {
      const std::uint8_t* p = &buffer[i * channels];
      const auto c = [&](int k) { return srgb8_to_linear(p[channels == 3 ? k : 0]); };
      image.data()[i] = {c(0), c(1), c(2)};
    }
  }
  if (!ok) throw InputError("cannot read " + path + ": " + in->geterror());
  return image;
}

}  // namespace shutter
