#include "render/embree_device.h"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <stdexcept>

#include "core/error.h"
#include "core/name_list.h"

namespace shutter {

namespace {

// Embree ignores a configuration it does not understand, so the choice is checked here.
std::string device_config(const std::string& max_isa) {
  const auto& names = embree_isa_names();
  if (std::find(names.begin(), names.end(), max_isa) == names.end()) {
    throw InputError("--embree-isa " + max_isa + ": not one of " + join(names, ", "));
  }
  return max_isa == "native" ? "" : "max_isa=" + max_isa;
}

}  // namespace

const std::vector<std::string>& embree_isa_names() {
  static const std::vector<std::string> names = {"native", "sse2", "sse4.2", "avx", "avx2",
                                                 "avx512"};
  return names;
}

EmbreeDevice::EmbreeDevice(const std::string& max_isa)
    : device_(rtcNewDevice(device_config(max_isa).c_str())) {
  if (!device_) {
    throw std::runtime_error("Embree: cannot create a device (error " +
                             std::to_string(rtcGetDeviceError(nullptr)) + ")");
  }
  rtcSetDeviceErrorFunction(device_, &EmbreeDevice::on_error, this);
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(device_); }

void EmbreeDevice::on_error(void* user, RTCError code, const char* message) {
  auto* self = static_cast<EmbreeDevice*>(user);
  std::lock_guard lock(self->mutex_);
  if (self->first_error_.empty()) {
    self->first_error_ = "Embree error " + std::to_string(code) + ": " + (message ? message : "");
  }
}

void EmbreeDevice::check(const char* context) const {
  std::lock_guard lock(mutex_);
  if (!first_error_.empty()) {
    std::string message = std::string(context) + ": " + first_error_;
    first_error_.clear();
    throw std::runtime_error(message);
  }
}

void enable_flush_denormals() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

}  // namespace shutter
