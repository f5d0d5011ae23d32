#pragma once

#include <cstdint>

#include "core/image.h"
#include "core/rgb8_image.h"

namespace shutter {

// The sRGB transfer curve, with rounding to the nearest 8-bit code; values outside [0, 1]
// are clamped. Every 8-bit output (PNG, video) goes through this one function.
std::uint8_t linear_to_srgb8(float linear);
float srgb8_to_linear(std::uint8_t code);

Rgb8Image to_srgb8(const Image& image);
Image to_linear(const Rgb8Image& image);

}  // namespace shutter
