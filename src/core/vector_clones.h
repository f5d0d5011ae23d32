#pragma once

// Marks a function whose loops vectorise to be compiled three times, for baseline x86-64, for
// AVX2 (x86-64-v3) and for AVX-512 (x86-64-v4), the CPU picking one when the program loads.
// Only for integer arithmetic and operations that round once (no a·b + c the compiler could
// fuse): then every version gives the same bits, and frames stay identical across machines.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SHUTTER_VECTOR_CLONES \
  __attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
#else
#define SHUTTER_VECTOR_CLONES
#endif
