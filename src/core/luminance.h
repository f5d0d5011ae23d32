#pragma once

#include "core/color.h"

namespace shutter {

// BT.709 luminance of linear RGB: what the analysers measure motion and flicker in.
inline double luminance(const Color& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

}  // namespace shutter
