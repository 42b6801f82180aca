#pragma once
// Storage for large arrays, and the cost of first touching memory.
//
// Every 4 KiB page an array writes for the first time is a page fault. On a virtual machine a fault
// costs microseconds (a large part of the time of building a large arrangement went to them on
// this project's machine), and an arrangement of a million vertices fills tens of thousands of
// fresh pages: its vertex, edge and half-edge arrays, and their copies while they grow. Linux can
// back memory with 2 MiB pages instead (transparent huge pages), one fault each, where asked to with
// madvise. HugePageAllocator does that for large blocks: at least kHugePageBytes, mapped on their
// own, 2 MiB-aligned, and advised before their first write; smaller ones come from operator new.
// A hint only: where the system declines (THP off, no free huge page) or elsewhere than Linux,
// the memory is ordinary memory.
//
// The cost in memory: a large array's last 2 MiB page is resident as a whole once any of it is
// written (at most 2 MiB per array); capacity never written stays unmapped as before.
#include <cstddef>
#include <vector>

namespace arcsweep {

/// Blocks at least this large (bytes) are mapped on their own and advised.
inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

// Under AddressSanitizer every block comes from operator new, so that ASan keeps checking the
// large arrays too (it cannot see into blocks mapped by hand).
#if defined(__SANITIZE_ADDRESS__)
#define ARCSWEEP_HUGE_PAGES_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ARCSWEEP_HUGE_PAGES_ASAN 1
#endif
#endif
/// Whether large blocks are mapped (2 MiB-aligned) here, rather than taken from operator new.
#if defined(__linux__) && !defined(ARCSWEEP_HUGE_PAGES_ASAN)
inline constexpr bool kHugePageBlocksMapped = true;
#else
inline constexpr bool kHugePageBlocksMapped = false;
#endif

/// A block of `bytes` (throws std::bad_alloc); large blocks as described above.
void* huge_page_allocate(std::size_t bytes);
/// Releases a block from huge_page_allocate(bytes), the same `bytes`.
void huge_page_deallocate(void* p, std::size_t bytes) noexcept;

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}  // NOLINT: rebinding
  T* allocate(std::size_t n) { return static_cast<T*>(huge_page_allocate(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { huge_page_deallocate(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept { return false; }
};

/// A vector for arrays that can grow to megabytes (an arrangement's vertices, edges, ...).
template <class T>
using BigVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace arcsweep
