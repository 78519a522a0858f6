#pragma once
// A std::allocator replacement for large arrays streamed by every step (the
// lattice populations): 2 MiB aligned, rounded up to whole 2 MiB pages, and
// marked for transparent huge pages (madvise MADV_HUGEPAGE; Linux's default
// THP mode "madvise" gives huge pages only to memory that asks). The D3Q19
// sweep streams 19 arrays at once; with 4 KiB pages every 512 cells of each
// stream cost a TLB miss. Where THP is off or madvise fails, the memory is
// ordinary pages: correctness never depends on it.
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace biofsi::core {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t page = std::size_t(2) << 20;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = (n * sizeof(T) + page - 1) / page * page;
    void* p = std::aligned_alloc(page, bytes);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, bytes, MADV_HUGEPAGE);  // advice only: ignored where THP is off
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace biofsi::core
