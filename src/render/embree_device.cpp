#include "render/embree_device.h"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <stdexcept>

namespace shutter {

EmbreeDevice::EmbreeDevice() : device_(rtcNewDevice(nullptr)) {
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
