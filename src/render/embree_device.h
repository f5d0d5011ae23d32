#pragma once

#include <embree3/rtcore.h>

#include <mutex>
#include <string>
#include <vector>

namespace shutter {

// Owns the Embree device and collects what Embree reports through its error callback, which
// cannot throw across the C API; check() turns a recorded error into an exception.
class EmbreeDevice {
 public:
  // `max_isa` caps the instruction set of Embree's kernels, one of embree_isa_names() ("native"
  // for the best the machine has): machines with different vector units trace bit-identical
  // hits when it is pinned.
  explicit EmbreeDevice(const std::string& max_isa = "native");
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice get() const { return device_; }
  void check(const char* context) const;

 private:
  static void on_error(void* user, RTCError code, const char* message);

  RTCDevice device_;
  mutable std::mutex mutex_;
  mutable std::string first_error_;
};

const std::vector<std::string>& embree_isa_names();

// Embree is much slower on denormals; TBB worker threads start without these flags.
void enable_flush_denormals();

}  // namespace shutter
