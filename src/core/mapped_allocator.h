#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <new>

namespace shutter {

// An allocator for memory kept for a run's length while frames come and go: each block is a
// mapping of its own, outside the heap. Kept in the heap, a few hundred kilobytes of the
// moving-bar model's trial points taken during the first frame made every later frame's
// render slower, though no later frame read them (docs/sampling.md, Speed of the patterns).
template <class T>
struct MappedAllocator {
  using value_type = T;

  MappedAllocator() = default;
  template <class U>
  MappedAllocator(const MappedAllocator<U>&) {}  // NOLINT: rebinding converts implicitly

  T* allocate(std::size_t n) {
    if (n == 0) return nullptr;
    void* p =
        mmap(nullptr, n * sizeof(T), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    if (p) munmap(p, n * sizeof(T));
  }
  template <class U>
  bool operator==(const MappedAllocator<U>&) const {
    return true;
  }
};

}  // namespace shutter
