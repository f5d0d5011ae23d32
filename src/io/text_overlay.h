#pragma once

#include <string>

#include "core/image.h"

namespace shutter {

// Draws a line of text into a linear-light frame (OpenImageIO's FreeType rendering, through
// io/image_codec.h, with Debian's DejaVu Sans), its top-left corner at (x, y). Labels on
// pictures and video panels.
void draw_text(Image& image, int x, int y, const std::string& text, int size, Color color);

}  // namespace shutter
