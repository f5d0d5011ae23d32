#include "io/plugin_library.h"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace shutter {

namespace {

std::vector<std::filesystem::path> candidates(const char* file_name, const char* built_at) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  const auto executable = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    out.push_back(executable.parent_path() / file_name);
    out.push_back(executable.parent_path() / ".." / "lib" / "shutter" / file_name);
  }
  out.emplace_back(built_at);
  return out;
}

}  // namespace

void* plugin_entry(const char* file_name, const char* built_at, const char* symbol) {
  std::string tried;
  for (const auto& path : candidates(file_name, built_at)) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      tried.append(" ").append(path.string());
      continue;
    }
    void* library = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!library) throw std::runtime_error(std::string(::dlerror()));
    void* entry = ::dlsym(library, symbol);
    if (!entry) throw std::runtime_error(path.string() + " has no " + symbol);
    return entry;
  }
  // Appended, not chained with +: GCC 12 warns wrongly (-Wrestrict) about such chains here.
  std::string message = "cannot find the plug-in ";
  message.append(file_name).append("; looked for").append(tried);
  throw std::runtime_error(message);
}

}  // namespace shutter
