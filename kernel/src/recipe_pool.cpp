// Storage of the lazy points' recipes (RootPoint::Recipe::operator new / delete) and of the other
// small objects made per constructed point (the segments' shared lines: detail::small_block_*).
//
// Every constructed point owns one small recipe (40 to 120 bytes), so an arrangement of a million
// crossings makes a million of them. Taken from malloc, each costs malloc's general path (nothing
// is freed during a build, so every request is carved from the top of the heap) plus its 8-byte
// header. Here each thread keeps free lists of blocks in 8-byte size classes and carves new
// blocks from 64 KiB chunks: a request is a pointer pop, a release a pointer push.
//
// Freed blocks stay on their class's list for the next recipes of that size (memory is not
// returned to the system, as with most of what malloc frees; peak use is what counts). When a
// thread ends, its lists and the rest of its chunk go to a shared depot, from which other threads
// refill before they take a new chunk, so that a program that starts many threads does not lose
// memory per thread. Chunks stay reachable from the depot (leak checkers see no leak).
//
// Alignment: blocks whose size is a multiple of 16 are 16-aligned (a type of alignment 16 has such
// a size), others 8-aligned, as operator new would give for those sizes. Under AddressSanitizer
// every recipe comes from ::operator new, so that ASan keeps checking them.
#include <arcsweep/kernel/huge_pages.hpp>  // ARCSWEEP_HUGE_PAGES_ASAN: whether ASan is on
#include <arcsweep/kernel/root_point.hpp>

#include <cstdint>
#include <mutex>
#include <new>
#include <tuple>
#include <utility>
#include <vector>

namespace arcsweep {
namespace {

#if defined(ARCSWEEP_HUGE_PAGES_ASAN)
constexpr bool kPooled = false;
#else
constexpr bool kPooled = true;
#endif

constexpr std::size_t kGrain = 8;
constexpr std::size_t kClasses = 16;  // blocks of 8 .. 128 bytes; larger recipes use ::operator new
constexpr std::size_t kChunkBytes = std::size_t{64} << 10;

struct Block {
  Block* next;
};

// Class c holds blocks of (c + 1) * kGrain bytes.
constexpr std::size_t class_of(std::size_t bytes) { return (bytes - 1) / kGrain; }

// One thread's lists and the rest of its current chunk. Trivially destructible, so that it stays
// usable to the thread's very end (recipes of static objects die after thread-local destructors).
struct Cache {
  Block* free[kClasses];
  char* cur;
  char* end;
  bool closed;  // the thread is ending: its lists went to the depot, which serves it from now on
};
thread_local Cache cache{};

// Lists and chunk remnants of ended threads; every chunk ever taken. Never destroyed (recipes may
// be freed during static destruction).
struct Depot {
  std::mutex m;
  Block* free[kClasses] = {};
  std::vector<std::pair<char*, char*>> remnants;
  std::vector<char*> chunks;
};
Depot& depot() {
  static Depot* d = new Depot;
  return *d;
}

void push(Block** list, void* p) {
  auto* b = static_cast<Block*>(p);
  b->next = *list;
  *list = b;
}

// Appends list `from` to *to (keeping both).
void splice(Block** to, Block* from) {
  if (!from) return;
  Block* last = from;
  while (last->next) last = last->next;
  last->next = *to;
  *to = from;
}

char* new_chunk(Depot& d) {  // d.m held
  char* chunk = static_cast<char*>(::operator new(kChunkBytes, std::align_val_t{16}));
  try {
    d.chunks.push_back(chunk);
  } catch (...) {
    ::operator delete(chunk, std::align_val_t{16});
    throw;
  }
  return chunk;
}

// A block of class c from the region [*cur, *end) (which stays 8-aligned), or null when the
// region is too short for it.
void* take_from(char** cur, char** end, std::size_t c) {
  const std::size_t bytes = (c + 1) * kGrain;
  if (!*cur) return nullptr;
  const std::size_t step = bytes % 16 == 0 ? reinterpret_cast<std::uintptr_t>(*cur) % 16 : 0;  // 0 or 8
  if (static_cast<std::size_t>(*end - *cur) < step + bytes) return nullptr;
  char* p = *cur + step;
  *cur = p + bytes;
  return p;
}

// A new region for [*cur, *end) that has room for a block of class c, and that block: a remnant
// of an ended thread, else a fresh chunk (d.m held). The rest of the old region is dropped (it
// was too short for this block: under 136 bytes).
void* refill(char** cur, char** end, std::size_t c, Depot& d) {
  while (!d.remnants.empty()) {
    std::tie(*cur, *end) = d.remnants.back();
    d.remnants.pop_back();
    if (void* p = take_from(cur, end, c)) return p;
  }
  *cur = new_chunk(d);
  *end = *cur + kChunkBytes;
  return take_from(cur, end, c);  // a fresh chunk always has room
}

// Hands this thread's lists and region to the depot when the thread ends.
struct Closer {
  Closer() = default;
  Closer(const Closer&) = delete;
  Closer& operator=(const Closer&) = delete;
  ~Closer() {
    Depot& d = depot();
    const std::lock_guard<std::mutex> lock(d.m);
    for (std::size_t c = 0; c < kClasses; ++c) {
      splice(&d.free[c], cache.free[c]);
      cache.free[c] = nullptr;
    }
    if (cache.cur && cache.end - cache.cur >= 16) {
      try {
        d.remnants.emplace_back(cache.cur, cache.end);
      } catch (...) {  // no room to remember it: the rest of the chunk is dropped
      }
    }
    cache.cur = cache.end = nullptr;
    cache.closed = true;
  }
};
thread_local Closer closer;

// The free list of class c is empty.
[[gnu::noinline]] void* allocate_slow(std::size_t c) {
  if (!cache.closed) {
    if (void* p = take_from(&cache.cur, &cache.end, c)) return p;  // no lock while the region lasts
    (void)&closer;  // its first use in this thread registers its destructor
    Depot& d = depot();
    const std::lock_guard<std::mutex> lock(d.m);
    if (Block* b = d.free[c]) {  // blocks of this class that ended threads left: all of them
      d.free[c] = nullptr;
      cache.free[c] = b->next;
      return b;
    }
    return refill(&cache.cur, &cache.end, c, d);
  }
  // The thread is ending: everything through the depot.
  Depot& d = depot();
  const std::lock_guard<std::mutex> lock(d.m);
  if (Block* b = d.free[c]) {
    d.free[c] = b->next;
    return b;
  }
  char* cur = nullptr;
  char* end = nullptr;
  void* p = refill(&cur, &end, c, d);
  if (end - cur >= 16) {
    try {
      d.remnants.emplace_back(cur, end);
    } catch (...) {  // no room to remember the rest: dropped
    }
  }
  return p;
}

}  // namespace

void* RootPoint::Recipe::operator new(std::size_t bytes) { return detail::small_block_allocate(bytes); }
void RootPoint::Recipe::operator delete(void* p, std::size_t bytes) noexcept { detail::small_block_free(p, bytes); }

void* detail::small_block_allocate(std::size_t bytes) {
  const std::size_t c = class_of(bytes);
  if (!kPooled || bytes == 0 || c >= kClasses) return ::operator new(bytes);
  if (Block* b = cache.free[c]) {
    cache.free[c] = b->next;
    return b;
  }
  return allocate_slow(c);
}

void detail::small_block_free(void* p, std::size_t bytes) noexcept {
  if (!p) return;
  const std::size_t c = class_of(bytes);
  if (!kPooled || bytes == 0 || c >= kClasses) {
    ::operator delete(p);
    return;
  }
  if (cache.closed) {
    Depot& d = depot();
    const std::lock_guard<std::mutex> lock(d.m);
    push(&d.free[c], p);
    return;
  }
  // A thread may free recipes without ever making one (an arrangement built by another): its
  // lists must reach the depot when it ends too. (A branch per release; the registration itself
  // happens once per thread.)
  if (!cache.free[c]) (void)&closer;
  push(&cache.free[c], p);
}

}  // namespace arcsweep
