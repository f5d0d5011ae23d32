#include "io/image_file.h"

#include "core/error.h"
#include "core/file_extension.h"
#include "core/srgb.h"
#include "io/compositing_layers.h"
#include "io/exr_encoding.h"
#include "io/image_codec.h"
#include "io/whole_file.h"

namespace shutter {

void write_image(const std::string& path, const Image& image) {
  if (lowercase_extension(path) == ".exr") {
    // The frame's layers without passes: its R, G, B. Copying the image costs little beside
    // the compression.
    write_whole_file(path, encode_exr(compositing_layers(RenderedFrame{.beauty = image})));
    return;
  }
  const Rgb8Image encoded = to_srgb8(image);
  write_whole_file(
      path, image_codec().encode(path, image.width(), image.height(), encoded.pixels.data()));
}

void write_layered_image(const std::string& path, const RenderedFrame& frame) {
  if (lowercase_extension(path) != ".exr") {
    throw InputError("cannot write " + path + ": passes need an EXR file (.exr)");
  }
  write_whole_file(path, encode_exr(compositing_layers(frame)));
}

std::pair<int, int> read_image_size(const std::string& path) {
  return image_codec().read_size(path);
}

Image read_image(const std::string& path) {
  const DecodedPixels decoded = image_codec().decode(path, max_image_side);
  const int channels = decoded.channels;
  Image image(decoded.width, decoded.height);
  const std::size_t count = static_cast<std::size_t>(decoded.width) * decoded.height;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t at = i * channels;
    const auto channel = [&](int k) {
      const std::size_t c = at + (channels == 3 ? k : 0);
      return decoded.linear ? decoded.floats[c] : srgb8_to_linear(decoded.bytes[c]);
    };
    image.data()[i] = {channel(0), channel(1), channel(2)};
  }
  return image;
}

}  // namespace shutter
