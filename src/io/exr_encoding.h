#pragma once

#include <string>
#include <utility>
#include <vector>

namespace shutter {

// Named float channels, interleaved, and header attributes: a multi-layer EXR's contents.
struct LayeredPixels {
  int width = 0, height = 0;
  std::vector<std::string> channels;  // "R", "forward.u", "CryptoObject00.r"...
  std::vector<float> values;          // width · height · channels.size(), interleaved
  std::vector<std::pair<std::string, std::string>> attributes;
};

// The bytes of a linear float EXR holding the pixels: 32-bit float channels, ZIP-compressed
// scanlines, the attributes as strings, and nothing that changes from run to run (no time
// stamp), so that the same pixels make the same file.
//
// Written with OpenEXR itself rather than through the image plug-in (io/image_codec.h): a
// process that writes EXRs then never loads OpenImageIO and the hundred-odd libraries it
// brings, which is most of what a short render costs (docs/performance.md). OpenImageIO
// still reads them back, writes PNGs and compares images.
std::string encode_exr(const LayeredPixels& pixels);

}  // namespace shutter
