// Huge-page advice and the raw allocation behind ScratchArray.
#include "engine/common/scratch_memory.h"

#include <sys/mman.h>

#include <cstdint>
#include <new>

namespace nadir {
namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;
// Below this a block comes from the heap: a huge page would zero more than it
// saves. One 2 MiB fault costs about what 20 fresh 4 KiB pages do here, so
// from 256 KiB (64 pages) on, the huge page is cheaper.
constexpr std::size_t kMapAtLeast = std::size_t(256) << 10;

std::uintptr_t round_up(std::uintptr_t v, std::size_t to) { return (v + to - 1) & ~(to - 1); }

}  // namespace

void advise_huge_pages(void* data, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = round_up(begin, kHugePage);
  const std::uintptr_t last = (begin + bytes) & ~(kHugePage - 1);
  if (data && last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

namespace scratch_detail {

std::size_t mapped_bytes(std::size_t bytes) {
  return bytes < kMapAtLeast ? 0 : round_up(bytes, kHugePage);
}

void* acquire(std::size_t bytes, std::size_t& mapped) {
  mapped = 0;
  if (bytes < kMapAtLeast) return ::operator new(bytes == 0 ? 1 : bytes);
  // Map a huge page more than needed, then trim to a 2 MiB-aligned span so
  // that the whole block can be huge pages.
  const std::size_t span = mapped_bytes(bytes);
  void* raw =
      mmap(nullptr, span + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto begin = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = round_up(begin, kHugePage);
  if (aligned > begin) munmap(raw, aligned - begin);
  const std::uintptr_t tail = aligned + span;
  const std::uintptr_t end = begin + span + kHugePage;
  if (end > tail) munmap(reinterpret_cast<void*>(tail), end - tail);
  advise_huge_pages(reinterpret_cast<void*>(aligned), span);
  mapped = span;
  return reinterpret_cast<void*>(aligned);
}

void release(void* data, std::size_t mapped) {
  if (!data) return;
  if (mapped > 0)
    munmap(data, mapped);
  else
    ::operator delete(data);
}

}  // namespace scratch_detail
}  // namespace nadir
