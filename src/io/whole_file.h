#pragma once

#include <string>
#include <string_view>

namespace shutter {

// Writes a whole file (JSON statistics, CSV tables, encoded images) atomically: all of it or
// nothing. A write that fails part-way (a full disk, a file size limit) is an InputError
// naming the file, and leaves nothing behind.
void write_whole_file(const std::string& path, std::string_view contents);

}  // namespace shutter
