#pragma once

#include <cstdint>

#include "core/image.h"

namespace shutter {

// Where rendered frames go, one at a time and in order, so memory does not grow with the
// length of a sequence. finish() completes the output; a sink destroyed before finish()
// leaves nothing half-written behind.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void write(std::int64_t frame, const Image& image) = 0;
  virtual void finish() = 0;
};

}  // namespace shutter
