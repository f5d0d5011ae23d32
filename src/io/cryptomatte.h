#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace shutter {

// Cryptomatte 1.1.0's encoding of names (docs/passes.md): the id a name's pixels carry is its
// MurmurHash3_32 (seed 0) reinterpreted as a float, with the exponent clamped to [1, 254] so
// that no id is a NaN, an infinity or a denormal ("uint32_to_float32").
std::uint32_t murmur3_32(std::string_view text);
float cryptomatte_id(std::string_view name);
// The id's bits as the manifest writes them: eight lower-case hex digits.
std::string cryptomatte_hex(float id);

// The header attributes of one Cryptomatte layer (e.g. "CryptoObject") whose ids are the
// hashes of `names`: cryptomatte/<key>/name, hash, conversion and manifest, where the key is
// the first seven hex digits of the layer name's hash.
std::vector<std::pair<std::string, std::string>> cryptomatte_metadata(
    std::string_view layer, const std::vector<std::string>& names);

}  // namespace shutter
