#include "io/image_codec.h"

#include "io/plugin_library.h"

namespace shutter {

const ImageCodec& image_codec() {
  static const ImageCodec& codec = plugin_table<ImageCodec>(
      "libshutter_oiio.so", SHUTTER_OIIO_PLUGIN, image_codec_symbol, image_codec_version);
  return codec;
}

}  // namespace shutter
