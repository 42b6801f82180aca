#include <arcsweep/kernel/huge_pages.hpp>

#include <cstdint>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace arcsweep {

#if defined(__linux__) && defined(MADV_HUGEPAGE) && !defined(ARCSWEEP_HUGE_PAGES_ASAN)
namespace {
constexpr std::size_t round_up(std::size_t bytes) { return (bytes + kHugePageBytes - 1) & ~(kHugePageBytes - 1); }
}  // namespace

void* huge_page_allocate(std::size_t bytes) {
  if (bytes < kHugePageBytes) return ::operator new(bytes);
  const std::size_t size = round_up(bytes);
  if (size < bytes) throw std::bad_alloc();  // overflow
  // Map one huge page more than needed and unmap the ends, so that the block starts on a 2 MiB
  // boundary (only whole aligned 2 MiB ranges can be huge pages).
  void* raw = mmap(nullptr, size + kHugePageBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const std::uintptr_t r = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t start = (r + kHugePageBytes - 1) & ~std::uintptr_t{kHugePageBytes - 1};
  if (start > r) munmap(raw, start - r);
  if (const std::size_t tail = kHugePageBytes - (start - r); tail > 0) munmap(reinterpret_cast<void*>(start + size), tail);
  // Only the whole 2 MiB pages of the block: a partial last one would be resident as a whole.
  // Refused (THP disabled, ...): ordinary pages, nothing to report.
  if (const std::size_t whole = bytes & ~(kHugePageBytes - 1); whole > 0)
    (void)madvise(reinterpret_cast<void*>(start), whole, MADV_HUGEPAGE);
  return reinterpret_cast<void*>(start);
}

void huge_page_deallocate(void* p, std::size_t bytes) noexcept {
  if (bytes < kHugePageBytes) {
    ::operator delete(p);
    return;
  }
  munmap(p, round_up(bytes));
}
#else
void* huge_page_allocate(std::size_t bytes) { return ::operator new(bytes); }
void huge_page_deallocate(void* p, std::size_t) noexcept { ::operator delete(p); }
#endif

}  // namespace arcsweep
