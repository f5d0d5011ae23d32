#pragma once

#include <string>

#include "core/image.h"
#include "core/rendered_frame.h"

namespace shutter {

// The largest side read_image() accepts: the renderer's largest frame.
inline constexpr int max_image_side = 8192;

// Writes a frame through OpenImageIO (io/image_codec.h), atomically: .exr as 32-bit float
// linear RGB, .png (and any other 8-bit format) as sRGB. Errors name the file.
void write_image(const std::string& path, const Image& image);

// Writes a frame and its passes as one multi-layer EXR (io/compositing_layers.h), atomically.
void write_layered_image(const std::string& path, const RenderedFrame& frame);

// Reads an image as linear RGB: 8-bit files are taken to be sRGB, float files linear.
Image read_image(const std::string& path);
// An image file's width and height, from its header alone.
std::pair<int, int> read_image_size(const std::string& path);

}  // namespace shutter
