#pragma once
// Private to the arrangement library: work buffers kept per thread between calls. A scene is many
// small calls (the tiger is 130 paths of about 50 segments), and each call's work vectors,
// allocated and freed every time, cost a good part of its time; kept, they are cleared and
// refilled in the capacity they already have.
//
// An engine declares its buffers once, as the fields of a plain struct (an aggregate: no
// constructors, no base classes, every field a vector or such a struct), and holds a Kept of it:
//
//   struct SweepBuffers { std::vector<Strand> strands; std::vector<std::uint32_t> order; ... };
//   class Sweep { detail::Kept<SweepBuffers> b_; ... b_->strands ... };
//
// Kept moves this thread's buffers into the engine (a fresh set when they are in use: re-entry)
// and back when the engine ends, releasing every field that grew past kKeptBytes on the way
// (release_all visits the fields itself, so no field can be forgotten). The buffers hold whatever
// the last call left: an engine clears or assigns each before use.
#include <cstddef>
#include <type_traits>
#include <utility>

namespace arcsweep::detail {

/// Buffers at most this many bytes are kept between calls; larger ones go back to the allocator.
/// (Smaller limits made the paths of a few hundred segments in a scene lose their arrays at the
/// end of each call, and glibc gave the pages back: every call paid their page faults again. What
/// a thread keeps is the working set of its largest recent path.)
constexpr std::size_t kKeptBytes = std::size_t{512} << 10;

template <class Vector>
void release_if_large(Vector& v, std::size_t limit = kKeptBytes) {
  if (v.capacity() * sizeof(typename Vector::value_type) > limit) Vector().swap(v);
  else v.clear();
}

namespace fields {
// The number of fields of an aggregate: the most initializers T{...} accepts, each an Any that
// converts to whatever its field is.
struct Any {
  template <class T>
  operator T&() const;  // NOLINT: converts implicitly (declared only: used in decltype)
};
template <class T, class Seq, class = void>
struct Takes : std::false_type {};
template <class T, std::size_t... I>
struct Takes<T, std::index_sequence<I...>, std::void_t<decltype(T{(void(I), Any{})...})>> : std::true_type {};
template <class T, std::size_t N = 0>
constexpr std::size_t count() {
  if constexpr (Takes<T, std::make_index_sequence<N + 1>>::value) return count<T, N + 1>();
  else return N;
}
template <class T, class = void>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<T, std::void_t<decltype(std::declval<T&>().capacity()), typename T::value_type>> : std::true_type {};
}  // namespace fields

/// Fields of a buffers struct that hold no buffer of their own (numbers, flags and the types
/// named here) are left as they are.
template <class T>
struct KeptAsIs : std::is_arithmetic<T> {};

/// release_if_large on every vector of a buffers struct, and of the structs among its fields.
template <class B>
void release_all(B& b) {
  if constexpr (fields::IsVector<B>::value) {
    release_if_large(b);
  } else if constexpr (KeptAsIs<B>::value) {
    return;
  } else {
    static_assert(std::is_aggregate_v<B>, "a buffers struct is an aggregate of vectors and buffers structs");
    constexpr std::size_t n = fields::count<B>();
    static_assert(n >= 1 && n <= 16, "release_all reads up to 16 fields (add a case below)");
    const auto each = [](auto&... f) { (release_all(f), ...); };
    // clang-format off
    if constexpr (n == 1) { auto& [a] = b; each(a); }
    else if constexpr (n == 2) { auto& [a, c] = b; each(a, c); }
    else if constexpr (n == 3) { auto& [a, c, d] = b; each(a, c, d); }
    else if constexpr (n == 4) { auto& [a, c, d, e] = b; each(a, c, d, e); }
    else if constexpr (n == 5) { auto& [a, c, d, e, f] = b; each(a, c, d, e, f); }
    else if constexpr (n == 6) { auto& [a, c, d, e, f, g] = b; each(a, c, d, e, f, g); }
    else if constexpr (n == 7) { auto& [a, c, d, e, f, g, h] = b; each(a, c, d, e, f, g, h); }
    else if constexpr (n == 8) { auto& [a, c, d, e, f, g, h, i] = b; each(a, c, d, e, f, g, h, i); }
    else if constexpr (n == 9) { auto& [a, c, d, e, f, g, h, i, j] = b; each(a, c, d, e, f, g, h, i, j); }
    else if constexpr (n == 10) { auto& [a, c, d, e, f, g, h, i, j, k] = b; each(a, c, d, e, f, g, h, i, j, k); }
    else if constexpr (n == 11) { auto& [a, c, d, e, f, g, h, i, j, k, l] = b; each(a, c, d, e, f, g, h, i, j, k, l); }
    else if constexpr (n == 12) { auto& [a, c, d, e, f, g, h, i, j, k, l, m] = b; each(a, c, d, e, f, g, h, i, j, k, l, m); }
    else if constexpr (n == 13) { auto& [a, c, d, e, f, g, h, i, j, k, l, m, o] = b; each(a, c, d, e, f, g, h, i, j, k, l, m, o); }
    else if constexpr (n == 14) { auto& [a, c, d, e, f, g, h, i, j, k, l, m, o, p] = b; each(a, c, d, e, f, g, h, i, j, k, l, m, o, p); }
    else if constexpr (n == 15) { auto& [a, c, d, e, f, g, h, i, j, k, l, m, o, p, q] = b; each(a, c, d, e, f, g, h, i, j, k, l, m, o, p, q); }
    else { auto& [a, c, d, e, f, g, h, i, j, k, l, m, o, p, q, r] = b; each(a, c, d, e, f, g, h, i, j, k, l, m, o, p, q, r); }
    // clang-format on
  }
}

/// This thread's buffers B for the lifetime of an engine (see the top of this file). Held by
/// value, so that the engine's loops read b_->x as one of its own members.
template <class B>
class Kept {
 public:
  Kept() {
    Slot& s = slot();
    if (!s.busy) {
      s.busy = true;
      owner_ = true;
      b_ = std::move(s.buffers);
    }
  }
  ~Kept() {
    if (!owner_) return;  // a re-entrant call's fresh buffers go
    Slot& s = slot();
    release_all(b_);
    s.buffers = std::move(b_);
    s.busy = false;
  }
  Kept(const Kept&) = delete;
  Kept& operator=(const Kept&) = delete;

  B& operator*() { return b_; }
  B* operator->() { return &b_; }
  const B* operator->() const { return &b_; }

 private:
  struct Slot {
    B buffers;
    bool busy = false;
  };
  static Slot& slot() {
    thread_local Slot s;
    return s;
  }
  B b_;
  bool owner_ = false;
};

}  // namespace arcsweep::detail
