// BigVector's allocator: large blocks mapped on their own, aligned for huge pages; small ones and
// the contents behave like any vector's.
#include <catch2/catch.hpp>

#include <cstdint>
#include <numeric>

#include <arcsweep/kernel/huge_pages.hpp>

using namespace arcsweep;

TEST_CASE("huge-page blocks are usable memory of the size asked for", "[kernel][memory]") {
  for (const std::size_t bytes : {std::size_t{1}, std::size_t{4096}, kHugePageBytes - 1, kHugePageBytes,
                                  kHugePageBytes + 1, 3 * kHugePageBytes + 12345}) {
    auto* p = static_cast<unsigned char*>(huge_page_allocate(bytes));
    REQUIRE(p != nullptr);
    if (kHugePageBlocksMapped && bytes >= kHugePageBytes) CHECK(reinterpret_cast<std::uintptr_t>(p) % kHugePageBytes == 0);
    for (std::size_t i = 0; i < bytes; ++i) p[i] = static_cast<unsigned char>(i * 7);
    bool same = true;
    for (std::size_t i = 0; i < bytes; ++i) same = same && p[i] == static_cast<unsigned char>(i * 7);
    CHECK(same);
    huge_page_deallocate(p, bytes);
  }
}

TEST_CASE("a BigVector grows across the huge-page threshold keeping its elements", "[kernel][memory]") {
  BigVector<std::uint64_t> v;
  const std::size_t n = 3 * kHugePageBytes / sizeof(std::uint64_t) + 17;  // several reallocations
  for (std::size_t i = 0; i < n; ++i) v.push_back(i * i);
  bool same = true;
  for (std::size_t i = 0; i < n; ++i) same = same && v[i] == i * i;
  CHECK(same);
  BigVector<std::uint64_t> w(v);  // copies and moves keep the contents
  BigVector<std::uint64_t> m(std::move(v));
  CHECK(w == m);
  m.resize(10);
  m.shrink_to_fit();  // back below the threshold: from operator new again
  CHECK(std::accumulate(m.begin(), m.end(), std::uint64_t{0}) == 285);
}
