// A std::allocator stand-in for large arrays that are filled right after
// they are allocated (a loaded cloud's points): big blocks come 2 MiB-aligned
// with the huge-page advice, so their first touch costs a few huge-page
// faults instead of one 4 KiB fault per page (about 13 us each on this VM).
#pragma once

#include <cstddef>
#include <new>
#include <vector>

#include "engine/common/scratch_memory.h"

namespace nadir {

template <typename T>
struct HugePageAllocator {
  using value_type = T;

  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    std::size_t mapped = 0;
    return static_cast<T*>(scratch_detail::acquire(n * sizeof(T), mapped));
  }
  // The block's mapping follows from its size alone, as acquire chose it.
  void deallocate(T* p, std::size_t n) noexcept {
    scratch_detail::release(p, scratch_detail::mapped_bytes(n * sizeof(T)));
  }

  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
  template <typename U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept {
    return false;
  }
};

// A vector of a large array built afresh each time (its first touch is what costs).
template <typename T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace nadir
