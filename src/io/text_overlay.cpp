#include "io/text_overlay.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <stdexcept>

namespace shutter {

void draw_text(Image& image, int x, int y, const std::string& text, int size, Color color) {
  // The buffer wraps the frame's own pixels, so OpenImageIO draws straight into it.
  OIIO::ImageSpec spec(image.width(), image.height(), 3, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf buffer(spec, image.data());
  const float rgb[3] = {color.r, color.g, color.b};
  const std::string font = std::string(SHUTTER_FONT_DIR) + "/DejaVuSans.ttf";
  if (!OIIO::ImageBufAlgo::render_text(buffer, x, y + size, text, size, font, rgb)) {
    throw std::runtime_error("drawing text: " + buffer.geterror());
  }
}

}  // namespace shutter
