// Scratch memory for large arrays that are overwritten before they are read:
// never zero-filled by us, kept between calls by whoever owns it, and backed
// by transparent huge pages where the kernel offers them (on this VM the first
// touch of a fresh 4 KiB page costs 4-14 us, of a 2 MiB page about 0.25 ms).
#pragma once

#include <cstddef>
#include <cstring>
#include <type_traits>
#include <utility>

namespace nadir {

// Asks the kernel to back the 2 MiB-aligned interior of [data, data + bytes)
// with huge pages on first touch (madvise MADV_HUGEPAGE). For memory someone
// else allocated (a std::vector's buffer); a no-op where unsupported.
void advise_huge_pages(void* data, std::size_t bytes);

namespace scratch_detail {
// Raw bytes: small blocks from the heap, large ones mapped 2 MiB-aligned with
// the huge-page advice. `mapped` is what release() needs back.
void* acquire(std::size_t bytes, std::size_t& mapped);
void release(void* data, std::size_t mapped);
// What acquire(bytes, mapped) sets `mapped` to: a function of the size alone.
std::size_t mapped_bytes(std::size_t bytes);
}  // namespace scratch_detail

// A growable array of trivially copyable T whose contents are unspecified
// after it grows. Move-only.
template <typename T>
class ScratchArray {
  static_assert(std::is_trivially_copyable_v<T>, "scratch arrays hold plain data");

 public:
  ScratchArray() = default;
  ScratchArray(const ScratchArray&) = delete;
  ScratchArray& operator=(const ScratchArray&) = delete;
  ScratchArray(ScratchArray&& o) noexcept { swap(o); }
  ScratchArray& operator=(ScratchArray&& o) noexcept {
    ScratchArray(std::move(o)).swap(*this);
    return *this;
  }
  ~ScratchArray() { scratch_detail::release(data_, mapped_); }

  // At least n elements; the old contents are lost when it has to grow.
  T* reserve(std::size_t n) {
    if (n > capacity_) {
      scratch_detail::release(data_, mapped_);
      data_ = nullptr;
      capacity_ = mapped_ = 0;
      data_ = static_cast<T*>(scratch_detail::acquire(n * sizeof(T), mapped_));
      capacity_ = n;
    }
    return data_;
  }
  // n elements set to the bytes of `byte` (memset), e.g. 0, or 0xff for NaN floats.
  T* fill_bytes(std::size_t n, unsigned char byte) {
    T* p = reserve(n);
    if (n > 0) std::memset(static_cast<void*>(p), byte, n * sizeof(T));
    return p;
  }

  T* data() { return data_; }
  const T* data() const { return data_; }
  std::size_t capacity() const { return capacity_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

 private:
  void swap(ScratchArray& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(capacity_, o.capacity_);
    std::swap(mapped_, o.mapped_);
  }
  T* data_ = nullptr;
  std::size_t capacity_ = 0;
  std::size_t mapped_ = 0;  // 0: from the heap (or empty)
};

}  // namespace nadir
