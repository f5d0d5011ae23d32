#pragma once

#include <cstdio>
#include <cstdlib>

// SHUTTER_DCHECK(condition): a precondition the code relies on, checked in debug and sanitizer
// builds (SHUTTER_DCHECKS defined) and compiled away in release builds, where it is on hot
// paths. A failed check names the condition and its place and aborts: it is a bug, never bad
// input, which gets an InputError.
#if defined(SHUTTER_DCHECKS)
#define SHUTTER_DCHECK(condition) \
  ((condition) ? static_cast<void>(0) : ::shutter::dcheck_failed(#condition, __FILE__, __LINE__))
#else
#define SHUTTER_DCHECK(condition) static_cast<void>(0)
#endif

namespace shutter {

[[noreturn]] inline void dcheck_failed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "shutter: internal check failed at %s:%d: %s\n", file, line, condition);
  std::abort();
}

}  // namespace shutter
