#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace shutter {

// An image file's pixels as decoded: interleaved, 1 to 3 channels, floats for float formats
// (linear light) and bytes for 8-bit ones (sRGB).
struct DecodedPixels {
  int width = 0, height = 0, channels = 0;
  bool linear = false;
  std::vector<float> floats;
  std::vector<std::uint8_t> bytes;
};

// What shutter asks of OpenImageIO, as a table of functions in a plug-in of its own
// (oiio_plugin/, libshutter_oiio.so). Debian's OpenImageIO brings some 130 shared libraries
// (GDAL, OpenCV, OpenVDB...) whose loading cost every process 0.4 s; behind the plug-in only
// the processes that read an image, write a PNG or draw a label pay it, when they first do. Every
// function throws InputError naming the file.
struct ImageCodec {
  int version;  // image_codec_version: the plug-in and the program are from one build
  // The file's bytes for interleaved 8-bit sRGB pixels, in the format `path` names (PNG; EXRs
  // are written without the plug-in, io/exr_encoding.h).
  std::string (*encode)(const std::string& path, int width, int height,
                        const std::uint8_t* rgb);
  std::pair<int, int> (*read_size)(const std::string& path);
  // Refuses, before allocating, a file that declares a side over `max_side`.
  DecodedPixels (*decode)(const std::string& path, int max_side);
  // Draws `text` into linear RGB floats with the TrueType font at `font`.
  void (*draw_text)(float* rgb, int width, int height, int x, int y, const std::string& text,
                    int size, const float color[3], const std::string& font);
};

inline constexpr int image_codec_version = 3;
// The symbol the plug-in exports: a function returning its table.
inline constexpr const char* image_codec_symbol = "shutter_image_codec";

// The plug-in's table, loaded on first use (thread-safe; io/plugin_library.h says where from).
const ImageCodec& image_codec();

}  // namespace shutter
