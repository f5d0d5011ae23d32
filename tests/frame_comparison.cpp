#include "frame_comparison.h"

#include <OpenImageIO/imagebufalgo.h>

#include <stdexcept>

#include "io/image_file.h"

namespace shutter::testing {

namespace {

// A read-only view of an Image as an OIIO buffer; the Image must outlive it.
OIIO::ImageBuf view(const Image& image) {
  const OIIO::ImageSpec spec(image.width(), image.height(), 3, OIIO::TypeDesc::FLOAT);
  return OIIO::ImageBuf(spec, const_cast<Color*>(image.data()));
}

}  // namespace

FrameComparison compare_frames(const Image& frame, const Image& golden, double pixel_tolerance) {
  if (frame.width() != golden.width() || frame.height() != golden.height()) {
    throw std::runtime_error("frame and golden frame differ in size");
  }
  const auto tolerance = static_cast<float>(pixel_tolerance);
  const auto result = OIIO::ImageBufAlgo::compare(view(frame), view(golden), tolerance, tolerance);
  // result.error only says that some pixel exceeded the threshold, which nfail counts.
  const double pixels = static_cast<double>(frame.width()) * frame.height();
  return {.rmse = result.rms_error,
          .failing_fraction = static_cast<double>(result.nfail) / pixels,
          .max_error = result.maxerror,
          .max_x = result.maxx,
          .max_y = result.maxy};
}

void write_difference(const std::string& path, const Image& frame, const Image& golden,
                      float gain) {
  OIIO::ImageBuf difference = OIIO::ImageBufAlgo::absdiff(view(frame), view(golden));
  difference = OIIO::ImageBufAlgo::mul(difference, gain);
  Image out(frame.width(), frame.height());
  difference.get_pixels(difference.roi(), OIIO::TypeDesc::FLOAT, out.data());
  write_image(path, out);
}

}  // namespace shutter::testing
