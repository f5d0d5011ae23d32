#pragma once

#include <stdexcept>
#include <string>

namespace shutter {

// The entry function `symbol` of the plug-in file `file_name`, loaded with its libraries the
// first time a caller asks: looked for beside the executable, in ../lib/shutter from it (an
// installed layout), then at `built_at`, where the build put it. Never unloaded: the libraries
// behind a plug-in keep threads and caches to the end. Throws std::runtime_error naming where
// it looked.
void* plugin_entry(const char* file_name, const char* built_at, const char* symbol);

// The table of functions a plug-in's entry returns, checked to be from this build: a Table
// has an int `version` first.
template <class Table>
const Table& plugin_table(const char* file_name, const char* built_at, const char* symbol,
                          int version) {
  using Entry = const Table* (*)();
  const Table* table = reinterpret_cast<Entry>(plugin_entry(file_name, built_at, symbol))();
  if (!table || table->version != version) {
    throw std::runtime_error(std::string(file_name) + " is not this build's plug-in");
  }
  return *table;
}

}  // namespace shutter
