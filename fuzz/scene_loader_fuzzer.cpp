// libFuzzer target for the scene loader: any bytes must either load or be refused with an
// InputError. Anything else escaping, a crash, a hang or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.h"
#include "objects/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    shutter::parse_scene({reinterpret_cast<const char*>(data), size}, "fuzz.toml");
  } catch (const shutter::InputError&) {
  }
  return 0;
}
