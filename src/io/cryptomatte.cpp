#include "io/cryptomatte.h"

#include <murmurhash.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace shutter {

std::uint32_t murmur3_32(std::string_view text) {
  std::uint32_t hash[1];
  lmmh_x86_32(text.data(), static_cast<unsigned>(text.size()), 0, hash);
  return hash[0];
}

float cryptomatte_id(std::string_view name) {
  const std::uint32_t hash = murmur3_32(name);
  const std::uint32_t exponent = std::clamp<std::uint32_t>((hash >> 23) & 0xffu, 1, 254);
  return std::bit_cast<float>((hash & 0x807fffffu) | (exponent << 23));
}

std::string cryptomatte_hex(float id) {
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08x", std::bit_cast<std::uint32_t>(id));
  return hex;
}

std::vector<std::pair<std::string, std::string>> cryptomatte_metadata(
    std::string_view layer, const std::vector<std::string>& names) {
  char key[9];
  std::snprintf(key, sizeof key, "%08x", murmur3_32(layer));
  const std::string prefix = "cryptomatte/" + std::string(key, 7) + "/";
  nlohmann::json manifest = nlohmann::json::object();
  for (const std::string& name : names) {
    if (!name.empty()) manifest[name] = cryptomatte_hex(cryptomatte_id(name));
  }
  return {{prefix + "name", std::string(layer)},
          {prefix + "hash", "MurmurHash3_32"},
          {prefix + "conversion", "uint32_to_float32"},
          {prefix + "manifest", manifest.dump()}};
}

}  // namespace shutter
