#include "io/image_codec.h"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <vector>

namespace shutter {

namespace {

constexpr const char* plugin_name = "libshutter_oiio.so";

std::vector<std::filesystem::path> plugin_candidates() {
  std::vector<std::filesystem::path> candidates;
  std::error_code ec;
  const auto executable = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(executable.parent_path() / plugin_name);
    candidates.push_back(executable.parent_path() / ".." / "lib" / "shutter" / plugin_name);
  }
  candidates.emplace_back(SHUTTER_OIIO_PLUGIN);
  return candidates;
}

const ImageCodec& load_image_codec() {
  std::string tried;
  for (const auto& path : plugin_candidates()) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      tried.append(" ").append(path.string());
      continue;
    }
    void* library = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!library) throw std::runtime_error(std::string(::dlerror()));
    using Entry = const ImageCodec* (*)();
    const auto entry = reinterpret_cast<Entry>(::dlsym(library, image_codec_symbol));
    const ImageCodec* codec = entry ? entry() : nullptr;
    if (!codec || codec->version != image_codec_version) {
      throw std::runtime_error(path.string() + " is not this build's image plug-in");
    }
    return *codec;  // never unloaded: OpenImageIO keeps threads and caches to the end
  }
  // Appended, not chained with +: GCC 12 warns wrongly (-Wrestrict) about such chains here.
  std::string message = "cannot find the image plug-in ";
  message.append(plugin_name).append("; looked for").append(tried);
  throw std::runtime_error(message);
}

}  // namespace

const ImageCodec& image_codec() {
  static const ImageCodec& codec = load_image_codec();
  return codec;
}

}  // namespace shutter
