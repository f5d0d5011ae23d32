#include "io/text_overlay.h"

#include "io/image_codec.h"

namespace shutter {

void draw_text(Image& image, int x, int y, const std::string& text, int size, Color color) {
  const float rgb[3] = {color.r, color.g, color.b};
  image_codec().draw_text(reinterpret_cast<float*>(image.data()), image.width(), image.height(),
                          x, y, text, size, rgb, std::string(SHUTTER_FONT_DIR) + "/DejaVuSans.ttf");
}

}  // namespace shutter
