#pragma once

#include <string>

namespace shutter {

// Throws InputError, naming the option, when `path` could not be written once the work that
// fills it is done: it names a directory, its folder does not exist, or the folder refuses a
// new file. Commands call it before rendering, so a typo costs no render. A frame pattern
// (frame_%04d.exr) is checked by its folder.
void check_can_write(const std::string& option, const std::string& path);

}  // namespace shutter
