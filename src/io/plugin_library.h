#pragma once

namespace shutter {

// The entry function `symbol` of the plug-in file `file_name`, loaded with its libraries the
// first time a caller asks: looked for beside the executable, in ../lib/shutter from it (an
// installed layout), then at `built_at`, where the build put it. Never unloaded: the libraries
// behind a plug-in keep threads and caches to the end. Throws std::runtime_error naming where
// it looked.
void* plugin_entry(const char* file_name, const char* built_at, const char* symbol);

}  // namespace shutter
