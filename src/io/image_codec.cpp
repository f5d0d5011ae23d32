#include "io/image_codec.h"

#include <stdexcept>

#include "io/plugin_library.h"

namespace shutter {

namespace {

const ImageCodec& load_image_codec() {
  using Entry = const ImageCodec* (*)();
  const auto entry = reinterpret_cast<Entry>(
      plugin_entry("libshutter_oiio.so", SHUTTER_OIIO_PLUGIN, image_codec_symbol));
  const ImageCodec* codec = entry();
  if (!codec || codec->version != image_codec_version) {
    throw std::runtime_error("libshutter_oiio.so is not this build's image plug-in");
  }
  return *codec;
}

}  // namespace

const ImageCodec& image_codec() {
  static const ImageCodec& codec = load_image_codec();
  return codec;
}

}  // namespace shutter
